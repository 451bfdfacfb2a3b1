//! Writing the ragdoll as an ordinary creature file, plus the per-part bone map.
//!
//! Part frames are expressed relative to their parents the way the format
//! derives poses: anchors in each part's own frame, joint axes in the
//! parent's frame, `child_rotation_deg` the child's rest orientation relative
//! to the parent (Euler x, then y, then z about fixed axes), every `rest_deg`
//! zero. The rest pose is the file's default pose, and limits read as
//! "degrees away from rest", which is how ragdoll editors show them.

use crate::fit::ShapeKind;
use crate::joints::Kind;
use crate::math::{M3, V3};
use crate::naming;
use crate::ragdoll::Ragdoll;
use crate::source::Model;
use crate::{ImportOptions, ImportReport, ImportResult, ModelTransform, PartSource};
use serde_json::{json, Value};

fn r6(x: f64) -> f64 {
    let v = (x * 1e6).round() / 1e6;
    if v == 0.0 {
        0.0
    } else {
        v
    }
}
fn r4(x: f64) -> f64 {
    let v = (x * 1e4).round() / 1e4;
    if v == 0.0 {
        0.0
    } else {
        v
    }
}
fn vec(v: V3) -> Value {
    json!([r6(v.x), r6(v.y), r6(v.z)])
}

