//! Animation export: a recorded episode as a binary glTF 2.0 file (`.glb`)
//! that plays without the physics engine (the paper's "kinematic replay").
//!
//! The file holds one node per creature part under a root node, each with a
//! mesh of the shape the 3D view draws ([`PartShape`]: box, capsule, sphere)
//! in the part's colour, and one animation clip with a translation and a rotation channel
//! per part, sampled from the recorded poses (7 floats per part per frame:
//! position, then the quaternion x, y, z, w, in world space).
//!
//! Options: the clip's frame rate (the physics rate or a lower one; lower
//! rates resample the recording, linear for positions and spherical for
//! rotations), and keyframe reduction to a maximum error. Reduction is a
//! greedy pass per channel: from each kept key it extends the next one as far
//! as every key in between stays within the tolerance of the interpolation
//! glTF players do (linear, and spherical for rotations), so at every sampled
//! time the reduced clip is within the tolerance of the recording.
//!
//! The JSON is written with `gltf-json`'s types and the container with
//! `gltf`'s GLB writer. What the Khronos validator rejects is avoided by
//! construction: sampler inputs carry min/max, key times increase strictly
//! after rounding to float32, rotations are unit quaternions kept in one
//! hemisphere (consecutive dot products >= 0, so interpolation takes the short
//! way), one channel per node and property, no byte stride on animation data.

use super::export_options::{
    check_recording, ClipRecording, ClipSummary, ExportOptions, ExportSummary,
};
use super::glb_parts::{component_bounds, glb_file};
use super::keyframes::{
    angle_between, distance3, key_times, lerp3, reduce, refuse, sample_tracks, slerp, ExportError,
    POSE_FLOATS,
};
use super::part_meshes::{parse_colour, part_mesh, srgb_to_linear};
use crate::model::PartShape;
use gltf_json as json;
use json::validation::{Checked, USize64};
use std::collections::BTreeMap;

// ------------------------------------------------------------------ writing

/// Collects the binary chunk and the JSON objects that point into it.
struct Builder {
    root: json::Root,
    bin: Vec<u8>,
}

impl Builder {
    fn view(
        &mut self,
        bytes: &[u8],
        target: Option<json::buffer::Target>,
    ) -> json::Index<json::buffer::View> {
        while self.bin.len() % 4 != 0 {
            self.bin.push(0);
        }
        let offset = self.bin.len();
        self.bin.extend_from_slice(bytes);
        self.root.push(json::buffer::View {
            buffer: json::Index::new(0),
            byte_length: USize64::from(bytes.len()),
            byte_offset: Some(USize64::from(offset)),
            byte_stride: None,
            name: None,
            target: target.map(Checked::Valid),
            extensions: None,
            extras: Default::default(),
        })
    }

