//! The automatic ragdoll: bodies from the selected bones, their shapes,
//! anchors, rest-pose separation, masses, then the joints.
//!
//! Choices follow what other engines' generators do and what their users
//! report going wrong (see the field notes): one body per significant bone
//! ([`crate::select`]), everything else merged into its nearest ancestor with
//! a body; shapes fitted to the vertices ([`crate::fit`]); joints at the child
//! bone's head, linked to the nearest ancestor with a body
//! ([`crate::joints`]); the centre of mass over the feet ([`crate::balance`]);
//! neighbour mass ratios kept within [`MAX_MASS_RATIO`];
//! and no two non-adjacent bodies touching at rest ([`crate::overlap`]).

use crate::balance;
use crate::error::{ErrorKind, ImportError, Result};
use crate::fit::{self, Fitted};
use crate::joints::{self, Joint};
use crate::math::{M3, V3};
use crate::naming;
use crate::overlap;
use crate::select;
use crate::source::Model;
use crate::units;
use crate::ImportOptions;

/// Largest mass ratio between jointed neighbours (users report solver
/// divergence at hundreds to one; 10:1 is the usual advice).
pub const MAX_MASS_RATIO: f64 = 8.0;
/// Largest density a light body may be raised to, kg/m³ (the format's cap is 50 000).
const MAX_DENSITY: f64 = 20_000.0;
/// Density factor of bodies resting on the ground (feet), as the built-in creatures' 3000 vs 1000.
const FOOT_DENSITY_FACTOR: f64 = 3.0;

/// One body.
#[derive(Debug, Clone)]
pub struct Body {
    /// The bone it follows (index into `Model::bones`).
    pub bone: usize,
    /// Bones merged into it.
    pub merged: Vec<usize>,
    /// Parent body.
    pub parent: Option<usize>,
    /// Joint position (model frame); the root's is unused.
    pub anchor: V3,
    /// Shape and pose in the model frame.
    pub fit: Fitted,
    /// kg/m³.
    pub density: f64,
    /// Identifier.
    pub name: String,
    /// Vertices it was fitted to.
    pub vertices: usize,
}

/// The finished ragdoll in the model frame.
pub struct Ragdoll {
    /// Bodies, root first, parents before children.
    pub bodies: Vec<Body>,
    /// One joint per non-root body.
    pub joints: Vec<Joint>,
    /// File units → metres.
    pub unit_scale: f64,
    /// Why that factor.
    pub scale_reason: String,
    /// File axes → model axes (glTF +z front → +x).
    pub facing: M3,
    /// Model size in metres.
    pub size_m: f64,
    /// Thresholds used (share, length ratio).
    pub thresholds: (f64, f64),
    /// `false` if parts could not be separated and self-collision is off.
    pub self_collision: bool,
    /// Notes.
    pub warnings: Vec<String>,
}