/// Serialises `doll` (built from `model`) into the import result.
pub fn emit(model: &Model, doll: &Ragdoll, opts: &ImportOptions, file: &[u8]) -> ImportResult {
    let root_centre = doll.bodies.first().map_or(V3::ZERO, |b| b.fit.centre);
    let centre = |k: usize| doll.bodies[k].fit.centre - root_centre;
    let rot = |k: usize| doll.bodies[k].fit.rot;
    let parts: Vec<Value> = doll
        .bodies
        .iter()
        .map(|b| {
            let shape = match b.fit.shape {
                ShapeKind::Box { half } => json!({"type": "box", "size": [r6(2.0 * half.x), r6(2.0 * half.y), r6(2.0 * half.z)]}),
                ShapeKind::Capsule { radius, length } => {
                    json!({"type": "capsule", "radius": r6(radius), "length": r6(length.max(2.0 * radius))})
                }
            };
            json!({"name": b.name, "shape": shape, "density": r4(b.density)})
        })
        .collect();
    let mut hinges = 0;
    let joints: Vec<Value> = doll
        .joints
        .iter()
        .map(|j| {
            let k = j.child;
            let p = doll.bodies[k].parent.unwrap_or(0);
            let rp = rot(p);
            let rpt = rp.transpose();
            let a = doll.bodies[k].anchor - root_centre;
            let parent_anchor = rpt.mul_v(a - centre(p));
            let child_anchor = rot(k).transpose().mul_v(a - centre(k));
            let rel = rpt.mul_m(&rot(k));
            let e = rel.to_euler_xyz_deg();
            let axis = rpt.mul_v(j.axis);
            let secondary = rpt.mul_v(j.secondary);
            let lim = |i: usize| json!([r4(j.limits[i][0]), r4(j.limits[i][1])]);
            let limits = match j.kind {
                Kind::Hinge => {
                    hinges += 1;
                    json!({"x": lim(0)})
                }
                Kind::Ball => json!({"x": lim(0), "y": lim(1), "z": lim(2)}),
            };
            json!({
                "name": j.name,
                "type": if j.kind == Kind::Hinge { "hinge" } else { "ball" },
                "parent": doll.bodies[p].name,
                "child": doll.bodies[k].name,
                "parent_anchor": vec(parent_anchor),
                "child_anchor": vec(child_anchor),
                "axis": vec(axis),
                "secondary_axis": vec(secondary),
                "child_rotation_deg": [r6(e[0]), r6(e[1]), r6(e[2])],
                "limits_deg": limits,
                "motor": {
                    "stiffness": r4(j.motor.stiffness),
                    "damping": r4(j.motor.damping),
                    "max_torque": r4(j.motor.max_torque),
                    "max_speed_deg": 180
                }
            })
        })
        .collect();
    let default_motor = doll.joints.first().map_or(json!({"stiffness": 100, "damping": 5, "max_torque": 50, "max_speed_deg": 180}), |j| {
        json!({"stiffness": r4(j.motor.stiffness), "damping": r4(j.motor.damping), "max_torque": r4(j.motor.max_torque), "max_speed_deg": 180})
    });
    let weighted = model.bones.iter().filter(|b| b.weighted).count();
    let description =
        format!(
        "Imported from glTF: {} {} ({} moving vertices) became {} parts and {} joints; units: {}.",
        model.bones.len(),
        if model.skin.is_some() { "bones" } else { "rigid mesh nodes" },
        weighted,
        doll.bodies.len(),
        doll.joints.len(),
        doll.scale_reason
    );
    let sources = part_sources(model, doll, root_centre);
    let parts: Vec<Value> = parts
        .into_iter()
        .zip(&sources)
        .map(|(mut part, src)| {
            part["bone"] = bone_json(src);
            part
        })
        .collect();
    let model_transform = ModelTransform {
        scale: doll.unit_scale,
        rotation: doll.facing.to_quat(),
        translation: (-root_centre).arr(),
    };
    let q = model_transform.rotation;
    let creature = json!({
        "name": naming::file_name(&opts.name),
        "description": description.chars().take(4000).collect::<String>(),
        "source": {
            "file": opts.file_name,
            "bytes": file.len(),
            "hash": format!("{:016x}", crate::content_hash(file)),
            "unit_scale": model_transform.scale,
            "transform": {
                "rotation": [r6(q[0]), r6(q[1]), r6(q[2]), r6(q[3])],
                "translation": vec(-root_centre),
            },
        },
        "self_collision": if doll.self_collision { "non_adjacent" } else { "none" },
        "motor": default_motor,
        "parts": parts,
        "joints": joints,
    });
    let order = [
        "name",
        "description",
        "source",
        "file",
        "bytes",
        "hash",
        "unit_scale",
        "transform",
        "rotation",
        "translation",
        "self_collision",
        "motor",
        "parts",
        "joints",
        "type",
        "parent",
        "child",
        "shape",
        "size",
        "radius",
        "length",
        "density",
        "bone",
        "node",
        "offset",
        "scale",
        "merged",
        "parent_anchor",
        "child_anchor",
        "axis",
        "secondary_axis",
        "child_rotation_deg",
        "limits_deg",
        "x",
        "y",
        "z",
        "stiffness",
        "damping",
        "max_torque",
        "max_speed_deg",
    ];
    let mut creature_json = String::new();
    write_json(&creature, &order, 0, &mut creature_json);
    creature_json.push('\n');

    let mass_kg = doll.bodies.iter().map(|b| b.fit.volume() * b.density).sum();
    let report = ImportReport {
        bones: model.bones.len(),
        weighted_bones: weighted,
        parts: doll.bodies.len(),
        joints: doll.joints.len(),
        hinges,
        skinned: model.skin.is_some(),
        unit_scale: doll.unit_scale,
        scale_reason: doll.scale_reason.clone(),
        size_m: doll.size_m,
        thresholds: doll.thresholds,
        mass_kg,
        vertices: model.verts.len(),
        warnings: doll.warnings.clone(),
    };
    ImportResult {
        creature_json,
        parts: sources,
        model_transform,
        report,
    }
}

