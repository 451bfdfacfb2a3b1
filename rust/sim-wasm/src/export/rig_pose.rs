//! The bones of an imported creature's original model, posed from its
//! bodies: for every part that follows a bone (`parts[i].bone`), the bone's
//! local translation and rotation in the model's node tree that put it where
//! the body is (`boneWorld = part · offset`, in creature space), mapped back
//! into the model's file space through `source` (`p = R·(s·p_file) + t`).
//!
//! Locals are solved parent first with the composition a glTF player uses
//! (`world = parentWorld · T·R·S`), so a player reproduces the world pose:
//! a bone's parent world is its nearest followed ancestor's *emitted* world
//! times the rest transforms of the unfollowed nodes in between (merged
//! bones ride with their part this way, keeping their rest locals), or the
//! rest world when no ancestor is followed. Scales are not animated: every
//! bone keeps its rest local scale (bodies carry none).
//!
//! Only a *root* bone (no followed ancestor: the hip, or whichever bone the
//! creature's root part follows) moves by translation. Every other bone
//! keeps its rest local translation, so bone lengths are exactly the rest
//! lengths, as game rigs and retargeting (Unity Humanoid, Unreal) assume;
//! its rotation is the body's, so world rotations stay exact and the
//! physics joints' small separations show only as a position error of the
//! bones below (measured by `npm run bench:clips`).

use super::keyframes::{dot4, ExportError};
use crate::files::{CreatureDef, ModelSourceDef};
use gltf_import::math::{v3, Affine, M3, V3};

/// One followed bone, ready to pose.
#[derive(Debug, Clone)]
pub(super) struct RigBone {
    /// The part it follows (index in the creature).
    pub(super) part: usize,
    /// Its glTF node.
    pub(super) node: usize,
    /// The index in [`Rig::bones`] of the nearest followed ancestor.
    anchor: Option<usize>,
    /// The parent's world: `anchorWorld · between` (or `between` alone, the
    /// parent's rest world, without an anchor).
    between: Affine,
    /// The node's rest local scale (kept).
    pub(super) scale: [f64; 3],
    /// The node's rest local translation (kept on every bone but a root).
    rest_t: V3,
    /// The largest axis scale of the parent's rest world (file units per
    /// local unit): turns a metre tolerance into the local translation's.
    pub(super) parent_scale: f64,
    /// Bind offset in the part's frame (m, unit quaternion).
    offset_t: V3,
    offset_q: [f64; 4],
    /// Followed bones from the root down to this one, itself included (≥ 1):
    /// a world rotation error is at most the sum of its chain's local errors.
    pub(super) depth: usize,
    /// The farthest rest distance from this bone to a followed bone below
    /// it (m): a local rotation error moves that one by about this much
    /// times the angle.
    pub(super) lever_m: f64,
}

/// The followed bones in parent-first order, and the model's frame.
#[derive(Debug, Clone)]
pub(super) struct Rig {
    pub(super) bones: Vec<RigBone>,
    /// File units to metres.
    pub(super) unit_scale: f64,
    /// File space (after the unit scale) to creature space.
    model_q: [f64; 4],
    model_t: V3,
}

/// A bone's emitted local transform (file units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct LocalPose {
    pub(super) translation: [f64; 3],
    pub(super) rotation: [f64; 4],
    /// A root bone (no followed ancestor): the only kind whose translation is keyed.
    pub(super) root: bool,
}

pub(super) fn quat_mul(a: &[f64; 4], b: &[f64; 4]) -> [f64; 4] {
    let [ax, ay, az, aw] = *a;
    let [bx, by, bz, bw] = *b;
    [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ]
}

pub(super) fn quat_conj(q: &[f64; 4]) -> [f64; 4] {
    [-q[0], -q[1], -q[2], q[3]]
}

pub(super) fn quat_rotate(q: &[f64; 4], v: V3) -> V3 {
    let p = quat_mul(&quat_mul(q, &[v.x, v.y, v.z, 0.0]), &quat_conj(q));
    v3(p[0], p[1], p[2])
}

fn unit(q: [f64; 4]) -> [f64; 4] {
    let n = dot4(&q, &q).sqrt();
    q.map(|c| c / n)
}

fn affine_trs(t: V3, q: &[f64; 4], s: [f64; 3]) -> Affine {
    let r = |v: V3| quat_rotate(q, v);
    Affine {
        m: M3::from_cols(r(V3::X) * s[0], r(V3::Y) * s[1], r(V3::Z) * s[2]),
        t,
    }
}

/// Inverse of an affine transform; `None` when its linear part is singular.
pub(super) fn affine_inverse(a: &Affine) -> Option<Affine> {
    let [c0, c1, c2] = a.m.c;
    let det = c0.dot(c1.cross(c2));
    if !det.is_finite() || det.abs() < 1e-30 {
        return None;
    }
    // Rows of the inverse are the cross products of the columns over det.
    let r0 = c1.cross(c2) * (1.0 / det);
    let r1 = c2.cross(c0) * (1.0 / det);
    let r2 = c0.cross(c1) * (1.0 / det);
    let m = M3::from_cols(
        v3(r0.x, r1.x, r2.x),
        v3(r0.y, r1.y, r2.y),
        v3(r0.z, r1.z, r2.z),
    );
    let t = m.mul_v(a.t) * -1.0;
    Some(Affine { m, t })
}

