//! The NEAT network as a creature's brain.
//!
//! A [`neat::Network`] already has the shape a [`Brain`] needs: `f32` inputs
//! in, `f32` outputs out, no allocation per activation, state carried across
//! activations by recurrent links (one activation per physics frame, so a
//! recurrent network can keep a rhythm). Its node values are what the
//! playground draws as live activations.

use crate::run::Brain;
use neat::Network;

impl Brain for Network {
    fn activate(&mut self, inputs: &[f32], outputs: &mut [f32]) {
        Network::activate(self, inputs, outputs);
    }

    fn node_values(&self) -> &[f32] {
        Network::node_values(self)
    }
}
