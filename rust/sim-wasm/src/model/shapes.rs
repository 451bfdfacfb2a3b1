//! What the renderer needs to draw a creature: per part a shape, size and colour.
//!
//! Poses come separately, 7 floats per part per frame (`Episode::write_poses`),
//! in the same order as these shapes.

use serde::Serialize;

/// Colours for parts whose file gives none (cycled in part order).
pub const DEFAULT_PALETTE: [&str; 6] = [
    "#d9822b", "#4f8fd9", "#6cbf5a", "#c9553f", "#9a6fc9", "#d9c23f",
];

/// A part's shape in its own frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ShapeInfo {
    /// Box with full edge lengths (m).
    Box {
        /// Full edge lengths x, y, z.
        size: [f32; 3],
    },
    /// Capsule along local y with end-to-end `length` (m).
    Capsule {
        /// Radius.
        radius: f32,
        /// End-to-end length.
        length: f32,
    },
    /// Sphere.
    Sphere {
        /// Radius.
        radius: f32,
    },
}

/// One part for the renderer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PartShape {
    /// Part name.
    pub name: String,
    /// Shape and size.
    #[serde(flatten)]
    pub shape: ShapeInfo,
    /// `#rrggbb`.
    pub colour: String,
}
