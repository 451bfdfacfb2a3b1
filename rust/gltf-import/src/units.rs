//! Units and axes: the model's size, its unit, and the model frame (metres, y up, facing +x).
//!
//! Scale is read from the vertex bounds after every node transform has been
//! applied (a Mixamo armature scaled 0.01 over centimetre bones is already
//! metres); a file still hundreds of units tall is centimetres or
//! millimetres. Degenerate rigs (zero scale, every bone on its parent) are
//! refused here, before anything divides by a length.

use crate::error::{ErrorKind, ImportError, Result};
use crate::math::{v3, M3, V3};
use crate::source::Model;

/// The model moved into the creature's axes and units.
pub struct ModelFrame {
    /// Vertices, metres, y up, facing +x.
    pub verts: Vec<V3>,
    /// Bone heads, same frame.
    pub heads: Vec<V3>,
    /// File units → metres.
    pub scale: f64,
    /// Why that factor.
    pub reason: String,
    /// File axes → model axes.
    pub facing: M3,
    /// Largest bounding-box side, metres.
    pub size_m: f64,
    /// Lowest vertex height: the ground at rest.
    pub ground_y: f64,
    /// The length reference for bone sizes: the height, but at least half
    /// the largest horizontal side (a spider or a snake is low, not small).
    pub ref_size: f64,
}

/// glTF front (+z) to creature front (+x): a quarter turn about +y.
pub fn facing() -> M3 {
    M3::from_cols(v3(0.0, 0.0, -1.0), V3::Y, V3::X)
}

pub fn unit_scale(size_raw: f64, bone_scale: f64) -> (f64, String) {
    let scale_note = if (bone_scale - 1.0).abs() > 1e-3 {
        format!("; node scales ({bone_scale:.4} on the bones) already applied")
    } else {
        String::new()
    };
    if (0.05..=25.0).contains(&size_raw) {
        return (
            1.0,
            format!("metres (glTF's unit): the model is {size_raw:.3} m across{scale_note}"),
        );
    }
    if size_raw > 25.0 {
        let score = |s: f64, bonus: f64| libm::fabs(libm::log(size_raw * s)) - bonus;
        let (s, unit) = if score(0.01, 0.3) <= score(0.001, 0.0) {
            (0.01, "centimetres")
        } else {
            (0.001, "millimetres")
        };
        if size_raw * s <= 25.0 {
            return (
                s,
                format!("{unit}: the model is {size_raw:.1} units across, {:.3} m as {unit}{scale_note}", size_raw * s),
            );
        }
        let s = 2.0 / size_raw;
        return (s, format!("scaled down to 2 m: the model is {size_raw:.1} units across, too large in any unit{scale_note}"));
    }
    let s = 0.5 / size_raw;
    (s, format!("scaled up to 0.5 m: the model is only {size_raw:.4} m across, too small to simulate{scale_note}"))
}

pub fn bbox(pts: &[V3]) -> (V3, V3) {
    pts.iter().fold(
        (
            v3(f64::INFINITY, f64::INFINITY, f64::INFINITY),
            v3(f64::NEG_INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY),
        ),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    )
}

/// Checks the rig for degenerate scale and moves it into the model frame;
/// `user_scale` multiplies the inferred unit (the importer's `scale` option).
pub fn model_frame(model: &Model, user_scale: f64) -> Result<ModelFrame> {
    let nb = model.bones.len();
    let (lo, hi) = bbox(&model.verts);
    let ext = hi - lo;
    let size_raw = ext.x.max(ext.y).max(ext.z);
    if !(size_raw.is_finite() && size_raw > 1e-9) {
        return Err(ImportError::new(
            ErrorKind::Degenerate,
            "degenerate model: all vertices sit at one point (zero scale?)",
        ));
    }
    let bone_scale = {
        let s: Vec<f64> = model
            .bones
            .iter()
            .map(|b| libm::cbrt(b.world.det().abs()))
            .collect();
        s.iter().sum::<f64>() / s.len().max(1) as f64
    };
    for b in model.bones.iter().filter(|b| b.weighted) {
        let l = b.world.m.c.map(|c| c.length());
        let (mn, mx) = (l[0].min(l[1]).min(l[2]), l[0].max(l[1]).max(l[2]));
        if mn <= 1e-4 * mx || mx <= 0.0 || b.world.det().abs() <= 1e-12 * mx * mx * mx {
            return Err(ImportError::new(
                ErrorKind::Degenerate,
                format!(
                    "bone '{}' has a zero or degenerate scale (its vertices collapse)",
                    b.name
                ),
            ));
        }
    }
    if nb > 1
        && model.bones.iter().all(|b| {
            b.parent
                .is_none_or(|p| (b.world.t - model.bones[p].world.t).length() <= 1e-6 * size_raw)
        })
    {
        return Err(ImportError::new(
            ErrorKind::Degenerate,
            format!("zero-length bones: all {nb} bones sit at their parent's position, so no joint can be placed"),
        ));
    }
    let (s, mut scale_reason) = unit_scale(size_raw, bone_scale);
    let s = if (user_scale - 1.0).abs() > 1e-12 {
        scale_reason.push_str(&format!(
            "; then scaled {user_scale} as asked: {:.3} m across",
            size_raw * s * user_scale
        ));
        s * user_scale
    } else {
        s
    };
    let face = facing();
    let to_model = |p: V3| face.mul_v(p * s);
    let verts: Vec<V3> = model.verts.iter().map(|p| to_model(*p)).collect();
    let heads: Vec<V3> = model.bones.iter().map(|b| to_model(b.world.t)).collect();
    let size_m = size_raw * s;
    let ground_y = verts.iter().map(|p| p.y).fold(f64::INFINITY, f64::min);
    // The length reference: the height, but at least half the largest
    // horizontal extent (a spider or a snake is low but not small).
    let ref_size = {
        let (lo, hi) = bbox(&verts);
        let e = hi - lo;
        e.y.max(0.5 * e.x.max(e.z))
    };

    Ok(ModelFrame {
        verts,
        heads,
        scale: s,
        reason: scale_reason,
        facing: face,
        size_m,
        ground_y,
        ref_size,
    })
}
