//! Quality-diversity maps (`sim::variety`): descriptor binning at the grid's
//! edges, archive insertion (a cell's elite is replaced only by a strictly
//! fitter genome), the task file's `variety` section refused with a field
//! path when malformed, a map run that does not depend on the thread count,
//! resumes from its map file bit for bit, and is pinned by a hash.

use neat::{Genome, NeatConfig, Rng};
use sim::evolution::{flags, EvolutionTask};
use sim::variety::{Archive, Elite, MapAxis, MapFile, MapRun, MapSpec, Measure};

fn builtin(name: &str) -> EvolutionTask {
    let loaded = sim::model::load_builtin_task(name).unwrap_or_else(|e| panic!("{e}"));
    EvolutionTask::new(loaded).unwrap_or_else(|e| panic!("{e}"))
}

/// A 4 × 5 grid over two measures that need no task.
fn grid() -> MapSpec {
    let axis = |name: &str, measure, min, max, bins| MapAxis {
        name: name.into(),
        measure,
        min,
        max,
        bins,
    };
    MapSpec {
        axes: vec![
            axis("body_height_m", Measure::BodyHeight, 0.0, 1.0, 4),
            axis("lateral_drift_m", Measure::LateralDrift, -1.0, 1.5, 5),
        ],
    }
}

fn elite(fitness: f64, values: [f64; 2], tag: u64) -> Elite {
    let cfg = NeatConfig::default();
    let mut rng = Rng::seed_from_u64(tag + 1);
    Elite {
        genome: Genome::initial(&cfg, 3, 2, &mut rng),
        fitness,
        flags: 0,
        seed: tag,
        values: values.to_vec(),
        iteration: tag,
    }
}

#[test]
fn values_fall_in_the_bins_their_edges_say() {
    let spec = grid();
    let a = &spec.axes[0];
    assert_eq!(a.bin(0.0), Some(0), "the lower edge is in the first bin");
    assert_eq!(a.bin(0.249_999), Some(0));
    assert_eq!(
        a.bin(0.25),
        Some(1),
        "an inner edge belongs to the upper bin"
    );
    assert_eq!(a.bin(0.999_999), Some(3));
    assert_eq!(a.bin(1.0), Some(3), "the upper edge is in the last bin");
    assert_eq!(a.bin(7.0), Some(3), "above the range: the last bin");
    assert_eq!(a.bin(-3.0), Some(0), "below the range: the first bin");
    assert_eq!(a.bin(f64::NAN), None);
    assert_eq!(a.bin(f64::INFINITY), None);
    assert_eq!(spec.cells(), 20);
    // cell = bin0 · 5 + bin1, and bins_of inverts it over the whole grid
    assert_eq!(spec.cell_of(&[0.3, 1.4]), Some(5 + 4));
    assert_eq!(spec.cell_of(&[0.3, f64::NAN]), None);
    for cell in 0..spec.cells() {
        let bins = spec.bins_of(cell);
        let centre: Vec<f64> = spec
            .axes
            .iter()
            .zip(&bins)
            .map(|(a, &b)| a.min + (b as f64 + 0.5) * (a.max - a.min) / a.bins as f64)
            .collect();
        assert_eq!(
            spec.cell_of(&centre),
            Some(cell),
            "cell {cell}: bins {bins:?}"
        );
    }
}