/// The bone each body follows and its bind offsets (`boneWorld = body · offset`).
fn part_sources(model: &Model, doll: &Ragdoll, root_centre: V3) -> Vec<PartSource> {
    let centre = |k: usize| doll.bodies[k].fit.centre - root_centre;
    let rot = |k: usize| doll.bodies[k].fit.rot;
    doll.bodies
        .iter()
        .enumerate()
        .map(|(k, b)| {
            let bone = &model.bones[b.bone];
            let head = doll.facing.mul_v(bone.world.t * doll.unit_scale) - root_centre;
            let bone_rot = doll
                .facing
                .mul_m(&bone.world.m)
                .orthonormalized()
                .unwrap_or(M3::IDENTITY);
            let rbt = rot(k).transpose();
            PartSource {
                part: b.name.clone(),
                bone_node: bone.node,
                bone_name: bone.name.clone(),
                merged: b
                    .merged
                    .iter()
                    .map(|&m| (model.bones[m].node, model.bones[m].name.clone()))
                    .collect(),
                bone_offset_translation: rbt.mul_v(head - centre(k)).arr(),
                bone_offset_rotation: rbt.mul_m(&bone_rot).to_quat(),
                bone_world_scale: bone.world.m.c.map(|c| c.length()),
            }
        })
        .collect()
}

/// A part's `bone` object of the creature format.
fn bone_json(s: &PartSource) -> Value {
    let t = s.bone_offset_translation;
    let q = s.bone_offset_rotation;
    let merged: Vec<Value> = s
        .merged
        .iter()
        .map(|(node, name)| json!({"node": node, "name": name}))
        .collect();
    json!({
        "node": s.bone_node,
        "name": s.bone_name,
        "offset": {
            "translation": [r6(t[0]), r6(t[1]), r6(t[2])],
            "rotation": [r6(q[0]), r6(q[1]), r6(q[2]), r6(q[3])],
        },
        "scale": s.bone_world_scale.map(r6),
        "merged": merged,
    })
}

/// Writes `v` as pretty JSON with object keys in `order` (the order of the
/// hand-written creature files: name first, shape before density, …) and
/// arrays of numbers on one line, so an imported file reads and diffs like
/// the built-in ones. (`serde_json` sorts keys unless its `preserve_order`
/// feature is on, which would change every JSON map in the sim crate.)
fn write_json(v: &Value, order: &[&str], indent: usize, out: &mut String) {
    let pad = |n: usize| "  ".repeat(n);
    match v {
        Value::Object(map) => {
            if map.is_empty() {
                out.push_str("{}");
                return;
            }
            let rank = |k: &str| order.iter().position(|o| *o == k).unwrap_or(order.len());
            let mut keys: Vec<&String> = map.keys().collect();
            keys.sort_by_key(|k| (rank(k), (*k).clone()));
            let flat = keys.len() <= 4
                && map
                    .values()
                    .all(|x| !x.is_object() && (!x.is_array() || is_flat(x)));
            if flat && indent > 1 {
                out.push('{');
                for (i, k) in keys.iter().enumerate() {
                    if i > 0 {
                        out.push_str(", ");
                    }
                    out.push_str(&Value::String((*k).clone()).to_string());
                    out.push_str(": ");
                    write_json(&map[*k], order, indent + 1, out);
                }
                out.push('}');
                return;
            }
            out.push_str("{\n");
            for (i, k) in keys.iter().enumerate() {
                out.push_str(&pad(indent + 1));
                out.push_str(&Value::String((*k).clone()).to_string());
                out.push_str(": ");
                write_json(&map[*k], order, indent + 1, out);
                if i + 1 < keys.len() {
                    out.push(',');
                }
                out.push('\n');
            }
            out.push_str(&pad(indent));
            out.push('}');
        }
        Value::Array(items) if is_flat(v) => {
            out.push('[');
            for (i, x) in items.iter().enumerate() {
                if i > 0 {
                    out.push_str(", ");
                }
                write_json(x, order, indent + 1, out);
            }
            out.push(']');
        }
        Value::Array(items) => {
            out.push_str("[\n");
            for (i, x) in items.iter().enumerate() {
                out.push_str(&pad(indent + 1));
                write_json(x, order, indent + 1, out);
                if i + 1 < items.len() {
                    out.push(',');
                }
                out.push('\n');
            }
            out.push_str(&pad(indent));
            out.push(']');
        }
        other => out.push_str(&other.to_string()),
    }
}

fn is_flat(v: &Value) -> bool {
    v.as_array()
        .is_some_and(|a| a.iter().all(|x| x.is_number() || x.is_string()))
}
