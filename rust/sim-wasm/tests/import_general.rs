//! Beyond the three files: centimetre units and node scales, rigid mesh
//! hierarchies without a skin, unweighted IK/helper bones, unused skins.

mod import_util;

use gltf_import::{import_gltf, ImportOptions};
#[allow(unused_imports)]
use import_util::rest_max_speed;
use import_util::*;
use serde_json::json;

fn opts(name: &str) -> ImportOptions {
    ImportOptions {
        name: name.to_string(),
        ..ImportOptions::default()
    }
}

#[test]
fn centimetre_rig_is_detected_and_built_in_metres() {
    let (mut json, bin) = split_glb(&model("RiggedFigure.glb"));
    let scene_nodes = json["scenes"][0]["nodes"].clone();
    let n = json["nodes"].as_array().expect("nodes").len();
    json["nodes"]
        .as_array_mut()
        .expect("nodes")
        .push(json!({"name": "cm", "scale": [100.0, 100.0, 100.0], "children": scene_nodes}));
    json["scenes"][0]["nodes"] = json!([n]);
    let metres = import_gltf(&model("RiggedFigure.glb"), &opts("figure")).expect("metres");
    let cm = import_gltf(&join_glb(&json, &bin), &opts("figure")).expect("centimetres");
    assert_eq!(cm.report.unit_scale, 0.01, "{}", cm.report.scale_reason);
    assert!(
        cm.report.scale_reason.contains("centimetres"),
        "{}",
        cm.report.scale_reason
    );
    assert_eq!(cm.report.parts, metres.report.parts);
    assert!((cm.report.size_m - metres.report.size_m).abs() < 1e-6);
    assert!((cm.report.mass_kg - metres.report.mass_kg).abs() < 1e-3 * metres.report.mass_kg);
    sim::files::CreatureDef::from_json(&cm.creature_json, "figure.creature.json").expect("loads");
}

#[test]
fn unweighted_ik_bone_gets_no_body() {
    let (mut json, bin) = split_glb(&model("RiggedFigure.glb"));
    let n = json["nodes"].as_array().expect("nodes").len();
    // An IK target far in front of the model, child of the skeleton root, in the skin.
    json["nodes"]
        .as_array_mut()
        .expect("nodes")
        .push(json!({"name": "hand_ik_target", "translation": [0.0, 0.5, 3.0]}));
    // A second skeleton root: the IK target hangs from the scene, not the rig.
    json["scenes"][0]["nodes"]
        .as_array_mut()
        .expect("scene")
        .push(json!(n));
    // The skin needs an inverse bind matrix per joint: append an identity.
    let ibm = json["skins"][0]["inverseBindMatrices"]
        .as_u64()
        .expect("ibm") as usize;
    let count = json["accessors"][ibm]["count"].as_u64().expect("count") as usize;
    let view = json["accessors"][ibm]["bufferView"].as_u64().expect("view") as usize;
    let mut bin = bin;
    let new_off = bin.len();
    let old_off = json["bufferViews"][view]["byteOffset"]
        .as_u64()
        .unwrap_or(0) as usize;
    let old = bin[old_off..old_off + count * 64].to_vec();
    bin.extend_from_slice(&old);
    for (i, v) in [
        1f32, 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1.,
    ]
    .iter()
    .enumerate()
    {
        let _ = i;
        bin.extend_from_slice(&v.to_le_bytes());
    }
    let views = json["bufferViews"].as_array_mut().expect("views");
    views.push(json!({"buffer": 0, "byteOffset": new_off, "byteLength": (count + 1) * 64}));
    let nv = views.len() - 1;
    json["accessors"][ibm]["bufferView"] = json!(nv);
    json["accessors"][ibm]["count"] = json!(count + 1);
    json["skins"][0]["joints"]
        .as_array_mut()
        .expect("joints")
        .push(json!(n));
    json["buffers"][0]["byteLength"] = json!(bin.len());
    let r = import_gltf(&join_glb(&json, &bin), &opts("figure")).expect("imports");
    assert_eq!(r.report.bones, 20);
    assert_eq!(r.report.weighted_bones, 19);
    assert!(r.parts.iter().all(|p| p.bone_name != "hand_ik_target"));
    assert!(
        r.report.warnings.iter().any(|w| w.contains("2 root bones")),
        "{:?}",
        r.report.warnings
    );
    let base = import_gltf(&model("RiggedFigure.glb"), &opts("figure")).expect("base");
    assert_eq!(r.report.parts, base.report.parts);
}

