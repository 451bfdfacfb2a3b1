//! *Export animation* for an imported creature: the ORIGINAL model (its
//! mesh, skin, materials, textures and animations exactly as loaded) with
//! one more animation clip that drives its bones from the replay, so the
//! evolved motion plays on the unchanged rig in three.js, Blender or an
//! engine. One implementation for the page (`exportRigAnimation`) and the
//! CLI (`npm run export -- --run F --model M.glb`).
//!
//! The model must be the one the creature was imported from (`source.hash`,
//! 64-bit FNV-1a of its bytes), or a file this exporter wrote on it (one of
//! its clips records that hash in `extras.creatureFarm.sourceHash`), so
//! several clips (a stand, a walk loop, an in-place variant) go into one
//! file one export after another; a clip name already in the file is
//! refused. It is parsed with the importer's own checks
//! (size cap, no external files), so hostile bytes get the importer's
//! message. The glTF JSON is edited as JSON (unknown extensions survive):
//! new accessors and buffer views for the clip are appended after the
//! binary chunk, and an animated bone given as a `matrix` is rewritten as
//! the equal translation/rotation/scale (glTF forbids animating a matrix).
//!
//! What is keyed (the convention game rigs and retargeting assume): a
//! rotation on every followed bone, a translation only on a root bone (no
//! followed ancestor, the hip), so every other bone keeps its rest length
//! ([`super::rig_pose`]); and every other skin joint the clip moves (merged
//! bones and unfollowed ones below a followed bone, such as toes) gets its
//! rest rotation keyed at the clip's ends, so a player that keeps another
//! clip's last pose on an unkeyed bone (Blender switching actions) shows it
//! at rest. Joints outside the followed bones' subtrees are left out: the
//! clip does not move them.
//!
//! Keys: sampled as the shapes writer samples (physics rate or `fps`), then
//! reduced per channel. Half the rotation tolerance goes to absorbing the
//! joints' separations (a bone turns up to that much from its body's
//! rotation, [`super::rig_pose`]), the other half to reduction: a bone's
//! world rotation error from reduction is at most the sum of the local
//! errors along its chain of followed bones, so each rotation channel gets
//! that half divided by the deepest chain `D`, and every frame stays within
//! the rotation tolerance of the replay's `body · offset`. A
//! world position error adds, along the chain, each translation error and
//! each rotation error times its lever (the distance to the farthest
//! followed bone below); translations get half the position tolerance over
//! `D` (in the parent's units), rotations at most the other half over `D`
//! divided by their lever, so positions stay within about the position
//! tolerance too.

use super::clip_cut::{root_part, shape_recording};
use super::export_options::{check_recording, ClipSummary, ExportOptions, ExportSummary};
use super::glb_parts::{component_bounds, glb_file};
use super::keyframes::{
    angle_between, distance3, dot4, key_times, lerp3, reduce, refuse, sample_tracks, slerp,
    ExportError, POSE_FLOATS,
};
use super::rig_pose::{LocalPose, Rig};
use crate::evolution::EvolutionTask;
use gltf_import::math::{Affine, M3};
use serde_json::{json, Value};

/// Largest absorbing turn accepted (degrees).
pub const MAX_ABSORB_DEG: f64 = 30.0;

/// The hash `source.hash` records for a model's bytes.
pub fn model_hash(bytes: &[u8]) -> String {
    format!("{:016x}", gltf_import::content_hash(bytes))
}

/// A node's rest local as translation, rotation, scale (a `matrix` decomposed).
fn node_trs(node: &gltf::json::Node) -> ([f32; 3], [f32; 4], [f32; 3]) {
    match node.matrix {
        Some(m) => {
            let a = Affine::from_cols16(&m);
            let mut s = [a.m.c[0].length(), a.m.c[1].length(), a.m.c[2].length()];
            let mut cols = a.m.c;
            if a.det() < 0.0 {
                s[0] = -s[0];
                cols[0] = cols[0] * -1.0;
            }
            let q = M3::from_cols(cols[0], cols[1], cols[2])
                .orthonormalized()
                .map_or([0.0, 0.0, 0.0, 1.0], |r| r.to_quat());
            (
                a.t.arr().map(|v| v as f32),
                q.map(|v| v as f32),
                s.map(|v| v as f32),
            )
        }
        None => (
            node.translation.unwrap_or([0.0; 3]),
            node.rotation.map_or([0.0, 0.0, 0.0, 1.0], |q| q.0),
            node.scale.unwrap_or([1.0; 3]),
        ),
    }
}

