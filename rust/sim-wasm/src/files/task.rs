//! The task file format (`<name>.task.json`): what to evolve, on which creature, in which world.
//!
//! A task names a creature, the sensors fed to the network (in input order),
//! the evaluator text (parsed later by `fitness-lang`; carried verbatim here),
//! episode length and physics step, population size, NEAT overrides (an
//! arbitrary JSON object validated later by the NEAT config), the world, the
//! joints the network drives, how outputs map onto motors, and a typed
//! `solved` criterion. Names of parts, joints and slots are checked against
//! the creature when both are combined in `model::LoadedTask`.

use super::bounds::*;
use super::check;
use super::errors::{parse_json, Issue, LoadError, Source};
use super::solved::SolvedDef;
use super::variety::VarietyDef;
use serde::{Deserialize, Serialize};

/// A parsed and validated task file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskDef {
    /// File-style name (`quadbot-stand`).
    pub name: String,
    /// What the task asks for, for people.
    #[serde(default)]
    pub description: String,
    /// Which list of the task picker shows it (default `paper`).
    #[serde(default)]
    pub group: TaskGroup,
    /// Name of the creature file (`quadbot` → `quadbot.creature.json`).
    pub creature: String,
    /// Episode length in seconds of simulated time.
    pub episode_seconds: f64,
    /// Physics time step in seconds (default 1/60).
    #[serde(default = "default_dt")]
    pub dt_seconds: f64,
    /// Genomes per generation.
    pub population: u32,
    /// Hidden nodes in every initial genome (the paper uses 1).
    #[serde(default = "default_hidden")]
    pub initial_hidden_nodes: u32,
    /// NEAT configuration overrides, validated by the NEAT config later.
    #[serde(default = "empty_object")]
    pub neat: serde_json::Value,
    /// The evaluator text, scored every frame (parsed by fitness-lang later).
    pub evaluator: String,
    /// Network inputs, concatenated in this order.
    pub sensors: Vec<SensorDef>,
    /// Joints the network drives; absent means all. Others hold their rest pose.
    #[serde(default)]
    pub controlled_joints: Option<Vec<String>>,
    /// Per controlled joint, the axes the network drives (`"z"`, `"xz"`);
    /// a listed joint's other free axes hold their rest angle with the
    /// motor. Absent (or a joint not listed): every free axis is driven.
    /// Fewer outputs for a many-jointed imported rig: the walk template
    /// drives only each leg joint's fore-and-aft swing. Compact mapping only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub driven_axes: Option<std::collections::BTreeMap<String, String>>,
    /// How network outputs become motor targets.
    #[serde(default)]
    pub motor_mapping: MotorMapping,
    /// Ground and static objects.
    #[serde(default)]
    pub world: WorldDef,
    /// Where and how the creature starts.
    #[serde(default)]
    pub start: StartDef,
    /// When a person watching would call the task solved.
    pub solved: SolvedDef,
    /// The grid of a quality-diversity map (`npm run map`); absent: the
    /// defaults of `variety::MapSpec::for_task`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub variety: Option<VarietyDef>,
    /// Where the text came from (not part of the format).
    #[serde(skip)]
    pub source: Source,
}

fn default_dt() -> f64 {
    1.0 / 60.0
}
fn default_hidden() -> u32 {
    1
}
fn empty_object() -> serde_json::Value {
    serde_json::Value::Object(serde_json::Map::new())
}

/// Which group of the task picker a task belongs to: the paper's
/// reproductions, or challenges that need evolution to be solved.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TaskGroup {
    /// One of the NEATAnim paper's experiments, reproduced.
    #[default]
    Paper,
    /// A task whose generation-0 champion does not solve it: progress is visible.
    Challenge,
    /// A task meant to be evolved on top of another task's champion
    /// (*Evolve from this*, `evolve --from`): the paper's second item of
    /// future work, new behaviour built on old.
    TwoStage,
}

/// How network outputs (each in `[0, 1]`) drive the controlled joints.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MotorMapping {
    /// The paper's eq. (1): 6 outputs per joint, target angles x, y, z then
    /// target angular velocities x, y, z; outputs for a hinge's locked axes are ignored.
    #[default]
    Paper,
    /// 2 outputs per degree of freedom: (target angle, target velocity) per free axis.
    Compact,
}

/// How a joint-orientation sensor scales angles into `[-1, 1]`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AngleScale {
    /// Lower limit → -1, upper limit → +1 (locked axes read 0).
    #[default]
    Limits,
    /// Angle / π.
    Pi,
}

