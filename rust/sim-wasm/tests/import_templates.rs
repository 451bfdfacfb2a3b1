//! Task templates for imported creatures: for each shared model, the stand,
//! walk and raise templates load as ordinary task files and evolve for 3
//! generations without a broken episode (physics blow-up).

mod import_util;

use sim::evolution::{Evolution, EvolutionTask};
use sim::model::{
    default_raise_part, import_creature, task_template, task_templates, ImportOptions,
    ImportedCreature, TemplateKind,
};

fn imported(file: &str, name: &str) -> ImportedCreature {
    import_creature(
        &import_util::model(file),
        &ImportOptions {
            name: name.to_string(),
            file_name: file.to_string(),
            ..ImportOptions::default()
        },
    )
    .unwrap_or_else(|e| panic!("{file}: {e}"))
}

/// `file`'s creature as a user gets it: at `scale` (the size the importer
/// offers) and the body detail the import chooses (the finest that holds
/// its rest pose).
fn imported_as_offered(file: &str, name: &str, scale: f64) -> ImportedCreature {
    let options = ImportOptions {
        name: name.to_string(),
        file_name: file.to_string(),
        scale,
        ..ImportOptions::default()
    };
    sim::episode::import_with_detail(&import_util::model(file), &options, None, None)
        .unwrap_or_else(|e| panic!("{file}: {e}"))
        .imported
}

/// Every template of `file`'s creature, 3 generations of population 12.
fn evolve_templates(file: &str, name: &str) {
    evolve_templates_of(&imported(file, name), name);
}

/// Every template of `c`, 3 generations of population 12.
fn evolve_templates_of(c: &ImportedCreature, name: &str) {
    let templates = task_templates(&c.creature, &c.plan, None).expect("templates");
    assert_eq!(templates.len(), TemplateKind::ALL.len());
    for t in &templates {
        assert!(t.name.starts_with(name), "{}", t.name);
        let mut v: serde_json::Value = serde_json::from_str(&t.json).expect("task JSON");
        v["population"] = serde_json::json!(12);
        let task = EvolutionTask::from_json(
            &v.to_string(),
            &format!("{}.task.json", t.name),
            &c.result.creature_json,
            &format!("{name}.creature.json"),
        )
        .unwrap_or_else(|e| panic!("{}: {e:?}", t.name));
        let mut evo = Evolution::new(task, 5).expect("evolution");
        let mut broken = 0;
        for _ in 0..3 {
            let rep = evo.step().expect("generation");
            assert!(rep.neat.best_fitness.is_finite(), "{}", t.name);
            broken += rep.broken_count;
        }
        assert_eq!(broken, 0, "{}: {broken} broken episodes", t.name);
    }
}

#[test]
fn simple_templates_evolve() {
    evolve_templates("RiggedSimple.glb", "simple");
}

#[test]
fn figure_templates_evolve() {
    evolve_templates("RiggedFigure.glb", "figure");
}

/// The spider at the size the importer offers (0.157: 0.48 m across). At
/// its finest detail (27 parts) a random controller tears a leg joint in a
/// few episodes of every generation; the import keeps the 12-part rig that
/// holds its rest pose, and that one never tears.
#[test]
fn spider_templates_evolve() {
    evolve_templates_of(
        &imported_as_offered("spider-animations.glb", "spider", 0.157),
        "spider",
    );
}

#[test]
fn the_dog_stands_on_all_four_soles_with_hinged_hind_knees() {
    // Its hind paws are tilted: their boxes used to stand on a corner 3.8 cm
    // below the mesh, lifting the front paws off the ground. Level soles
    // put all four down, and the rig with knees holds its rest pose.
    let dog = imported_as_offered("dog.glb", "dog", 0.259);
    let figures = sim::model::body_figures(&dog.creature, &dog.plan, None).expect("figures");
    assert_eq!(figures.legs(), 4);
    for &f in &figures.feet {
        assert!(
            figures.part_soles_m[f] < 0.005,
            "{}: sole {} m above the ground",
            dog.creature.parts[f].name,
            figures.part_soles_m[f]
        );
    }
    // The hind legs have a thigh and a lower leg each ("Back_Leg_Upper" names
    // the thigh), joined by a knee hinge.
    let knees: Vec<&str> = dog
        .creature
        .joints
        .iter()
        .filter(|j| j.kind == sim::files::JointKind::Hinge)
        .map(|j| j.name.as_str())
        .collect();
    assert_eq!(
        knees,
        ["back_leg_ankle_l_joint", "back_leg_ankle_r_joint"],
        "{knees:?}"
    );
}

