//! Small pieces the command-line tools (`evolve`, `bench_tasks`) share:
//! strict flag parsing with clear errors, a progress bar on stderr, loading
//! a task by name or path, and human-readable run summaries.
//!
//! Written here rather than pulled from a crate: the tools need a dozen
//! flags and one bar, and every message should say what to type instead.

use crate::evolution::species_variety;
use crate::evolution::{Evolution, GenerationReport};
use crate::files;
use crate::files::LoadError;
use crate::model::LoadedTask;
use std::collections::BTreeMap;
use std::io::{IsTerminal, Write};
use std::path::Path;
use std::time::{Duration, Instant};

/// One flag a tool accepts.
#[derive(Debug, Clone, Copy)]
pub struct FlagSpec {
    /// `--name`.
    pub name: &'static str,
    /// Placeholder of its value (`N`, `PATH`), `None` for a switch.
    pub value: Option<&'static str>,
    /// One line of help.
    pub help: &'static str,
}

/// Parsed flags: values by flag name, switches present.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Flags {
    values: BTreeMap<&'static str, String>,
}

impl Flags {
    /// Parses `args` (without the program name) against `spec`. Refuses
    /// unknown flags, positional arguments, missing values and repeats.
    pub fn parse(args: &[String], spec: &[FlagSpec]) -> Result<Flags, String> {
        let mut out = Flags::default();
        let mut i = 0;
        while i < args.len() {
            let arg = &args[i];
            let (name, inline) = match arg.split_once('=') {
                Some((n, v)) if n.starts_with("--") => (n, Some(v.to_string())),
                _ => (arg.as_str(), None),
            };
            let Some(flag) = spec.iter().find(|f| f.name == name) else {
                let hint = if name.starts_with("--") {
                    format!("unknown flag `{name}`")
                } else {
                    format!("unexpected argument `{arg}` (flags start with --)")
                };
                return Err(hint);
            };
            if out.values.contains_key(flag.name) {
                return Err(format!("`{}` is given twice", flag.name));
            }
            let value = match (flag.value, inline) {
                (None, None) => String::new(),
                (None, Some(_)) => return Err(format!("`{}` takes no value", flag.name)),
                (Some(_), Some(v)) => v,
                (Some(placeholder), None) => {
                    i += 1;
                    match args.get(i) {
                        Some(v) if !v.starts_with("--") => v.clone(),
                        _ => {
                            return Err(format!(
                                "`{}` needs a value: {} {placeholder}",
                                flag.name, flag.name
                            ))
                        }
                    }
                }
            };
            out.values.insert(flag.name, value);
            i += 1;
        }
        Ok(out)
    }

    /// Whether a switch (or flag) was given.
    pub fn has(&self, name: &str) -> bool {
        self.values.contains_key(name)
    }

    /// The value of a flag, if given.
    pub fn get(&self, name: &str) -> Option<&str> {
        self.values.get(name).map(String::as_str)
    }

    /// A whole number in `[min, max]`, or `default` when absent.
    pub fn number(&self, name: &str, default: u64, min: u64, max: u64) -> Result<u64, String> {
        let Some(v) = self.get(name) else {
            return Ok(default);
        };
        let n: u64 = v
            .parse()
            .map_err(|_| format!("`{name}` must be a whole number, got `{v}`"))?;
        if n < min || n > max {
            return Err(format!("`{name}` must be between {min} and {max}, got {n}"));
        }
        Ok(n)
    }
}

/// The usage text of a tool.
pub fn usage(tool: &str, about: &str, spec: &[FlagSpec]) -> String {
    let mut out = format!("{about}\n\nusage: {tool} [flags]\n\nflags:\n");
    for f in spec {
        let head = match f.value {
            Some(v) => format!("{} {v}", f.name),
            None => f.name.to_string(),
        };
        out.push_str(&format!("  {head:<24} {}\n", f.help));
    }
    out
}