/// The rotation of a linear part (columns normalised; no shear assumed).
fn rotation_of(m: &M3) -> Option<[f64; 4]> {
    let r = m.orthonormalized()?;
    Some(r.to_quat())
}

fn err(message: String) -> ExportError {
    ExportError { message }
}

impl Rig {
    /// The rig of `creature` on a model whose node parents, rest locals and
    /// rest worlds are given (index-aligned, file space). Errors name the
    /// part and node when the creature and the model do not fit together.
    pub(super) fn new(
        creature: &CreatureDef,
        source: &ModelSourceDef,
        parent: &[Option<usize>],
        local_rest: &[([f64; 3], [f64; 3])],
        rest_world: &[Affine],
    ) -> Result<Rig, ExportError> {
        let nodes = parent.len();
        let mut followed: Vec<(usize, usize)> = Vec::new(); // (node, part)
        for (i, part) in creature.parts.iter().enumerate() {
            let Some(bone) = &part.bone else { continue };
            let node = bone.node as usize;
            if node >= nodes {
                return Err(err(format!(
                    "part '{}' follows node {node} ('{}'), but the model has {nodes} nodes: not the model this creature was imported from",
                    part.name, bone.name
                )));
            }
            followed.push((node, i));
        }
        if followed.is_empty() {
            return Err(err(format!(
                "the creature '{}' has no part that follows a bone of the model",
                creature.name
            )));
        }
        let depth_of = |mut n: usize| {
            let mut d = 0usize;
            while let Some(p) = parent[n] {
                n = p;
                d += 1;
                if d > nodes {
                    break;
                }
            }
            d
        };
        // Parent-first: by node depth, then node index (deterministic).
        followed.sort_by_key(|&(node, _)| (depth_of(node), node));
        let mut bones: Vec<RigBone> = Vec::with_capacity(followed.len());
        for &(node, part) in &followed {
            let bone = creature.parts[part]
                .bone
                .as_ref()
                .ok_or_else(|| err("lost bone".into()))?;
            // The nearest followed ancestor.
            let mut anchor = None;
            let mut up = parent[node];
            let mut steps = 0;
            while let Some(p) = up {
                if let Some(k) = bones.iter().position(|b| b.node == p) {
                    anchor = Some(k);
                    break;
                }
                up = parent[p];
                steps += 1;
                if steps > nodes {
                    break;
                }
            }
            let parent_rest = parent[node].map_or(Affine::IDENTITY, |p| rest_world[p]);
            let between = match anchor {
                Some(k) => {
                    let a = affine_inverse(&rest_world[bones[k].node]).ok_or_else(|| {
                        err(format!(
                            "node {} ('{}') has a singular rest transform",
                            bones[k].node, bone.name
                        ))
                    })?;
                    a.mul(&parent_rest)
                }
                None => parent_rest,
            };
            let o = &bone.offset;
            bones.push(RigBone {
                part,
                node,
                anchor,
                between,
                scale: local_rest[node].1,
                rest_t: v3(
                    local_rest[node].0[0],
                    local_rest[node].0[1],
                    local_rest[node].0[2],
                ),
                parent_scale: parent_rest
                    .m
                    .c
                    .iter()
                    .map(|c| c.length())
                    .fold(1e-12, f64::max),
                offset_t: v3(o.translation[0], o.translation[1], o.translation[2]),
                offset_q: unit(o.rotation),
                depth: anchor.map_or(1, |k| bones[k].depth + 1),
                lever_m: 0.0,
            });
            // This bone lengthens the lever of every followed ancestor.
            let here = rest_world[node].t;
            let mut up = anchor;
            while let Some(k) = up {
                let d = (here - rest_world[bones[k].node].t).length() * source.unit_scale;
                bones[k].lever_m = bones[k].lever_m.max(d);
                up = bones[k].anchor;
            }
        }
        let t = source.transform.translation;
        Ok(Rig {
            bones,
            unit_scale: source.unit_scale,
            model_q: unit(source.transform.rotation),
            model_t: v3(t[0], t[1], t[2]),
        })
    }

    /// The bone's world pose in creature space (m) for its part's pose:
    /// `part · offset`.
    pub(super) fn bone_world_creature(
        &self,
        bone: &RigBone,
        part_p: [f64; 3],
        part_q: &[f64; 4],
    ) -> (V3, [f64; 4]) {
        let p = v3(part_p[0], part_p[1], part_p[2]) + quat_rotate(part_q, bone.offset_t);
        (p, quat_mul(part_q, &bone.offset_q))
    }

    /// Creature space to file space (the inverse of `source`).
    pub(super) fn to_file(&self, p: V3, q: &[f64; 4]) -> (V3, [f64; 4]) {
        let inv = quat_conj(&self.model_q);
        let pf = quat_rotate(&inv, p - self.model_t) * (1.0 / self.unit_scale);
        (pf, quat_mul(&inv, q))
    }

