//! Which bones get a body: significance by vertex share and length, merging from the leaves up.
//!
//! Walking from the leaves to the root, a bone that moves too few vertices
//! or is too short merges into its parent together with everything already
//! merged into it (Unreal's generator does the same), so a chain of small
//! bones adds up to one body. Name hints keep fingers, toes, faces, twist,
//! IK and helper bones out; left/right twins get the same decision; feet
//! need only half the length. Thresholds are lowered when nothing
//! qualifies and raised, within bounds, when too much does.

use crate::error::{ErrorKind, ImportError, Result};
use crate::fit;
use crate::math::V3;
use crate::naming;
use crate::source::Model;
use crate::units::ModelFrame;
use crate::ImportOptions;

/// How often the thresholds are raised (×1.25 share, ×1.15 length each) before giving up.
const MAX_RAISES: u32 = 8;

/// The outcome of the selection.
pub struct Selection {
    /// Whether each bone has a body of its own.
    pub sig: Vec<bool>,
    /// Vertex indices each bone owns (dominant weight).
    pub owned: Vec<Vec<usize>>,
    /// Vertices owned by each bone and its descendants.
    pub subtree: Vec<usize>,
    /// Each bone's name as words.
    pub words: Vec<Vec<String>>,
    /// Thresholds finally used.
    pub share: f64,
    /// Thresholds finally used.
    pub ratio: f64,
}

/// Picks the significant bones of `model`; notes go to `warnings`.
pub fn select(
    model: &Model,
    frame: &ModelFrame,
    opts: &ImportOptions,
    warnings: &mut Vec<String>,
) -> Result<Selection> {
    let nb = model.bones.len();
    let verts = &frame.verts;
    let heads = &frame.heads;
    let (ground_y, size_m, ref_size) = (frame.ground_y, frame.size_m, frame.ref_size);
    let mut owned: Vec<Vec<usize>> = vec![Vec::new(); nb];
    for (i, &o) in model.owner.iter().enumerate() {
        if let Some(v) = owned.get_mut(o as usize) {
            v.push(i);
        }
    }
    let pts_of = |idx: &[usize]| -> Vec<V3> { idx.iter().map(|&i| verts[i]).collect() };
    let words: Vec<Vec<String>> = model.bones.iter().map(|b| naming::words(&b.name)).collect();
    let skinned = model.skin.is_some();
    let total = verts.len() as f64;
    // Subtree vertex counts (bones are ordered parents first).
    let mut subtree: Vec<usize> = owned.iter().map(|o| o.len()).collect();
    for b in (0..nb).rev() {
        if let Some(p) = model.bones[b].parent {
            subtree[p] += subtree[b];
        }
    }
    let main_skeleton_root = (0..nb)
        .filter(|&b| model.bones[b].parent.is_none())
        .max_by_key(|&b| (subtree[b], usize::MAX - b));

    // Bones are ordered parents first, so reverse order is leaves up.
    let select_once = |share: f64, ratio: f64, forced: &[bool]| -> Vec<bool> {
        let mut acc: Vec<Vec<usize>> = owned.clone();
        let mut sig = vec![false; nb];
        for b in (0..nb).rev() {
            let mut pts = pts_of(&acc[b]);
            let enough_verts = pts.len() >= 4;
            // The body reaches from its joint (the bone head) to its vertices.
            pts.push(heads[b]);
            let extent = fit::principal_extent(&pts);
            let enough = enough_verts && extent > 1e-9;
            let share_ok = !skinned || acc[b].len() as f64 >= share * total;
            // Feet keep their bodies at half the length: a creature stands on
            // them, and a shin capsule standing on its rounded end topples. A
            // foot is the first bone of its chain that reaches the ground
            // (toes below it, also on the ground, are judged as usual).
            let touches =
                |idx: &[usize]| idx.iter().any(|&i| verts[i].y <= ground_y + 0.02 * size_m);
            let parent_touches = model.bones[b].parent.is_some_and(|p| touches(&owned[p]));
            let on_ground = touches(&acc[b]) && !parent_touches;
            let long_ok = extent >= ratio * ref_size * if on_ground { 0.5 } else { 1.0 };
            let named_out =
                skinned && naming::never_a_body(&words[b]) && Some(b) != main_skeleton_root;
            sig[b] = enough && ((share_ok && long_ok && !named_out) || forced[b]);
            let is_main = Some(b) == main_skeleton_root;
            if is_main && enough && !sig[b] {
                // The root always gets a body when anything is left to carry.
                sig[b] = true;
            }
            if !sig[b] {
                if let Some(p) = model.bones[b].parent {
                    let moved = core::mem::take(&mut acc[b]);
                    acc[p].extend(moved);
                }
            }
        }
        sig
    };
    // Left and right twins (`arm_L_1` / `arm_R_1`) get the same decision, so
    // an asymmetric mesh still gives a symmetric creature.
    let twins: Vec<Option<usize>> = (0..nb)
        .map(|b| {
            naming::mirror_of(&words[b]).and_then(|m| (0..nb).find(|&o| o != b && words[o] == m))
        })
        .collect();
    let select = |share: f64, ratio: f64| -> Vec<bool> {
        let first = select_once(share, ratio, &vec![false; nb]);
        let forced: Vec<bool> = (0..nb)
            .map(|b| first[b] || twins[b].is_some_and(|t| first[t]))
            .collect();
        if forced == first {
            first
        } else {
            select_once(share, ratio, &forced)
        }
    };
    let (mut share, mut ratio) = (opts.min_weight_share, opts.min_length_ratio);
    let mut sig = select(share, ratio);
    let mut attempts = 0;
    let mut raised = 0;
    loop {
        let n = sig.iter().filter(|x| **x).count();
        if n == 0 && attempts < 6 {
            share *= 0.5;
            ratio *= 0.5;
        } else if n > opts.max_parts && raised < MAX_RAISES {
            // Raise gently, and not without bound: a rig whose significant
            // bones are all alike would otherwise collapse into one body.
            share = (share * 1.25).max(0.005);
            ratio = (ratio * 1.15).max(0.01);
            raised += 1;
        } else {
            break;
        }
        attempts += 1;
        sig = select(share, ratio);
    }
    let n = sig.iter().filter(|x| **x).count();
    if n == 0 {
        return Err(ImportError::new(
            ErrorKind::Degenerate,
            "no bone moves enough vertices to carry a body, even at lowered thresholds",
        ));
    }
    if n > opts.max_parts {
        return Err(ImportError::new(
            ErrorKind::TooManyParts,
            format!(
                "{n} significant bones even at raised thresholds (weight share {share:.3}, length ratio {ratio:.3}); the creature limit is {} parts",
                opts.max_parts
            ),
        ));
    }
    if (share, ratio) != (opts.min_weight_share, opts.min_length_ratio) {
        warnings.push(format!("thresholds changed to weight share {share:.4}, length ratio {ratio:.4} to get 1 to {} bodies", opts.max_parts));
    }

    Ok(Selection {
        sig,
        owned,
        subtree,
        words,
        share,
        ratio,
    })
}