#[test]
fn rigid_robot_in_centimetres() {
    // A base, an upright arm of two links and a gripper pad, modelled in cm.
    let boxes = [
        ([0.0, 0.1, 0.0], [0.3, 0.1, 0.3], None),
        ([0.0, 0.45, 0.0], [0.06, 0.25, 0.06], Some(0)),
        ([0.0, 0.95, 0.0], [0.05, 0.25, 0.05], Some(1)),
        ([0.0, 1.25, 0.0], [0.08, 0.05, 0.08], Some(2)),
    ];
    let text = rigid_gltf(&boxes, 100.0);
    let r = import_gltf(text.as_bytes(), &opts("robot")).unwrap_or_else(|e| panic!("{e}"));
    assert!(!r.report.skinned);
    assert_eq!(r.report.unit_scale, 0.01, "{}", r.report.scale_reason);
    assert_eq!(
        r.report.parts,
        4,
        "{:?}",
        r.parts.iter().map(|p| &p.part).collect::<Vec<_>>()
    );
    let c = sim::files::CreatureDef::from_json(&r.creature_json, "robot.creature.json")
        .unwrap_or_else(|e| panic!("{e}\n{}", r.creature_json));
    assert_eq!(c.parts[0].name, "part_0");
    assert_eq!(c.joints.len(), 3);
    let (speed, broken) = rest_max_speed(&c);
    assert!(!broken && speed < 2.0, "robot at rest: {speed} m/s");
}

#[test]
fn unused_skin_is_ignored() {
    let (mut json, bin) = split_glb(&model("RiggedFigure.glb"));
    let skin = json["skins"][0].clone();
    json["skins"].as_array_mut().expect("skins").insert(0, skin);
    for n in json["nodes"].as_array_mut().expect("nodes") {
        if n.get("skin").is_some() {
            n["skin"] = json!(1);
        }
    }
    let r = import_gltf(&join_glb(&json, &bin), &opts("figure")).expect("imports");
    let base = import_gltf(&model("RiggedFigure.glb"), &opts("figure")).expect("base");
    // The same creature; only the source model's size and hash differ.
    assert_eq!(
        without_source(&r.creature_json),
        without_source(&base.creature_json)
    );
    assert_ne!(r.creature_json, base.creature_json);
}

#[test]
fn import_is_deterministic() {
    let b = model("spider-animations.glb");
    let a = import_gltf(&b, &opts("spider")).expect("a");
    let c = import_gltf(&b, &opts("spider")).expect("b");
    assert_eq!(a, c);
}

#[test]
fn thresholds_change_the_part_count() {
    let b = model("spider-animations.glb");
    let coarse = import_gltf(
        &b,
        &ImportOptions {
            min_length_ratio: 0.3,
            ..opts("spider")
        },
    )
    .expect("coarse");
    let fine = import_gltf(&b, &opts("spider")).expect("fine");
    assert!(
        coarse.report.parts < fine.report.parts,
        "{} vs {}",
        coarse.report.parts,
        fine.report.parts
    );
    sim::files::CreatureDef::from_json(&coarse.creature_json, "spider.creature.json")
        .expect("loads");
}

