//! A task combined with its creature: names resolved, counts known, ready to run.
//!
//! [`LoadedTask`] is cheap to clone (shared, immutable) so every episode and
//! worker can hold one. All cross-file checks happen here: a task naming a
//! part or joint its creature lacks is an error in the *task* file, located at
//! the offending field.

use super::behaviour_spec::{BehaviourSpec, GaitSpec};
use super::body_plan::BodyPlan;
use super::settings::PhysicsSettings;
use super::shapes::{PartShape, ShapeInfo, DEFAULT_PALETTE};
use super::slots::SlotLayout;
use super::solved_criterion::SolvedCriterion;
use super::world::{static_boxes, StaticBox, StaticBoxShape};
use crate::files::bounds::MAX_INPUTS;
use crate::files::{AngleScale, MotorMapping, SensorDef, TaskDef};
use crate::files::{CreatureDef, ShapeDef};
use crate::files::{Issue, LoadError};
use rapier3d::math::Vector;
use std::sync::Arc;

/// A sensor with names resolved to indices.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Sensor {
    Walk,
    JointOrientation {
        joints: Vec<usize>,
        scale: AngleScale,
    },
    Eye {
        part: usize,
        origin: Vector,
        direction: Vector,
        range: f32,
    },
    Contact {
        part: usize,
    },
    Height {
        part: usize,
        inv_scale: f32,
    },
    /// A local axis of a part in world coordinates (`up`: +y, `forward`: +x).
    Axis {
        part: usize,
        local: Vector,
    },
    Clock {
        omega_rad_s: f32,
        phase_rad: f32,
    },
}

impl Sensor {
    /// Number of network inputs this sensor provides.
    pub(crate) fn width(&self) -> usize {
        match self {
            Sensor::JointOrientation { joints, .. } => 3 * joints.len(),
            Sensor::Axis { .. } => 3,
            _ => 1,
        }
    }
}

/// Everything an episode needs, resolved once.
#[derive(Debug, Clone)]
pub(crate) struct TaskModel {
    pub task: TaskDef,
    pub creature: CreatureDef,
    pub plan: BodyPlan,
    pub statics: Vec<StaticBox>,
    pub sensors: Vec<Sensor>,
    pub input_count: usize,
    /// Controlled joint indices, in output order.
    pub controlled: Vec<usize>,
    /// First output index of each controlled joint.
    pub output_offsets: Vec<usize>,
    /// Per controlled joint: which axes the network drives (the free axes
    /// unless `driven_axes` names fewer; the others hold rest).
    pub driven: Vec<[bool; 3]>,
    pub output_count: usize,
    pub layout: SlotLayout,
    pub slot_names: Vec<String>,
    pub solved: SolvedCriterion,
    pub frames: u32,
    pub dt: f32,
    pub settings: PhysicsSettings,
    /// Per joint: anchor distance (m) beyond which the joint counts as torn apart.
    pub tear_distance: Vec<f32>,
    /// The behaviour descriptor's layout (from the slot layout and the body plan).
    pub behaviour: BehaviourSpec,
    /// What the gait descriptors need (layout, step, gravity, mass).
    pub gait: GaitSpec,
    /// The creature's size (m): the largest distance from the root's centre
    /// to a part's surface in the rest pose (the energy audit's length scale).
    pub size_m: f64,
}

/// A validated task with its creature, shared cheaply between episodes.
#[derive(Debug, Clone)]
pub struct LoadedTask {
    pub(crate) inner: Arc<TaskModel>,
}