#[test]
fn a_cell_keeps_its_elite_until_a_strictly_fitter_one_comes() {
    let mut archive = Archive::new(grid());
    assert_eq!(archive.insert(elite(1.0, [0.1, -0.9], 1)), Some(0));
    assert_eq!(archive.insert(elite(0.5, [0.2, -0.8], 2)), None, "less fit");
    assert_eq!(
        archive.insert(elite(1.0, [0.2, -0.8], 3)),
        None,
        "equal: the first stays"
    );
    assert_eq!(archive.cells()[0].as_ref().map(|e| e.seed), Some(1));
    assert_eq!(
        archive.insert(elite(1.5, [0.0, -1.0], 4)),
        Some(0),
        "fitter"
    );
    assert_eq!(archive.cells()[0].as_ref().map(|e| e.seed), Some(4));
    assert_eq!(
        archive.insert(elite(f64::NAN, [0.5, 0.0], 5)),
        None,
        "no fitness"
    );
    assert_eq!(
        archive.insert(elite(9.0, [f64::NAN, 0.0], 6)),
        None,
        "no place"
    );
    assert_eq!(
        archive.insert(elite(0.1, [0.9, 1.4], 7)),
        Some(19),
        "another cell"
    );
    assert_eq!(archive.filled(), vec![0, 19]);
    let f = archive.figures(0.0);
    assert_eq!(f.coverage, 0.1);
    assert_eq!(f.qd_score, 1.6);
    assert_eq!(f.solved_cells, 0);
}

/// [`elite`] flagged as meeting the task's criterion.
fn solved(fitness: f64, values: [f64; 2], tag: u64) -> Elite {
    let mut e = elite(fitness, values, tag);
    e.flags = flags::SOLVED;
    e
}

#[test]
fn a_solved_elite_is_displaced_only_by_a_fitter_solved_one() {
    let mut archive = Archive::new(grid());
    assert_eq!(archive.insert(elite(5.0, [0.1, -0.9], 1)), Some(0));
    assert_eq!(
        archive.insert(solved(2.0, [0.1, -0.9], 2)),
        Some(0),
        "a solved one displaces a fitter unsolved one"
    );
    assert_eq!(
        archive.insert(elite(9.0, [0.1, -0.9], 3)),
        None,
        "a fitter unsolved one does not displace it"
    );
    assert_eq!(archive.insert(solved(2.0, [0.1, -0.9], 4)), None, "equal");
    assert_eq!(archive.insert(solved(2.5, [0.1, -0.9], 5)), Some(0));
    assert_eq!(archive.cells()[0].as_ref().map(|e| e.seed), Some(5));
}

#[test]
fn distinct_solved_elites_are_picked_fittest_first_and_far_apart() {
    let mut archive = Archive::new(grid());
    archive.insert(solved(3.0, [0.1, -0.9], 1)); // cell 0
    archive.insert(solved(2.0, [0.3, -0.9], 2)); // cell 5: 0.2 away on axis 0
    archive.insert(solved(1.0, [0.1, -0.4], 3)); // cell 1: 0.2 away on axis 1
    archive.insert(elite(9.0, [0.9, 1.4], 4)); // unsolved, far away
    assert_eq!(archive.figures(0.0).solved_cells, 3);
    // 0.2 apart on a 0…1 axis: distinct at 0.15, not at 0.25
    assert_eq!(archive.distinct_solved(0.15), vec![0, 5, 1]);
    assert_eq!(archive.distinct_solved(0.25), vec![0]);
    // A pack ranks as a cell does: the solved walk first, then the fitter
    // unsolved elite far from it.
    assert_eq!(archive.most_different(0.25, false), vec![0, 19]);
    // The focused parents: every solved elite (in cell order), never the
    // fitter unsolved one.
    assert_eq!(archive.best_cells(0.1), vec![0, 1, 5]);
    assert_eq!(archive.best_cells(1.0), vec![0, 1, 5]);
    // Without a solved elite: the fittest share, at least one cell.
    let mut unsolved = Archive::new(grid());
    unsolved.insert(elite(1.0, [0.1, -0.9], 1));
    unsolved.insert(elite(3.0, [0.3, -0.9], 2));
    unsolved.insert(elite(2.0, [0.1, -0.4], 3));
    assert_eq!(unsolved.best_cells(0.0), vec![5]);
    assert_eq!(unsolved.best_cells(0.5), vec![5, 1]);
    assert_eq!(unsolved.best_cells(1.0), vec![5, 1, 0]);
    assert!(Archive::new(grid()).best_cells(0.1).is_empty());
}

