//! Test helpers: GLB split/join, a tiny base64 encoder, synthetic rigid
//! hierarchies written as self-contained `.gltf` text, and a deterministic RNG.
#![allow(dead_code)]

use serde_json::{json, Value};
use sim::episode::hold_rest;
use sim::files::{CreatureDef, TaskDef};
use sim::model::LoadedTask;

pub const MODELS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../web/public/models");

pub fn model(file: &str) -> Vec<u8> {
    std::fs::read(format!("{MODELS}/{file}")).unwrap_or_else(|e| panic!("{file}: {e}"))
}

/// A creature text as JSON without its `source` (which must be there).
pub fn without_source(text: &str) -> Value {
    let mut v: Value = serde_json::from_str(text).expect("creature JSON");
    let source = v.as_object_mut().and_then(|o| o.remove("source"));
    assert!(source.is_some(), "an imported creature names its source");
    v
}

/// GLB → (JSON, BIN).
pub fn split_glb(b: &[u8]) -> (Value, Vec<u8>) {
    let u = |o: usize| u32::from_le_bytes([b[o], b[o + 1], b[o + 2], b[o + 3]]) as usize;
    let jl = u(12);
    let json: Value = serde_json::from_slice(&b[20..20 + jl]).expect("GLB JSON");
    let bin = if b.len() > 28 + jl {
        b[28 + jl..28 + jl + u(20 + jl)].to_vec()
    } else {
        Vec::new()
    };
    (json, bin)
}

/// (JSON, BIN) → GLB.
pub fn join_glb(json: &Value, bin: &[u8]) -> Vec<u8> {
    let mut j = serde_json::to_vec(json).expect("json");
    while j.len() % 4 != 0 {
        j.push(b' ');
    }
    let mut bn = bin.to_vec();
    while bn.len() % 4 != 0 {
        bn.push(0);
    }
    let total = 12 + 8 + j.len() + if bn.is_empty() { 0 } else { 8 + bn.len() };
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(j.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&j);
    if !bn.is_empty() {
        out.extend_from_slice(&(bn.len() as u32).to_le_bytes());
        out.extend_from_slice(b"BIN\0");
        out.extend_from_slice(&bn);
    }
    out
}

pub fn base64(data: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::new();
    for c in data.chunks(3) {
        let n = (c[0] as u32) << 16
            | (*c.get(1).unwrap_or(&0) as u32) << 8
            | *c.get(2).unwrap_or(&0) as u32;
        for i in 0..4 {
            if i <= c.len() {
                s.push(A[(n >> (18 - 6 * i) & 63) as usize] as char);
            } else {
                s.push('=');
            }
        }
    }
    s
}

/// A GLB rewritten as a self-contained `.gltf` (buffer 0 as a data: URI).
pub fn glb_to_gltf(glb: &[u8]) -> (Value, Vec<u8>) {
    let (mut json, bin) = split_glb(glb);
    json["buffers"][0]["uri"] = json!(format!(
        "data:application/octet-stream;base64,{}",
        base64(&bin)
    ));
    (json, bin)
}

