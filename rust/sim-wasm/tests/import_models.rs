//! The third-party example models of `web/public/models`: import, validate with the real
//! loader, and stand still for a second with motors holding the rest pose.

use gltf_import::{import_gltf, ImportOptions, ImportResult};
use sim::files::CreatureDef;

mod import_util;
use import_util::rest_max_speed;

const MODELS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../web/public/models");

fn load(file: &str) -> Vec<u8> {
    std::fs::read(format!("{MODELS}/{file}")).unwrap_or_else(|e| panic!("{file}: {e}"))
}

fn import(file: &str, name: &str) -> (ImportResult, f64) {
    let bytes = load(file);
    let opts = ImportOptions {
        name: name.to_string(),
        ..ImportOptions::default()
    };
    // Best of three, so a busy machine does not inflate the figure.
    let mut best = f64::INFINITY;
    let mut result = None;
    for _ in 0..3 {
        let t = std::time::Instant::now();
        let r = import_gltf(&bytes, &opts).unwrap_or_else(|e| panic!("{file}: {e}"));
        best = best.min(t.elapsed().as_secs_f64() * 1000.0);
        result = Some(r);
    }
    (result.expect("three imports ran"), best)
}

fn check_model(file: &str, name: &str) -> (ImportResult, CreatureDef, f64, f64) {
    let (r, ms) = import(file, name);
    let creature = CreatureDef::from_json(&r.creature_json, &format!("{name}.creature.json"))
        .unwrap_or_else(|e| {
            panic!(
                "{file}: loader refused the import: {e}\n{}",
                r.creature_json
            )
        });
    let (speed, broken) = rest_max_speed(&creature);
    println!(
        "{{\"file\": \"{file}\", \"bones\": {}, \"weighted_bones\": {}, \"parts\": {}, \"joints\": {}, \"hinges\": {}, \"import_ms\": {ms:.2}, \"rest_max_speed_m_s\": {speed:.3}, \"mass_kg\": {:.1}, \"unit_scale\": {}}}",
        r.report.bones, r.report.weighted_bones, r.report.parts, r.report.joints, r.report.hinges, r.report.mass_kg, r.report.unit_scale
    );
    for w in &r.report.warnings {
        println!("  warning: {w}");
    }
    assert!(!broken, "{file}: the episode broke at rest");
    assert!(
        speed < 2.0,
        "{file}: a body moved at {speed:.2} m/s in the first second at rest"
    );
    assert_eq!(r.parts.len(), r.report.parts);
    assert_eq!(creature.parts.len(), r.report.parts);
    assert_eq!(creature.joints.len(), r.report.joints);
    (r, creature, ms, speed)
}

#[test]
fn rigged_simple() {
    let (r, c, _, _) = check_model("RiggedSimple.glb", "rigged-simple");
    assert_eq!(r.report.bones, 2);
    assert_eq!(r.report.weighted_bones, 2);
    assert_eq!(
        c.parts.len(),
        2,
        "both bones of the 2-bone cylinder carry half of it"
    );
    assert_eq!(c.joints.len(), 1);
}

#[test]
fn rigged_figure() {
    let (r, c, _, _) = check_model("RiggedFigure.glb", "rigged-figure");
    assert_eq!(r.report.bones, 19);
    assert!(
        (10..=15).contains(&c.parts.len()),
        "{} parts",
        c.parts.len()
    );
    // A humanoid of about 1.5 m, in metres.
    assert!((1.0..2.0).contains(&r.report.size_m), "{}", r.report.size_m);
    // Symmetric: every left part has a right twin.
    let names: Vec<&str> = c.parts.iter().map(|p| p.name.as_str()).collect();
    for n in &names {
        if let Some(stem) = n
            .strip_prefix("leg_joint_l")
            .or_else(|| n.strip_prefix("arm_joint_l"))
        {
            let side = if n.starts_with("leg") {
                "leg_joint_r"
            } else {
                "arm_joint_r"
            };
            assert!(
                names.contains(&format!("{side}{stem}").as_str()),
                "no twin for {n}"
            );
        }
    }
}