#[test]
fn the_default_grid_spans_half_to_one_and_a_half_rest_heights() {
    // Walk evaluators end an episode when the body drops, so heights under
    // half the rest height never hold an elite: the range starts there.
    let task = builtin("quadbot-walk");
    let spec = MapSpec::for_task(task.loaded()).expect("default grid");
    let plan = task.loaded().body_plan();
    let rest = plan.rest_poses();
    let h = f64::from(rest[0].translation.y - plan.lowest_y(&rest));
    let height = &spec.axes[1];
    assert_eq!(height.name, "body_height_m");
    assert!(
        height.min <= 0.5 * h && height.min > 0.45 * h,
        "{} for {h}",
        height.min
    );
    assert!(
        height.max >= 1.5 * h && height.max < 1.55 * h,
        "{} for {h}",
        height.max
    );
}

#[test]
fn a_malformed_variety_section_is_refused_with_its_field() {
    let text = sim::files::builtin_text("quadbot-walk.task.json").expect("built-in task");
    let creature = sim::files::builtin_text("quadbot.creature.json").expect("built-in creature");
    let with = |variety: serde_json::Value| {
        let mut v: serde_json::Value = serde_json::from_str(text).expect("json");
        v["variety"] = variety;
        let t = serde_json::to_string_pretty(&v).expect("json");
        EvolutionTask::from_json(&t, "x.task.json", creature, "quadbot.creature.json")
            .map(|task| MapSpec::for_task(task.loaded()).map_err(|e| e.to_string()))
            .map_err(|e| e.to_string())
    };
    let axis = |m: &str, min: f64, max: f64, bins: u32| serde_json::json!({ "measure": m, "min": min, "max": max, "bins": bins });
    let ok = with(serde_json::json!({ "axes": [
        axis("step_frequency_hz", 0.0, 4.0, 8), axis("hip_fr.mean_x", -1.0, 1.0, 8) ] }));
    let spec = ok.expect("task loads").expect("grid resolves");
    assert_eq!(spec.cells(), 64);
    let refused = [
        (
            serde_json::json!({ "axes": [axis("duty_factor", 0.0, 1.0, 4)] }),
            "variety.axes",
        ),
        (
            serde_json::json!({ "axes": [axis("duty_factor", 1.0, 1.0, 4), axis("effort_j", 0.0, 9.0, 4)] }),
            "variety.axes[0].max",
        ),
        (
            serde_json::json!({ "axes": [axis("duty_factor", 0.0, 1.0, 0), axis("effort_j", 0.0, 9.0, 4)] }),
            "variety.axes[0].bins",
        ),
        (
            serde_json::json!({ "axes": [axis("duty_factor", 0.0, 1.0, 64), axis("effort_j", 0.0, 9.0, 64), axis("body_tilt_deg", 0.0, 90.0, 2)] }),
            "variety.axes",
        ),
        (
            serde_json::json!({ "axes": [axis("duty_factor", 0.0, 1.0, 4), axis("effort_j", 0.0, 9.0, 4)], "colour": 1 }),
            "colour",
        ),
    ];
    for (variety, field) in refused {
        let e = with(variety.clone()).expect_err(&format!("{variety} must be refused"));
        assert!(e.contains(field), "{variety}: '{e}' should name {field}");
    }
    let unknown = with(serde_json::json!({ "axes": [
        axis("duty_factor", 0.0, 1.0, 4), axis("wingspan", 0.0, 9.0, 4) ] }))
    .expect("the file itself is well formed")
    .expect_err("an unknown measure is refused");
    assert!(
        unknown.contains("variety.axes[1].measure") && unknown.contains("wingspan"),
        "{unknown}"
    );
}

/// A small map run: quadbot-stand with 12 genomes per batch.
fn small_run(seed: u64) -> MapRun {
    let task = builtin("quadbot-stand");
    let spec = MapSpec::for_task(task.loaded()).expect("default grid");
    let mut cfg = task.neat_config().clone();
    cfg.population_size = 12;
    MapRun::new(task, spec, cfg, seed).expect("map run")
}

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool")
}

