//! What drives a creature: a [`Brain`] maps the sensors' network inputs to
//! motor outputs every physics frame.
//!
//! A [`neat::Network`] already has the shape a [`Brain`] needs: `f32` inputs
//! in, `f32` outputs out, no allocation per activation, state carried across
//! activations by recurrent links (one activation per physics frame, so a
//! recurrent network can keep a rhythm). Its node values are what the
//! playground draws as live activations. Scripted brains for tests and
//! benchmarks are in `scripted.rs`.

use neat::Network;

/// A controller: network inputs in, network outputs (each in `[0, 1]`) out.
pub trait Brain {
    /// Computes `outputs` from `inputs`; both have the task's counts.
    fn activate(&mut self, inputs: &[f32], outputs: &mut [f32]);

    /// Every internal node's value after the last `activate`, for drawing
    /// live activations; empty for brains without nodes.
    fn node_values(&self) -> &[f32] {
        &[]
    }
}

impl Brain for Network {
    fn activate(&mut self, inputs: &[f32], outputs: &mut [f32]) {
        Network::activate(self, inputs, outputs);
    }

    fn node_values(&self) -> &[f32] {
        Network::node_values(self)
    }
}