/// Builds the ragdoll of `model`.
pub fn build(model: &Model, opts: &ImportOptions) -> Result<Ragdoll> {
    let mut warnings = model.warnings.clone();
    let frame = units::model_frame(model, opts.scale)?;
    let sel = select::select(model, &frame, opts, &mut warnings)?;
    let nb = model.bones.len();
    let (verts, heads) = (&frame.verts, &frame.heads);
    let (ground_y, size_m) = (frame.ground_y, frame.size_m);
    let (sig, owned, subtree) = (&sel.sig, &sel.owned, &sel.subtree);
    // Body order: the main root first (the top-level significant bone moving
    // the most vertices), then the other significant bones, parents first.
    let sig_ancestor = |b: usize| {
        let mut cur = model.bones[b].parent;
        while let Some(p) = cur {
            if sig[p] {
                return Some(p);
            }
            cur = model.bones[p].parent;
        }
        None
    };
    let top: Vec<usize> = (0..nb)
        .filter(|&b| sig[b] && sig_ancestor(b).is_none())
        .collect();
    let main = top
        .iter()
        .copied()
        .max_by_key(|&b| (subtree[b], usize::MAX - b))
        .unwrap_or(0);
    let mut body_bones = vec![main];
    body_bones.extend((0..nb).filter(|&b| sig[b] && b != main));
    let body_of_bone: Vec<usize> = (0..nb)
        .map(|b| {
            let target = if sig[b] { Some(b) } else { sig_ancestor(b) };
            target
                .and_then(|t| body_bones.iter().position(|&x| x == t))
                .unwrap_or(0)
        })
        .collect();
    let nbody = body_bones.len();
    let mut merged: Vec<Vec<usize>> = vec![Vec::new(); nbody];
    let mut body_pts: Vec<Vec<V3>> = vec![Vec::new(); nbody];
    for b in 0..nb {
        let k = body_of_bone[b];
        if body_bones[k] != b {
            merged[k].push(b);
        }
        body_pts[k].extend(owned[b].iter().map(|&i| verts[i]));
    }
    let parent_body: Vec<Option<usize>> = body_bones
        .iter()
        .enumerate()
        .map(|(k, &b)| {
            if k == 0 {
                None
            } else {
                Some(sig_ancestor(b).map_or(0, |a| body_of_bone[a]))
            }
        })
        .collect();
    let pb = &parent_body;
    let children_of = move |k: usize| (0..nbody).filter(move |&c| pb[c] == Some(k));

    // Shapes.
    let mut fits: Vec<Fitted> = Vec::with_capacity(nbody);
    let mut grounded = vec![false; nbody];
    for k in 0..nbody {
        let pts = &body_pts[k];
        let kids: Vec<V3> = children_of(k).map(|c| heads[body_bones[c]]).collect();
        if k == 0 {
            fits.push(fit::fit_root(pts, &kids));
            continue;
        }
        let head = heads[body_bones[k]];
        let target = if kids.is_empty() {
            pts.iter().fold(V3::ZERO, |a, p| a + *p) * (1.0 / pts.len().max(1) as f64)
        } else {
            kids.iter().fold(V3::ZERO, |a, p| a + *p) * (1.0 / kids.len() as f64)
        };
        let mut joint_pts = kids.clone();
        joint_pts.push(head);
        let lowest = pts.iter().map(|p| p.y).fold(f64::INFINITY, f64::min);
        let on_ground = lowest <= ground_y + 0.02 * size_m;
        grounded[k] = on_ground;
        fits.push(fit::fit_part(
            pts,
            &joint_pts,
            (target - head).normalized(),
            on_ground,
            kids.is_empty(),
        ));
    }

    // Names.
    let names_in: Vec<&str> = model.bones.iter().map(|b| b.name.as_str()).collect();
    let ns = naming::common_namespace(&names_in);
    let mut taken: Vec<String> = Vec::new();
    let names: Vec<String> = body_bones
        .iter()
        .map(|&b| {
            naming::unique(
                &naming::identifier(&model.bones[b].name, ns.as_deref()),
                &mut taken,
            )
        })
        .collect();

    // Anchors at bone heads, moved onto the parts when a head lies off them.
    let mut anchors = vec![V3::ZERO; nbody];
    for k in 1..nbody {
        let p = parent_body[k].unwrap_or(0);
        let head = heads[body_bones[k]];
        let ok = |a: V3, f: &Fitted| (a - f.centre).length() <= 1.2 * f.bounding_radius() + 0.01;
        anchors[k] = if ok(head, &fits[k]) && ok(head, &fits[p]) {
            head
        } else {
            // The child's vertex nearest the parent's centre: where the two meet.
            let near = body_pts[k]
                .iter()
                .copied()
                .min_by(|a, b| {
                    (*a - fits[p].centre)
                        .length()
                        .total_cmp(&(*b - fits[p].centre).length())
                })
                .unwrap_or(fits[k].centre);
            if !(ok(near, &fits[k]) && ok(near, &fits[p])) {
                return Err(ImportError::new(
                    ErrorKind::Degenerate,
                    format!(
                        "part '{}' is {:.3} m away from its parent '{}': too far apart to join (disconnected geometry or a misplaced bone head)",
                        names[k],
                        (near - fits[p].centre).length(),
                        names[p]
                    ),
                ));
            }
            warnings.push(format!("bone '{}': its head lies off its geometry; the joint is placed where the parts meet", model.bones[body_bones[k]].name));
            near
        };
    }

    // Shrink until no two non-adjacent parts touch at rest.
    let adjacent = |a: usize, b: usize| parent_body[a] == Some(b) || parent_body[b] == Some(a);
    let anchors_ref = &anchors;
    let anchor_ok = move |k: usize, f: &Fitted| -> bool {
        let rule = |a: V3| (a - f.centre).length() <= 1.5 * f.bounding_radius() + 0.015;
        (k == 0 || rule(anchors_ref[k])) && children_of(k).all(|c| rule(anchors_ref[c]))
    };
    let mut self_collision = true;
    let mut shrunk = vec![false; nbody];
    for _round in 0..60 {
        let pairs = overlap::overlapping_pairs(&fits, &adjacent);
        if pairs.is_empty() {
            break;
        }
        let mut progressed = false;
        let mut touched = vec![false; nbody];
        for (a, b) in pairs {
            for k in [a, b] {
                if touched[k] {
                    continue;
                }
                touched[k] = true;
                let mut f = fits[k];
                f.shrink(0.9, 0.95);
                if f != fits[k] && anchor_ok(k, &f) {
                    fits[k] = f;
                    shrunk[k] = true;
                    progressed = true;
                } else {
                    let mut f = fits[k];
                    f.shrink(0.9, 1.0);
                    if f != fits[k] && anchor_ok(k, &f) {
                        fits[k] = f;
                        shrunk[k] = true;
                        progressed = true;
                    }
                }
            }
        }
        if !progressed {
            break;
        }
    }
    let left = overlap::overlapping_pairs(&fits, &adjacent);
    if !left.is_empty() {
        self_collision = false;
        warnings.push(format!(
            "parts '{}' and '{}' (and {} more pairs) still touch at rest after shrinking; self-collision is off",
            names[left[0].0],
            names[left[0].1],
            left.len() - 1
        ));
    }
    let n_shrunk = shrunk.iter().filter(|x| **x).count();
    if n_shrunk > 0 {
        warnings.push(format!(
            "{n_shrunk} parts were shrunk so that no two non-adjacent parts touch at rest"
        ));
    }

    // Bodies standing on the ground are made heavier, as the built-in
    // creatures' feet are: a heavy foot under a light leg keeps impulse
    // joints together when the ground pushes back.
    let mut density: Vec<f64> = (0..nbody)
        .map(|k| {
            if grounded[k] && k != 0 {
                (opts.density_kg_m3 * FOOT_DENSITY_FACTOR).min(MAX_DENSITY)
            } else {
                opts.density_kg_m3
            }
        })
        .collect();
    let vol: Vec<f64> = fits.iter().map(|f| f.volume()).collect();
    // Neighbour mass ratios within MAX_MASS_RATIO, light ones made denser;
    // kept again after the balance, which lightens parts.
    let keep_ratios = |density: &mut Vec<f64>| {
        for _pass in 0..6 {
            for k in 1..nbody {
                let p = parent_body[k].unwrap_or(0);
                let (mp, mc) = (vol[p] * density[p], vol[k] * density[k]);
                if mp > MAX_MASS_RATIO * mc {
                    density[k] = (mp / (MAX_MASS_RATIO * vol[k])).min(MAX_DENSITY);
                } else if mc > MAX_MASS_RATIO * mp {
                    density[p] = (mc / (MAX_MASS_RATIO * vol[p])).min(MAX_DENSITY);
                }
            }
        }
    };
    keep_ratios(&mut density);
    // Balance: the centre of mass over the feet at rest (see `balance.rs`).
    let mut on_legs = vec![false; nbody];
    on_legs[0] = true;
    // The feet's forward span: from the rearmost to the foremost centre of
    // a part on the ground (their middles, not their toes: a leg that gives
    // a little at rest still carries the body).
    let mut feet_x = [f64::INFINITY, f64::NEG_INFINITY];
    for k in (1..nbody).filter(|&k| grounded[k]) {
        let x = fits[k].centre.x;
        feet_x = [feet_x[0].min(x), feet_x[1].max(x)];
        let mut x = Some(k);
        while let Some(b) = x {
            on_legs[b] = true;
            x = parent_body[b];
        }
    }
    let centres: Vec<V3> = fits.iter().map(|f| f.centre).collect();
    if let Some(b) =
        balance::balance_over_feet(&centres, &vol, &mut density, &on_legs, feet_x, size_m)
    {
        let list: Vec<&str> = b.lightened.iter().map(|&k| names[k].as_str()).collect();
        let x0 = fits[0].centre.x;
        warnings.push(format!(
            "{} parts off the legs ({}) were made {:.0} % as dense, so that the centre of mass lies over the feet at rest ({:.3} m forward of the root, was {:.3} m; the feet's centres span {:.3} to {:.3} m)",
            list.len(),
            list.join(", "),
            100.0 * b.factor,
            b.com_x[1] - x0,
            b.com_x[0] - x0,
            feet_x[0] - x0,
            feet_x[1] - x0
        ));
    }
    keep_ratios(&mut density);
    let raised = (0..nbody)
        .filter(|&k| !grounded[k] && density[k] > opts.density_kg_m3 * 1.0001)
        .count();
    if raised > 0 {
        warnings.push(format!("{raised} light parts were made denser to keep neighbour mass ratios within {MAX_MASS_RATIO}:1"));
    }
    let mass: Vec<f64> = (0..nbody).map(|k| vol[k] * density[k]).collect();

    let body_words: Vec<&[String]> = body_bones
        .iter()
        .map(|&b| sel.words[b].as_slice())
        .collect();
    let mut joints = joints::build_joints(
        &fits,
        &anchors,
        &parent_body,
        &mass,
        &body_words,
        &names,
        &mut taken,
    );
    for j in &mut joints {
        for l in &mut j.limits {
            *l = joints::scale_limits(*l, opts.limit_scale);
        }
    }

    let bodies = (0..nbody)
        .map(|k| Body {
            bone: body_bones[k],
            merged: merged[k].clone(),
            parent: parent_body[k],
            anchor: anchors[k],
            fit: fits[k],
            density: density[k],
            name: names[k].clone(),
            vertices: body_pts[k].len(),
        })
        .collect();
    Ok(Ragdoll {
        bodies,
        joints,
        unit_scale: frame.scale,
        scale_reason: frame.reason.clone(),
        facing: frame.facing,
        size_m,
        thresholds: (sel.share, sel.ratio),
        self_collision,
        warnings,
    })
}