fn run_for(
    mut map: MapRun,
    iterations: usize,
    threads: usize,
) -> (MapRun, Vec<sim::variety::IterationEntry>) {
    let mut history = Vec::new();
    for _ in 0..iterations {
        let report = pool(threads).install(|| map.step()).expect("step");
        history.push((&report).into());
    }
    (map, history)
}

#[test]
fn a_map_run_resumes_from_its_file_bit_for_bit_on_any_thread_count() {
    let (whole, history) = run_for(small_run(3), 4, 2);
    let whole_text = MapFile::of(&whole, &history).to_json();

    let (half, history) = run_for(small_run(3), 2, 1);
    let saved = MapFile::of(&half, &history).to_json();
    let file = MapFile::from_json(&saved, "half.map.json").expect("reads back");
    let (resumed, mut history) = file.resume("half.map.json").expect("resumes");
    let (resumed, more) = run_for(resumed, 2, 1);
    history.extend(more);
    let resumed_text = MapFile::of(&resumed, &history).to_json();
    assert!(
        whole_text == resumed_text,
        "4 iterations on 2 threads differ from 2 + 2 resumed on 1 thread"
    );
    let figures = whole.figures();
    assert!(
        whole.archive().filled().len() >= 3,
        "a few cells fill: {figures:?}"
    );
    assert!(figures.qd_score > 0.0, "{figures:?}");
    assert_eq!(whole.evaluations(), 48);
}

#[test]
fn a_tiny_map_run_is_pinned_by_its_hash() {
    // Pins the whole archive (genomes, fitness bits, cells) of a 3-iteration
    // run: a change to selection, variation, evaluation or the file format
    // shows here. Update the hash only for an intended change, and say so:
    // 2026-12-25, NEAT until the first solved elite, then half the parents
    // from the solved elites, and the height range from half the rest
    // height (docs/variety.md); again 2026-12-25: NEAT goes on beside the
    // archive after the first solved elite, the batches taking turns.
    let (map, history) = run_for(small_run(11), 3, 2);
    let text = MapFile::of(&map, &history).to_json();
    let hash = format!("{:016x}", sim::files::content_hash(&text));
    assert_eq!(
        hash,
        "e0b9404d4600bff2",
        "map file hash; cells filled {:?}",
        map.archive().filled()
    );
}

#[test]
fn a_damaged_map_file_is_refused_with_its_field() {
    let (map, history) = run_for(small_run(5), 1, 2);
    let text = MapFile::of(&map, &history).to_json();
    let mut v: serde_json::Value = serde_json::from_str(&text).expect("json");
    v["rng"][2] = serde_json::json!("not hex");
    let bad = MapFile::from_json(&v.to_string(), "m.map.json")
        .expect("well formed")
        .resume("m.map.json")
        .expect_err("refused");
    assert!(bad.contains("rng[2]"), "{bad}");
    let mut v: serde_json::Value = serde_json::from_str(&text).expect("json");
    v["cells"][0]["cell"] = serde_json::json!(99_999);
    let bad = MapFile::from_json(&v.to_string(), "m.map.json")
        .expect("well formed")
        .resume("m.map.json")
        .expect_err("refused");
    assert!(bad.contains("cells[0].cell"), "{bad}");
    let mut v: serde_json::Value = serde_json::from_str(&text).expect("json");
    v["format"] = serde_json::json!("creature-farm/run");
    let bad = MapFile::from_json(&v.to_string(), "m.map.json").expect_err("refused");
    assert!(bad.to_string().contains("format"), "{bad}");
}