/// The model's JSON (as JSON) and its binary chunk.
fn split_model(bytes: &[u8]) -> Result<(Value, Option<Vec<u8>>), ExportError> {
    let (json_bytes, bin) = if bytes.starts_with(b"glTF") {
        let glb = gltf::binary::Glb::from_slice(bytes)
            .map_err(|e| refuse(format!("the model's GLB container: {e}")))?;
        (glb.json.into_owned(), glb.bin.map(|b| b.into_owned()))
    } else {
        (bytes.to_vec(), None)
    };
    let value: Value = serde_json::from_slice(&json_bytes)
        .map_err(|e| refuse(format!("the model's glTF JSON: {e}")))?;
    if !value.is_object() {
        return Err(refuse("the model's glTF JSON is not an object"));
    }
    Ok((value, bin))
}

/// Appends buffer views and accessors to the model's JSON, their bytes to `bin`.
struct Appender<'a> {
    gltf: &'a mut Value,
    bin: Vec<u8>,
    buffer: usize,
}

impl Appender<'_> {
    fn list(&mut self, key: &str) -> Result<&mut Vec<Value>, ExportError> {
        let object = self
            .gltf
            .as_object_mut()
            .ok_or_else(|| refuse("the model's glTF JSON is not an object"))?;
        object
            .entry(key)
            .or_insert_with(|| Value::Array(Vec::new()))
            .as_array_mut()
            .ok_or_else(|| refuse(format!("the model's `{key}` is not a list")))
    }

    fn push(&mut self, key: &str, item: Value) -> Result<usize, ExportError> {
        let list = self.list(key)?;
        list.push(item);
        Ok(list.len() - 1)
    }

    /// A float accessor of `per` components (`kind` SCALAR/VEC3/VEC4), with bounds if asked.
    fn floats(
        &mut self,
        values: &[f32],
        per: usize,
        kind: &str,
        bounds: bool,
    ) -> Result<usize, ExportError> {
        while self.bin.len() % 4 != 0 {
            self.bin.push(0);
        }
        let offset = self.bin.len();
        self.bin.extend(values.iter().flat_map(|v| v.to_le_bytes()));
        let view = self.push(
            "bufferViews",
            json!({"buffer": self.buffer, "byteOffset": offset, "byteLength": values.len() * 4}),
        )?;
        let mut accessor = json!({"bufferView": view, "componentType": 5126, "count": values.len() / per, "type": kind});
        if bounds {
            let (lo, hi) = component_bounds(values, per);
            accessor["min"] = json!(lo);
            accessor["max"] = json!(hi);
        }
        self.push("accessors", accessor)
    }
}

/// The skin joints (of every skin that holds a followed bone) that move with
/// the clip without being followed: below a followed bone (merged bones,
/// and unfollowed bones such as fingers), in node order.
fn riding_joints(root: &gltf::json::Root, parent: &[Option<usize>], rig: &Rig) -> Vec<usize> {
    let followed: Vec<usize> = rig.bones.iter().map(|b| b.node).collect();
    let mut out: Vec<usize> = Vec::new();
    for skin in &root.skins {
        let joints: Vec<usize> = skin.joints.iter().map(|j| j.value()).collect();
        if !joints.iter().any(|j| followed.contains(j)) {
            continue;
        }
        for &j in &joints {
            if followed.contains(&j) || out.contains(&j) || j >= parent.len() {
                continue;
            }
            let mut up = parent[j];
            let mut steps = 0;
            while let Some(p) = up {
                if followed.contains(&p) {
                    out.push(j);
                    break;
                }
                up = parent[p];
                steps += 1;
                if steps > parent.len() {
                    break;
                }
            }
        }
    }
    out.sort_unstable();
    out
}

