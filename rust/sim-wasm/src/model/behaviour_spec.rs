//! The layout of a task's behaviour descriptor: which slots to read and how
//! to scale them ([`BehaviourSpec`]), built once when the task is loaded.
//! The descriptor itself is computed by `scoring::BehaviourTracker`.
//!
//! Behaviour descriptors are a small vector that says *how* a creature solved its
//! task, so the variety the paper is after can be measured.
//!
//! Fitness says how well a creature did; two champions with equal fitness may
//! stand up in quite different ways (legs splayed or tucked, body tilted,
//! leaning on a knee). The descriptor summarises one episode from its
//! per-frame slot values, components in this order:
//!
//! | component | meaning | unit / range |
//! |---|---|---|
//! | `root.dx`, `root.dz` | final − initial position of the root part on the ground plane | m |
//! | `root.final_y` | final height of the root part's centre | m |
//! | `root.mean_y` | mean height of the root part's centre over the episode | m |
//! | `root.mean_up_y` | mean of the root's local up axis · world up (1 upright, −1 upside down) | −1…1 |
//! | `root.duty` | fraction of frames the root part touches the world (lying on the belly) | 0…1 |
//! | `limbs.duty` | mean over the other parts of the fraction of frames they touch the world (foot-contact duty factor) | 0…1 |
//! | `<joint>.mean_<axis>` | per free axis of each controlled joint: the mean angle, scaled so the lower limit is −1 and the upper +1 | −1…1 |
//!
//! Every component is of order 1, so the plain Euclidean distance between two
//! descriptors (`scoring::distance`) is a fair "how different do they look" measure;
//! the metres matter most in walking tasks, the joint means in standing ones.

use super::body_plan::BodyPlan;
use super::slots::SlotLayout;
use crate::files::CreatureDef;

/// Names of the fixed components, before the per-joint ones.
pub const FIXED_COMPONENTS: [&str; 7] = [
    "root.dx",
    "root.dz",
    "root.final_y",
    "root.mean_y",
    "root.mean_up_y",
    "root.duty",
    "limbs.duty",
];

/// What the gait descriptors need besides the slots: computed once per task.
///
/// Gait descriptors (`scoring::Gait`): for every *foot-like* part (a part
/// other than the root that touches the world at least once in the
/// episode) its step frequency (touch-downs per second) and duty factor
/// (fraction of frames in contact); for the creature its mean speed, its
/// effort and its cost of transport `effort / (mass · g · distance)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitSpec {
    /// Where the part and global slots are.
    pub layout: SlotLayout,
    /// Physics step, s.
    pub dt_s: f64,
    /// Gravity, m/s² (magnitude).
    pub gravity_m_s2: f64,
    /// The creature's mass, kg (Σ density × volume over the parts).
    pub mass_kg: f64,
}

impl GaitSpec {
    /// The gait inputs of a creature with `plan` in a world with `gravity_m_s2`.
    pub(crate) fn new(
        layout: SlotLayout,
        plan: &BodyPlan,
        dt_s: f64,
        gravity_m_s2: f64,
    ) -> GaitSpec {
        let mass_kg = plan
            .parts
            .iter()
            .map(|p| f64::from(p.density) * p.shape.volume_m3())
            .sum();
        GaitSpec {
            layout,
            dt_s,
            gravity_m_s2,
            mass_kg,
        }
    }
}

/// One controlled free axis: its slot and the limits that scale it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct AxisSpec {
    pub(crate) slot: usize,
    pub(crate) lower: f64,
    pub(crate) upper: f64,
}

/// What to read for a task's descriptor; built once per task.
#[derive(Debug, Clone, PartialEq)]
pub struct BehaviourSpec {
    pub(crate) layout: SlotLayout,
    pub(crate) axes: Vec<AxisSpec>,
    names: Vec<String>,
}

impl BehaviourSpec {
    /// The descriptor layout of a task: fixed components, then every free
    /// axis of every `controlled` joint (in output order). Built once, when
    /// the task is loaded.
    pub(crate) fn new(
        layout: SlotLayout,
        plan: &BodyPlan,
        creature: &CreatureDef,
        controlled: &[usize],
    ) -> BehaviourSpec {
        let mut axes = Vec::new();
        let mut names: Vec<String> = FIXED_COMPONENTS.iter().map(|s| s.to_string()).collect();
        for &j in controlled {
            let jp = &plan.joints[j];
            for (i, axis) in ["x", "y", "z"].iter().enumerate() {
                if !jp.free[i] {
                    continue;
                }
                axes.push(AxisSpec {
                    slot: layout.joint_base(j) + i,
                    lower: jp.limits[i][0] as f64,
                    upper: jp.limits[i][1] as f64,
                });
                names.push(format!("{}.mean_{axis}", creature.joints[j].name));
            }
        }
        BehaviourSpec {
            layout,
            axes,
            names,
        }
    }

    /// Number of components.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// Never empty (the fixed components are always there).
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Component names, in descriptor order.
    pub fn names(&self) -> &[String] {
        &self.names
    }
}
