//! Helpers shared by the integration tests: tiny scenes built from JSON text.
#![allow(dead_code)]

use sim::episode::Episode;
use sim::evolution::GenerationReport;
use sim::files::{CreatureDef, TaskDef};
use sim::model::LoadedTask;

/// A creature and task from JSON text, combined (panics with the load error: tests only).
pub fn scene(creature: &str, task: &str) -> LoadedTask {
    let c =
        CreatureDef::from_json(creature, "test.creature.json").unwrap_or_else(|e| panic!("{e}"));
    let t = TaskDef::from_json(task, "test.task.json").unwrap_or_else(|e| panic!("{e}"));
    LoadedTask::new(t, c).unwrap_or_else(|e| panic!("{e}"))
}

/// A block on the ground with an arm on a hinge about z at its top (arm along +y at zero).
pub fn pendulum(extra_joint_fields: &str, motor: &str) -> String {
    format!(
        r#"{{
  "name": "pendulum",
  "motor": {motor},
  "parts": [
    {{"name": "base", "shape": {{"type": "box", "size": [0.6, 0.2, 0.6]}}, "density": 5000}},
    {{"name": "arm", "shape": {{"type": "capsule", "radius": 0.03, "length": 0.46}}, "density": 500}}
  ],
  "joints": [
    {{"name": "hinge", "type": "hinge", "parent": "base", "child": "arm",
      "parent_anchor": [0, 0.1, 0], "child_anchor": [0, -0.2, 0], "axis": [0, 0, 1]{extra_joint_fields}}}
  ]
}}"#
    )
}

/// The default motor of the test scenes.
pub const MOTOR: &str = r#"{"stiffness": 50, "damping": 2, "max_torque": 50, "max_speed_deg": 90}"#;

/// A task for `creature` with the given sensors and extra top-level fields.
pub fn task(creature: &str, sensors: &str, extra: &str) -> String {
    format!(
        r#"{{
  "name": "test",
  "creature": "{creature}",
  "episode_seconds": 2,
  "population": 10,
  "evaluator": "fitness += 0",
  "sensors": {sensors},
  "solved": {{"all": [{{"type": "always", "slot": "time", "at_least": 0}}]}}{extra}
}}"#
    )
}

/// Steps `n` frames with the given outputs.
pub fn step_with(ep: &mut Episode, outputs: &[f32], n: u32) {
    for _ in 0..n {
        ep.apply_outputs(outputs);
        ep.step();
    }
}

/// Reads all sensors.
pub fn inputs(ep: &Episode) -> Vec<f32> {
    let mut v = vec![f32::NAN; ep.input_count()];
    ep.read_sensors(&mut v);
    v
}

/// Generation reports without their measured wall times (all else must be
/// identical between a continued run and an uninterrupted one).
pub fn unclocked(stats: &[GenerationReport]) -> Vec<GenerationReport> {
    stats
        .iter()
        .cloned()
        .map(|mut r| {
            r.wall_seconds = 0.0;
            r
        })
        .collect()
}

/// A fresh scratch folder for one test of one command (`cf-<command>-<pid>-<name>`).
pub fn scratch(command: &str, name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("cf-{command}-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// Runs the binary `exe` with `args`; returns (success, stdout + stderr).
pub fn run_command(exe: &str, args: &[&str]) -> (bool, String) {
    let out = std::process::Command::new(exe)
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("{exe} runs: {e}"));
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.success(), text)
}