impl LoadedTask {
    /// Validates both definitions and resolves every name of the task against the creature.
    pub fn new(task: TaskDef, creature: CreatureDef) -> Result<LoadedTask, LoadError> {
        task.validate()?;
        creature.validate()?;
        let plan = BodyPlan::of(&creature)?;
        let terr = |issue: Issue| task.source.error(issue);
        if task.creature != creature.name {
            return Err(terr(Issue::new(
                "creature",
                format!(
                    "the task names creature '{}' but was given creature '{}'",
                    task.creature, creature.name
                ),
            )));
        }
        let cname = &creature.name;
        let part = |path: String, name: &str| {
            creature.part_index(name).ok_or_else(|| {
                terr(Issue::new(
                    path,
                    format!("creature '{cname}' has no part named '{name}'"),
                ))
            })
        };
        let joint = |path: String, name: &str| {
            creature.joint_index(name).ok_or_else(|| {
                terr(Issue::new(
                    path,
                    format!("creature '{cname}' has no joint named '{name}'"),
                ))
            })
        };
        // A list of joint names at `at` (all joints when absent), each once.
        let joint_list = |at: &str, list: Option<&[String]>| -> Result<Vec<usize>, LoadError> {
            let Some(list) = list else {
                return Ok((0..creature.joints.len()).collect());
            };
            let mut idx = Vec::with_capacity(list.len());
            for (k, name) in list.iter().enumerate() {
                let j = joint(format!("{at}[{k}]"), name)?;
                if idx.contains(&j) {
                    return Err(terr(Issue::new(
                        format!("{at}[{k}]"),
                        format!("joint '{name}' is listed twice"),
                    )));
                }
                idx.push(j);
            }
            Ok(idx)
        };
        let v = |a: [f64; 3]| Vector::new(a[0] as f32, a[1] as f32, a[2] as f32);
        let mut sensors = Vec::with_capacity(task.sensors.len());
        let mut input_count = 0usize;
        for (i, s) in task.sensors.iter().enumerate() {
            let at = format!("sensors[{i}]");
            let sensor = match s {
                SensorDef::Walk => Sensor::Walk,
                SensorDef::JointOrientation { joints, scale } => Sensor::JointOrientation {
                    joints: joint_list(&format!("{at}.joints"), joints.as_deref())?,
                    scale: *scale,
                },
                SensorDef::Eye {
                    part: p,
                    origin,
                    direction,
                    range,
                } => Sensor::Eye {
                    part: part(format!("{at}.part"), p)?,
                    origin: v(*origin),
                    direction: v(*direction).normalize_or_zero(),
                    range: *range as f32,
                },
                SensorDef::Contact { part: p } => Sensor::Contact {
                    part: part(format!("{at}.part"), p)?,
                },
                SensorDef::Height { part: p, scale } => Sensor::Height {
                    part: part(format!("{at}.part"), p)?,
                    inv_scale: (1.0 / *scale) as f32,
                },
                SensorDef::Up { part: p } => Sensor::Axis {
                    part: part(format!("{at}.part"), p)?,
                    local: Vector::Y,
                },
                SensorDef::Forward { part: p } => Sensor::Axis {
                    part: part(format!("{at}.part"), p)?,
                    local: Vector::X,
                },
                SensorDef::Clock {
                    frequency_hz,
                    phase_deg,
                } => Sensor::Clock {
                    omega_rad_s: (2.0 * core::f64::consts::PI * frequency_hz) as f32,
                    phase_rad: crate::math::deg_to_rad(*phase_deg) as f32,
                },
            };
            input_count += sensor.width();
            if input_count > MAX_INPUTS {
                return Err(terr(Issue::new(
                    at,
                    format!("the sensors add up to more than {MAX_INPUTS} network inputs"),
                )));
            }
            sensors.push(sensor);
        }
        let controlled = joint_list("controlled_joints", task.controlled_joints.as_deref())?;
        let driven = driven_axes(&task, &creature, &plan, &controlled).map_err(terr)?;
        let mut output_offsets = Vec::with_capacity(controlled.len());
        let mut output_count = 0usize;
        for d in &driven {
            output_offsets.push(output_count);
            output_count += match task.motor_mapping {
                MotorMapping::Paper => 6,
                MotorMapping::Compact => 2 * d.iter().filter(|&&a| a).count(),
            };
        }
        let layout = SlotLayout {
            parts: creature.parts.len(),
            joints: creature.joints.len(),
            inputs: input_count,
        };
        let part_names: Vec<&str> = creature.parts.iter().map(|p| p.name.as_str()).collect();
        let joint_names: Vec<&str> = creature.joints.iter().map(|j| j.name.as_str()).collect();
        let slot_names = layout.names(&part_names, &joint_names);
        let frames = task.frames();
        let gait = GaitSpec::new(layout, &plan, task.dt_seconds, task.world.gravity);
        let solved = SolvedCriterion::resolve(
            &task.solved,
            "solved",
            &slot_names,
            task.dt_seconds,
            frames,
            gait,
        )
        .map_err(terr)?;
        let statics = static_boxes(&task.world);
        let tear_distance = plan
            .joints
            .iter()
            .map(|jp| {
                let r = |p: usize| creature.parts[p].shape.bounding_radius() as f32;
                0.05 + 0.5 * (r(jp.parent) + r(jp.child))
            })
            .collect();
        let dt = task.dt_seconds as f32;
        let behaviour = BehaviourSpec::new(layout, &plan, &creature, &controlled);
        let rest = plan.rest_poses();
        let size_m = rest
            .iter()
            .zip(&creature.parts)
            .map(|(pose, part)| {
                let d = pose.translation - rest[0].translation;
                f64::from(d.length()) + part.shape.bounding_radius()
            })
            .fold(0.0, f64::max);
        Ok(LoadedTask {
            inner: Arc::new(TaskModel {
                task,
                creature,
                plan,
                statics,
                sensors,
                input_count,
                controlled,
                output_offsets,
                driven,
                output_count,
                layout,
                slot_names,
                solved,
                frames,
                dt,
                settings: PhysicsSettings::default(),
                tear_distance,
                behaviour,
                gait,
                size_m,
            }),
        })
    }

    /// The same task with different engine settings (for measurements).
    pub fn with_settings(&self, settings: PhysicsSettings) -> LoadedTask {
        let mut model = (*self.inner).clone();
        model.settings = settings;
        LoadedTask {
            inner: Arc::new(model),
        }
    }

