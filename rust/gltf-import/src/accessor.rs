//! Bounds-checked accessor decoding into `f64` rows.
//!
//! Our own reader rather than `gltf`'s: every offset, stride and count is
//! checked against its buffer view and buffer before a byte is read, counts
//! are capped before anything is allocated, and every value is checked for
//! NaN, infinity and absurd magnitudes, so a hostile file yields an
//! [`ImportError`] naming the accessor instead of a panic or a huge allocation.

use crate::error::{ErrorKind, ImportError, Result};
use gltf::json::accessor::{ComponentType, Type};
use gltf::json::validation::Checked;
use gltf::json::{self, Root};

/// Most elements one accessor may hold.
pub const MAX_COUNT: u64 = 8 * 1024 * 1024;
/// Largest magnitude accepted for a position or matrix entry (file units).
pub const MAX_MAGNITUDE: f64 = 1.0e7;

fn bad(msg: String) -> ImportError {
    ImportError::new(ErrorKind::BadData, msg)
}

fn width(t: Type) -> usize {
    match t {
        Type::Scalar => 1,
        Type::Vec2 => 2,
        Type::Vec3 => 3,
        Type::Vec4 => 4,
        Type::Mat2 => 4,
        Type::Mat3 => 9,
        Type::Mat4 => 16,
    }
}

fn comp_size(c: ComponentType) -> usize {
    match c {
        ComponentType::I8 | ComponentType::U8 => 1,
        ComponentType::I16 | ComponentType::U16 => 2,
        ComponentType::U32 | ComponentType::F32 => 4,
    }
}

fn read_comp(b: &[u8], c: ComponentType, normalized: bool) -> f64 {
    match c {
        ComponentType::I8 => {
            let v = b[0] as i8 as f64;
            if normalized {
                (v / 127.0).max(-1.0)
            } else {
                v
            }
        }
        ComponentType::U8 => {
            let v = b[0] as f64;
            if normalized {
                v / 255.0
            } else {
                v
            }
        }
        ComponentType::I16 => {
            let v = i16::from_le_bytes([b[0], b[1]]) as f64;
            if normalized {
                (v / 32767.0).max(-1.0)
            } else {
                v
            }
        }
        ComponentType::U16 => {
            let v = u16::from_le_bytes([b[0], b[1]]) as f64;
            if normalized {
                v / 65535.0
            } else {
                v
            }
        }
        ComponentType::U32 => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
        ComponentType::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
    }
}

/// The bytes of buffer view `view` (checked against its buffer).
fn view_bytes<'a>(
    root: &Root,
    buffers: &'a [Vec<u8>],
    view: usize,
    what: &str,
) -> Result<(&'a [u8], Option<usize>)> {
    let v = root
        .buffer_views
        .get(view)
        .ok_or_else(|| bad(format!("{what}: buffer view {view} does not exist")))?;
    let buf = buffers.get(v.buffer.value()).ok_or_else(|| {
        bad(format!(
            "{what}: buffer {} does not exist",
            v.buffer.value()
        ))
    })?;
    let off = v.byte_offset.map_or(0, |o| o.0);
    let len = v.byte_length.0;
    let end = off.checked_add(len).filter(|e| *e <= buf.len() as u64).ok_or_else(|| {
        bad(format!(
            "{what}: buffer view {view} (bytes {off}..{}) runs past the end of buffer {} ({} bytes)",
            off.saturating_add(len),
            v.buffer.value(),
            buf.len()
        ))
    })?;
    Ok((&buf[off as usize..end as usize], v.byte_stride.map(|s| s.0)))
}