    #[allow(clippy::too_many_arguments)]
    fn accessor(
        &mut self,
        bytes: &[u8],
        count: usize,
        component: json::accessor::ComponentType,
        type_: json::accessor::Type,
        target: Option<json::buffer::Target>,
        min: Option<serde_json::Value>,
        max: Option<serde_json::Value>,
    ) -> json::Index<json::Accessor> {
        let view = self.view(bytes, target);
        self.root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64::from(count),
            component_type: Checked::Valid(json::accessor::GenericComponentType(component)),
            extensions: None,
            extras: Default::default(),
            type_: Checked::Valid(type_),
            min,
            max,
            name: None,
            normalized: false,
            sparse: None,
        })
    }

    fn floats(
        &mut self,
        values: &[f32],
        per: usize,
        type_: json::accessor::Type,
        target: Option<json::buffer::Target>,
        bounds: bool,
    ) -> json::Index<json::Accessor> {
        let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
        let (min, max) = if bounds {
            let (lo, hi) = component_bounds(values, per);
            (Some(serde_json::json!(lo)), Some(serde_json::json!(hi)))
        } else {
            (None, None)
        };
        self.accessor(
            &bytes,
            values.len() / per,
            json::accessor::ComponentType::F32,
            type_,
            target,
            min,
            max,
        )
    }

    fn mesh(&mut self, part: &PartShape) -> json::Index<json::Mesh> {
        let data = part_mesh(&part.shape);
        let flat = |v: &[[f32; 3]]| v.iter().flatten().copied().collect::<Vec<f32>>();
        let positions = self.floats(
            &flat(&data.positions),
            3,
            json::accessor::Type::Vec3,
            Some(json::buffer::Target::ArrayBuffer),
            true,
        );
        let normals = self.floats(
            &flat(&data.normals),
            3,
            json::accessor::Type::Vec3,
            Some(json::buffer::Target::ArrayBuffer),
            false,
        );
        let index_bytes: Vec<u8> = data.indices.iter().flat_map(|i| i.to_le_bytes()).collect();
        let indices = self.accessor(
            &index_bytes,
            data.indices.len(),
            json::accessor::ComponentType::U16,
            json::accessor::Type::Scalar,
            Some(json::buffer::Target::ElementArrayBuffer),
            None,
            None,
        );
        let [r, g, b] = parse_colour(&part.colour).map(srgb_to_linear);
        let material = self.root.push(json::Material {
            name: Some(part.name.clone()),
            pbr_metallic_roughness: json::material::PbrMetallicRoughness {
                base_color_factor: json::material::PbrBaseColorFactor([r, g, b, 1.0]),
                metallic_factor: json::material::StrengthFactor(0.0),
                roughness_factor: json::material::StrengthFactor(0.8),
                ..Default::default()
            },
            ..Default::default()
        });
        let mut attributes = BTreeMap::new();
        attributes.insert(Checked::Valid(json::mesh::Semantic::Positions), positions);
        attributes.insert(Checked::Valid(json::mesh::Semantic::Normals), normals);
        self.root.push(json::Mesh {
            extensions: None,
            extras: Default::default(),
            name: Some(part.name.clone()),
            primitives: vec![json::mesh::Primitive {
                attributes,
                extensions: None,
                extras: Default::default(),
                indices: Some(indices),
                material: Some(material),
                mode: Checked::Valid(json::mesh::Mode::Triangles),
                targets: None,
            }],
            weights: None,
        })
    }
}

/// Writes a recording as a `.glb` with one animation clip.
///
/// `poses` holds `frames x parts.len() x 7` floats (frame 0 = the start),
/// `frame_seconds` is the time between recorded frames (the physics step).
pub fn export_animation(
    parts: &[PartShape],
    poses: &[f32],
    frame_seconds: f64,
    options: &ExportOptions,
) -> Result<ExportSummary, ExportError> {
    let (glb, mut clips) = export_animations(
        parts,
        &[ClipRecording { poses, options }],
        frame_seconds,
        &options.name,
    )?;
    let clip = clips.pop().ok_or_else(|| refuse("no clip was written"))?;
    Ok(ExportSummary { glb, clip })
}

