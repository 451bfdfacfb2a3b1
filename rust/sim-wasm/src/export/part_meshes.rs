//! The meshes of the exported parts: the shapes the 3D view draws (box,
//! capsule, sphere), with normals, and the parts' colours as glTF's linear
//! base colour factors.

use crate::model::ShapeInfo;

/// Triangle mesh of one part: positions, normals, indices.
pub(super) struct MeshData {
    pub(super) positions: Vec<[f32; 3]>,
    pub(super) normals: Vec<[f32; 3]>,
    pub(super) indices: Vec<u16>,
}

fn box_mesh(size: [f32; 3]) -> MeshData {
    let h = [size[0] / 2.0, size[1] / 2.0, size[2] / 2.0];
    let mut m = MeshData {
        positions: Vec::with_capacity(24),
        normals: Vec::with_capacity(24),
        indices: Vec::with_capacity(36),
    };
    // Each face: its normal axis and sign; the two other axes span it.
    for axis in 0..3 {
        for sign in [1.0f32, -1.0] {
            let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
            let base = m.positions.len() as u16;
            for (su, sv) in [(-1.0f32, -1.0f32), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                let mut p = [0.0f32; 3];
                p[axis] = sign * h[axis];
                p[u] = su * h[u];
                p[v] = sv * h[v];
                let mut n = [0.0f32; 3];
                n[axis] = sign;
                m.positions.push(p);
                m.normals.push(n);
            }
            // Counter-clockwise seen from outside.
            if sign > 0.0 {
                m.indices
                    .extend([base, base + 1, base + 2, base, base + 2, base + 3]);
            } else {
                m.indices
                    .extend([base, base + 2, base + 1, base, base + 3, base + 2]);
            }
        }
    }
    m
}

/// A sphere of `radius` whose upper half is raised by `half_gap` and lower
/// half lowered by it along y: a sphere for 0, a capsule otherwise.
fn rounded_mesh(radius: f32, half_gap: f32) -> MeshData {
    const SEGMENTS: usize = 16;
    const RINGS: usize = 12; // even, so the equator is a ring of its own
    let mut m = MeshData {
        positions: Vec::new(),
        normals: Vec::new(),
        indices: Vec::new(),
    };
    // Rings from the top pole to the bottom one; the equator appears twice
    // for a capsule (top and bottom edges of the cylinder).
    let mut rings: Vec<(f32, f32)> = Vec::new(); // (polar angle, y offset)
    for r in 0..=RINGS {
        let phi = std::f32::consts::PI * r as f32 / RINGS as f32;
        if r == RINGS / 2 && half_gap > 0.0 {
            rings.push((phi, half_gap));
            rings.push((phi, -half_gap));
        } else {
            rings.push((phi, if r < RINGS / 2 { half_gap } else { -half_gap }));
        }
    }
    for &(phi, dy) in &rings {
        for s in 0..=SEGMENTS {
            let theta = 2.0 * std::f32::consts::PI * s as f32 / SEGMENTS as f32;
            let n = [
                libm::sinf(phi) * libm::cosf(theta),
                libm::cosf(phi),
                libm::sinf(phi) * libm::sinf(theta),
            ];
            m.positions
                .push([radius * n[0], radius * n[1] + dy, radius * n[2]]);
            m.normals.push(n);
        }
    }
    let row = (SEGMENTS + 1) as u16;
    for r in 0..rings.len() - 1 {
        for s in 0..SEGMENTS as u16 {
            let a = r as u16 * row + s;
            let b = a + row;
            m.indices.extend([a, a + 1, b, a + 1, b + 1, b]);
        }
    }
    m
}

pub(super) fn part_mesh(shape: &ShapeInfo) -> MeshData {
    match *shape {
        ShapeInfo::Box { size } => box_mesh(size),
        ShapeInfo::Sphere { radius } => rounded_mesh(radius, 0.0),
        ShapeInfo::Capsule { radius, length } => {
            rounded_mesh(radius, (length / 2.0 - radius).max(0.0))
        }
    }
}

/// `#rrggbb` to bytes; grey for anything else (the renderer's fallback).
pub(super) fn parse_colour(hex: &str) -> [u8; 3] {
    let byte = |i: usize| {
        hex.get(i..i + 2)
            .and_then(|h| u8::from_str_radix(h, 16).ok())
    };
    match (hex.len(), hex.starts_with('#'), byte(1), byte(3), byte(5)) {
        (7, true, Some(r), Some(g), Some(b)) => [r, g, b],
        _ => [0xa0, 0xa8, 0xb4],
    }
}

/// sRGB byte to the linear factor glTF's `baseColorFactor` expects.
pub(super) fn srgb_to_linear(c: u8) -> f32 {
    let c = f64::from(c) / 255.0;
    let l = if c <= 0.04045 {
        c / 12.92
    } else {
        libm::pow((c + 0.055) / 1.055, 2.4)
    };
    l as f32
}
