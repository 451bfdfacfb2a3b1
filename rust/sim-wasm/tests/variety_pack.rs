//! The variety pack (`sim::variety::{pack_cells, open_pack, export_pack}`):
//! the cells it takes are the fittest first and far apart, every elite
//! replays to its map fitness bit for bit, the file holds one named clip per
//! elite (on the part shapes, and on an imported creature's original rig
//! next to the model's own clips), its share links open to the same fitness,
//! and a cell without an elite, a repeated cell or a blank name is refused.

use sim::episode::import_with_detail;
use sim::evolution::{open_link, EvolutionTask};
use sim::export::ExportOptions;
use sim::files::ShareLink;
use sim::model::{task_template, ImportOptions, TemplateKind};
use sim::variety::{
    export_pack, open_pack, pack_cells, MapFile, MapRun, MapSpec, DISTINCT_DISTANCE,
};

mod import_util;

/// A map file of `iterations` batches of `batch` genomes on `task`.
fn map_file(task: EvolutionTask, batch: usize, iterations: usize, seed: u64) -> MapFile {
    let spec = MapSpec::for_task(task.loaded()).expect("default grid");
    let mut cfg = task.neat_config().clone();
    cfg.population_size = batch;
    let mut map = MapRun::new(task, spec, cfg, seed).expect("map run");
    let mut history = Vec::new();
    for _ in 0..iterations {
        history.push((&map.step().expect("step")).into());
    }
    let text = MapFile::of(&map, &history).to_json();
    MapFile::from_json(&text, "test.map.json").expect("reads back")
}

fn builtin(name: &str) -> EvolutionTask {
    let loaded = sim::model::load_builtin_task(name).unwrap_or_else(|e| panic!("{e}"));
    EvolutionTask::new(loaded).unwrap_or_else(|e| panic!("{e}"))
}

fn clip_names(glb: &[u8]) -> Vec<String> {
    let g = gltf::Gltf::from_slice(glb).expect("valid glTF");
    g.animations()
        .map(|a| a.name().unwrap_or_default().to_string())
        .collect()
}

#[test]
fn a_pack_takes_the_fittest_far_apart_elites_and_writes_one_clip_each() {
    let map = map_file(builtin("quadbot-stand"), 12, 3, 7);
    let (run, _) = map.resume("test.map.json").expect("resumes");
    let archive = run.archive();
    let cells = pack_cells(archive, 3, false);
    assert_eq!(
        cells.len(),
        3,
        "three far-apart elites in {:?}",
        archive.filled()
    );
    let elite = |c: usize| archive.cells()[c].as_ref().expect("filled");
    let best = archive
        .filled()
        .into_iter()
        .map(|c| elite(c).fitness)
        .fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(
        elite(cells[0]).fitness,
        best,
        "the fittest elite comes first"
    );
    for (i, &a) in cells.iter().enumerate() {
        for &b in &cells[..i] {
            let d = archive.spec().distance(&elite(a).values, &elite(b).values);
            assert!(d > DISTINCT_DISTANCE, "cells {a} and {b} only {d} apart");
        }
    }

    let elites = open_pack(&map, &cells, "stand").expect("opens");
    for e in &elites {
        assert!(
            e.opened.fitness_matches(),
            "{}: {}",
            e.clip,
            e.opened.verdict()
        );
    }
    let (glb, clips) = export_pack(&elites, None, &ExportOptions::default()).expect("exports");
    assert_eq!(clip_names(&glb), ["stand-1", "stand-2", "stand-3"]);
    assert_eq!(clips.len(), 3);
    let parts = elites[0].opened.task.loaded().part_shapes().len();
    let g = gltf::Gltf::from_slice(&glb).expect("valid glTF");
    assert_eq!(
        g.nodes().count(),
        parts + 1,
        "the part nodes once, under one root"
    );
    for a in g.animations() {
        assert_eq!(a.channels().count(), 2 * parts, "{:?}", a.name());
    }

    // Each share link opens to the map's fitness, bit for bit.
    let link = ShareLink::decode(&elites[1].link()).expect("decodes");
    let opened = open_link(link, "", "").expect("opens");
    assert!(opened.fitness_matches(), "{}", opened.verdict());
    assert_eq!(
        opened.replay.fitness.to_bits(),
        elites[1].entry.fitness.to_bits()
    );
}

#[test]
fn a_pack_refuses_a_cell_without_an_elite_a_repeated_cell_and_a_blank_name() {
    let map = map_file(builtin("quadbot-stand"), 8, 1, 3);
    let filled: Vec<usize> = map.cells.iter().map(|c| c.cell).collect();
    let empty = (0..).find(|c| !filled.contains(c)).expect("an empty cell");
    let err = open_pack(&map, &[filled[0], empty], "p").expect_err("empty cell");
    assert!(
        err.contains(&format!("cell {empty}")) && err.contains("no elite"),
        "{err}"
    );
    let err = open_pack(&map, &[filled[0], filled[0]], "p").expect_err("twice");
    assert!(err.contains("twice"), "{err}");
    let err = open_pack(&map, &[filled[0]], "  ").expect_err("blank name");
    assert!(err.contains("name"), "{err}");
    let err = open_pack(&map, &[], "p").expect_err("no cells");
    assert!(err.contains("no cells"), "{err}");
}

#[test]
fn a_pack_on_an_imported_creature_goes_onto_its_original_rig() {
    let bytes = import_util::model("RiggedSimple.glb");
    let options = ImportOptions {
        name: "simple".to_string(),
        file_name: "RiggedSimple.glb".to_string(),
        ..ImportOptions::default()
    };
    let simple = import_with_detail(&bytes, &options, None, None)
        .expect("imports")
        .imported;
    let stand =
        task_template(TemplateKind::Stand, &simple.creature, &simple.plan, None).expect("stand");
    let task = EvolutionTask::from_json(
        &stand.json,
        "simple-stand.task.json",
        &simple.result.creature_json,
        "simple.creature.json",
    )
    .expect("task");
    let map = map_file(task, 8, 1, 5);
    let cells: Vec<usize> = map.cells.iter().take(2).map(|c| c.cell).collect();
    assert_eq!(cells.len(), 2, "two cells filled");
    let elites = open_pack(&map, &cells, "variant").expect("opens");
    let before = clip_names(&bytes);
    let (glb, _) = export_pack(&elites, Some(&bytes), &ExportOptions::default()).expect("exports");
    let mut want = before.clone();
    want.extend(["variant-1".to_string(), "variant-2".to_string()]);
    assert_eq!(
        clip_names(&glb),
        want,
        "the model's own clips, then the pack's"
    );
    let g = gltf::Gltf::from_slice(&glb).expect("valid glTF");
    let model = gltf::Gltf::from_slice(&bytes).expect("model");
    assert_eq!(g.skins().count(), model.skins().count(), "the skin is kept");
    assert_eq!(
        g.meshes().count(),
        model.meshes().count(),
        "the mesh is kept"
    );
}