/// One sensor; its values are appended to the network inputs in file order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum SensorDef {
    /// The paper's walk input: constant 1 while the animation should play. 1 value.
    Walk,
    /// Pitch/roll/yaw (joint x, y, z angles) of each listed joint (all when absent). 3 values each.
    JointOrientation {
        /// Joint names; absent means every joint in creature order.
        #[serde(default)]
        joints: Option<Vec<String>>,
        /// Normalisation of the angles.
        #[serde(default)]
        scale: AngleScale,
    },
    /// A ray from a part: distance to the first world object / range, 1 when nothing is hit. 1 value.
    Eye {
        /// The part the eye sits on.
        part: String,
        /// Ray origin in the part's frame (m).
        #[serde(default)]
        origin: [f64; 3],
        /// Ray direction in the part's frame.
        direction: [f64; 3],
        /// Ray length (m).
        range: f64,
    },
    /// 1 when the part touches the world (ground or objects), else 0. 1 value.
    Contact {
        /// The part.
        part: String,
    },
    /// The part centre's height y divided by `scale` (m). 1 value.
    Height {
        /// The part.
        part: String,
        /// Divisor in metres (default 1).
        #[serde(default = "one")]
        scale: f64,
    },
    /// The part's local up (+y) axis in world coordinates. 3 values.
    Up {
        /// The part.
        part: String,
    },
    /// The part's local forward (+x) axis in world coordinates: its heading,
    /// which a walker needs to keep to a lane (its z component is the turn
    /// away from +x). 3 values.
    Forward {
        /// The part.
        part: String,
    },
    /// `sin(2π · frequency_hz · t + phase)`. 1 value.
    Clock {
        /// Frequency in Hz.
        frequency_hz: f64,
        /// Phase in degrees.
        #[serde(default)]
        phase_deg: f64,
    },
}

fn one() -> f64 {
    1.0
}

/// The static world of a task.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorldDef {
    /// The ground plane y = 0; `null` for none.
    #[serde(default = "default_ground")]
    pub ground: Option<GroundDef>,
    /// Gravity's magnitude in m/s², pointing down (−y).
    #[serde(default = "default_gravity")]
    pub gravity: f64,
    /// Static objects.
    #[serde(default)]
    pub objects: Vec<WorldObjectDef>,
}

impl Default for WorldDef {
    fn default() -> Self {
        WorldDef {
            ground: default_ground(),
            gravity: default_gravity(),
            objects: Vec::new(),
        }
    }
}

fn default_ground() -> Option<GroundDef> {
    Some(GroundDef {
        friction: default_world_friction(),
    })
}
fn default_gravity() -> f64 {
    9.81
}
fn default_world_friction() -> f64 {
    1.0
}

/// The ground plane.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GroundDef {
    /// Friction coefficient.
    #[serde(default = "default_world_friction")]
    pub friction: f64,
}

/// A static world object. Positions are world coordinates (m), y up, x forward.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum WorldObjectDef {
    /// A box centred at `position` with full edge lengths `size`.
    Box {
        /// Centre.
        position: [f64; 3],
        /// Full edge lengths.
        size: [f64; 3],
        /// Euler degrees about fixed x, then y, then z.
        #[serde(default)]
        rotation_deg: [f64; 3],
        /// Friction coefficient.
        #[serde(default = "default_world_friction")]
        friction: f64,
    },
    /// A ramp whose top surface starts at `position` and rises along +x
    /// (turned by `yaw_deg` about y) at `angle_deg` for `length` metres.
    Slope {
        /// Foot of the ramp (centre of its lower edge).
        position: [f64; 3],
        /// Incline in degrees (0 < angle < 80).
        angle_deg: f64,
        /// Length along the incline (m).
        length: f64,
        /// Width across (m).
        width: f64,
        /// Heading of the ramp about y, degrees.
        #[serde(default)]
        yaw_deg: f64,
        /// Friction coefficient.
        #[serde(default = "default_world_friction")]
        friction: f64,
    },
    /// A staircase rising along +x (turned by `yaw_deg`) from `position`.
    Steps {
        /// Foot of the first step (centre of its front edge, at its base).
        position: [f64; 3],
        /// Number of steps.
        count: u32,
        /// Height of each step (m).
        rise: f64,
        /// Depth of each step (m).
        run: f64,
        /// Width across (m).
        width: f64,
        /// Heading about y, degrees.
        #[serde(default)]
        yaw_deg: f64,
        /// Friction coefficient.
        #[serde(default = "default_world_friction")]
        friction: f64,
    },
}

