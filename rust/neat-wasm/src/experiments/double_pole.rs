//! Double-pole balancing with velocities (Markovian), the NEAT paper's second
//! benchmark (Stanley & Miikkulainen 2002, section 5; the physics of Wieland
//! 1991 as integrated in Gomez's and Stanley's `pole2` code).
//!
//! A cart (1 kg) on a 4.8 m track carries two hinged poles of lengths 1 m and
//! 0.1 m (half-lengths 0.5 m and 0.05 m, masses 0.1 kg and 0.01 kg). The
//! network sees the six state variables, scaled, plus its bias, and its one
//! sigmoid output pushes the cart with `F = (out - 0.5) · 20 N`, i.e. within
//! ±10 N. One network decision is held for two fourth-order Runge–Kutta steps
//! of 0.01 s (as in `pole2`). The long pole starts at 0.07 rad (4.0°), the rest
//! at 0. A trial fails when a pole leaves ±36° or the cart leaves ±2.4 m;
//! balancing 100,000 decisions solves the task. Fitness is the number of
//! decisions survived.

use super::RunResult;
use crate::config::{InitialConnection, NeatConfig};
use crate::error::NeatError;
use crate::network::Network;

/// Gravity as signed in Wieland's equations here (m/s²).
pub const GRAVITY_M_S2: f64 = -9.8;
/// Mass of the cart (kg).
pub const CART_MASS_KG: f64 = 1.0;
/// Mass of the long pole (kg).
pub const POLE1_MASS_KG: f64 = 0.1;
/// Half-length of the long pole (m).
pub const POLE1_HALF_LENGTH_M: f64 = 0.5;
/// Mass of the short pole (kg).
pub const POLE2_MASS_KG: f64 = 0.01;
/// Half-length of the short pole (m).
pub const POLE2_HALF_LENGTH_M: f64 = 0.05;
/// Largest force on the cart (N).
pub const FORCE_MAX_N: f64 = 10.0;
/// Friction coefficient of the pole hinges.
pub const HINGE_FRICTION: f64 = 0.000_002;
/// Integration step (s).
pub const STEP_S: f64 = 0.01;
/// Integration steps per network decision.
pub const STEPS_PER_DECISION: usize = 2;
/// Failure angle of either pole (rad, 36°).
pub const FAIL_ANGLE_RAD: f64 = 36.0 * std::f64::consts::PI / 180.0;
/// Failure position of the cart (m).
pub const TRACK_HALF_LENGTH_M: f64 = 2.4;
/// Initial angle of the long pole (rad, about 4°).
pub const INITIAL_ANGLE_RAD: f64 = 0.07;
/// Decisions to balance for a solution.
pub const SOLVED_STEPS: u64 = 100_000;

/// State: cart position and velocity, then angle and angular velocity of each
/// pole.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CartPoles {
    /// `[x, ẋ, θ1, θ̇1, θ2, θ̇2]` in m, m/s, rad, rad/s.
    pub state: [f64; 6],
}

impl Default for CartPoles {
    fn default() -> Self {
        CartPoles {
            state: [0.0, 0.0, INITIAL_ANGLE_RAD, 0.0, 0.0, 0.0],
        }
    }
}

/// Time derivative of the state under `force` (Wieland's equations).
fn derivatives(force: f64, s: &[f64; 6]) -> [f64; 6] {
    let pole = |theta: f64, omega: f64, mass: f64, half: f64| {
        let (sin, cos) = (libm::sin(theta), libm::cos(theta));
        let g_sin = GRAVITY_M_S2 * sin;
        let ml = half * mass;
        let friction = HINGE_FRICTION * omega / ml;
        let effective_force = ml * omega * omega * sin + 0.75 * mass * cos * (friction + g_sin);
        let effective_mass = mass * (1.0 - 0.75 * cos * cos);
        (effective_force, effective_mass, cos, g_sin, friction)
    };
    let (f1, m1, c1, gs1, fr1) = pole(s[2], s[3], POLE1_MASS_KG, POLE1_HALF_LENGTH_M);
    let (f2, m2, c2, gs2, fr2) = pole(s[4], s[5], POLE2_MASS_KG, POLE2_HALF_LENGTH_M);
    let x_acc = (force + f1 + f2) / (m1 + m2 + CART_MASS_KG);
    [
        s[1],
        x_acc,
        s[3],
        -0.75 * (x_acc * c1 + gs1 + fr1) / POLE1_HALF_LENGTH_M,
        s[5],
        -0.75 * (x_acc * c2 + gs2 + fr2) / POLE2_HALF_LENGTH_M,
    ]
}