/// Loads a task given as a built-in name (`quadbot-stand`) or as a path to a
/// `.task.json` file (its creature is looked up next to it).
pub fn load_task_arg(arg: &str) -> Result<LoadedTask, LoadError> {
    let looks_like_path = arg.contains('/') || arg.contains('\\') || arg.ends_with(".json");
    if !looks_like_path {
        let dir = files::creatures_dir();
        if !dir.join(format!("{arg}{}", files::TASK_SUFFIX)).is_file() {
            let known = files::list_tasks(&dir);
            return Err(LoadError {
                file: format!("{arg}{}", files::TASK_SUFFIX),
                path: String::new(),
                line: 0,
                column: 0,
                reason: format!(
                    "no built-in task named '{arg}' (built-in: {}); or give a path to a .task.json file",
                    known.join(", ")
                ),
            });
        }
        return crate::model::load_builtin_task(arg);
    }
    let path = Path::new(arg);
    let file = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let Some(name) = file.strip_suffix(files::TASK_SUFFIX) else {
        return Err(LoadError {
            file,
            path: String::new(),
            line: 0,
            column: 0,
            reason: format!("a task file's name ends with `{}`", files::TASK_SUFFIX),
        });
    };
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    crate::model::load_task(dir, name)
}

/// A one-line progress bar on stderr, redrawn at most 10 times a second and
/// only when stderr is a terminal (logs stay clean).
pub struct ProgressBar {
    total: u64,
    started: Instant,
    last_draw: Option<Instant>,
    enabled: bool,
}

impl ProgressBar {
    /// A bar counting to `total`.
    pub fn new(total: u64) -> ProgressBar {
        ProgressBar {
            total: total.max(1),
            started: Instant::now(),
            last_draw: None,
            enabled: std::io::stderr().is_terminal(),
        }
    }

    /// Shows `done` of `total` with a short message.
    pub fn set(&mut self, done: u64, message: &str) {
        if !self.enabled {
            return;
        }
        let now = Instant::now();
        if self
            .last_draw
            .is_some_and(|t| now - t < Duration::from_millis(100))
            && done < self.total
        {
            return;
        }
        self.last_draw = Some(now);
        const WIDTH: u64 = 30;
        let filled = (done.min(self.total) * WIDTH / self.total) as usize;
        let elapsed = self.started.elapsed().as_secs_f64();
        let eta = if done > 0 {
            format!(
                "eta {:>4.0} s",
                elapsed / done as f64 * (self.total - done.min(self.total)) as f64
            )
        } else {
            "eta    ? s".to_string()
        };
        let bar = format!(
            "{}{}",
            "#".repeat(filled),
            "-".repeat(WIDTH as usize - filled)
        );
        let mut err = std::io::stderr();
        let _ = write!(
            err,
            "\r\x1b[2K[{bar}] {done}/{} {eta}  {message}",
            self.total
        );
        let _ = err.flush();
    }

    /// Clears the bar so the next line starts clean.
    pub fn clear(&mut self) {
        if self.enabled {
            let mut err = std::io::stderr();
            let _ = write!(err, "\r\x1b[2K");
            let _ = err.flush();
        }
    }
}

/// Runs `f` with `threads` worker threads for the evaluations inside it
/// (a rayon pool natively; WASM has one thread and just runs `f`).
pub fn with_threads<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> Result<T, String> {
    #[cfg(not(target_arch = "wasm32"))]
    {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| format!("cannot start {threads} threads: {e}"))?;
        Ok(pool.install(f))
    }
    #[cfg(target_arch = "wasm32")]
    {
        let _ = threads;
        Ok(f())
    }
}

/// One line of statistics for a generation.
pub fn generation_line(r: &GenerationReport) -> String {
    let solved = if r.champion_solved {
        "yes".to_string()
    } else if r.solved_count > 0 {
        format!("no ({} others)", r.solved_count)
    } else {
        "no".to_string()
    };
    let broken = if r.broken_count > 0 {
        format!("  broken {}", r.broken_count)
    } else {
        String::new()
    };
    format!(
        "gen {:>4}  best {:>10.3}  mean {:>10.3}  species {:>3}  solved {solved:<12} {:>6.2} s{broken}",
        r.neat.generation, r.neat.best_fitness, r.neat.mean_fitness, r.neat.species_count, r.wall_seconds
    )
}