/// One box mesh per node: `boxes` are (centre, half size, parent index or
/// None) in file units; the whole file is scaled by `unit` (e.g. 100 for cm).
pub fn rigid_gltf(boxes: &[([f32; 3], [f32; 3], Option<usize>)], unit: f32) -> String {
    let mut bin: Vec<u8> = Vec::new();
    let mut accessors = Vec::new();
    let mut meshes = Vec::new();
    let mut nodes: Vec<Value> = Vec::new();
    for (i, (c, h, _)) in boxes.iter().enumerate() {
        let offset = bin.len();
        let (mut lo, mut hi) = ([f32::MAX; 3], [f32::MIN; 3]);
        for k in 0..8 {
            // Vertices relative to the node origin, which sits at the box's
            // bottom centre (where a joint would go).
            let p = [
                if k & 1 == 0 { -h[0] } else { h[0] },
                if k & 2 == 0 { 0.0 } else { 2.0 * h[1] },
                if k & 4 == 0 { -h[2] } else { h[2] },
            ];
            for d in 0..3 {
                lo[d] = lo[d].min(p[d]);
                hi[d] = hi[d].max(p[d]);
                bin.extend_from_slice(&p[d].to_le_bytes());
            }
        }
        accessors.push(json!({"bufferView": i, "componentType": 5126, "count": 8, "type": "VEC3", "min": lo, "max": hi}));
        meshes.push(json!({"primitives": [{"attributes": {"POSITION": i}, "mode": 0}]}));
        let _ = offset;
        nodes.push(json!({"name": format!("part{i}"), "mesh": i, "translation": [c[0], c[1] - h[1], c[2]]}));
    }
    let views: Vec<Value> = (0..boxes.len())
        .map(|i| json!({"buffer": 0, "byteOffset": i * 96, "byteLength": 96}))
        .collect();
    // Children lists and local translations relative to the parent's origin.
    let world: Vec<[f32; 3]> = boxes
        .iter()
        .map(|(c, h, _)| [c[0], c[1] - h[1], c[2]])
        .collect();
    for (i, (_, _, parent)) in boxes.iter().enumerate() {
        if let Some(p) = parent {
            let t = [
                world[i][0] - world[*p][0],
                world[i][1] - world[*p][1],
                world[i][2] - world[*p][2],
            ];
            nodes[i]["translation"] = json!(t);
            let kids = nodes[*p].get("children").cloned().unwrap_or(json!([]));
            let mut kids: Vec<Value> = kids.as_array().cloned().unwrap_or_default();
            kids.push(json!(i));
            nodes[*p]["children"] = json!(kids);
        }
    }
    let roots: Vec<usize> = boxes
        .iter()
        .enumerate()
        .filter(|(_, b)| b.2.is_none())
        .map(|(i, _)| i)
        .collect();
    let top = nodes.len();
    nodes.push(json!({"name": "units", "scale": [unit, unit, unit], "children": roots}));
    let doc = json!({
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [top]}],
        "nodes": nodes,
        "meshes": meshes,
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": bin.len(), "uri": format!("data:application/octet-stream;base64,{}", base64(&bin))}]
    });
    serde_json::to_string(&doc).expect("json")
}

/// xorshift64*: deterministic mutations.
pub struct Rng(pub u64);
impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// A minimal stand task for any creature: 1 s, motors holding rest.
pub fn stand_task(creature: &CreatureDef) -> LoadedTask {
    let root = &creature.parts[0].name;
    let task = format!(
        r#"{{
  "name": "{n}-stand",
  "creature": "{n}",
  "episode_seconds": 1,
  "population": 10,
  "evaluator": "fitness += {root}.y * time",
  "sensors": [{{"type": "walk"}}],
  "motor_mapping": "paper",
  "solved": {{"description": "never judged here", "all": [{{"type": "always", "slot": "{root}.y", "at_least": -1000}}]}}
}}"#,
        n = creature.name
    );
    let task = TaskDef::from_json(&task, "stand.task.json").unwrap_or_else(|e| panic!("{e}"));
    LoadedTask::new(task, creature.clone()).unwrap_or_else(|e| panic!("{e}"))
}

/// Largest body speed (m/s) over 1 s holding rest, and whether it broke.
pub fn rest_max_speed(creature: &CreatureDef) -> (f64, bool) {
    let task = stand_task(creature);
    let r = hold_rest(&task, 1);
    assert_eq!(
        r.frames,
        task.frames(),
        "episode ran {} frames: {:?}",
        r.frames,
        r.broken
    );
    (r.max_speed_m_s, r.broken.is_some())
}

