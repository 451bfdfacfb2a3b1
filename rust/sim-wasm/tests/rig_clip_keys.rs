//! The rig export's key count: "N of M keys kept" never says more kept
//! than sampled. The bones that ride with a merged part get two rest keys
//! each, written whole, so they count on both sides.

use sim::episode::{import_with_detail, run_episode, ConstantBrain};
use sim::evolution::EvolutionTask;
use sim::export::{export_rig_clip, ExportOptions};
use sim::model::{task_template, ImportOptions, TemplateKind};
use sim::scoring::ProgramScorer;

mod import_util;

#[test]
fn every_key_kept_is_every_key_sampled() {
    // The dog merges bones into its parts, so some joints ride with them.
    let bytes = import_util::model("dog.glb");
    let options = ImportOptions {
        name: "dog".to_string(),
        file_name: "dog.glb".to_string(),
        scale: 0.259,
        ..ImportOptions::default()
    };
    let dog = import_with_detail(&bytes, &options, None, None)
        .expect("imports")
        .imported;
    let stand = task_template(TemplateKind::Stand, &dog.creature, &dog.plan, None).expect("stand");
    let task = EvolutionTask::from_json(
        &stand.json,
        "dog-stand.task.json",
        &dog.result.creature_json,
        "dog.creature.json",
    )
    .expect("task");
    let loaded = task.loaded();
    let mut brain = ConstantBrain::hold_rest(loaded);
    let mut scorer = ProgramScorer::new(task.program_arc());
    let episode = run_episode(loaded, &mut brain, &mut scorer, 1, true);
    // No tolerance: every sampled key is written.
    let exact = ExportOptions::from_units(None, 0.0, 0.0, "stand");
    let s = export_rig_clip(&task, &episode.poses, &bytes, &exact).expect("exports");
    assert_eq!(s.clip.keys_written, s.clip.keys_sampled);
    let reduced = ExportOptions::from_units(None, 1.0, 0.5, "stand");
    let s = export_rig_clip(&task, &episode.poses, &bytes, &reduced).expect("exports");
    assert!(
        s.clip.keys_written < s.clip.keys_sampled,
        "{} of {}",
        s.clip.keys_written,
        s.clip.keys_sampled
    );
}