#[test]
fn templates_follow_the_creature() {
    let c = imported("RiggedFigure.glb", "figure");
    let root = &c.creature.parts[0].name;
    let stand = task_template(TemplateKind::Stand, &c.creature, &c.plan, None).expect("stand");
    // The stand pays standing: the root high and level and both feet down.
    for slot in [
        format!("{root}.y >= "),
        format!("{root}.up_y >= "),
        "leg_joint_l_3.since_contact".to_string(),
        "leg_joint_r_3.since_contact".to_string(),
    ] {
        assert!(stand.json.contains(&slot), "{slot} in {}", stand.json);
    }
    // The raise template drives exactly the joints from the root to the part.
    let part = default_raise_part(&c.creature, &c.plan);
    assert_ne!(&part, root);
    let raise =
        task_template(TemplateKind::Raise, &c.creature, &c.plan, Some(&part)).expect("raise");
    let v: serde_json::Value = serde_json::from_str(&raise.json).expect("json");
    let chain = v["controlled_joints"]
        .as_array()
        .expect("controlled joints");
    assert!(!chain.is_empty() && chain.len() < c.creature.joints.len());
    let last = chain.last().and_then(|j| j.as_str()).expect("joint name");
    let j = c.creature.joint_index(last).expect("a real joint");
    assert_eq!(c.creature.joints[j].child, part);
    // Unknown and root parts are refused with the reason.
    let e = task_template(TemplateKind::Raise, &c.creature, &c.plan, Some("tail")).unwrap_err();
    assert!(e.contains("no part named 'tail'"), "{e}");
    let e = task_template(TemplateKind::Raise, &c.creature, &c.plan, Some(root)).unwrap_err();
    assert!(e.contains("is the root"), "{e}");
}

/// The stand-up template starts the creature lying: the figure (taller than
/// wide) face down, the spider (wider than tall) on its back; either way its
/// lowest point is 5 mm above the ground and its root far from upright (so
/// the start does not meet the solved criterion).
#[test]
fn stand_up_starts_lying() {
    use sim::episode::{Episode, SPAWN_CLEARANCE_M};
    for (file, pitch, roll) in [
        ("RiggedFigure.glb", -90.0, 0.0),
        ("spider-animations.glb", 0.0, 180.0),
    ] {
        let c = imported(file, "lying");
        let t = task_template(TemplateKind::StandUp, &c.creature, &c.plan, None).expect("stand-up");
        let v: serde_json::Value = serde_json::from_str(&t.json).expect("json");
        assert_eq!(v["start"]["pitch_deg"].as_f64(), Some(pitch), "{file}");
        assert_eq!(v["start"]["roll_deg"].as_f64(), Some(roll), "{file}");
        let task = EvolutionTask::from_json(
            &t.json,
            &format!("{}.task.json", t.name),
            &c.result.creature_json,
            "lying.creature.json",
        )
        .expect("task");
        let loaded = task.loaded();
        let ep = Episode::new(loaded, 1);
        let poses: Vec<_> = (0..c.creature.parts.len())
            .map(|i| ep.part_pose(i).expect("pose"))
            .collect();
        let lowest = loaded.body_plan().lowest_y(&poses);
        assert!(
            (lowest - SPAWN_CLEARANCE_M).abs() < 1e-4,
            "{file}: lowest {lowest}"
        );
        let up_y = (poses[0].rotation * rapier3d::math::Vector::Y).y;
        let rest_up_y = (c.plan.rest_poses()[0].rotation * rapier3d::math::Vector::Y).y;
        // Lying: the root's up axis turned a quarter (face down) or half (on its back) away.
        assert!(
            up_y < rest_up_y - 0.6,
            "{file}: up_y {up_y} at rest {rest_up_y}"
        );
        // Not standing by the solved criterion (a spider on its back may
        // hold its hips high on its arched legs, but upside down).
        let solved_up = v["solved"]["all"][1]["value"].as_f64().expect("up");
        assert!(f64::from(up_y) < solved_up, "{file}");
    }
}

#[test]
fn imported_creature_names_its_model_and_bones() {
    let c = imported("RiggedFigure.glb", "figure");
    let src = c.creature.model_source.as_ref().expect("source");
    assert_eq!(src.file, "RiggedFigure.glb");
    assert_eq!(
        src.bytes,
        import_util::model("RiggedFigure.glb").len() as u64
    );
    assert_eq!(src.hash.len(), 16);
    for (p, s) in c.creature.parts.iter().zip(&c.result.parts) {
        let bone = p.bone.as_ref().expect("every imported part follows a bone");
        assert_eq!(bone.node as usize, s.bone_node);
        assert_eq!(bone.name, s.bone_name);
        assert_eq!(bone.merged.len(), s.merged.len());
    }
}