/// How the creature is placed at the start of every episode.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StartDef {
    /// x and z of the root part; y of the creature's lowest point (m).
    #[serde(default)]
    pub position: [f64; 3],
    /// Heading about y, degrees (0 faces +x).
    #[serde(default)]
    pub yaw_deg: f64,
    /// Tilt about the creature's side axis (z), degrees, applied before the
    /// yaw: +90 lays it on its back (its front faces up), −90 on its front.
    #[serde(default)]
    pub pitch_deg: f64,
    /// Tilt about the creature's forward axis (x), degrees, applied first:
    /// ±90 lays it on a side.
    #[serde(default)]
    pub roll_deg: f64,
    /// Uniform noise (± degrees) added to every rest angle, drawn from the
    /// episode seed; 0 (the default) makes the start identical for every seed.
    #[serde(default)]
    pub pose_noise_deg: f64,
}

impl TaskDef {
    /// Parses and validates a task file's text; `file_name` is used in errors.
    pub fn from_json(text: &str, file_name: &str) -> Result<TaskDef, LoadError> {
        let mut def: TaskDef = parse_json(text, file_name)?;
        def.source = Source {
            file: file_name.to_string(),
            text: text.to_string(),
        };
        def.validate()?;
        Ok(def)
    }

    /// Checks everything that does not need the creature.
    pub fn validate(&self) -> Result<(), LoadError> {
        self.check().map_err(|issue| self.source.error(issue))
    }

    /// Physics steps in one episode.
    pub fn frames(&self) -> u32 {
        (self.episode_seconds / self.dt_seconds).round().max(1.0) as u32
    }

    fn check(&self) -> Result<(), Issue> {
        check::file_name("name", &self.name)?;
        check::file_name("creature", &self.creature)?;
        check::text_len("description", &self.description, MAX_DESCRIPTION_LEN)?;
        check::text_len("evaluator", &self.evaluator, MAX_EVALUATOR_LEN)?;
        check::positive(
            "episode_seconds",
            self.episode_seconds,
            0.0,
            MAX_EPISODE_S,
            " s",
        )?;
        check::in_range("dt_seconds", self.dt_seconds, MIN_DT_S, MAX_DT_S, " s")?;
        let frames = (self.episode_seconds / self.dt_seconds).round() as u64;
        if frames > MAX_FRAMES {
            return Err(Issue::new(
                "episode_seconds",
                format!("{frames} physics steps per episode; at most {MAX_FRAMES} allowed (lengthen dt_seconds or shorten the episode)"),
            ));
        }
        if self.population == 0 || self.population > MAX_POPULATION {
            return Err(Issue::new(
                "population",
                format!(
                    "population {} is out of range; allowed 1 to {MAX_POPULATION}",
                    self.population
                ),
            ));
        }
        if self.initial_hidden_nodes > MAX_INITIAL_HIDDEN {
            return Err(Issue::new(
                "initial_hidden_nodes",
                format!(
                    "{} initial hidden nodes; at most {MAX_INITIAL_HIDDEN} allowed",
                    self.initial_hidden_nodes
                ),
            ));
        }
        if !self.neat.is_object() {
            return Err(Issue::new("neat", "NEAT overrides must be a JSON object"));
        }
        if let Some(v) = &self.variety {
            v.check("variety")?;
        }
        if self.sensors.len() > MAX_SENSORS {
            return Err(Issue::new(
                "sensors",
                format!(
                    "{} sensors; at most {MAX_SENSORS} allowed",
                    self.sensors.len()
                ),
            ));
        }
        for (i, s) in self.sensors.iter().enumerate() {
            check_sensor(&format!("sensors[{i}]"), s)?;
        }
        if let Some(list) = &self.controlled_joints {
            if list.is_empty() {
                return Err(Issue::new(
                    "controlled_joints",
                    "list at least one joint, or leave the field out to control all joints",
                ));
            }
        }
        if let Some(axes) = &self.driven_axes {
            super::driven_axes::check(axes, self.motor_mapping == MotorMapping::Compact)?;
        }
        self.check_world()?;
        check::vec3(
            "start.position",
            self.start.position,
            MAX_WORLD_COORD_M,
            " m",
        )?;
        check::in_range("start.yaw_deg", self.start.yaw_deg, -360.0, 360.0, "°")?;
        check::in_range("start.pitch_deg", self.start.pitch_deg, -180.0, 180.0, "°")?;
        check::in_range("start.roll_deg", self.start.roll_deg, -180.0, 180.0, "°")?;
        check::in_range(
            "start.pose_noise_deg",
            self.start.pose_noise_deg,
            0.0,
            MAX_POSE_NOISE_DEG,
            "°",
        )?;
        self.solved.check("solved", self.episode_seconds)?;
        Ok(())
    }

