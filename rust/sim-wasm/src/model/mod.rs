//! What a loaded task is: a task file resolved against its creature file into
//! one immutable [`LoadedTask`] (sensors, controlled joints, motor outputs,
//! slot layout and names, body plan, world, physics settings, behaviour
//! descriptor layout, solved criterion), built once per load and shared.
//!
//! The cross-file checks live here: joint and part names, slot names, and
//! the body plan's geometry ([`BodyPlan::of`], reported at the creature
//! file's position). Bringing your own creature is here too: a glTF model
//! through the importer into a validated creature ([`import_creature`]), and
//! task templates for any creature ([`task_templates`]). Native loading of a task by name is here too
//! ([`load_task`]), since its result is a model, not a file.

mod behaviour_spec;
mod body_figures;
mod body_plan;
mod imported;
mod loaded_task;
mod settings;
mod shapes;
mod size_check;
mod slots;
mod solved_criterion;
#[cfg(not(target_arch = "wasm32"))]
mod task_files;
mod task_templates;
mod template_scale;
mod template_turn;
mod template_walk;
mod world;

pub use behaviour_spec::{BehaviourSpec, GaitSpec, FIXED_COMPONENTS};
pub use body_figures::{body_figures, BodyFigures, FOOT_GROUND_SHARE, MIDLINE_SHARE, PAIR_SLANT};
pub use body_plan::{BodyPlan, JointPlan, MotorPlan, PartPlan, Shape};
pub use imported::{
    import_creature, ImportError, ImportFailure, ImportOptions, ImportReport, ImportResult,
    ImportedCreature, PartSource,
};
pub use loaded_task::LoadedTask;
pub(crate) use loaded_task::{Sensor, TaskModel};
pub use settings::{JointBackend, PhysicsSettings};
pub use shapes::{PartShape, ShapeInfo, DEFAULT_PALETTE};
pub use size_check::{kind_size, size_warning, KindSize};
pub use slots::{
    SlotLayout, EFFORT_SLOT, FRAME_EFFORT_SLOT, GLOBAL_SLOTS, JOINT_FIELDS, JOINT_POWER,
    JOINT_TORQUE, PART_FIELDS,
};
pub(crate) use solved_criterion::Condition;
pub use solved_criterion::SolvedCriterion;
#[cfg(not(target_arch = "wasm32"))]
pub use task_files::{load_builtin_task, load_task, load_task_arg, TaskFiles};
pub use task_templates::{
    default_raise_part, default_stand_tip_deg, task_template, task_template_with, task_templates,
    task_templates_with, TaskTemplate, TemplateKind, TemplateOptions,
};
pub use template_scale::{TemplateScale, MAX_STEP_CAP_HZ, MIN_FOOT_STEP_HZ};
pub use template_turn::{TURN_SECONDS, TURN_TARGET_DEG, TURN_TOLERANCE_DEG};
pub use template_walk::WALK_SECONDS;
pub use world::{
    static_boxes, StaticBox, StaticBoxShape, GROUND_HALF_EXTENT_M, GROUND_HALF_THICKNESS_M,
    SLOPE_THICKNESS_M,
};
