//! Tests of [`super`]: bones posed from their bodies keep their rest
//! lengths, turn to take up joint separations, and map through the source.

use super::*;
use crate::files::CreatureDef;

fn angle(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    2.0 * libm::acos(dot4(a, b).abs().min(1.0))
}

fn axis_quat(axis: V3, rad: f64) -> [f64; 4] {
    let (s, c) = (libm::sin(rad / 2.0), libm::cos(rad / 2.0));
    [axis.x * s, axis.y * s, axis.z * s, c]
}

/// A three-part chain: a root bone (node 1) under a scaled, rotated
/// armature (node 0), a child bone (node 2) followed by part 1 and a
/// merged bone (node 3) between it and the grandchild (node 4, part 2).
fn creature() -> CreatureDef {
    let text = r##"{"name": "chain", "motor": {"stiffness": 10, "damping": 1, "max_torque": 5, "max_speed_deg": 180},
      "source": {"file": "m.glb", "bytes": 10, "hash": "0123456789abcdef", "unit_scale": 0.01,
                 "transform": {"rotation": [0, 0.7071068, 0, 0.7071068], "translation": [0.1, 0.2, 0.3]}},
      "parts": [
        {"name": "a", "shape": {"type": "sphere", "radius": 0.05},
         "bone": {"node": 1, "name": "a", "offset": {"translation": [0, 0.01, 0], "rotation": [0, 0, 0.3826834, 0.9238795]}, "scale": [1, 1, 1]}},
        {"name": "b", "shape": {"type": "sphere", "radius": 0.05},
         "bone": {"node": 2, "name": "b", "offset": {"translation": [0.02, 0, 0], "rotation": [0, 0, 0, 1]}, "scale": [1, 1, 1],
                  "merged": [{"node": 3, "name": "m"}]}},
        {"name": "c", "shape": {"type": "sphere", "radius": 0.05},
         "bone": {"node": 4, "name": "c", "offset": {"translation": [0, 0, 0.01], "rotation": [0.5, 0.5, 0.5, 0.5]}, "scale": [1, 1, 1]}}
      ],
      "joints": [
        {"name": "j1", "type": "ball", "parent": "a", "child": "b", "axis": [1, 0, 0], "parent_anchor": [0, 0.05, 0], "child_anchor": [0, -0.05, 0]},
        {"name": "j2", "type": "ball", "parent": "b", "child": "c", "axis": [1, 0, 0], "parent_anchor": [0, 0.05, 0], "child_anchor": [0, -0.05, 0]}
      ]}"##;
    CreatureDef::from_json(text, "chain.creature.json").expect("creature")
}

/// A node's rest local: translation, rotation, scale.
type RestLocal = (V3, [f64; 4], [f64; 3]);

/// The test chain's rest locals and worlds.
fn rest_chain() -> (Vec<RestLocal>, Vec<Affine>) {
    let trs = vec![
        (V3::ZERO, axis_quat(v3(1.0, 0.0, 0.0), -1.2), [2.0; 3]),
        (
            v3(0.0, 1.0, 0.0),
            axis_quat(v3(0.0, 0.0, 1.0), 0.4),
            [1.0; 3],
        ),
        (
            v3(0.0, 5.0, 0.0),
            axis_quat(v3(0.0, 1.0, 0.0), 0.2),
            [1.0; 3],
        ),
        (
            v3(1.0, 2.0, 0.0),
            axis_quat(v3(1.0, 0.0, 0.0), 0.7),
            [1.0; 3],
        ),
        (v3(0.0, 3.0, 0.5), [0.0, 0.0, 0.0, 1.0], [1.0; 3]),
    ];
    let mut world: Vec<Affine> = trs.iter().map(|(t, q, s)| affine_trs(*t, q, *s)).collect();
    for i in 1..5 {
        world[i] = world[i - 1].mul(&world[i]);
    }
    (trs, world)
}