#[test]
fn limit_scale_widens_and_narrows_the_limits() {
    let range = |scale: f64| {
        let c = import_creature(
            &import_util::model("RiggedFigure.glb"),
            &ImportOptions {
                limit_scale: scale,
                ..ImportOptions::default()
            },
        )
        .expect("imports");
        c.creature
            .joints
            .iter()
            .enumerate()
            .map(|(j, _)| {
                let l = c.creature.joints[j].limit_deg(0).expect("x is free");
                l[1] - l[0]
            })
            .sum::<f64>()
    };
    let (narrow, base, wide) = (range(0.5), range(1.0), range(2.0));
    assert!(narrow < base && base < wide, "{narrow} {base} {wide}");
}

/// The example dog at the size the importer offers it (0.259: 1 m long).
fn dog_options(merge_threshold: f64) -> ImportOptions {
    ImportOptions {
        name: "dog".to_string(),
        file_name: "dog.glb".to_string(),
        scale: 0.259,
        min_weight_share: merge_threshold,
        ..ImportOptions::default()
    }
}

#[test]
fn the_import_says_when_a_rig_does_not_carry_its_own_weight_at_rest() {
    // The built-in spider stands still holding rest (within a degree or so).
    let spider = sim::model::load_builtin_task("spider-walk").expect("built-in");
    let sag = sim::episode::rest_sag(&spider, 3.0);
    assert!(
        sag.max_joint_error_deg < 3.0 && sag.tilt_deg < 3.0,
        "{sag:?}"
    );
    assert_eq!(sim::episode::rest_sag_warning(&spider, 8), None);
    // The example dog at its offered size teeters onto its head (docs/tasks.md):
    // the import warns, naming the joint and the tilt.
    let dog = import_creature(&import_util::model("dog.glb"), &dog_options(0.02)).expect("imports");
    let w =
        sim::episode::imported_rest_warning(&dog.creature, &dog.plan, None).expect("the dog sags");
    assert!(
        w.contains("does not carry its own weight") && w.contains("_joint'"),
        "{w}"
    );
    // A biped that falls over is not warned of (it cannot stand without balancing).
    let figure = imported("RiggedFigure.glb", "figure");
    assert_eq!(
        sim::episode::imported_rest_warning(&figure.creature, &figure.plan, None),
        None
    );
}

#[test]
fn without_a_threshold_the_import_keeps_the_finest_rig_that_holds_its_rest_pose() {
    // The example dog at its offered size: 24 parts at the default 0.02 sag
    // (the test above); the importer goes coarser until a rig stands still.
    let bytes = import_util::model("dog.glb");
    let auto =
        sim::episode::import_with_detail(&bytes, &dog_options(0.02), None, None).expect("imports");
    let (dog, choice) = (auto.imported, auto.detail.expect("a detail chosen"));
    assert_eq!(auto.rest_warning, None);
    assert!(choice.holds, "{choice:?}");
    assert!(
        choice.threshold > sim::episode::DETAIL_LADDER[0],
        "{choice:?}"
    );
    assert_eq!(
        sim::episode::imported_rest_warning(&dog.creature, &dog.plan, None),
        None
    );
    // Every finer rung was passed over, each for its rest-pose warning.
    let finer: Vec<f64> = sim::episode::DETAIL_LADDER
        .iter()
        .copied()
        .filter(|t| *t < choice.threshold)
        .collect();
    let passed: Vec<f64> = choice.passed_over.iter().map(|(t, _)| *t).collect();
    assert_eq!(passed, finer);
    assert!(choice
        .passed_over
        .iter()
        .all(|(_, why)| why.contains("does not carry its own weight")));
    let line = choice.summary(dog.creature.parts.len());
    assert!(line.contains("chosen because the finer 0.02"), "{line}");
    // Fewer, larger bodies: the same bones, merged.
    assert!(
        dog.creature.parts.len() < 24,
        "{}",
        dog.creature.parts.len()
    );
    // A threshold given is kept, and the rest-pose test says the rig sags.
    let fine = sim::episode::import_with_detail(&bytes, &dog_options(0.02), Some(0.02), None)
        .expect("imports");
    assert!(fine.detail.is_none());
    assert_eq!(fine.imported.creature.parts.len(), 24);
    assert!(fine
        .rest_warning
        .is_some_and(|w| w.contains("does not carry its own weight")));
    // A rig that already holds is kept at the finest rung.
    let simple_at_default = imported("RiggedSimple.glb", "simple");
    let (simple, choice) = sim::episode::import_holding_rest(
        &import_util::model("RiggedSimple.glb"),
        &ImportOptions {
            name: "simple".to_string(),
            file_name: "RiggedSimple.glb".to_string(),
            ..ImportOptions::default()
        },
        None,
    )
    .map(|d| (d.imported, d.detail.expect("a detail chosen")))
    .expect("imports");
    assert_eq!(
        choice.threshold,
        sim::episode::DETAIL_LADDER[0],
        "{choice:?}"
    );
    assert!(choice.passed_over.is_empty());
    assert_eq!(
        simple.creature.parts.len(),
        simple_at_default.creature.parts.len()
    );
}