#[test]
fn the_first_batch_is_neat_generation_zero_so_the_baseline_is_fair() {
    // One iteration of a map run and one generation of NEAT evaluate the
    // same genomes with the same episode seed: the same archive.
    let (map, _) = run_for(small_run(7), 1, 2);
    let task = map.task().clone();
    let (byproduct, floor) = sim::variety::byproduct_archive(
        task,
        map.archive().spec().clone(),
        map.config().clone(),
        7,
        1,
    )
    .expect("baseline");
    assert_eq!(&byproduct, map.archive());
    assert_eq!(floor, map.floor());
    let (two, _) = sim::variety::byproduct_archive(
        map.task().clone(),
        map.archive().spec().clone(),
        map.config().clone(),
        7,
        2,
    )
    .expect("baseline");
    // A second generation keeps every cell the first filled, each with an
    // elite at least as fit (an archive never trades an elite for a worse one).
    for c in byproduct.filled() {
        let (one, later) = (&byproduct.cells()[c], &two.cells()[c]);
        let (Some(one), Some(later)) = (one, later) else {
            panic!("cell {c} emptied by a second generation");
        };
        assert!(
            later.fitness >= one.fitness,
            "cell {c}: {} < {}",
            later.fitness,
            one.fitness
        );
    }
    assert_ne!(
        &two, &byproduct,
        "the second generation added or replaced nothing"
    );
}

#[test]
fn the_map_picture_is_wide_enough_for_its_title_and_legend() {
    let (map, _) = run_for(small_run(5), 1, 1);
    let title = "a long title that is wider than the ten columns of the grid below it";
    let svg = sim::variety::map_svg(map.archive(), map.floor(), title);
    let width: f64 = svg
        .split("width=\"")
        .nth(1)
        .and_then(|rest| rest.split('"').next())
        .and_then(|w| w.parse().ok())
        .expect("an svg width");
    // 13 px title glyphs at about 0.6 of the font size, from the 56 px margin.
    assert!(width >= 56.0 + 0.6 * 13.0 * title.len() as f64, "{width}");
    let legend = svg
        .lines()
        .find(|l| l.contains("colour: fitness"))
        .expect("a legend");
    let chars = legend
        .split('>')
        .nth(1)
        .map_or(0, |t| t.split('<').next().unwrap_or("").len());
    assert!(
        width >= 56.0 + 0.6 * 11.0 * chars as f64,
        "{width} for {chars} legend characters"
    );
}

#[test]
fn until_an_elite_is_solved_the_map_is_the_neat_byproduct_and_resumes_so() {
    // quadbot-walk is not solved in three generations of 12: NEAT breeds
    // every batch, so the archive is exactly NEAT's by-product.
    let task = builtin("quadbot-walk");
    let spec = MapSpec::for_task(task.loaded()).expect("default grid");
    let mut cfg = task.neat_config().clone();
    cfg.population_size = 12;
    let fresh = || MapRun::new(task.clone(), spec.clone(), cfg.clone(), 4).expect("map run");
    let (whole, history) = run_for(fresh(), 3, 2);
    assert!(whole.breeds_with_neat(), "{:?}", whole.figures());
    let (byproduct, floor) =
        sim::variety::byproduct_archive(task.clone(), spec.clone(), cfg.clone(), 4, 3)
            .expect("baseline");
    assert_eq!(&byproduct, whole.archive());
    assert_eq!(floor, whole.floor());
    // The NEAT population travels in the map file, so a resume goes on bit for bit.
    let (part, history_part) = run_for(fresh(), 2, 1);
    let saved = MapFile::of(&part, &history_part).to_json();
    assert!(
        saved.contains("\"neat_population\":\""),
        "the population is saved"
    );
    let file = MapFile::from_json(&saved, "part.map.json").expect("reads back");
    let (resumed, mut resumed_history) = file.resume("part.map.json").expect("resumes");
    let (resumed, more) = run_for(resumed, 1, 2);
    resumed_history.extend(more);
    assert!(
        MapFile::of(&resumed, &resumed_history).to_json()
            == MapFile::of(&whole, &history).to_json(),
        "3 iterations differ from 2 + 1 resumed"
    );
    // A damaged population is refused with its field.
    let mut bad = file.clone();
    bad.neat_population = Some("0g".into());
    let e = bad.resume("bad.map.json").expect_err("refused");
    assert!(e.contains("neat_population"), "{e}");
}

