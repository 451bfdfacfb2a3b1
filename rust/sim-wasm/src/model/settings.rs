//! Physics engine settings that are ours to choose, not the task author's.
//!
//! The defaults are the measured choice recorded in docs/creatures.md
//! (`cargo run --release -p sim-wasm --bin joint_choice` for stability,
//! `--bin bench_physics -- --all` for speed): impulse joints, 2 solver
//! iterations (substeps) of 8 PGS iterations each. Multibody joints held poses
//! as well but ran 5–15× slower; more substeps cost more than more PGS
//! iterations for the same stability. The alternatives stay selectable so
//! the measurement can be re-run after a Rapier upgrade.

/// Which Rapier joint formulation connects a creature's parts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointBackend {
    /// Impulse (constraint) joints: maximal coordinates, solved iteratively.
    Impulse,
    /// Multibody (reduced-coordinate) joints: exact chains, a dense solve per creature.
    Multibody,
}

/// Engine settings applied to every episode of a task.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PhysicsSettings {
    /// Joint formulation.
    pub joints: JointBackend,
    /// Rapier solver iterations per step (each is a substep of the constraint solve).
    pub solver_iterations: usize,
    /// Rapier's internal PGS iterations per solver iteration.
    pub pgs_iterations: usize,
}

impl Default for PhysicsSettings {
    fn default() -> Self {
        PhysicsSettings {
            joints: JointBackend::Impulse,
            solver_iterations: 2,
            pgs_iterations: 8,
        }
    }
}
