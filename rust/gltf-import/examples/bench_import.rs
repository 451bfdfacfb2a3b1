//! Import benchmark over the shared models; the last line is one JSON object:
//! `{"models":[{"file","bones","weighted_bones","parts","joints","import_ms","rest_max_speed_m_s"}...]}`.
//!
//! `cargo run --release --example bench_import [-- DIR]` (default `../shared/models`).
//! `import_ms` is the median of 21 imports (parse, rig, ragdoll, JSON);
//! `rest_max_speed_m_s` the fastest body over 1 s with motors holding rest.

use sim::episode::{run_episode_with, RunOptions};
use sim::scoring::Scorer;

struct NoScore;
impl Scorer for NoScore {
    fn step(&mut self, _c: &[f64], _l: &[f64]) -> bool {
        false
    }
    fn fitness(&self) -> f64 {
        0.0
    }
}

fn rest_speed(c: &sim::files::CreatureDef) -> Result<f64, String> {
    let root = &c.parts[0].name;
    let task = format!(
        r#"{{"name":"{n}-rest","creature":"{n}","episode_seconds":1,"population":1,"evaluator":"fitness += 0","sensors":[{{"type":"walk"}}],"solved":{{"description":"","all":[{{"type":"always","slot":"{root}.y","at_least":-1000}}]}}}}"#,
        n = c.name
    );
    let task =
        sim::files::TaskDef::from_json(&task, "rest.task.json").map_err(|e| e.to_string())?;
    let task = sim::model::LoadedTask::new(task, c.clone()).map_err(|e| e.to_string())?;
    let mut brain = sim::episode::ConstantBrain::hold_rest(&task);
    let opts = RunOptions {
        record_poses: true,
        record_activations: false,
    };
    let r = run_episode_with(&task, &mut brain, &mut NoScore, 1, opts);
    if r.broken {
        return Err(format!("broken: {:?}", r.broken_reason));
    }
    let n = c.parts.len() * 7;
    let dt = task.dt() as f64;
    let mut max = 0.0f64;
    for f in 1..r.poses.len() / n {
        for p in 0..c.parts.len() {
            let (a, b) = ((f - 1) * n + p * 7, f * n + p * 7);
            let d: f64 = (0..3)
                .map(|i| ((r.poses[b + i] - r.poses[a + i]) as f64).powi(2))
                .sum::<f64>()
                .sqrt();
            max = max.max(d / dt);
        }
    }
    Ok(max)
}

fn main() {
    let dir = std::env::args().nth(1).unwrap_or_else(|| {
        concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/models").to_string()
    });
    let mut rows = Vec::new();
    for file in [
        "RiggedSimple.glb",
        "RiggedFigure.glb",
        "spider-animations.glb",
    ] {
        let bytes = match std::fs::read(format!("{dir}/{file}")) {
            Ok(b) => b,
            Err(e) => {
                eprintln!("{file}: {e}");
                std::process::exit(1);
            }
        };
        let opts = gltf_import::ImportOptions {
            name: file.trim_end_matches(".glb").to_string(),
            ..Default::default()
        };
        let mut times = Vec::new();
        let mut last = None;
        for _ in 0..21 {
            let t = std::time::Instant::now();
            let r = gltf_import::import_gltf(&bytes, &opts);
            times.push(t.elapsed().as_secs_f64() * 1000.0);
            last = Some(r);
        }
        times.sort_by(f64::total_cmp);
        let r = match last {
            Some(Ok(r)) => r,
            Some(Err(e)) => {
                eprintln!("{file}: {e}");
                std::process::exit(1);
            }
            None => std::process::exit(1),
        };
        let speed = sim::files::CreatureDef::from_json(&r.creature_json, "x.creature.json")
            .map_err(|e| e.to_string())
            .and_then(|c| rest_speed(&c));
        let speed = match speed {
            Ok(s) => s,
            Err(e) => {
                eprintln!("{file}: {e}");
                std::process::exit(1);
            }
        };
        eprintln!("{file}: {} bones ({} weighted) -> {} parts, {} joints ({} hinges), {:.2} ms, rest max {:.3} m/s", r.report.bones, r.report.weighted_bones, r.report.parts, r.report.joints, r.report.hinges, times[10], speed);
        rows.push(format!(
            "{{\"file\":\"{file}\",\"bones\":{},\"weighted_bones\":{},\"parts\":{},\"joints\":{},\"import_ms\":{:.3},\"rest_max_speed_m_s\":{:.3}}}",
            r.report.bones, r.report.weighted_bones, r.report.parts, r.report.joints, times[10], speed
        ));
    }
    println!("{{\"models\":[{}]}}", rows.join(","));
}
