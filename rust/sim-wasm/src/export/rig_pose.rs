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
#[path = "rig_pose_tests.rs"]
mod tests;
