//! `bench_neat`: the NEAT engine's benchmarks (run with `--release`).
//!
//! - `xor`: 100 seeds of XOR (population 150, at most 150 generations): how many
//!   solve, mean generations and evaluations, mean hidden nodes of solutions.
//! - `double_pole`: seeds of double-pole balancing with velocities.
//! - `reproduce`: median time of one `advance` (speciation and reproduction,
//!   no evaluation) for 150 genomes with 31 inputs and 60 outputs after 50
//!   generations of growth under random fitness (the creature default config,
//!   subtractive mutations off so the genomes grow).
//! - `xor_timing`: ms per XOR generation (evaluation included) over 300
//!   generations without stopping at a solution, best of three runs, to
//!   compare with neat-python.
//!
//! Prints one JSON object per section, then a summary object on the last line.
//! Options: `--xor-runs N`, `--dp-runs N`, `--only SECTION`, `--xor-config JSON`,
//! `--dp-config JSON` (overrides applied to the experiment configs),
//! `--seed-offset N` (first seed; default 0).

use neat::experiments::{double_pole, xor, RunResult};
use neat::{NeatConfig, Network, Population, Rng};
use serde_json::{json, Value};
use std::io::Write;
use std::time::Instant;

struct Options {
    xor_runs: u64,
    dp_runs: u64,
    only: Option<String>,
    xor_overrides: Option<String>,
    dp_overrides: Option<String>,
    seed_offset: u64,
}

fn parse_args() -> Result<Options, String> {
    let mut o = Options {
        xor_runs: 100,
        dp_runs: 100,
        only: None,
        xor_overrides: None,
        dp_overrides: None,
        seed_offset: 0,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().ok_or(format!("{a} needs a value"));
        match a.as_str() {
            "--xor-runs" => o.xor_runs = value()?.parse().map_err(|e| format!("{e}"))?,
            "--dp-runs" => o.dp_runs = value()?.parse().map_err(|e| format!("{e}"))?,
            "--only" => o.only = Some(value()?),
            "--xor-config" => o.xor_overrides = Some(value()?),
            "--dp-config" => o.dp_overrides = Some(value()?),
            "--seed-offset" => o.seed_offset = value()?.parse().map_err(|e| format!("{e}"))?,
            _ => return Err(format!("unknown option {a}")),
        }
    }
    Ok(o)
}

fn with_overrides(mut cfg: NeatConfig, overrides: &Option<String>) -> Result<NeatConfig, String> {
    if let Some(text) = overrides {
        cfg.apply_overrides_json(text).map_err(|e| e.to_string())?;
    }
    Ok(cfg)
}

fn summarize(results: &[RunResult]) -> Value {
    let runs = results.len();
    let solved: Vec<&RunResult> = results.iter().filter(|r| r.solved).collect();
    let mean = |f: &dyn Fn(&RunResult) -> f64| {
        if solved.is_empty() {
            0.0
        } else {
            solved.iter().map(|r| f(r)).sum::<f64>() / solved.len() as f64
        }
    };
    let mut evals: Vec<u64> = solved.iter().map(|r| r.evaluations).collect();
    evals.sort_unstable();
    json!({
        "runs": runs,
        "solved": solved.len(),
        "mean_generations": mean(&|r| r.generations as f64),
        "mean_evaluations": mean(&|r| r.evaluations as f64),
        "median_evaluations": evals.get(evals.len() / 2).copied().unwrap_or(0),
        "max_evaluations": evals.last().copied().unwrap_or(0),
        "mean_hidden_nodes": mean(&|r| r.hidden_nodes as f64),
        "mean_connections": mean(&|r| r.connections as f64),
    })
}

fn bench_xor(runs: u64, offset: u64, cfg: &NeatConfig) -> Result<Value, String> {
    let t = Instant::now();
    let mut results = Vec::new();
    for seed in offset..offset + runs {
        results.push(xor::run(cfg, seed, 150).map_err(|e| e.to_string())?);
    }
    let mut v = summarize(&results);
    v["seconds"] = json!(t.elapsed().as_secs_f64());
    Ok(v)
}

fn bench_double_pole(runs: u64, offset: u64, cfg: &NeatConfig) -> Result<Value, String> {
    let t = Instant::now();
    let mut results = Vec::new();
    for seed in offset..offset + runs {
        results.push(double_pole::run(cfg, seed, 200).map_err(|e| e.to_string())?);
    }
    let mut v = summarize(&results);
    v["max_generations"] = json!(200);
    v["seconds"] = json!(t.elapsed().as_secs_f64());
    Ok(v)
}