#[test]
fn after_the_first_solved_elite_the_archive_and_neat_take_turns() {
    // quadbot-stand is solved in the first batch of 12 on this seed.
    let mut map = small_run(11);
    assert!(
        map.batch_is_neat(),
        "the first batch is NEAT's generation 0"
    );
    let mut turns = Vec::new();
    for _ in 0..5 {
        let report = pool(2).install(|| map.step()).expect("step");
        turns.push((report.figures.solved_cells > 0, map.batch_is_neat()));
    }
    let first = turns.iter().position(|t| t.0).expect("an elite is solved");
    let after: Vec<bool> = turns[first..].iter().map(|t| t.1).collect();
    let want: Vec<bool> = (0..after.len()).map(|i| i % 2 == 1).collect();
    assert_eq!(
        after, want,
        "archive, NEAT, archive, … after the first solved: {turns:?}"
    );
    assert!(!map.breeds_with_neat(), "NEAT no longer breeds every batch");
}

#[test]
fn a_map_resumes_bit_for_bit_with_the_archive_batch_pending() {
    // quadbot-stand on seed 11 is solved in the first batch: iteration 1's
    // batch is the archive's offspring, iteration 2's NEAT's generation.
    let (whole, history) = run_for(small_run(11), 4, 2);
    for split in [1, 2, 3] {
        let (part, part_history) = run_for(small_run(11), split, 1);
        let saved = MapFile::of(&part, &part_history).to_json();
        let file = MapFile::from_json(&saved, "part.map.json").expect("reads back");
        let (resumed, mut resumed_history) = file.resume("part.map.json").expect("resumes");
        assert_eq!(resumed.batch_is_neat(), part.batch_is_neat());
        let (resumed, more) = run_for(resumed, 4 - split, 2);
        resumed_history.extend(more);
        assert!(
            MapFile::of(&resumed, &resumed_history).to_json()
                == MapFile::of(&whole, &history).to_json(),
            "4 iterations differ from {split} + {} resumed",
            4 - split
        );
    }
}

#[test]
fn a_map_refuses_scores_of_the_wrong_shape_and_a_file_with_no_batch() {
    let mut map = small_run(5);
    let n = map.batch().len();
    let short: Vec<sim::variety::Scored> = (0..n)
        .map(|_| sim::variety::Scored {
            fitness: 1.0,
            flags: 0,
            values: vec![0.5],
        })
        .collect();
    let e = map.advance(&short, 0).expect_err("one value for two axes");
    assert!(
        e.to_string().contains("1 values for a grid of 2 axes"),
        "{e}"
    );
    let (map, history) = run_for(small_run(5), 1, 2);
    let file = MapFile::of(&map, &history);
    let mut empty = file.clone();
    empty.batch.clear();
    let e = empty.resume("empty.map.json").expect_err("no batch");
    assert!(e.contains("batch"), "{e}");
    let mut orphan = file.clone();
    orphan.neat_population = None;
    orphan.neat_batch = Some(true);
    let e = orphan.resume("orphan.map.json").expect_err("no population");
    assert!(e.contains("NEAT population"), "{e}");
}

#[test]
fn a_map_file_from_before_the_turns_still_resumes() {
    // Such a file, past its first solved elite, has neither the population
    // nor `neat_batch`: the archive breeds every batch from there.
    let (map, history) = run_for(small_run(11), 2, 2);
    let mut v: serde_json::Value =
        serde_json::from_str(&MapFile::of(&map, &history).to_json()).expect("json");
    let o = v.as_object_mut().expect("object");
    assert!(o.remove("neat_population").is_some() && o.remove("neat_batch").is_some());
    let file = MapFile::from_json(&v.to_string(), "old.map.json").expect("reads");
    let (resumed, _) = file.resume("old.map.json").expect("resumes");
    assert!(!resumed.batch_is_neat(), "the archive's batch");
    let (resumed, _) = run_for(resumed, 2, 2);
    assert!(!resumed.batch_is_neat(), "and every batch after");
    assert_eq!(resumed.evaluations(), map.evaluations() + 24);
}
