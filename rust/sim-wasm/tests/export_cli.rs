//! The `export` command's variety pack end to end: `--map F --pack K`
//! writes K named clips in one `.glb` and, with `--links`, one share link
//! per clip; each elite's replay is checked bit for bit; a cell without an
//! elite and `--solved-only` on a map with no solved elite are refused with
//! the reason.

mod support;

use sim::variety::{MapFile, MapRun, MapSpec};
use std::path::PathBuf;

/// Runs `export` with `args`; returns (success, stdout + stderr).
fn export(args: &[&str]) -> (bool, String) {
    support::run_command(env!("CARGO_BIN_EXE_export"), args)
}

/// A two-iteration map of quadbot-walk (10 genomes a batch), saved in `dir`.
fn small_map(dir: &std::path::Path) -> (PathBuf, MapFile) {
    let loaded = sim::model::load_builtin_task("quadbot-walk").expect("task");
    let task = sim::evolution::EvolutionTask::new(loaded).expect("task");
    let spec = MapSpec::for_task(task.loaded()).expect("grid");
    let mut cfg = task.neat_config().clone();
    cfg.population_size = 10;
    let mut map = MapRun::new(task, spec, cfg, 2).expect("map");
    let mut history = Vec::new();
    for _ in 0..2 {
        history.push((&map.step().expect("step")).into());
    }
    let file = MapFile::of(&map, &history);
    let path = dir.join("stand.map.json");
    std::fs::write(&path, file.to_json()).expect("write");
    (path, file)
}

#[test]
fn a_pack_of_two_clips_with_their_links() {
    let dir = support::scratch("export-cli", "pack");
    let (map, file) = small_map(&dir);
    assert!(
        file.cells.iter().all(|c| !c.solved),
        "a map with no solved elite"
    );
    let out = dir.join("pack.glb");
    let links = dir.join("links.txt");
    let s = |p: &PathBuf| p.to_str().expect("utf-8").to_string();
    let (ok, text) = export(&[
        "--map",
        &s(&map),
        "--pack",
        "2",
        "--name",
        "walk",
        "--links",
        &s(&links),
        "--out",
        &s(&out),
    ]);
    assert!(ok, "{text}");
    assert_eq!(
        text.matches("equals the stored one bit for bit").count(),
        2,
        "{text}"
    );
    let glb = std::fs::read(&out).expect("the pack");
    let g = gltf::Gltf::from_slice(&glb).expect("valid glTF");
    let names: Vec<_> = g
        .animations()
        .map(|a| a.name().unwrap_or("").to_string())
        .collect();
    assert_eq!(names, ["walk-1", "walk-2"]);
    let lines = std::fs::read_to_string(&links).expect("links");
    let lines: Vec<&str> = lines.lines().collect();
    assert_eq!(lines.len(), 2, "{lines:?}");
    assert!(lines[0].starts_with("walk-1\t#/play?c="), "{}", lines[0]);

    let (ok, text) = export(&["--map", &s(&map), "--cells", "99999", "--out", &s(&out)]);
    assert!(
        !ok && text.contains("cell 99999 of the map holds no elite"),
        "{text}"
    );
    let (ok, text) = export(&["--map", &s(&map), "--solved-only", "--out", &s(&out)]);
    assert!(!ok && text.contains("no solved elite yet"), "{text}");
}