fn bench_reproduce() -> Result<Value, String> {
    // The creature default, with the subtractive mutations off so that random
    // fitness grows the genomes instead of letting them drift smaller.
    let cfg = NeatConfig {
        delete_node_prob: 0.0,
        delete_connection_prob: 0.0,
        ..NeatConfig::default()
    };
    let mut pop = Population::new(cfg, 31, 60, 1).map_err(|e| e.to_string())?;
    let mut rng = Rng::seed_from_u64(2);
    let mut fitness = vec![0.0; pop.size()];
    for _ in 0..50 {
        fitness.iter_mut().for_each(|f| *f = rng.next_f64() * 100.0);
        pop.advance(&fitness).map_err(|e| e.to_string())?;
    }
    let mut times = Vec::new();
    for _ in 0..200 {
        fitness.iter_mut().for_each(|f| *f = rng.next_f64() * 100.0);
        let t = Instant::now();
        pop.advance(&fitness).map_err(|e| e.to_string())?;
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    let genomes = pop.genomes();
    let mean_conns =
        genomes.iter().map(|g| g.connections().len()).sum::<usize>() as f64 / genomes.len() as f64;
    let mean_hidden =
        genomes.iter().map(|g| g.hidden_count()).sum::<usize>() as f64 / genomes.len() as f64;

    // Activation speed of a 31x60 network of this population.
    let mut net = Network::from_genome(&genomes[0]).map_err(|e| e.to_string())?;
    let inputs: Vec<f32> = (0..31).map(|i| (i as f32 * 0.1).sin()).collect();
    let mut out = vec![0.0f32; 60];
    let n = 200_000;
    let t = Instant::now();
    for _ in 0..n {
        net.activate(&inputs, &mut out);
    }
    let activate_ns = t.elapsed().as_secs_f64() * 1e9 / n as f64;
    std::hint::black_box(&out);

    Ok(json!({
        "population": pop.size(),
        "inputs": pop.num_inputs(),
        "outputs": pop.num_outputs(),
        "median_ms": times[times.len() / 2],
        "p90_ms": times[times.len() * 9 / 10],
        "species": pop.species().len(),
        "mean_connection_genes": mean_conns,
        "mean_hidden_nodes": mean_hidden,
        "activate_ns_31x60": activate_ns,
        "network_connections": net.connection_count(),
    }))
}

fn bench_xor_timing(cfg: &NeatConfig) -> Result<Value, String> {
    // Best of three identical runs: the machine is shared, so the minimum is
    // the least disturbed measurement (scripts/bench-neat.mjs does the same
    // for neat-python).
    let generations = 300;
    let mut best_ms = f64::INFINITY;
    let mut all_ms = Vec::new();
    let mut last = None;
    for _ in 0..3 {
        let mut pop = Population::new(cfg.clone(), 2, 1, 12345).map_err(|e| e.to_string())?;
        let mut fitness = vec![0.0; pop.size()];
        let mut net = Network::default();
        let t = Instant::now();
        for _ in 0..generations {
            for (i, g) in pop.genomes().iter().enumerate() {
                net.decode(g).map_err(|e| e.to_string())?;
                fitness[i] = xor::evaluate(&mut net).0;
            }
            pop.advance(&fitness).map_err(|e| e.to_string())?;
        }
        let ms = t.elapsed().as_secs_f64() * 1e3 / generations as f64;
        best_ms = best_ms.min(ms);
        all_ms.push(ms);
        last = Some(pop);
    }
    let pop = last.ok_or("no timing run")?;
    let g = pop.genomes();
    let mean_conns = g.iter().map(|g| g.enabled_count()).sum::<usize>() as f64 / g.len() as f64;
    let mean_hidden = g.iter().map(|g| g.hidden_count()).sum::<usize>() as f64 / g.len() as f64;
    Ok(json!({
        "generations": generations,
        "ms_per_generation": best_ms,
        "runs_ms_per_generation": all_ms,
        "final_mean_enabled_connections": mean_conns,
        "final_mean_hidden_nodes": mean_hidden,
        "final_species": pop.species().len(),
    }))
}

/// Prints one JSON line; a closed stdout (e.g. `| head`) is not an error.
fn emit(v: &Value) {
    let _ = writeln!(std::io::stdout(), "{v}");
}

fn main() {
    let result = (|| -> Result<(), String> {
        let o = parse_args()?;
        let want = |s: &str| o.only.as_deref().is_none_or(|only| only == s);
        let xor_cfg = with_overrides(xor::config(), &o.xor_overrides)?;
        let dp_cfg = with_overrides(double_pole::config(), &o.dp_overrides)?;
        let mut summary = serde_json::Map::new();
        if want("xor") {
            let v = bench_xor(o.xor_runs, o.seed_offset, &xor_cfg)?;
            emit(&json!({ "xor": v }));
            summary.insert("xor".into(), v);
        }
        if want("double_pole") {
            let v = bench_double_pole(o.dp_runs, o.seed_offset, &dp_cfg)?;
            emit(&json!({ "double_pole": v }));
            summary.insert("double_pole".into(), v);
        }
        if want("reproduce") {
            let v = bench_reproduce()?;
            emit(&json!({ "reproduce": v }));
            summary.insert("reproduce".into(), v);
        }
        if want("xor_timing") {
            let v = bench_xor_timing(&xor_cfg)?;
            emit(&json!({ "xor_timing": v }));
            summary.insert("xor_timing".into(), v);
        }
        emit(&Value::Object(summary));
        Ok(())
    })();
    if let Err(e) = result {
        eprintln!("bench_neat: {e}");
        std::process::exit(1);
    }
}