#[test]
fn spider() {
    let (r, c, _, _) = check_model("spider-animations.glb", "spider-import");
    assert_eq!(r.report.bones, 56);
    assert_eq!(r.report.weighted_bones, 55);
    assert!(
        (10..=30).contains(&c.parts.len()),
        "{} parts",
        c.parts.len()
    );
    // Eight legs: leg parts hanging from a non-leg part.
    let parent_of = |child: &str| {
        c.joints
            .iter()
            .find(|j| j.child == child)
            .map(|j| j.parent.clone())
    };
    let legs = c
        .parts
        .iter()
        .filter(|p| {
            p.name.starts_with("leg_")
                && parent_of(&p.name).is_some_and(|par| !par.starts_with("leg_"))
        })
        .count();
    assert_eq!(legs, 8);
    // Every leg has at least two segments.
    let segments = c
        .parts
        .iter()
        .filter(|p| p.name.starts_with("leg_"))
        .count();
    assert!(segments >= 16, "{segments} leg segments");
    // The unweighted `root` bone has no body of its own.
    assert!(r.parts.iter().all(|p| p.bone_name != "root"));
}

#[test]
fn bone_offsets_reproduce_bone_rest_positions() {
    // body · offset = bone rest, so the offset's translation, mapped back
    // through the body's rest frame, lands on the bone head.
    let (r, _) = import("RiggedFigure.glb", "rigged-figure");
    for p in &r.parts {
        let t = p.bone_offset_translation;
        let len = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
        assert!(len < 1.0, "{}: bone head {len} m from its body", p.part);
        let q = p.bone_offset_rotation;
        let n = (q.iter().map(|v| v * v).sum::<f64>()).sqrt();
        assert!((n - 1.0).abs() < 1e-9);
    }
}

fn qmul(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [
        a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
        a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
        a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
        a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
    ]
}

fn qrot(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    let p = qmul(
        qmul(q, [v[0], v[1], v[2], 0.0]),
        [-q[0], -q[1], -q[2], q[3]],
    );
    [p[0], p[1], p[2]]
}

/// What the skinned renderer will do: `boneWorld = body · offset` at rest
/// must land every followed bone on its rest position and orientation in
/// creature space (the file's node transforms mapped by `model_transform`).
#[test]
fn bone_offsets_drive_bones_to_their_rest_pose() {
    for (file, name) in [
        ("RiggedFigure.glb", "figure"),
        ("spider-animations.glb", "spider"),
    ] {
        let bytes = load(file);
        let (r, _) = import(file, name);
        let c = CreatureDef::from_json(&r.creature_json, "c.creature.json").expect("loads");
        let task = import_util::stand_task(&c);
        let poses = task.body_plan().rest_poses();
        let container = gltf_import::container::parse(&bytes).expect("parse");
        let scene = gltf_import::scene::build(&container.root).expect("scene");
        let mt = &r.model_transform;
        for (k, src) in r.parts.iter().enumerate() {
            let pose = poses[k];
            let bq = [
                pose.rotation.x as f64,
                pose.rotation.y as f64,
                pose.rotation.z as f64,
                pose.rotation.w as f64,
            ];
            let bt = [
                pose.translation.x as f64,
                pose.translation.y as f64,
                pose.translation.z as f64,
            ];
            let off = qrot(bq, src.bone_offset_translation);
            let got = [bt[0] + off[0], bt[1] + off[1], bt[2] + off[2]];
            let w = scene.world[src.bone_node].t;
            let f = qrot(
                mt.rotation,
                [w.x * mt.scale, w.y * mt.scale, w.z * mt.scale],
            );
            let want = [
                f[0] + mt.translation[0],
                f[1] + mt.translation[1],
                f[2] + mt.translation[2],
            ];
            let err = ((got[0] - want[0]).powi(2)
                + (got[1] - want[1]).powi(2)
                + (got[2] - want[2]).powi(2))
            .sqrt();
            assert!(err < 1e-3, "{file} {}: bone head off by {err} m", src.part);
            // Orientation: body rotation · offset rotation = facing · bone rotation.
            let m = scene.world[src.bone_node].m;
            let rot = gltf_import::math::M3::from_cols(m.c[0], m.c[1], m.c[2])
                .orthonormalized()
                .expect("bone rotation");
            let bone_q = rot.to_quat();
            let want_q = qmul(mt.rotation, bone_q);
            let got_q = qmul(bq, src.bone_offset_rotation);
            let dot: f64 = (0..4).map(|i| want_q[i] * got_q[i]).sum();
            assert!(
                dot.abs() > 1.0 - 1e-5,
                "{file} {}: bone rotation off (dot {dot})",
                src.part
            );
        }
    }
}
