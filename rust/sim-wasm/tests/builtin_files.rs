//! The built-in task and creature files are embedded in the crate (build.rs),
//! so the tools and the Python package find them wherever they run: the
//! embedded copies are exactly the folder's files, and `evolve` evolves a
//! built-in task with `web/public/creatures` out of sight (an empty folder
//! mounted over it in a private mount namespace).

use sim::files::{builtin_files, CREATURE_SUFFIX, TASK_SUFFIX};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The folder the built-ins are embedded from (tests run in the checkout).
fn source_folder() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../web/public/creatures")
        .canonicalize()
        .expect("web/public/creatures")
}

#[test]
fn the_embedded_copies_are_the_folders_files_byte_for_byte() {
    let mut on_disk: Vec<(String, String)> = std::fs::read_dir(source_folder())
        .expect("folder")
        .map(|e| e.expect("entry"))
        .filter_map(|e| {
            let name = e.file_name().into_string().ok()?;
            (name.ends_with(TASK_SUFFIX) || name.ends_with(CREATURE_SUFFIX)).then(|| {
                let text = std::fs::read_to_string(e.path()).expect("readable");
                (name, text)
            })
        })
        .collect();
    on_disk.sort();
    let embedded: Vec<(String, String)> = builtin_files()
        .iter()
        .map(|(n, t)| (n.to_string(), t.to_string()))
        .collect();
    let names = |files: &[(String, String)]| files.iter().map(|f| f.0.clone()).collect::<Vec<_>>();
    assert_eq!(names(&embedded), names(&on_disk));
    assert!(on_disk.len() >= 10, "{:?}", names(&on_disk));
    for ((name, text), (_, disk)) in embedded.iter().zip(&on_disk) {
        assert!(
            text == disk,
            "{name}: the embedded copy differs from the file"
        );
    }
}

/// `sh -c script` in a new user and mount namespace (root inside it), or
/// `None` when this system does not allow one.
fn in_private_mounts(script: &str) -> Option<std::process::Output> {
    let probe = Command::new("unshare")
        .args(["-rm", "true"])
        .output()
        .ok()?;
    if !probe.status.success() {
        return None;
    }
    Some(
        Command::new("unshare")
            .args(["-rm", "sh", "-c", script])
            .output()
            .expect("unshare runs"),
    )
}

#[test]
fn evolve_runs_a_builtin_task_with_the_creature_folder_hidden() {
    let scratch = std::env::temp_dir().join(format!("cf-builtin-{}", std::process::id()));
    let empty = scratch.join("empty");
    std::fs::create_dir_all(&empty).expect("temp dir");
    let out = scratch.join("stand.run.json");
    let folder = source_folder();
    // The check inside the namespace proves the folder really is hidden there.
    let script = format!(
        "mount --bind '{empty}' '{folder}' && test ! -e '{folder}/quadbot-stand.task.json' && \
         cd '{scratch}' && exec '{evolve}' --task quadbot-stand --generations 1 --seed 3 \
         --neat '{{\"population_size\": 6}}' --out '{out}'",
        empty = empty.display(),
        folder = folder.display(),
        scratch = scratch.display(),
        evolve = env!("CARGO_BIN_EXE_evolve"),
        out = out.display(),
    );
    let Some(result) = in_private_mounts(&script) else {
        eprintln!("skipped: this system allows no user/mount namespace (unshare -rm)");
        return;
    };
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&result.stdout),
        String::from_utf8_lossy(&result.stderr)
    );
    assert!(
        result.status.success(),
        "evolve with the folder hidden failed:\n{text}"
    );
    let run = std::fs::read_to_string(&out).expect("run file written");
    assert!(run.contains("\"quadbot-stand\""), "{run}");
    // Outside the namespace the folder is untouched.
    assert!(folder.join("quadbot-stand.task.json").is_file());
    std::fs::remove_dir_all(&scratch).ok();
}
