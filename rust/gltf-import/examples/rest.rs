//! Drops an imported model with motors holding rest and prints per-part peak
//! speeds: `cargo run --release --example rest -- model.glb [seconds]`.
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
fn main() {
    let path = std::env::args().nth(1).unwrap_or_default();
    let secs: f64 = std::env::args()
        .nth(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1.0);
    let bytes = std::fs::read(&path).unwrap_or_default();
    let r = match gltf_import::import_gltf(
        &bytes,
        &gltf_import::ImportOptions {
            name: "x".into(),
            ..Default::default()
        },
    ) {
        Ok(r) => r,
        Err(e) => {
            println!("{e}");
            return;
        }
    };
    let c = match sim::files::CreatureDef::from_json(&r.creature_json, "x.creature.json") {
        Ok(c) => c,
        Err(e) => {
            println!("{e}");
            return;
        }
    };
    let root = c.parts[0].name.clone();
    let task = format!(
        r#"{{"name":"x-stand","creature":"x","episode_seconds":{secs},"population":10,"evaluator":"fitness += 0","sensors":[{{"type":"walk"}}],"solved":{{"description":"","all":[{{"type":"always","slot":"{root}.y","at_least":-1000}}]}}}}"#
    );
    let task = sim::model::LoadedTask::new(
        sim::files::TaskDef::from_json(&task, "t").unwrap_or_else(|e| panic!("{e}")),
        c.clone(),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let mut brain = sim::episode::ConstantBrain::hold_rest(&task);
    let res = run_episode_with(
        &task,
        &mut brain,
        &mut NoScore,
        1,
        RunOptions {
            record_poses: true,
            record_activations: false,
        },
    );
    println!("broken {:?} frames {}", res.broken_reason, res.frames);
    let n = c.parts.len();
    let fr = n * 7;
    let dt = task.dt() as f64;
    for p in 0..n {
        let mut best = (0.0, 0);
        for f in 1..res.poses.len() / fr {
            let a = &res.poses[(f - 1) * fr + p * 7..];
            let b = &res.poses[f * fr + p * 7..];
            let d = (((b[0] - a[0]) as f64).powi(2)
                + ((b[1] - a[1]) as f64).powi(2)
                + ((b[2] - a[2]) as f64).powi(2))
            .sqrt()
                / dt;
            if d > best.0 {
                best = (d, f);
            }
        }
        let y0 = res.poses[p * 7 + 1];
        let yl = res.poses[(res.poses.len() / fr - 1) * fr + p * 7 + 1];
        println!(
            "{:20} max {:.3} m/s at frame {:3}  y {:.3} -> {:.3}  {:?}",
            c.parts[p].name, best.0, best.1, y0, yl, c.parts[p].shape
        );
    }
}