    fn check_world(&self) -> Result<(), Issue> {
        let w = &self.world;
        if let Some(g) = &w.ground {
            check::in_range(
                "world.ground.friction",
                g.friction,
                FRICTION_RANGE.0,
                FRICTION_RANGE.1,
                "",
            )?;
        }
        check::in_range("world.gravity", w.gravity, 0.0, MAX_GRAVITY_M_S2, " m/s²")?;
        let mut boxes = 0usize;
        for (i, o) in w.objects.iter().enumerate() {
            let at = format!("world.objects[{i}]");
            let size =
                |path: String, v: f64| check::positive(&path, v, 0.0, MAX_WORLD_SIZE_M, " m");
            let fric = |f: f64| {
                check::in_range(
                    &format!("{at}.friction"),
                    f,
                    FRICTION_RANGE.0,
                    FRICTION_RANGE.1,
                    "",
                )
            };
            match o {
                WorldObjectDef::Box {
                    position,
                    size: s,
                    rotation_deg,
                    friction,
                } => {
                    check::vec3(
                        &format!("{at}.position"),
                        *position,
                        MAX_WORLD_COORD_M,
                        " m",
                    )?;
                    for (k, v) in s.iter().enumerate() {
                        size(format!("{at}.size[{k}]"), *v)?;
                    }
                    check::vec3(&format!("{at}.rotation_deg"), *rotation_deg, 360.0, "°")?;
                    fric(*friction)?;
                    boxes += 1;
                }
                WorldObjectDef::Slope {
                    position,
                    angle_deg,
                    length,
                    width,
                    yaw_deg,
                    friction,
                } => {
                    check::vec3(
                        &format!("{at}.position"),
                        *position,
                        MAX_WORLD_COORD_M,
                        " m",
                    )?;
                    check::positive(&format!("{at}.angle_deg"), *angle_deg, 0.0, 80.0, "°")?;
                    size(format!("{at}.length"), *length)?;
                    size(format!("{at}.width"), *width)?;
                    check::in_range(&format!("{at}.yaw_deg"), *yaw_deg, -360.0, 360.0, "°")?;
                    fric(*friction)?;
                    boxes += 1;
                }
                WorldObjectDef::Steps {
                    position,
                    count,
                    rise,
                    run,
                    width,
                    yaw_deg,
                    friction,
                } => {
                    check::vec3(
                        &format!("{at}.position"),
                        *position,
                        MAX_WORLD_COORD_M,
                        " m",
                    )?;
                    if *count == 0 || *count > MAX_STEPS {
                        return Err(Issue::new(
                            format!("{at}.count"),
                            format!("{count} steps; allowed 1 to {MAX_STEPS}"),
                        ));
                    }
                    size(format!("{at}.rise"), *rise)?;
                    size(format!("{at}.run"), *run)?;
                    size(format!("{at}.width"), *width)?;
                    check::in_range(&format!("{at}.yaw_deg"), *yaw_deg, -360.0, 360.0, "°")?;
                    fric(*friction)?;
                    boxes += *count as usize;
                }
            }
            if boxes > MAX_WORLD_BOXES {
                return Err(Issue::new(
                    at,
                    format!(
                        "the world has more than {MAX_WORLD_BOXES} boxes (steps count one each)"
                    ),
                ));
            }
        }
        Ok(())
    }
}

fn check_sensor(at: &str, s: &SensorDef) -> Result<(), Issue> {
    match s {
        SensorDef::Walk
        | SensorDef::Contact { .. }
        | SensorDef::Up { .. }
        | SensorDef::Forward { .. } => Ok(()),
        SensorDef::JointOrientation { joints, .. } => {
            if joints.as_ref().is_some_and(|j| j.is_empty()) {
                return Err(Issue::new(
                    format!("{at}.joints"),
                    "list at least one joint, or leave the field out for all joints",
                ));
            }
            Ok(())
        }
        SensorDef::Eye {
            origin,
            direction,
            range,
            ..
        } => {
            check::vec3(&format!("{at}.origin"), *origin, MAX_LOCAL_COORD_M, " m")?;
            check::direction(&format!("{at}.direction"), *direction)?;
            check::positive(&format!("{at}.range"), *range, 0.0, MAX_EYE_RANGE_M, " m")
        }
        SensorDef::Height { scale, .. } => {
            check::positive(&format!("{at}.scale"), *scale, 0.0, 1000.0, " m")
        }
        SensorDef::Clock {
            frequency_hz,
            phase_deg,
        } => {
            check::positive(
                &format!("{at}.frequency_hz"),
                *frequency_hz,
                0.0,
                MAX_CLOCK_HZ,
                " Hz",
            )?;
            check::in_range(&format!("{at}.phase_deg"), *phase_deg, -360.0, 360.0, "°")
        }
    }
}