/// The end-of-run summary: species, each champion's behaviour, distances.
pub fn variety_summary(evolution: &Evolution) -> String {
    let names = evolution.task().loaded().behaviour_spec();
    let champions = evolution.species_champions();
    let mut out = format!(
        "{} species in the last generation; champion behaviours ({}):\n",
        champions.len(),
        names.names().join(", ")
    );
    for c in champions {
        let v: Vec<String> = c.behaviour.iter().map(|x| format!("{x:.2}")).collect();
        out.push_str(&format!(
            "  species {:>3} ({:>3} members) fitness {:>10.3} solved {:<3} [{}]\n",
            c.species,
            c.size,
            c.fitness,
            if c.flags & crate::evolution::flags::SOLVED != 0 {
                "yes"
            } else {
                "no"
            },
            v.join(", ")
        ));
    }
    let variety = species_variety(evolution);
    if champions.len() > 1 {
        out.push_str("behaviour distances between species champions:\n");
        for (c, row) in champions.iter().zip(&variety.matrix) {
            let cells: Vec<String> = row.iter().map(|d| format!("{d:>6.2}")).collect();
            out.push_str(&format!("  {:>3} {}\n", c.species, cells.join(" ")));
        }
        out.push_str(&format!(
            "mean distance {:.3}, min distance {:.3}\n",
            variety.mean, variety.min
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const SPEC: [FlagSpec; 3] = [
        FlagSpec {
            name: "--seed",
            value: Some("S"),
            help: "",
        },
        FlagSpec {
            name: "--quick",
            value: None,
            help: "",
        },
        FlagSpec {
            name: "--task",
            value: Some("NAME"),
            help: "",
        },
    ];

    fn args(a: &[&str]) -> Vec<String> {
        a.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn flags_parse_strictly() {
        let f = Flags::parse(&args(&["--seed", "3", "--quick", "--task=a"]), &SPEC).expect("ok");
        assert_eq!(f.number("--seed", 1, 0, 10), Ok(3));
        assert!(f.has("--quick"));
        assert_eq!(f.get("--task"), Some("a"));
        let e = |a: &[&str]| Flags::parse(&args(a), &SPEC).unwrap_err();
        assert!(e(&["--sed", "3"]).contains("unknown flag `--sed`"));
        assert!(e(&["--seed"]).contains("needs a value"));
        assert!(e(&["--seed", "--quick"]).contains("needs a value"));
        assert!(e(&["--quick=1"]).contains("takes no value"));
        assert!(e(&["--seed", "1", "--seed", "2"]).contains("twice"));
        assert!(e(&["extra"]).contains("unexpected argument"));
        let f = Flags::parse(&args(&["--seed", "x"]), &SPEC).expect("parsed");
        assert!(f
            .number("--seed", 1, 0, 10)
            .unwrap_err()
            .contains("whole number"));
        let f = Flags::parse(&args(&["--seed", "11"]), &SPEC).expect("parsed");
        assert!(f
            .number("--seed", 1, 0, 10)
            .unwrap_err()
            .contains("between"));
    }

    #[test]
    fn task_arguments() {
        assert!(load_task_arg("quadbot-stand").is_ok());
        let dir = files::creatures_dir().join("quadbot-stand.task.json");
        assert!(load_task_arg(&dir.to_string_lossy()).is_ok());
        let e = load_task_arg("no-such-task").unwrap_err();
        assert!(e.to_string().contains("no-such-task.task.json"), "{e}");
        let e = load_task_arg("x/quadbot.creature.json").unwrap_err();
        assert!(e.to_string().contains(".task.json"), "{e}");
    }
}