    /// What the behaviour descriptor of this task's episodes holds; built
    /// once per task, not per episode.
    pub fn behaviour_spec(&self) -> &BehaviourSpec {
        &self.inner.behaviour
    }

    /// What the gait descriptors of this task's episodes need.
    pub fn gait_spec(&self) -> &GaitSpec {
        &self.inner.gait
    }

    /// Network inputs per frame (the sensors' total width).
    pub fn input_count(&self) -> usize {
        self.inner.input_count
    }
    /// Network outputs per frame (6 per controlled joint, or 2 per controlled DOF).
    pub fn output_count(&self) -> usize {
        self.inner.output_count
    }
    /// Physics steps per episode.
    pub fn frames(&self) -> u32 {
        self.inner.frames
    }
    /// Physics step in seconds.
    pub fn dt(&self) -> f32 {
        self.inner.dt
    }
    /// Slot names in slot order (see `slots.rs`).
    pub fn slot_names(&self) -> &[String] {
        &self.inner.slot_names
    }
    /// The slot layout.
    pub fn slot_layout(&self) -> SlotLayout {
        self.inner.layout
    }
    /// Index of the slot called `name`.
    pub fn slot_index(&self, name: &str) -> Option<usize> {
        self.inner.slot_names.iter().position(|s| s == name)
    }
    /// The task definition.
    pub fn task(&self) -> &TaskDef {
        &self.inner.task
    }
    /// The creature definition.
    pub fn creature(&self) -> &CreatureDef {
        &self.inner.creature
    }
    /// The creature's resolved geometry.
    pub fn body_plan(&self) -> &BodyPlan {
        &self.inner.plan
    }
    /// The solved criterion, resolved.
    pub fn solved_criterion(&self) -> &SolvedCriterion {
        &self.inner.solved
    }
    /// Controlled joint indices in output order.
    pub fn controlled_joints(&self) -> &[usize] {
        &self.inner.controlled
    }
    /// Which axes of the `k`-th controlled joint the network drives.
    pub fn driven_axes(&self, k: usize) -> [bool; 3] {
        self.inner.driven.get(k).copied().unwrap_or([false; 3])
    }
    /// First output index of the `k`-th controlled joint.
    pub fn output_offset(&self, k: usize) -> Option<usize> {
        self.inner.output_offsets.get(k).copied()
    }

    /// Each part's shape, size and colour for the renderer, in pose order.
    pub fn part_shapes(&self) -> Vec<PartShape> {
        self.inner
            .creature
            .parts
            .iter()
            .enumerate()
            .map(|(i, p)| PartShape {
                name: p.name.clone(),
                shape: match p.shape {
                    ShapeDef::Box { size } => ShapeInfo::Box {
                        size: size.map(|s| s as f32),
                    },
                    ShapeDef::Capsule { radius, length } => ShapeInfo::Capsule {
                        radius: radius as f32,
                        length: length as f32,
                    },
                    ShapeDef::Sphere { radius } => ShapeInfo::Sphere {
                        radius: radius as f32,
                    },
                },
                colour: p
                    .colour
                    .clone()
                    .unwrap_or_else(|| DEFAULT_PALETTE[i % DEFAULT_PALETTE.len()].to_string()),
            })
            .collect()
    }

    /// [`Self::part_shapes`] as JSON text.
    pub fn part_shapes_json(&self) -> String {
        serde_json::to_string(&self.part_shapes()).unwrap_or_else(|_| "[]".to_string())
    }

    /// The world's static boxes for the renderer.
    pub fn world_shapes(&self) -> Vec<StaticBoxShape> {
        self.inner.statics.iter().map(|b| b.shape()).collect()
    }
}

/// Per controlled joint (output order), the axes the network drives: every
/// free axis, or for a joint named in `driven_axes` only the listed ones
/// (each must be free; the joint must be controlled).
fn driven_axes(
    task: &TaskDef,
    creature: &CreatureDef,
    plan: &BodyPlan,
    controlled: &[usize],
) -> Result<Vec<[bool; 3]>, Issue> {
    let mut driven: Vec<[bool; 3]> = controlled.iter().map(|&j| plan.joints[j].free).collect();
    let Some(axes) = &task.driven_axes else {
        return Ok(driven);
    };
    for (name, letters) in axes {
        let at = format!("driven_axes.{name}");
        let j = creature.joint_index(name).ok_or_else(|| {
            Issue::new(
                &at,
                format!("creature '{}' has no joint named '{name}'", creature.name),
            )
        })?;
        let k = controlled.iter().position(|&c| c == j).ok_or_else(|| {
            Issue::new(&at, format!("joint '{name}' is not in controlled_joints"))
        })?;
        let mut mask = [false; 3];
        for c in letters.chars() {
            let i = match c {
                'x' => 0,
                'y' => 1,
                _ => 2,
            };
            if !plan.joints[j].free[i] {
                return Err(Issue::new(
                    &at,
                    format!("joint '{name}' does not turn about its {c} axis (a hinge turns about x only)"),
                ));
            }
            mask[i] = true;
        }
        driven[k] = mask;
    }
    Ok(driven)
}