impl CartPoles {
    /// One RK4 step of `STEP_S` under a constant `force`.
    pub fn rk4_step(&mut self, force: f64) {
        let y = self.state;
        let h = STEP_S;
        let add = |a: &[f64; 6], k: &[f64; 6], f: f64| {
            let mut r = [0.0; 6];
            for i in 0..6 {
                r[i] = a[i] + k[i] * f;
            }
            r
        };
        let k1 = derivatives(force, &y);
        let k2 = derivatives(force, &add(&y, &k1, h / 2.0));
        let k3 = derivatives(force, &add(&y, &k2, h / 2.0));
        let k4 = derivatives(force, &add(&y, &k3, h));
        for i in 0..6 {
            self.state[i] = y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }

    /// The network's inputs: the state scaled to about [-1, 1].
    pub fn inputs(&self) -> [f32; 6] {
        let s = &self.state;
        [
            (s[0] / 4.8) as f32,
            (s[1] / 2.0) as f32,
            (s[2] / 0.52) as f32,
            (s[3] / 2.0) as f32,
            (s[4] / 0.52) as f32,
            (s[5] / 2.0) as f32,
        ]
    }

    /// Whether the cart is off the track or a pole has fallen.
    pub fn failed(&self) -> bool {
        let s = &self.state;
        s[0].abs() > TRACK_HALF_LENGTH_M
            || s[2].abs() > FAIL_ANGLE_RAD
            || s[4].abs() > FAIL_ANGLE_RAD
    }
}

/// Balances with `net` from the standard start for at most `max_steps`
/// decisions; returns the decisions survived.
pub fn evaluate(net: &mut Network, max_steps: u64) -> u64 {
    net.reset();
    let mut cart = CartPoles::default();
    let mut out = [0.0f32];
    for step in 0..max_steps {
        net.activate(&cart.inputs(), &mut out);
        let force = (f64::from(out[0]) - 0.5) * 2.0 * FORCE_MAX_N;
        for _ in 0..STEPS_PER_DECISION {
            cart.rk4_step(force);
        }
        if cart.failed() {
            return step;
        }
    }
    max_steps
}

/// The double-pole setup: population 150, 6 inputs and 1 output, no hidden
/// nodes, fully connected, feed-forward.
pub fn config() -> NeatConfig {
    NeatConfig {
        population_size: 150,
        initial_hidden: 0,
        initial_connection: InitialConnection::Full,
        allow_recurrent: false,
        activation_options: vec![crate::Activation::Sigmoid],
        weight_gene_prob: 1.0,
        weight_perturb_power: 0.5,
        add_node_prob: 0.03,
        add_connection_prob: 0.05,
        delete_node_prob: 0.0,
        delete_connection_prob: 0.0,
        toggle_enable_prob: 0.0,
        activation_mutate_prob: 0.0,
        target_species: 0,
        ..NeatConfig::default()
    }
}

/// Evolves double-pole balancing from `seed` for at most `max_generations`,
/// stopping at the first generation holding a network that balances
/// `SOLVED_STEPS` decisions.
pub fn run(cfg: &NeatConfig, seed: u64, max_generations: u64) -> Result<RunResult, NeatError> {
    super::run_until_solved(cfg, (6, 1), seed, max_generations, |net| {
        let steps = evaluate(net, SOLVED_STEPS);
        (steps as f64, steps >= SOLVED_STEPS)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uncontrolled_poles_fall() {
        let mut cart = CartPoles::default();
        let mut steps = 0;
        while !cart.failed() && steps < 10_000 {
            cart.rk4_step(0.0);
            steps += 1;
        }
        assert!(cart.failed(), "a tilted pole falls without control");
        assert!(cart.state[2] > 0.0, "it falls the way it leans");
        assert!(steps > 20 && steps < 500, "{steps} steps");
    }

    #[test]
    fn upright_and_still_stays() {
        let mut cart = CartPoles { state: [0.0; 6] };
        for _ in 0..1000 {
            cart.rk4_step(0.0);
        }
        assert_eq!(cart.state, [0.0; 6]);
    }

    #[test]
    fn pushing_moves_the_cart_and_tilts_poles_back() {
        let mut cart = CartPoles { state: [0.0; 6] };
        cart.rk4_step(10.0);
        assert!(cart.state[1] > 0.0);
        assert!(cart.state[3] < 0.0, "pushing right swings the poles left");
    }
}
