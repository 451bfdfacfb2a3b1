//! Node activation functions.
//!
//! Every hidden and output node carries its own function, so evolution can pick
//! oscillators (`sin`) or bumps (`gauss`) where a creature's gait needs them.
//! Transcendental functions go through `libm`, which gives the same bits natively
//! and in WASM; that keeps a recorded run replayable everywhere.

use serde::{Deserialize, Serialize};

/// Slope of NEAT's steepened sigmoid, `1 / (1 + exp(-4.9 x))` (Stanley &
/// Miikkulainen 2002): nearly linear over [-0.5, 0.5], where most weighted sums lie.
pub const SIGMOID_SLOPE: f32 = 4.9;

/// Bound on the output of the unbounded functions (identity, relu, abs), so that
/// recurrent loops cannot grow a value into infinity and then NaN.
pub const MAX_UNBOUNDED_OUTPUT: f32 = 1.0e6;

/// The activation functions a node can have.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[repr(u8)]
pub enum Activation {
    /// NEAT's steepened sigmoid, range (0, 1).
    Sigmoid = 0,
    /// Hyperbolic tangent, range (-1, 1).
    Tanh = 1,
    /// `max(0, x)`.
    Relu = 2,
    /// `sin(x)`, useful for periodic gaits.
    Sin = 3,
    /// `exp(-x^2)`, a bump centred on 0, range (0, 1].
    Gauss = 4,
    /// `|x|`.
    Abs = 5,
    /// `x` (what input and bias nodes use; they are never computed).
    Identity = 6,
    /// 1 when `x > 0`, else 0.
    Step = 7,
}

impl Activation {
    /// Every function, in code order (the binary format stores this index).
    pub const ALL: [Activation; 8] = [
        Activation::Sigmoid,
        Activation::Tanh,
        Activation::Relu,
        Activation::Sin,
        Activation::Gauss,
        Activation::Abs,
        Activation::Identity,
        Activation::Step,
    ];

    /// The function's stable code for the binary format.
    pub fn code(self) -> u8 {
        self as u8
    }

    /// The function with binary code `code`, if any.
    pub fn from_code(code: u8) -> Option<Activation> {
        Activation::ALL.get(code as usize).copied()
    }

    /// The function's name as written in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Activation::Sigmoid => "sigmoid",
            Activation::Tanh => "tanh",
            Activation::Relu => "relu",
            Activation::Sin => "sin",
            Activation::Gauss => "gauss",
            Activation::Abs => "abs",
            Activation::Identity => "identity",
            Activation::Step => "step",
        }
    }

    /// Applies the function to a weighted sum.
    #[inline]
    pub fn apply(self, x: f32) -> f32 {
        match self {
            Activation::Sigmoid => 1.0 / (1.0 + libm::expf(-SIGMOID_SLOPE * x)),
            Activation::Tanh => libm::tanhf(x),
            Activation::Relu => bound(if x > 0.0 { x } else { 0.0 }),
            Activation::Sin => libm::sinf(x),
            Activation::Gauss => libm::expf(-x * x),
            Activation::Abs => bound(x.abs()),
            Activation::Identity => bound(x),
            Activation::Step => {
                if x > 0.0 {
                    1.0
                } else {
                    0.0
                }
            }
        }
    }
}

/// Clamps an unbounded output into `±MAX_UNBOUNDED_OUTPUT`; NaN becomes 0.
#[inline]
fn bound(x: f32) -> f32 {
    if x.is_nan() {
        0.0
    } else {
        x.clamp(-MAX_UNBOUNDED_OUTPUT, MAX_UNBOUNDED_OUTPUT)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_values() {
        assert_eq!(Activation::Sigmoid.apply(0.0), 0.5);
        let s = Activation::Sigmoid.apply(1.0);
        assert!((s - 1.0 / (1.0 + (-4.9f32).exp())).abs() < 1e-6);
        assert!(Activation::Sigmoid.apply(-100.0) >= 0.0);
        assert_eq!(Activation::Sigmoid.apply(100.0), 1.0);
        assert!((Activation::Tanh.apply(0.5) - 0.5f32.tanh()).abs() < 1e-6);
        assert_eq!(Activation::Relu.apply(-2.0), 0.0);
        assert_eq!(Activation::Relu.apply(2.0), 2.0);
        assert!((Activation::Sin.apply(1.0) - 1.0f32.sin()).abs() < 1e-6);
        assert_eq!(Activation::Gauss.apply(0.0), 1.0);
        assert!((Activation::Gauss.apply(1.0) - (-1.0f32).exp()).abs() < 1e-6);
        assert_eq!(Activation::Abs.apply(-3.0), 3.0);
        assert_eq!(Activation::Identity.apply(-3.0), -3.0);
        assert_eq!(Activation::Step.apply(0.0), 0.0);
        assert_eq!(Activation::Step.apply(0.1), 1.0);
        assert_eq!(
            Activation::Identity.apply(f32::INFINITY),
            MAX_UNBOUNDED_OUTPUT
        );
        assert_eq!(Activation::Identity.apply(f32::NAN), 0.0);
    }

    #[test]
    fn codes_round_trip() {
        for a in Activation::ALL {
            assert_eq!(Activation::from_code(a.code()), Some(a));
            let json = serde_json::to_string(&a).expect("serialize");
            assert_eq!(json, format!("\"{}\"", a.name()));
        }
        assert_eq!(Activation::from_code(8), None);
    }
}
