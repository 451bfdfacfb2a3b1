//! What both `.glb` writers (the shapes clip and the clip on an imported
//! model's rig) share: the per-component bounds glTF requires on animation
//! inputs, and the GLB container around the JSON and the binary chunk.

use super::keyframes::{refuse, ExportError};

/// Smallest and largest value of each of the `per` components.
pub(super) fn component_bounds(values: &[f32], per: usize) -> (Vec<f32>, Vec<f32>) {
    let mut lo = vec![f32::INFINITY; per];
    let mut hi = vec![f32::NEG_INFINITY; per];
    for chunk in values.chunks_exact(per) {
        for (k, &v) in chunk.iter().enumerate() {
            lo[k] = lo[k].min(v);
            hi[k] = hi[k].max(v);
        }
    }
    (lo, hi)
}

/// The GLB file of a glTF JSON text and its binary chunk (padded here).
pub(super) fn glb_file(json_text: Vec<u8>, mut bin: Vec<u8>) -> Result<Vec<u8>, ExportError> {
    while bin.len() % 4 != 0 {
        bin.push(0);
    }
    gltf::binary::Glb {
        header: gltf::binary::Header {
            magic: *b"glTF",
            version: 2,
            length: 0,
        },
        json: std::borrow::Cow::Owned(json_text),
        bin: Some(std::borrow::Cow::Owned(bin)),
    }
    .to_vec()
    .map_err(|e| refuse(format!("writing the GLB container failed: {e}")))
}