/// The worlds a player composes from the rest locals with `locals` emitted.
fn played(rig: &Rig, rest: &[RestLocal], locals: &[LocalPose]) -> Vec<Affine> {
    let mut w: Vec<Affine> = rest.iter().map(|(t, q, s)| affine_trs(*t, q, *s)).collect();
    for (bone, l) in rig.bones.iter().zip(locals) {
        let t = l.translation;
        w[bone.node] = affine_trs(v3(t[0], t[1], t[2]), &l.rotation, bone.scale);
    }
    for i in 1..w.len() {
        w[i] = w[i - 1].mul(&w[i]);
    }
    w
}

#[test]
fn bones_rotate_as_their_bodies_and_keep_their_rest_lengths() {
    let c = creature();
    let source = c.model_source.clone().expect("source");
    let parent = vec![None, Some(0), Some(1), Some(2), Some(3)];
    let (rest, world) = rest_chain();
    let local_rest: Vec<_> = rest.iter().map(|(t, _, s)| (t.arr(), *s)).collect();
    let rig = Rig::new(&c, &source, &parent, &local_rest, &world).expect("rig");
    assert_eq!(
        rig.bones.iter().map(|b| b.node).collect::<Vec<_>>(),
        [1, 2, 4]
    );
    assert_eq!(
        rig.bones.iter().map(|b| b.depth).collect::<Vec<_>>(),
        [1, 2, 3]
    );
    // Levers: the farthest followed bone below, in metres (unit scale 0.01).
    let dist = |a: usize, b: usize| (world[a].t - world[b].t).length() * 0.01;
    assert!((rig.bones[0].lever_m - dist(1, 2).max(dist(1, 4))).abs() < 1e-12);
    assert!((rig.bones[1].lever_m - dist(2, 4)).abs() < 1e-12);
    assert_eq!(rig.bones[2].lever_m, 0.0);
    // Arbitrary part poses (the joints far apart): every bone's world
    // rotation is its body's times the offset; only the root moves by
    // translation; every other bone keeps its rest local translation.
    let poses = [
        ([0.3, 0.9, -0.2], axis_quat(v3(0.0, 1.0, 0.0), 0.8)),
        ([0.1, 1.2, 0.4], axis_quat(v3(0.6, 0.0, 0.8), -1.9)),
        ([-0.5, 0.2, 0.0], axis_quat(v3(0.0, 0.0, 1.0), 2.7)),
    ];
    let locals = rig.locals(|i| poses[i], 0.0).expect("locals");
    assert_eq!(
        locals.iter().map(|l| l.root).collect::<Vec<_>>(),
        [true, false, false]
    );
    for (bone, l) in rig.bones.iter().zip(&locals).skip(1) {
        assert_eq!(l.translation, rest[bone.node].0.arr(), "node {}", bone.node);
    }
    let w = played(&rig, &rest, &locals);
    for bone in &rig.bones {
        let (pp, pq) = poses[bone.part];
        let (pc, qc) = rig.bone_world_creature(bone, pp, &pq);
        let (pf, qf) = rig.to_file(pc, &qc);
        let gq = rotation_of(&w[bone.node].m).expect("rotation");
        assert!(angle(&gq, &qf) < 1e-9, "node {} rotation", bone.node);
        if bone.anchor.is_none() {
            assert!((w[bone.node].t - pf).length() < 1e-9, "root position");
        }
    }
    for n in 2..5 {
        let (a, b) = (
            (w[n].t - w[n - 1].t).length(),
            (world[n].t - world[n - 1].t).length(),
        );
        assert!((a - b).abs() < 1e-9, "node {n}: length {a} at rest {b}");
    }
    // The merged bone keeps its rest local: it rides with part b.
    let rebuilt = w[2].mul(&affine_trs(rest[3].0, &rest[3].1, rest[3].2));
    assert!((w[3].t - rebuilt.t).length() < 1e-12);

    // Poses of rigid parts with exact joints (the played worlds read back
    // as part poses): every bone lands on its body, positions included.
    let rigid: Vec<([f64; 3], [f64; 4])> = rig
        .bones
        .iter()
        .map(|bone| {
            let qf = rotation_of(&w[bone.node].m).expect("rotation");
            let pc = quat_rotate(&rig.model_q, w[bone.node].t * rig.unit_scale) + rig.model_t;
            let qc = quat_mul(&rig.model_q, &qf);
            let q = quat_mul(&qc, &quat_conj(&bone.offset_q));
            ((pc - quat_rotate(&q, bone.offset_t)).arr(), q)
        })
        .collect();
    let again = played(&rig, &rest, &rig.locals(|i| rigid[i], 0.0).expect("locals"));
    for bone in &rig.bones {
        assert!(
            (again[bone.node].t - w[bone.node].t).length() < 1e-9,
            "node {} position",
            bone.node
        );
    }
    // Exact joints leave nothing to absorb.
    let turned = played(&rig, &rest, &rig.locals(|i| rigid[i], 0.1).expect("locals"));
    for bone in &rig.bones {
        assert!(
            (turned[bone.node].t - w[bone.node].t).length() < 1e-9,
            "node {} position",
            bone.node
        );
    }

    // The last joint separated by 2 mm across its bone: bone b turns to
    // take it up, by at most the budget, and c's head comes nearer its body.
    let u_file = w[4].t - w[2].t;
    let u = quat_rotate(&rig.model_q, u_file * rig.unit_scale);
    let side = u.cross(v3(0.3, 0.1, 0.9));
    let side = side * (0.002 / side.length());
    let mut loose = rigid.clone();
    let c = &mut loose[2].0;
    *c = [c[0] + side.x, c[1] + side.y, c[2] + side.z];
    let target = |rig: &Rig, b: &RigBone| {
        let (pp, pq) = loose[b.part];
        let (pc, qc) = rig.bone_world_creature(b, pp, &pq);
        rig.to_file(pc, &qc)
    };
    let head_error_m = |budget: f64| {
        let w = played(
            &rig,
            &rest,
            &rig.locals(|i| loose[i], budget).expect("locals"),
        );
        let (pf, _) = target(&rig, &rig.bones[2]);
        let (_, qb) = target(&rig, &rig.bones[1]);
        let turn = angle(&rotation_of(&w[2].m).expect("rotation"), &qb);
        ((w[4].t - pf).length() * rig.unit_scale, turn)
    };
    let (before, turn0) = head_error_m(0.0);
    assert!(
        (before - 0.002).abs() < 1e-6 && turn0 < 1e-9,
        "{before} {turn0}"
    );
    let small = 0.5_f64.to_radians();
    let (partly, turn) = head_error_m(small);
    assert!((turn - small).abs() < 1e-9, "turned {turn}");
    let lever_m = u.length();
    assert!(
        (before - partly - lever_m * small).abs() < 2e-5,
        "{before} -> {partly}"
    );
    let (after, turn) = head_error_m(10_f64.to_radians());
    assert!(after < 0.05 * before, "{before} -> {after}");
    assert!((turn - (0.002 / lever_m)).abs() < 1e-3, "turned {turn}");
}