/// A synthetic Mixamo-style humanoid: `mixamorig:` names, bones in
/// centimetres under an armature scaled 0.01, five three-bone fingers per
/// hand, toes, a head-top end bone and an unweighted IK target. Each bone
/// gets a tube of vertices (16 around, `rings` rings per 100 cm² of length ×
/// radius, so counts follow surface area), weighted
/// fully to it, with a soft 50/50 blend on the ring nearest each joint.
/// Returns a GLB and the bone count.
pub fn synthetic_humanoid(rings: usize) -> (Vec<u8>, usize) {
    type SynthBone = (String, Option<usize>, [f32; 3], f32, bool);
    // (name, parent, head offset from parent head in cm, tube radius cm, weighted)
    let mut bones: Vec<SynthBone> = Vec::new();
    let mut add = |name: &str, parent: Option<usize>, off: [f32; 3], r: f32, w: bool| -> usize {
        bones.push((format!("mixamorig:{name}"), parent, off, r, w));
        bones.len() - 1
    };
    let hips = add("Hips", None, [0.0, 100.0, 0.0], 14.0, true);
    let s0 = add("Spine", Some(hips), [0.0, 10.0, 0.0], 13.0, true);
    let s1 = add("Spine1", Some(s0), [0.0, 12.0, 0.0], 14.0, true);
    let s2 = add("Spine2", Some(s1), [0.0, 12.0, 0.0], 15.0, true);
    let neck = add("Neck", Some(s2), [0.0, 16.0, 0.0], 5.0, true);
    let head = add("Head", Some(neck), [0.0, 9.0, 0.0], 10.0, true);
    add("HeadTop_End", Some(head), [0.0, 20.0, 0.0], 1.0, false);
    for (side, sx) in [("Left", 1.0f32), ("Right", -1.0f32)] {
        let sh = add(
            &format!("{side}Shoulder"),
            Some(s2),
            [sx * 6.0, 12.0, 0.0],
            5.0,
            true,
        );
        let arm = add(
            &format!("{side}Arm"),
            Some(sh),
            [sx * 12.0, 0.0, 0.0],
            5.0,
            true,
        );
        let fore = add(
            &format!("{side}ForeArm"),
            Some(arm),
            [sx * 28.0, 0.0, 0.0],
            4.0,
            true,
        );
        let hand = add(
            &format!("{side}Hand"),
            Some(fore),
            [sx * 26.0, 0.0, 0.0],
            3.5,
            true,
        );
        for (f, fz) in [
            ("Thumb", 3.0f32),
            ("Index", 2.0),
            ("Middle", 0.5),
            ("Ring", -1.0),
            ("Pinky", -2.5),
        ] {
            let f1 = add(
                &format!("{side}Hand{f}1"),
                Some(hand),
                [sx * 8.0, 0.0, fz],
                0.8,
                true,
            );
            let f2 = add(
                &format!("{side}Hand{f}2"),
                Some(f1),
                [sx * 3.0, 0.0, 0.0],
                0.7,
                true,
            );
            add(
                &format!("{side}Hand{f}3"),
                Some(f2),
                [sx * 2.5, 0.0, 0.0],
                0.6,
                true,
            );
        }
        let up = add(
            &format!("{side}UpLeg"),
            Some(hips),
            [sx * 9.0, -5.0, 0.0],
            8.0,
            true,
        );
        let leg = add(
            &format!("{side}Leg"),
            Some(up),
            [0.0, -42.0, 0.0],
            6.0,
            true,
        );
        let foot = add(
            &format!("{side}Foot"),
            Some(leg),
            [0.0, -44.0, 0.0],
            4.5,
            true,
        );
        add(
            &format!("{side}ToeBase"),
            Some(foot),
            [0.0, 0.0, 14.0],
            3.0,
            true,
        );
    }
    add("LeftHandIK", Some(hips), [40.0, 0.0, 30.0], 1.0, false);
    let n = bones.len();
    // World heads (cm).
    let mut heads = vec![[0.0f32; 3]; n];
    for i in 0..n {
        let o = bones[i].2;
        heads[i] = match bones[i].1 {
            Some(p) => [heads[p][0] + o[0], heads[p][1] + o[1], heads[p][2] + o[2]],
            None => o,
        };
    }
    let first_child = |i: usize| (0..n).find(|&c| bones[c].1 == Some(i));
    let mut pos: Vec<f32> = Vec::new();
    let mut joints: Vec<u8> = Vec::new();
    let mut weights: Vec<f32> = Vec::new();
    for i in 0..n {
        if !bones[i].4 {
            continue;
        }
        let tail = match first_child(i) {
            Some(c) => heads[c],
            _ => {
                // Leaves: a tube as long as the bone offset, continuing its direction.
                let o = bones[i].2;
                let l = (o[0] * o[0] + o[1] * o[1] + o[2] * o[2]).sqrt().max(1e-3);
                let k = if bones[i].0.contains("Hand") && !bones[i].0.ends_with("Hand") {
                    2.0
                } else {
                    8.0
                };
                [
                    heads[i][0] + o[0] / l * k,
                    heads[i][1] + o[1] / l * k,
                    heads[i][2] + o[2] / l * k,
                ]
            }
        };
        let h = heads[i];
        let d = [tail[0] - h[0], tail[1] - h[1], tail[2] - h[2]];
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt().max(1e-3);
        let u = [d[0] / len, d[1] / len, d[2] / len];
        let hint = if u[1].abs() < 0.9 {
            [0.0, 1.0, 0.0]
        } else {
            [1.0, 0.0, 0.0]
        };
        let dot = hint[0] * u[0] + hint[1] * u[1] + hint[2] * u[2];
        let v0 = [
            hint[0] - dot * u[0],
            hint[1] - dot * u[1],
            hint[2] - dot * u[2],
        ];
        let vl = (v0[0] * v0[0] + v0[1] * v0[1] + v0[2] * v0[2]).sqrt();
        let v = [v0[0] / vl, v0[1] / vl, v0[2] / vl];
        let w = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        let r = bones[i].3;
        let parent = bones[i].1.filter(|&p| bones[p].4);
        // Vertex count proportional to the tube's surface, as in a real mesh.
        let n_rings = ((rings as f32) * len * r / 100.0).round().max(1.0) as usize;
        for ring in 0..n_rings {
            let t = (ring as f32 + 0.5) / n_rings as f32;
            for k in 0..16 {
                let a = k as f32 / 16.0 * std::f32::consts::TAU;
                let (s, c) = a.sin_cos();
                for j in 0..3 {
                    // Mesh space is the armature's parent space: metres.
                    pos.push(0.01 * (h[j] + d[j] * t + r * (c * v[j] + s * w[j])));
                }
                let blend = ring == 0 && parent.is_some();
                joints.extend_from_slice(&[i as u8, parent.unwrap_or(0) as u8, 0, 0]);
                weights.extend_from_slice(if blend {
                    &[0.5, 0.5, 0.0, 0.0]
                } else {
                    &[1.0, 0.0, 0.0, 0.0]
                });
            }
        }
    }
    let count = pos.len() / 3;
    let mut bin: Vec<u8> = Vec::new();
    let mut put = |bytes: &[u8]| {
        let off = bin.len();
        bin.extend_from_slice(bytes);
        while bin.len() % 4 != 0 {
            bin.push(0);
        }
        off
    };
    let f32s = |v: &[f32]| v.iter().flat_map(|x| x.to_le_bytes()).collect::<Vec<u8>>();
    let p_off = put(&f32s(&pos));
    let j_off = put(&joints);
    let w_off = put(&f32s(&weights));
    // Inverse bind matrices: the armature scale 0.01 times the bone's
    // translation, inverted (bones carry no rotation here).
    let mut ibm = Vec::new();
    for hd in &heads {
        ibm.extend_from_slice(&[
            100.0, 0.0, 0.0, 0.0, 0.0, 100.0, 0.0, 0.0, 0.0, 0.0, 100.0, 0.0, -hd[0], -hd[1],
            -hd[2], 1.0,
        ]);
    }
    let i_off = put(&f32s(&ibm));
    let (mut lo, mut hi) = ([f32::MAX; 3], [f32::MIN; 3]);
    for p in pos.chunks(3) {
        for j in 0..3 {
            lo[j] = lo[j].min(p[j]);
            hi[j] = hi[j].max(p[j]);
        }
    }
    let mut nodes: Vec<Value> = bones
        .iter()
        .map(|(name, _, off, _, _)| json!({"name": name, "translation": off}))
        .collect();
    for (i, bone) in bones.iter().enumerate() {
        if let Some(p) = bone.1 {
            let mut kids = nodes[p]
                .get("children")
                .and_then(|k| k.as_array().cloned())
                .unwrap_or_default();
            kids.push(json!(i));
            nodes[p]["children"] = json!(kids);
        }
    }
    nodes.push(json!({"name": "Armature", "scale": [0.01, 0.01, 0.01], "children": [0]}));
    nodes.push(json!({"name": "Body", "mesh": 0, "skin": 0}));
    let json = json!({
        "asset": {"version": "2.0", "generator": "synthetic test rig"},
        "scene": 0,
        "scenes": [{"nodes": [n, n + 1]}],
        "nodes": nodes,
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2}, "mode": 0}]}],
        "skins": [{"joints": (0..n).collect::<Vec<_>>(), "inverseBindMatrices": 3, "skeleton": 0}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": count, "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5121, "count": count, "type": "VEC4"},
            {"bufferView": 2, "componentType": 5126, "count": count, "type": "VEC4"},
            {"bufferView": 3, "componentType": 5126, "count": n, "type": "MAT4"}
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": p_off, "byteLength": pos.len() * 4},
            {"buffer": 0, "byteOffset": j_off, "byteLength": joints.len()},
            {"buffer": 0, "byteOffset": w_off, "byteLength": weights.len() * 4},
            {"buffer": 0, "byteOffset": i_off, "byteLength": ibm.len() * 4}
        ],
        "buffers": [{"byteLength": bin.len()}]
    });
    (join_glb(&json, &bin), n)
}