#[test]
fn fifty_bone_rig_gives_ten_to_twenty_parts() {
    let (glb, bones) = synthetic_humanoid(6);
    let t = std::time::Instant::now();
    let r = import_gltf(&glb, &opts("synthetic")).unwrap_or_else(|e| panic!("{e}"));
    println!(
        "import {:.2} ms, {} vertices",
        t.elapsed().as_secs_f64() * 1000.0,
        r.report.vertices
    );
    let names: Vec<&str> = r.parts.iter().map(|p| p.part.as_str()).collect();
    println!(
        "{bones} bones -> {} parts: {names:?}; {}",
        r.report.parts, r.report.scale_reason
    );
    assert!(bones >= 49);
    assert_eq!(
        r.report.weighted_bones,
        bones - 2,
        "the head-top end and the IK target move no vertex"
    );
    assert!(
        (10..=20).contains(&r.report.parts),
        "{} parts",
        r.report.parts
    );
    // The mixamorig: namespace is dropped; no finger, toe, end or IK body.
    assert!(names.iter().all(|n| !n.contains("mixamorig")));
    assert!(
        names.iter().all(
            |n| !["thumb", "index", "middle", "ring", "pinky", "toe", "end", "ik"]
                .iter()
                .any(|w| n.split('_').any(|x| x == *w))
        ),
        "{names:?}"
    );
    for n in [
        "hips",
        "head",
        "left_arm",
        "right_arm",
        "left_fore_arm",
        "right_fore_arm",
        "left_up_leg",
        "right_leg",
        "spine",
    ] {
        assert!(names.contains(&n), "no part {n}: {names:?}");
    }
    // Node scales (armature 0.01 over centimetre bones) give a 1.8 m figure.
    assert_eq!(r.report.unit_scale, 1.0);
    assert!((1.5..2.1).contains(&r.report.size_m), "{}", r.report.size_m);
    // Elbows are hinges (named fore arm).
    let c = sim::files::CreatureDef::from_json(&r.creature_json, "s.creature.json")
        .unwrap_or_else(|e| panic!("{e}"));
    let elbow = c
        .joints
        .iter()
        .find(|j| j.child == "left_fore_arm")
        .expect("elbow");
    assert_eq!(elbow.kind, sim::files::JointKind::Hinge);
    // Knees too: Mixamo's shin is just `Leg`, below `UpLeg`.
    let knee = c
        .joints
        .iter()
        .find(|j| j.child == "left_leg")
        .expect("knee");
    assert_eq!(knee.kind, sim::files::JointKind::Hinge);
    let (speed, broken) = rest_max_speed(&c);
    println!("rest max speed {speed:.3} m/s");
    assert!(!broken && speed < 2.0, "synthetic rig at rest: {speed} m/s");
}

/// How long one import of `glb` takes, in ms, and its report.
fn import_ms(glb: &[u8]) -> (f64, gltf_import::ImportReport) {
    let t = std::time::Instant::now();
    let r = import_gltf(glb, &opts("synthetic")).unwrap_or_else(|e| panic!("{e}"));
    (t.elapsed().as_secs_f64() * 1000.0, r.report)
}

/// A big mesh (over 100k vertices on 54 bones) imports in time proportional
/// to its size: against a mesh 5 times smaller on the same rig it may take
/// at most 3.5 times that ratio, 17.5 times as long (measured: 5.3 to 9.7
/// times, best of three, while other tests ran; work growing with the square
/// of the vertices would take 25 times as long or more). A ratio, not a wall
/// time, so tests running beside it on a busy machine slow both sides alike;
/// the best of five runs each, interleaved, for the same reason.
#[test]
fn big_mesh_import_time_grows_in_proportion_to_its_vertices() {
    let (small, _) = synthetic_humanoid(46);
    let (big, _) = synthetic_humanoid(230);
    let (mut small_ms, small_report) = import_ms(&small);
    let (mut big_ms, big_report) = import_ms(&big);
    for _ in 0..4 {
        small_ms = small_ms.min(import_ms(&small).0);
        big_ms = big_ms.min(import_ms(&big).0);
    }
    let vertex_ratio = big_report.vertices as f64 / small_report.vertices as f64;
    let time_ratio = big_ms / small_ms;
    println!(
        "{} vertices in {small_ms:.1} ms, {} vertices ({vertex_ratio:.1}x) in {big_ms:.1} ms ({time_ratio:.1}x)",
        small_report.vertices, big_report.vertices
    );
    assert!(big_report.vertices > 100_000);
    assert_eq!(big_report.bones, small_report.bones);
    assert!(vertex_ratio > 4.5, "{vertex_ratio}");
    assert!(
        time_ratio < 3.5 * vertex_ratio,
        "{time_ratio:.1}x the time for {vertex_ratio:.1}x the vertices"
    );
}