#[test]
fn file_space_round_trips_through_the_source_transform() {
    let c = creature();
    let s = c.model_source.clone().expect("source");
    let rig = Rig::new(
        &c,
        &s,
        &[None; 5],
        &[([0.0; 3], [1.0; 3]); 5],
        &[Affine::IDENTITY; 5],
    )
    .expect("rig");
    let p_file = v3(10.0, -20.0, 5.0);
    let mq = rig.model_q;
    let p_creature = quat_rotate(&mq, p_file * 0.01) + rig.model_t;
    let (back, q) = rig.to_file(p_creature, &mq);
    assert!((back - p_file).length() < 1e-9);
    assert!(angle(&q, &[0.0, 0.0, 0.0, 1.0]) < 1e-9);
}

#[test]
fn a_model_without_the_creatures_nodes_is_refused() {
    let c = creature();
    let s = c.model_source.clone().expect("source");
    let e = Rig::new(
        &c,
        &s,
        &[None; 3],
        &[([0.0; 3], [1.0; 3]); 3],
        &[Affine::IDENTITY; 3],
    )
    .expect_err("refused");
    assert!(
        e.message.contains("part 'c' follows node 4"),
        "{}",
        e.message
    );
    let inv = affine_inverse(&Affine {
        m: M3::from_cols(V3::X, V3::X, V3::Z),
        t: V3::ZERO,
    });
    assert!(inv.is_none());
}