/// The replay `poses` (frames × parts × 7 floats, as `export_replay` takes
/// them) as one new clip on the original `model` of `task`'s imported creature.
pub fn export_rig_clip(
    task: &EvolutionTask,
    poses: &[f32],
    model: &[u8],
    options: &ExportOptions,
) -> Result<ExportSummary, ExportError> {
    let loaded = task.loaded();
    let creature = loaded.creature();
    let Some(source) = &creature.model_source else {
        return Err(refuse(format!(
            "the creature '{}' was not imported from a model (no `source`); export its shapes instead",
            creature.name
        )));
    };
    let hash = model_hash(model);
    let (mut gltf, bin) = split_model(model)?;
    if hash != source.hash && !exported_on(&gltf, &source.hash) {
        return Err(refuse(format!(
            "this model ({} bytes, hash {hash}) is not the one the creature '{}' was imported from ('{}', {} bytes, hash {})",
            model.len(),
            creature.name,
            source.file,
            source.bytes,
            source.hash
        )));
    }
    if let Some(list) = gltf["animations"].as_array() {
        if list
            .iter()
            .any(|a| a["name"].as_str() == Some(options.name.as_str()))
        {
            return Err(refuse(format!(
                "the model already has a clip named '{}': give this one another name",
                options.name
            )));
        }
    }
    let parts = loaded.part_shapes();
    let dt = f64::from(loaded.dt());
    check_recording(parts.len(), poses.len(), dt, options)?;
    if let Some(a) = options.absorb_deg {
        if !(0.0..=MAX_ABSORB_DEG).contains(&a) {
            return Err(refuse(format!(
                "the absorbing turn must be between 0 and {MAX_ABSORB_DEG} degrees, got {a}"
            )));
        }
    }
    let (shaped, cut) = shape_recording(
        poses,
        parts.len(),
        root_part(creature),
        dt,
        (options.loop_clip, options.in_place),
    )?;
    let poses = &shaped[..];
    let container =
        gltf_import::container::parse(model).map_err(|e| refuse(format!("the model: {e}")))?;
    let scene = gltf_import::scene::build(&container.root)
        .map_err(|e| refuse(format!("the model: {e}")))?;
    let trs: Vec<_> = container.root.nodes.iter().map(node_trs).collect();
    let local_rest: Vec<([f64; 3], [f64; 3])> = trs
        .iter()
        .map(|t| (t.0.map(f64::from), t.2.map(f64::from)))
        .collect();
    let rig = Rig::new(creature, source, &scene.parent, &local_rest, &scene.world)?;
    let riders = riding_joints(&container.root, &scene.parent, &rig);

    let frames = poses.len() / (parts.len() * POSE_FLOATS);
    let times = key_times(frames, dt, options.fps, options.loop_clip);
    let tol_rad = options.max_rotation_error_deg.to_radians();
    let absorb_rad = options.absorb_deg.map_or(tol_rad / 2.0, f64::to_radians);
    let tracks = sample_tracks(&parts, poses, frames, dt, &times)?;
    let n = rig.bones.len();
    let mut translations: Vec<Vec<[f64; 3]>> = vec![Vec::with_capacity(times.len()); n];
    let mut rotations: Vec<Vec<[f64; 4]>> = vec![Vec::with_capacity(times.len()); n];
    let mut roots = vec![false; n];
    for k in 0..times.len() {
        let locals: Vec<LocalPose> = rig.locals(
            |i| (tracks[i].positions[k], tracks[i].rotations[k]),
            absorb_rad,
        )?;
        for (b, l) in locals.into_iter().enumerate() {
            roots[b] = l.root;
            let mut q = l.rotation;
            if let Some(prev) = rotations[b].last() {
                if dot4(prev, &q) < 0.0 {
                    q = q.map(|c| -c);
                }
            }
            rotations[b].push(q);
            translations[b].push(l.translation);
        }
    }

    // The binary chunk's buffer is buffer 0 (GLB); without one, a new buffer
    // 0 is inserted and every buffer view's index moves up by one.
    let has_chunk = bin.is_some()
        && gltf["buffers"]
            .get(0)
            .is_some_and(|b| b.get("uri").is_none());
    let mut bin = bin.unwrap_or_default();
    if !has_chunk {
        bin.clear();
        if let Some(views) = gltf["bufferViews"].as_array_mut() {
            for v in views {
                let i = v["buffer"].as_u64().unwrap_or(0);
                v["buffer"] = json!(i + 1);
            }
        }
        let object = gltf
            .as_object_mut()
            .ok_or_else(|| refuse("not an object"))?;
        let buffers = object
            .entry("buffers")
            .or_insert_with(|| Value::Array(Vec::new()));
        let list = buffers
            .as_array_mut()
            .ok_or_else(|| refuse("the model's `buffers` is not a list"))?;
        list.insert(0, json!({"byteLength": 0}));
    }
    // Animated bones given as a matrix become the equal TRS.
    for node in rig
        .bones
        .iter()
        .map(|b| b.node)
        .chain(riders.iter().copied())
    {
        let (t, r, s) = trs[node];
        let node = &mut gltf["nodes"][node];
        if let Some(o) = node.as_object_mut() {
            if o.remove("matrix").is_some() {
                o.insert("translation".into(), json!(t));
                o.insert("rotation".into(), json!(r));
                o.insert("scale".into(), json!(s));
            }
        }
    }

    let depth = rig.bones.iter().map(|b| b.depth).max().unwrap_or(1) as f64;
    let pos_share_m = options.max_position_error_m / (2.0 * depth);
    let mut app = Appender {
        gltf: &mut gltf,
        bin,
        buffer: 0,
    };
    let mut samplers = Vec::new();
    let mut channels = Vec::new();
    let mut keys_written = 0;
    for (b, bone) in rig.bones.iter().enumerate() {
        let pos_tol = pos_share_m / (rig.unit_scale * bone.parent_scale);
        let mut rot_tol = (tol_rad - absorb_rad).max(tol_rad / 2.0) / depth;
        if bone.lever_m > 0.0 {
            rot_tol = rot_tol.min(pos_share_m / bone.lever_m);
        }
        let keep_t = reduce(&times, &translations[b], pos_tol, lerp3, distance3);
        let keep_r = reduce(&times, &rotations[b], rot_tol, slerp, angle_between);
        // Translation on a root bone only: the others keep their rest lengths.
        let paths: &[(&Vec<usize>, &str)] = if roots[b] {
            &[(&keep_t, "translation"), (&keep_r, "rotation")]
        } else {
            &[(&keep_r, "rotation")]
        };
        for &(keep, path) in paths {
            let t: Vec<f32> = keep.iter().map(|&k| times[k] as f32).collect();
            let input = app.floats(&t, 1, "SCALAR", true)?;
            let output = if path == "translation" {
                let v: Vec<f32> = keep
                    .iter()
                    .flat_map(|&k| translations[b][k].map(|x| x as f32))
                    .collect();
                app.floats(&v, 3, "VEC3", false)?
            } else {
                let v: Vec<f32> = keep
                    .iter()
                    .flat_map(|&k| rotations[b][k].map(|x| x as f32))
                    .collect();
                app.floats(&v, 4, "VEC4", false)?
            };
            keys_written += keep.len();
            channels.push(
                json!({"sampler": samplers.len(), "target": {"node": bone.node, "path": path}}),
            );
            samplers.push(json!({"input": input, "output": output, "interpolation": "LINEAR"}));
        }
    }
    // Joints that ride with a followed bone hold their rest rotation, keyed
    // so a player that keeps the last pose of another clip on an unkeyed
    // bone (Blender switching actions) still shows them at rest.
    let ends: Vec<f32> = if times.len() > 1 {
        vec![0.0, *times.last().unwrap_or(&0.0) as f32]
    } else {
        vec![0.0]
    };
    for &node in &riders {
        let input = app.floats(&ends, 1, "SCALAR", true)?;
        let q: Vec<f32> = ends.iter().flat_map(|_| trs[node].1).collect();
        let output = app.floats(&q, 4, "VEC4", false)?;
        keys_written += ends.len();
        channels
            .push(json!({"sampler": samplers.len(), "target": {"node": node, "path": "rotation"}}));
        samplers.push(json!({"input": input, "output": output, "interpolation": "LINEAR"}));
    }
    let clip = ClipSummary {
        name: options.name.clone(),
        duration_s: *times.last().unwrap_or(&0.0),
        frames: times.len(),
        keys_written,
        // The riders' two rest keys count as sampled too (they are written
        // whole), so "kept" never exceeds "sampled".
        keys_sampled: times.len() * (n + roots.iter().filter(|&&r| r).count())
            + riders.len() * ends.len(),
        loop_cut: cut,
        in_place: options.in_place,
        frame_s: dt,
    };
    app.push(
        "animations",
        json!({"name": options.name, "channels": channels, "samplers": samplers,
               "extras": {"creatureFarm": {"sourceHash": source.hash, "note": clip.note()}}}),
    )?;
    let mut bin = app.bin;
    while bin.len() % 4 != 0 {
        bin.push(0);
    }
    gltf["buffers"][0]["byteLength"] = json!(bin.len());
    let json_text = serde_json::to_vec(&gltf)
        .map_err(|e| refuse(format!("writing the glTF JSON failed: {e}")))?;
    Ok(ExportSummary {
        glb: glb_file(json_text, bin)?,
        clip,
    })
}

/// Whether the model's JSON is a file this exporter wrote on the model
/// whose hash is `hash` (a clip of it records the hash).
fn exported_on(gltf: &Value, hash: &str) -> bool {
    gltf["animations"].as_array().is_some_and(|list| {
        list.iter()
            .any(|a| a["extras"]["creatureFarm"]["sourceHash"].as_str() == Some(hash))
    })
}