#[test]
fn a_heavy_head_is_lightened_so_the_body_balances_over_its_feet() {
    // The dog's head box holds its neck and chest; at uniform density the
    // centre of mass lies at the front edge of its feet and it tips at rest.
    let dog = import_creature(&import_util::model("dog.glb"), &dog_options(0.06)).expect("imports");
    let w = dog
        .result
        .report
        .warnings
        .iter()
        .find(|w| w.contains("off the legs"))
        .expect("a balance note");
    assert!(w.contains("head"), "{w}");
    let head = dog.creature.part_index("head").expect("a head");
    let root = &dog.creature.parts[0];
    assert!(
        dog.creature.parts[head].density < root.density,
        "head {} root {}",
        dog.creature.parts[head].density,
        root.density
    );
}

/// The spider's body rests 6 mm above the ground between its legs, so at
/// 80 % of its rest height it "stood" lying flat, from every tip (solved at
/// generation 0). Its stand asks the body lifted a quarter of a leg clear,
/// and from the default tip that already takes a controller.
#[test]
fn the_spider_stands_by_lifting_its_body() {
    let c = imported_as_offered("spider-animations.glb", "spider", 0.157);
    let options = sim::model::TemplateOptions::default();
    let stand =
        sim::evolution::calibrated_stand(&c.creature, &c.plan, &options).expect("a template");
    assert!(stand.asks && !stand.raised, "{stand:?}");
    let f = sim::model::body_figures(&c.creature, &c.plan, None).expect("figures");
    let v: serde_json::Value = serde_json::from_str(&stand.template.json).expect("json");
    let height = v["solved"]["all"][0]["value"].as_f64().expect("height");
    let underside = height - (f.root_height_m - f.part_soles_m[0]);
    assert!(f.part_soles_m[0] < 0.01, "rests at {}", f.part_soles_m[0]);
    assert!(
        (underside - 0.25 * f.leg_m).abs() < 0.001,
        "underside {underside} leg {}",
        f.leg_m
    );
    let text = v["description"].as_str().expect("description");
    assert!(text.contains("clear of the ground"), "{text}");
}

#[test]
fn stand_starts_tipped_until_standing_takes_a_controller() {
    // The dog that holds its rest pose rights itself from the default 40°
    // (its generation 0 "solved" stand): the import tips the start further.
    let bytes = import_util::model("dog.glb");
    let dog = sim::episode::import_holding_rest(&bytes, &dog_options(0.02), None)
        .expect("imports")
        .imported;
    let options = sim::model::TemplateOptions::default();
    let stand =
        sim::evolution::calibrated_stand(&dog.creature, &dog.plan, &options).expect("a template");
    assert!(stand.asks && stand.raised, "{stand:?}");
    assert!(stand.tip_deg > 40.0 && stand.tip_deg <= sim::evolution::MAX_TIP_DEG);
    let file: serde_json::Value = serde_json::from_str(&stand.template.json).expect("json");
    assert_eq!(file["start"]["roll_deg"].as_f64(), Some(stand.tip_deg));
    assert!(stand
        .summary()
        .is_some_and(|l| l.contains(&format!("starts tipped {}°", stand.tip_deg))));
    // The import's templates carry that stand, and its note.
    let (templates, note) =
        sim::evolution::import_task_templates(&dog.creature, &dog.plan, &options)
            .expect("templates");
    let written = templates
        .iter()
        .find(|t| t.kind == TemplateKind::Stand)
        .expect("a stand template");
    assert_eq!(written, &stand.template);
    assert_eq!(note, stand.summary());
    // From that start, holding rest does not stand.
    let task =
        sim::files::TaskDef::from_json(&stand.template.json, "stand.task.json").expect("valid");
    let loaded = sim::model::LoadedTask::new(task, dog.creature.clone()).expect("loads");
    let evo = EvolutionTask::new(loaded).expect("compiles");
    let mut brain = sim::episode::ConstantBrain::hold_rest(evo.loaded());
    let mut scorer = sim::scoring::ProgramScorer::new(evo.program_arc());
    let r = sim::episode::run_episode(evo.loaded(), &mut brain, &mut scorer, 1, false);
    assert!(!r.solved);
    // A tip the caller sets is where the search starts.
    let from_60 = sim::evolution::calibrated_stand(
        &dog.creature,
        &dog.plan,
        &sim::model::TemplateOptions {
            stand_tip_deg: Some(60.0),
            ..options
        },
    )
    .expect("a template");
    assert!(from_60.tip_deg >= 60.0, "{from_60:?}");
}