/// Writes several recordings of one creature as one `.glb` (a variety
/// pack): the part nodes once, placed at the first recording's first pose,
/// and one clip per recording under its options' name, which must differ.
/// `name` names the root node and the scene.
pub fn export_animations(
    parts: &[PartShape],
    clips: &[ClipRecording<'_>],
    frame_seconds: f64,
    name: &str,
) -> Result<(Vec<u8>, Vec<ClipSummary>), ExportError> {
    if clips.is_empty() {
        return Err(refuse("no recording to write"));
    }
    for (i, c) in clips.iter().enumerate() {
        check_recording(parts.len(), c.poses.len(), frame_seconds, c.options)?;
        if clips[..i].iter().any(|o| o.options.name == c.options.name) {
            return Err(refuse(format!(
                "two clips are named '{}': give each its own name",
                c.options.name
            )));
        }
    }
    let mut b = Builder {
        root: json::Root {
            asset: json::Asset {
                copyright: None,
                extensions: None,
                extras: Default::default(),
                generator: Some("Creature Farm".to_string()),
                min_version: None,
                version: "2.0".to_string(),
            },
            ..Default::default()
        },
        bin: Vec::new(),
    };
    // Placed at the first clip's first sampled pose by `write_clip`.
    let mut part_nodes = Vec::with_capacity(parts.len());
    for part in parts {
        let mesh = b.mesh(part);
        part_nodes.push(b.root.push(json::Node {
            name: Some(part.name.clone()),
            mesh: Some(mesh),
            ..Default::default()
        }));
    }
    let root_node = b.root.push(json::Node {
        name: Some(name.to_string()),
        children: Some(part_nodes.clone()),
        ..Default::default()
    });
    let scene = b.root.push(json::Scene {
        extensions: None,
        extras: Default::default(),
        name: Some(name.to_string()),
        nodes: vec![root_node],
    });
    b.root.scene = Some(scene);
    let mut summaries = Vec::with_capacity(clips.len());
    for (i, c) in clips.iter().enumerate() {
        summaries.push(write_clip(
            &mut b,
            parts,
            &part_nodes,
            c,
            frame_seconds,
            i == 0,
        )?);
    }
    while b.bin.len() % 4 != 0 {
        b.bin.push(0);
    }
    b.root.push(json::Buffer {
        byte_length: USize64::from(b.bin.len()),
        name: None,
        uri: None,
        extensions: None,
        extras: Default::default(),
    });
    let json_text = json::serialize::to_vec(&b.root)
        .map_err(|e| refuse(format!("writing the glTF JSON failed: {e}")))?;
    Ok((glb_file(json_text, b.bin)?, summaries))
}

/// One clip's channels and samplers, on the part nodes `b` already holds;
/// with `place_nodes` the nodes rest at its first sampled pose.
fn write_clip(
    b: &mut Builder,
    parts: &[PartShape],
    part_nodes: &[json::Index<json::Node>],
    clip: &ClipRecording<'_>,
    frame_seconds: f64,
    place_nodes: bool,
) -> Result<ClipSummary, ExportError> {
    let (poses, options) = (clip.poses, clip.options);
    let per_frame = parts.len() * POSE_FLOATS;
    let frames = poses.len() / per_frame;
    let times = key_times(frames, frame_seconds, options.fps, options.loop_clip);
    let tracks = sample_tracks(parts, poses, frames, frame_seconds, &times)?;
    let pos_tol = options.max_position_error_m;
    let rot_tol = options.max_rotation_error_deg.to_radians();
    if place_nodes {
        for (node, track) in part_nodes.iter().zip(&tracks) {
            let (p, q) = (track.positions[0], track.rotations[0]);
            let n = &mut b.root.nodes[node.value()];
            n.translation = Some([p[0] as f32, p[1] as f32, p[2] as f32]);
            n.rotation = Some(json::scene::UnitQuaternion([
                q[0] as f32,
                q[1] as f32,
                q[2] as f32,
                q[3] as f32,
            ]));
        }
    }

    let mut samplers = Vec::new();
    let mut channels = Vec::new();
    let mut keys_written = 0;
    let time_values = |b: &mut Builder, keep: &[usize]| {
        let t: Vec<f32> = keep.iter().map(|&k| times[k] as f32).collect();
        b.floats(&t, 1, json::accessor::Type::Scalar, None, true)
    };
    for (node, track) in part_nodes.iter().zip(&tracks) {
        let keep_p = reduce(&times, &track.positions, pos_tol, lerp3, distance3);
        let keep_r = reduce(&times, &track.rotations, rot_tol, slerp, angle_between);
        for (keep, property) in [
            (&keep_p, json::animation::Property::Translation),
            (&keep_r, json::animation::Property::Rotation),
        ] {
            let input = time_values(b, keep);
            let output = if property == json::animation::Property::Translation {
                let v: Vec<f32> = keep
                    .iter()
                    .flat_map(|&k| track.positions[k].map(|x| x as f32))
                    .collect();
                b.floats(&v, 3, json::accessor::Type::Vec3, None, false)
            } else {
                let v: Vec<f32> = keep
                    .iter()
                    .flat_map(|&k| track.rotations[k].map(|x| x as f32))
                    .collect();
                b.floats(&v, 4, json::accessor::Type::Vec4, None, false)
            };
            keys_written += keep.len();
            let sampler = json::Index::new(samplers.len() as u32);
            samplers.push(json::animation::Sampler {
                extensions: None,
                extras: Default::default(),
                input,
                interpolation: Checked::Valid(json::animation::Interpolation::Linear),
                output,
            });
            channels.push(json::animation::Channel {
                sampler,
                target: json::animation::Target {
                    extensions: None,
                    extras: Default::default(),
                    node: *node,
                    path: Checked::Valid(property),
                },
                extensions: None,
                extras: Default::default(),
            });
        }
    }
    b.root.push(json::Animation {
        extensions: None,
        extras: Default::default(),
        channels,
        name: Some(options.name.clone()),
        samplers,
    });
    Ok(ClipSummary {
        name: options.name.clone(),
        duration_s: *times.last().unwrap_or(&0.0),
        frames: times.len(),
        keys_written,
        keys_sampled: times.len() * 2 * parts.len(),
        loop_cut: None,
        in_place: false,
        frame_s: frame_seconds,
    })
}

#[cfg(test)]
mod tests {
    use super::super::keyframes::dot4;
    use super::*;
    use crate::model::ShapeInfo;

    fn parts() -> Vec<PartShape> {
        vec![
            PartShape {
                name: "body".into(),
                shape: ShapeInfo::Box {
                    size: [0.4, 0.1, 0.3],
                },
                colour: "#d9822b".into(),
            },
            PartShape {
                name: "leg".into(),
                shape: ShapeInfo::Capsule {
                    radius: 0.03,
                    length: 0.2,
                },
                colour: "#4f8fd9".into(),
            },
            PartShape {
                name: "head".into(),
                shape: ShapeInfo::Sphere { radius: 0.05 },
                colour: "not a colour".into(),
            },
        ]
    }

    #[test]
    fn colours_parse_or_fall_back() {
        assert_eq!(parse_colour("#d9822b"), [0xd9, 0x82, 0x2b]);
        assert_eq!(parse_colour("#d9822"), [0xa0, 0xa8, 0xb4]);
        assert_eq!(parse_colour("#zz822b"), [0xa0, 0xa8, 0xb4]);
        assert_eq!(parse_colour("é#d9822b"), [0xa0, 0xa8, 0xb4]);
    }

    /// A recording: the body slides along x, the leg swings about z, the head rests.
    fn recording(frames: usize, dt: f64) -> Vec<f32> {
        let mut poses = Vec::new();
        for f in 0..frames {
            let t = f as f64 * dt;
            let a = 0.6 * libm::sin(2.0 * std::f64::consts::PI * t);
            poses.extend([t as f32 * 0.5, 0.3, 0.0, 0.0, 0.0, 0.0, 1.0]);
            let (s, c) = (libm::sin(a / 2.0), libm::cos(a / 2.0));
            poses.extend([0.1, 0.2, 0.0, 0.0, 0.0, s as f32, c as f32]);
            poses.extend([0.25, 0.35, 0.0, 0.0, 0.0, 0.0, 1.0]);
        }
        poses
    }

    #[test]
    fn writes_a_glb_that_gltf_reads_back() {
        let dt = 1.0 / 60.0;
        let poses = recording(121, dt);
        let s = export_animation(&parts(), &poses, dt, &ExportOptions::default()).expect("export");
        assert_eq!(&s.glb[..4], b"glTF");
        assert!((s.clip.duration_s - 2.0).abs() < 1e-9);
        let g = gltf::Gltf::from_slice(&s.glb).expect("valid glTF");
        assert_eq!(g.nodes().count(), 4);
        assert_eq!(g.animations().count(), 1);
        assert_eq!(g.animations().next().map(|a| a.channels().count()), Some(6));
        // The resting head keeps only its first and last keys; the swinging leg keeps more.
        assert!(
            s.clip.keys_written < s.clip.keys_sampled / 2,
            "{} of {}",
            s.clip.keys_written,
            s.clip.keys_sampled
        );
    }

    #[test]
    fn reduction_stays_within_tolerance_at_every_frame() {
        let dt = 1.0 / 60.0;
        let poses = recording(241, dt);
        let p = parts();
        let times = key_times(241, dt, None, false);
        let tracks = sample_tracks(&p, &poses, 241, dt, &times).expect("tracks");
        let tol = 0.5f64.to_radians();
        let leg = &tracks[1];
        let keep = reduce(&times, &leg.rotations, tol, slerp, angle_between);
        assert!(keep.len() < 241 && keep.len() > 10, "{}", keep.len());
        // Every frame's rotation, interpolated from the kept keys, within 0.5 degrees.
        for (k, actual) in leg.rotations.iter().enumerate() {
            let j = keep.partition_point(|&i| i <= k).min(keep.len() - 1);
            let (a, b) = (keep[j.saturating_sub(1)], keep[j]);
            let got = if a == b {
                leg.rotations[a]
            } else {
                slerp(
                    &leg.rotations[a],
                    &leg.rotations[b],
                    (times[k] - times[a]) / (times[b] - times[a]),
                )
            };
            assert!(angle_between(&got, actual) <= tol + 1e-9, "frame {k}");
        }
        // Zero tolerance keeps every key.
        let all = reduce(&times, &leg.rotations, 0.0, slerp, angle_between);
        assert_eq!(all.len(), 241);
    }

    #[test]
    fn resamples_to_a_lower_rate() {
        let dt = 1.0 / 60.0;
        let poses = recording(601, dt);
        let o = ExportOptions {
            fps: Some(30.0),
            max_position_error_m: 0.0,
            max_rotation_error_deg: 0.0,
            ..ExportOptions::default()
        };
        let s = export_animation(&parts(), &poses, dt, &o).expect("export");
        assert_eq!(s.clip.frames, 301);
        assert_eq!(s.clip.keys_written, 301 * 6);
    }

    #[test]
    fn bad_input_is_refused() {
        let dt = 1.0 / 60.0;
        let o = ExportOptions::default();
        let msg = |r: Result<ExportSummary, ExportError>| r.expect_err("refused").to_string();
        assert!(msg(export_animation(&[], &[], dt, &o)).contains("no parts"));
        assert!(msg(export_animation(&parts(), &[0.0; 7], dt, &o)).contains("not a whole number"));
        let mut poses = recording(10, dt);
        poses[7 * 3 * 4 + 1] = f32::NAN;
        assert!(msg(export_animation(&parts(), &poses, dt, &o)).contains("frame 4, part 'body'"));
        let fast = ExportOptions {
            fps: Some(1000.0),
            ..o.clone()
        };
        assert!(
            msg(export_animation(&parts(), &recording(10, dt), dt, &fast)).contains("frame rate")
        );
    }

    #[test]
    fn rotations_stay_in_one_hemisphere() {
        // A recording whose quaternion flips sign between frames (same rotation).
        let dt = 1.0 / 60.0;
        let mut poses = Vec::new();
        for f in 0..20 {
            let s = if f % 2 == 0 { 1.0f32 } else { -1.0 };
            for _ in 0..3 {
                poses.extend([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, s]);
            }
        }
        let times = key_times(20, dt, None, false);
        let tracks = sample_tracks(&parts(), &poses, 20, dt, &times).expect("tracks");
        for w in tracks[0].rotations.windows(2) {
            assert!(dot4(&w[0], &w[1]) >= 0.0);
        }
    }
}
