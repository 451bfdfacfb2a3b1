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

use super::clip_cut::LoopCut;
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

/// How to write the clip.
#[derive(Debug, Clone, PartialEq)]
pub struct ExportOptions {
    /// Clip frame rate (frames per second); `None` keeps the physics rate.
    pub fps: Option<f64>,
    /// Largest position error a dropped key may leave (m); 0 keeps every key.
    pub max_position_error_m: f64,
    /// Largest rotation error a dropped key may leave (degrees); 0 keeps every key.
    pub max_rotation_error_deg: f64,
    /// Name of the clip, the root node and the scene.
    pub name: String,
    /// Cut a loop from the episode's steady part ([`super::clip_cut`]).
    pub loop_clip: bool,
    /// Leave the root's horizontal travel out (root motion for the engine).
    pub in_place: bool,
    /// On an original rig: how far (degrees) a bone may turn from its
    /// body's rotation to take up the joints' separations (its followed
    /// children's heads nearer their bodies); `None`: half the rotation
    /// tolerance, the other half going to keyframe reduction.
    pub absorb_deg: Option<f64>,
}

impl Default for ExportOptions {
    /// The physics rate, reduced to about 1 mm and 0.5 degrees (the issue's
    /// defaults; Unity's rotation tolerance is 0.5 degrees too).
    fn default() -> Self {
        ExportOptions {
            fps: None,
            max_position_error_m: 0.001,
            max_rotation_error_deg: 0.5,
            name: "creature".to_string(),
            loop_clip: false,
            in_place: false,
            absorb_deg: None,
        }
    }
}

/// Lowest and highest clip rate accepted (frames per second).
pub const FPS_RANGE: (f64, f64) = (1.0, 240.0);
/// Largest tolerances accepted (coarser ones make a clip that no longer shows the motion).
pub const MAX_POSITION_ERROR_M: f64 = 0.1;
/// See [`MAX_POSITION_ERROR_M`].
pub const MAX_ROTATION_ERROR_DEG: f64 = 10.0;

/// What the export wrote, for the UI and the benchmark.
#[derive(Debug, Clone, PartialEq)]
pub struct ExportSummary {
    /// The `.glb` bytes.
    pub glb: Vec<u8>,
    /// Clip length (s).
    pub duration_s: f64,
    /// Keys per channel before reduction.
    pub frames: usize,
    /// Keys written over all channels.
    pub keys_written: usize,
    /// Keys there would be without reduction (frames x channels).
    pub keys_sampled: usize,
    /// The loop the clip holds, when one was asked for.
    pub loop_cut: Option<LoopCut>,
    /// Whether the root's horizontal travel was left out.
    pub in_place: bool,
    /// Recording frame time (s): a loop's start and period in seconds.
    pub frame_s: f64,
}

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

/// Refuses a recording or options no clip can be written from: no parts,
/// not whole frames, a frame time outside (0, 1] s, a rate or tolerances
/// out of range. Both writers (shapes and the original rig) check with it.
pub(super) fn check_recording(
    parts: usize,
    floats: usize,
    frame_seconds: f64,
    options: &ExportOptions,
) -> Result<(), ExportError> {
    if parts == 0 {
        return Err(refuse("the creature has no parts"));
    }
    let per_frame = parts * POSE_FLOATS;
    if floats < 2 * per_frame || floats % per_frame != 0 {
        return Err(refuse(format!(
            "the recording has {floats} floats, not a whole number (at least 2) of frames of {parts} parts x 7"
        )));
    }
    if !(frame_seconds.is_finite() && frame_seconds > 0.0 && frame_seconds <= 1.0) {
        return Err(refuse(format!(
            "the frame time must be between 0 and 1 s, got {frame_seconds}"
        )));
    }
    if let Some(fps) = options.fps {
        if !(FPS_RANGE.0..=FPS_RANGE.1).contains(&fps) {
            return Err(refuse(format!(
                "the frame rate must be between {} and {} frames per second, got {fps}",
                FPS_RANGE.0, FPS_RANGE.1
            )));
        }
    }
    if !(0.0..=MAX_POSITION_ERROR_M).contains(&options.max_position_error_m) {
        return Err(refuse(format!(
            "the position tolerance must be between 0 and {MAX_POSITION_ERROR_M} m, got {}",
            options.max_position_error_m
        )));
    }
    if !(0.0..=MAX_ROTATION_ERROR_DEG).contains(&options.max_rotation_error_deg) {
        return Err(refuse(format!(
            "the rotation tolerance must be between 0 and {MAX_ROTATION_ERROR_DEG} degrees, got {}",
            options.max_rotation_error_deg
        )));
    }
    Ok(())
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
    check_recording(parts.len(), poses.len(), frame_seconds, options)?;
    let per_frame = parts.len() * POSE_FLOATS;
    let frames = poses.len() / per_frame;
    let times = key_times(frames, frame_seconds, options.fps, options.loop_clip);
    let tracks = sample_tracks(parts, poses, frames, frame_seconds, &times)?;
    let pos_tol = options.max_position_error_m;
    let rot_tol = options.max_rotation_error_deg.to_radians();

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
    let mut part_nodes = Vec::with_capacity(parts.len());
    for (part, track) in parts.iter().zip(&tracks) {
        let mesh = b.mesh(part);
        let p = track.positions[0];
        let q = track.rotations[0];
        part_nodes.push(b.root.push(json::Node {
            name: Some(part.name.clone()),
            mesh: Some(mesh),
            translation: Some([p[0] as f32, p[1] as f32, p[2] as f32]),
            rotation: Some(json::scene::UnitQuaternion([
                q[0] as f32,
                q[1] as f32,
                q[2] as f32,
                q[3] as f32,
            ])),
            ..Default::default()
        }));
    }
    let root_node = b.root.push(json::Node {
        name: Some(options.name.clone()),
        children: Some(part_nodes.clone()),
        ..Default::default()
    });
    let scene = b.root.push(json::Scene {
        extensions: None,
        extras: Default::default(),
        name: Some(options.name.clone()),
        nodes: vec![root_node],
    });
    b.root.scene = Some(scene);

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
            let input = time_values(&mut b, keep);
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
    let glb = glb_file(json_text, b.bin)?;
    Ok(ExportSummary {
        glb,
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
        assert!((s.duration_s - 2.0).abs() < 1e-9);
        let g = gltf::Gltf::from_slice(&s.glb).expect("valid glTF");
        assert_eq!(g.nodes().count(), 4);
        assert_eq!(g.animations().count(), 1);
        assert_eq!(g.animations().next().map(|a| a.channels().count()), Some(6));
        // The resting head keeps only its first and last keys; the swinging leg keeps more.
        assert!(
            s.keys_written < s.keys_sampled / 2,
            "{} of {}",
            s.keys_written,
            s.keys_sampled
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
        assert_eq!(s.frames, 301);
        assert_eq!(s.keys_written, 301 * 6);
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