    /// Every followed bone's local pose for one frame of part poses
    /// (`part_pose(i)` = position and unit quaternion of part `i`). A bone
    /// with followed bones below may turn up to `absorb_rad` away from its
    /// body's rotation to bring their heads nearer their bodies
    /// ([`Rig::absorption`]): the joints' small separations end up in the
    /// rotations instead of in the bone lengths.
    pub(super) fn locals(
        &self,
        part_pose: impl Fn(usize) -> ([f64; 3], [f64; 4]),
        absorb_rad: f64,
    ) -> Result<Vec<LocalPose>, ExportError> {
        // Every bone's target first: a bone turns toward its children's.
        let targets: Vec<(V3, [f64; 4])> = self
            .bones
            .iter()
            .map(|bone| {
                let (pp, pq) = part_pose(bone.part);
                let (pc, qc) = self.bone_world_creature(bone, pp, &pq);
                self.to_file(pc, &qc)
            })
            .collect();
        let mut worlds: Vec<Affine> = Vec::with_capacity(self.bones.len());
        let mut out = Vec::with_capacity(self.bones.len());
        for (b, bone) in self.bones.iter().enumerate() {
            let (pf, qf) = targets[b];
            let parent = match bone.anchor {
                Some(k) => worlds[k].mul(&bone.between),
                None => bone.between,
            };
            let singular = || {
                err(format!(
                    "node {}: its parent's transform is singular",
                    bone.node
                ))
            };
            let lt = match bone.anchor {
                None => affine_inverse(&parent).ok_or_else(singular)?.point(pf),
                Some(_) => bone.rest_t,
            };
            let pr = rotation_of(&parent.m).ok_or_else(singular)?;
            let posed = |q: &[f64; 4]| {
                let lq = unit(quat_mul(&quat_conj(&pr), q));
                (lq, parent.mul(&affine_trs(lt, &lq, bone.scale)))
            };
            let (mut lq, mut world) = posed(&qf);
            if let Some(turn) = self.absorption(b, &world, &targets, absorb_rad) {
                (lq, world) = posed(&unit(quat_mul(&turn, &qf)));
            }
            if !(world.is_finite() && lt.is_finite() && lq.iter().all(|c| c.is_finite())) {
                return Err(err(format!(
                    "node {}: the posed bone is not finite",
                    bone.node
                )));
            }
            worlds.push(world);
            out.push(LocalPose {
                translation: lt.arr(),
                rotation: lq,
                root: bone.anchor.is_none(),
            });
        }
        Ok(out)
    }

    /// The world turn (unit quaternion, at most `max_rad`) about bone `b`'s
    /// head that brings the heads of the followed bones right below it
    /// nearest their targets, in the least-squares sense, with `world` the
    /// bone's pose at its body's rotation: for head offsets `u` and target
    /// offsets `v`, the small turn `ω` minimising `Σ|u + ω×u − v|²` solves
    /// `Σ(|u|²I − u·uᵀ) ω = Σ u×v` (a tiny ridge keeps a single child's
    /// twist at 0). `None` when nothing is to turn.
    fn absorption(
        &self,
        b: usize,
        world: &Affine,
        targets: &[(V3, [f64; 4])],
        max_rad: f64,
    ) -> Option<[f64; 4]> {
        if max_rad <= 0.0 {
            return None;
        }
        let mut cols = [V3::ZERO; 3];
        let mut rhs = V3::ZERO;
        let mut any = false;
        for (c, child) in self.bones.iter().enumerate() {
            if child.anchor != Some(b) {
                continue;
            }
            let u = world.mul(&child.between).point(child.rest_t) - world.t;
            let v = targets[c].0 - world.t;
            let uu = u.dot(u);
            for (j, col) in cols.iter_mut().enumerate() {
                let e = [V3::X, V3::Y, V3::Z][j];
                *col = *col + e * uu - u * u.get(j);
            }
            rhs = rhs + u.cross(v);
            any = true;
        }
        if !any {
            return None;
        }
        let ridge = 1e-9 * (cols[0].x + cols[1].y + cols[2].z).max(1e-30);
        let a = M3::from_cols(
            cols[0] + V3::X * ridge,
            cols[1] + V3::Y * ridge,
            cols[2] + V3::Z * ridge,
        );
        let inv = affine_inverse(&Affine { m: a, t: V3::ZERO })?;
        let mut w = inv.m.mul_v(rhs);
        let angle = w.length();
        if !angle.is_finite() || angle < 1e-15 {
            return None;
        }
        if angle > max_rad {
            w = w * (max_rad / angle);
        }
        let a = w.length();
        let axis = w * (1.0 / a);
        let (s, c) = (libm::sin(a / 2.0), libm::cos(a / 2.0));
        Some([axis.x * s, axis.y * s, axis.z * s, c])
    }
}

#[cfg(test)]
mod tests {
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
}
