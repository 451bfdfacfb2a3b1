//! Size and range bounds for everything loaded from files.
//!
//! Files are untrusted: these bounds keep a hostile or mistaken file from
//! exhausting memory or time (a 10 000-part creature, a 1e9-frame episode)
//! and keep the physics in a range Rapier handles well. Every bound here is
//! enforced with an error naming the field, never by a panic.

/// Largest creature or task file accepted, in bytes.
pub const MAX_FILE_BYTES: usize = 512 * 1024;
/// Most rigid parts in one creature.
pub const MAX_PARTS: usize = 64;
/// Most joints in one creature (a tree of `MAX_PARTS` parts has one fewer).
pub const MAX_JOINTS: usize = MAX_PARTS - 1;
/// Most objects in a task's world (each `steps` object counts its steps).
pub const MAX_WORLD_BOXES: usize = 512;
/// Most steps in one `steps` world object.
pub const MAX_STEPS: u32 = 64;
/// Most sensors a task lists.
pub const MAX_SENSORS: usize = 128;
/// Most network inputs the sensors of a task may add up to.
pub const MAX_INPUTS: usize = 512;
/// Longest part, joint, creature or task name, in bytes.
pub const MAX_NAME_LEN: usize = 40;
/// Longest description, in bytes.
pub const MAX_DESCRIPTION_LEN: usize = 4096;
/// Longest evaluator text, in bytes.
pub const MAX_EVALUATOR_LEN: usize = 32 * 1024;
/// Largest population a task may ask for.
pub const MAX_POPULATION: u32 = 10_000;
/// Most initial hidden nodes a task may ask for.
pub const MAX_INITIAL_HIDDEN: u32 = 256;
/// Longest episode, in seconds.
pub const MAX_EPISODE_S: f64 = 600.0;
/// Most physics steps in one episode (episode length / dt).
pub const MAX_FRAMES: u64 = 72_000;
/// Smallest physics time step, in seconds.
pub const MIN_DT_S: f64 = 1.0 / 1000.0;
/// Largest physics time step, in seconds.
pub const MAX_DT_S: f64 = 1.0 / 15.0;
/// Smallest dimension (radius, half-size) of a creature part, in metres.
pub const MIN_PART_SIZE_M: f64 = 0.002;
/// Largest dimension of a creature part, in metres.
pub const MAX_PART_SIZE_M: f64 = 10.0;
/// Largest coordinate of an anchor or offset in a part's frame, in metres.
pub const MAX_LOCAL_COORD_M: f64 = 20.0;
/// Largest world coordinate of a placed object, in metres.
pub const MAX_WORLD_COORD_M: f64 = 1000.0;
/// Largest world object dimension, in metres.
pub const MAX_WORLD_SIZE_M: f64 = 2000.0;
/// Density range of parts, in kg/m³ (air-light foam to beyond osmium).
pub const DENSITY_RANGE_KG_M3: (f64, f64) = (1.0, 50_000.0);
/// Friction coefficient range.
pub const FRICTION_RANGE: (f64, f64) = (0.0, 10.0);
/// Largest motor stiffness, N·m/rad.
pub const MAX_STIFFNESS: f64 = 1.0e6;
/// Largest motor damping, N·m·s/rad.
pub const MAX_DAMPING: f64 = 1.0e5;
/// Largest motor torque, in N·m.
pub const MAX_TORQUE_NM: f64 = 1.0e6;
/// Largest motor target speed, in degrees per second.
pub const MAX_SPEED_DEG_S: f64 = 7200.0;
/// Largest magnitude of a joint limit or rest angle, in degrees.
pub const MAX_ANGLE_DEG: f64 = 180.0;
/// Largest eye range, in metres.
pub const MAX_EYE_RANGE_M: f64 = 1000.0;
/// Largest clock frequency, in hertz.
pub const MAX_CLOCK_HZ: f64 = 100.0;
/// Largest initial pose noise, in degrees.
pub const MAX_POSE_NOISE_DEG: f64 = 45.0;
/// Largest gravity magnitude, in m/s².
pub const MAX_GRAVITY_M_S2: f64 = 100.0;