/// Reads accessor `index` as rows of its component count, converted to `f64`
/// (normalised integers mapped to `[0, 1]` / `[-1, 1]`), with sparse
/// substitution. `what` names the use in messages (e.g. "POSITION of mesh 2").
pub fn read(
    root: &Root,
    buffers: &[Vec<u8>],
    index: usize,
    what: &str,
) -> Result<(usize, Vec<f64>)> {
    let what = format!("accessor {index} ({what})");
    let a = root
        .accessors
        .get(index)
        .ok_or_else(|| bad(format!("{what} does not exist")))?;
    let (Checked::Valid(ct), Checked::Valid(ty)) = (&a.component_type, &a.type_) else {
        return Err(bad(format!("{what} has an invalid component type or type")));
    };
    let ct = ct.0;
    let n = width(*ty);
    let count = a.count.0;
    if count > MAX_COUNT {
        return Err(bad(format!(
            "{what} has {count} elements; at most {MAX_COUNT} are accepted"
        )));
    }
    let count = count as usize;
    let csize = comp_size(ct);
    let elem = n * csize;
    let mut out = vec![0.0f64; count * n];
    if let Some(view) = a.buffer_view {
        let (bytes, stride) = view_bytes(root, buffers, view.value(), &what)?;
        let stride = stride.unwrap_or(elem);
        if stride < elem {
            return Err(bad(format!(
                "{what}: byte stride {stride} is smaller than one element ({elem} bytes)"
            )));
        }
        let off = a.byte_offset.map_or(0, |o| o.0) as usize;
        if count > 0 {
            let need = off
                .checked_add(stride.saturating_mul(count - 1))
                .and_then(|v| v.checked_add(elem));
            if need.is_none_or(|need| need > bytes.len()) {
                return Err(bad(format!(
                    "{what}: {count} elements at offset {off} with stride {stride} do not fit in its buffer view ({} bytes)",
                    bytes.len()
                )));
            }
        }
        for i in 0..count {
            let base = off + i * stride;
            for k in 0..n {
                let s = base + k * csize;
                out[i * n + k] = read_comp(&bytes[s..s + csize], ct, a.normalized);
            }
        }
    }
    if let Some(sp) = &a.sparse {
        apply_sparse(
            root,
            buffers,
            sp,
            &mut out,
            count,
            n,
            ct,
            a.normalized,
            &what,
        )?;
    }
    if let Some(i) = out.iter().position(|v| !v.is_finite()) {
        return Err(bad(format!(
            "{what} holds a non-finite value (NaN or infinity) at element {}",
            i / n.max(1)
        )));
    }
    if let Some(i) = out.iter().position(|v| v.abs() > MAX_MAGNITUDE) {
        return Err(bad(format!(
            "{what} holds the huge value {:e} at element {} (more than {MAX_MAGNITUDE:e})",
            out[i],
            i / n.max(1)
        )));
    }
    Ok((n, out))
}

#[allow(clippy::too_many_arguments)]
fn apply_sparse(
    root: &Root,
    buffers: &[Vec<u8>],
    sp: &json::accessor::sparse::Sparse,
    out: &mut [f64],
    count: usize,
    n: usize,
    ct: ComponentType,
    normalized: bool,
    what: &str,
) -> Result<()> {
    let k = sp.count.0 as usize;
    if k as u64 > MAX_COUNT || k > count {
        return Err(bad(format!(
            "{what}: sparse count {k} exceeds the accessor's {count} elements"
        )));
    }
    let Checked::Valid(ict) = &sp.indices.component_type else {
        return Err(bad(format!("{what}: invalid sparse index type")));
    };
    let ict = ict.0;
    let (ib, _) = view_bytes(root, buffers, sp.indices.buffer_view.value(), what)?;
    let (vb, _) = view_bytes(root, buffers, sp.values.buffer_view.value(), what)?;
    let isz = comp_size(ict);
    let ioff = sp.indices.byte_offset.0 as usize;
    let voff = sp.values.byte_offset.0 as usize;
    let vel = n * comp_size(ct);
    let fits = |off: usize, per: usize, len: usize| {
        off.checked_add(per.saturating_mul(k))
            .is_some_and(|e| e <= len)
    };
    if !fits(ioff, isz, ib.len()) || !fits(voff, vel, vb.len()) {
        return Err(bad(format!(
            "{what}: sparse indices or values do not fit in their buffer views"
        )));
    }
    for s in 0..k {
        let idx = read_comp(&ib[ioff + s * isz..ioff + (s + 1) * isz], ict, false) as usize;
        if idx >= count {
            return Err(bad(format!(
                "{what}: sparse index {idx} is out of range ({count} elements)"
            )));
        }
        for c in 0..n {
            let p = voff + s * vel + c * comp_size(ct);
            out[idx * n + c] = read_comp(&vb[p..p + comp_size(ct)], ct, normalized);
        }
    }
    Ok(())
}
