//! The grid of a quality-diversity map, resolved against a task: which
//! measure of an episode each axis reads and how it is cut into bins.
//!
//! A task file may set the grid (`variety` section, [`VarietyDef`]); without
//! one, [`MapSpec::for_task`] takes the default that suits every creature:
//! the feet's **duty factor** (0…1: a creature that runs on tiptoe versus
//! one that shuffles with its feet down) against the **body height** (0.5 to
//! 1.5 × the root's rest height above the ground: crouched versus tall), ten
//! bins each. The height range starts at half the rest height, not at the
//! ground: the walk evaluators end an episode when the body drops, so no
//! elite's mean height falls much below that, and bins under it stay empty.

use crate::evolution::Evaluation;
use crate::files::{GaitMeasure, Issue, LoadError, MapAxisDef, VarietyDef};
use crate::model::LoadedTask;
use crate::scoring::gait_value;

/// The measures an axis can read besides a joint's mean angle, with what
/// each means (task files and `npm run map -- --help` list them).
pub const MEASURE_NAMES: [(&str, &str); 8] = [
    (
        "mean_speed_m_s",
        "the root's horizontal travel over the episode's seconds (m/s)",
    ),
    (
        "step_frequency_hz",
        "touch-downs per second of the fastest foot (Hz)",
    ),
    (
        "duty_factor",
        "fraction of frames a foot touches the ground, mean over the feet (0…1)",
    ),
    ("body_height_m", "mean height of the root part's centre (m)"),
    (
        "body_tilt_deg",
        "mean angle between the root's up axis and world up (degrees)",
    ),
    (
        "lateral_drift_m",
        "the root's sideways (z) travel, start to end (m, signed)",
    ),
    (
        "effort_j",
        "Σ |motor torque · joint angular velocity| · dt (J)",
    ),
    (
        "cost_of_transport",
        "effort / (mass · g · distance); undefined when the root barely moved",
    ),
];

/// Index of `root.dz`, `root.mean_y` and `root.mean_up_y` in the behaviour
/// descriptor (`model::FIXED_COMPONENTS`).
const DZ: usize = 1;
const MEAN_Y: usize = 3;
const MEAN_UP_Y: usize = 4;

/// What one axis reads from an evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Measure {
    /// A gait descriptor.
    Gait(GaitMeasure),
    /// `root.mean_y` (m).
    BodyHeight,
    /// `acos(root.mean_up_y)` in degrees.
    BodyTilt,
    /// `root.dz` (m).
    LateralDrift,
    /// A component of the behaviour descriptor (a joint's scaled mean angle).
    Component(usize),
}

/// One resolved axis.
#[derive(Debug, Clone, PartialEq)]
pub struct MapAxis {
    /// The measure's name as the task file writes it.
    pub name: String,
    /// What it reads.
    pub measure: Measure,
    /// Lower edge of the first bin.
    pub min: f64,
    /// Upper edge of the last bin.
    pub max: f64,
    /// Number of bins.
    pub bins: usize,
}

impl MapAxis {
    /// The bin of `value`: values below `min` fall in the first bin, values
    /// at or above `max` in the last; `None` for a non-finite value (an
    /// undefined cost of transport has no place on the map).
    pub fn bin(&self, value: f64) -> Option<usize> {
        if !value.is_finite() {
            return None;
        }
        let t = (value - self.min) / (self.max - self.min);
        let b = (t * self.bins as f64).floor();
        Some(if b < 0.0 {
            0
        } else {
            (b as usize).min(self.bins - 1)
        })
    }

    /// `value` scaled to 0…1 over the axis's range (clamped), for distances.
    pub fn unit(&self, value: f64) -> f64 {
        ((value - self.min) / (self.max - self.min)).clamp(0.0, 1.0)
    }
}

/// The grid of a map over one task.
#[derive(Debug, Clone, PartialEq)]
pub struct MapSpec {
    /// Two or three axes; cell index = Σ bin · (product of the later axes' bins).
    pub axes: Vec<MapAxis>,
}

impl MapSpec {
    /// The task file's grid, or the default one (see the module docs); an
    /// error names the field (`variety.axes[1].measure`) with line:column.
    pub fn for_task(task: &LoadedTask) -> Result<MapSpec, LoadError> {
        let def = match &task.task().variety {
            Some(def) => def.clone(),
            None => default_grid(task),
        };
        MapSpec::resolve(&def, task).map_err(|issue| task.task().source.error(issue))
    }

    /// Resolves `def`'s measure names against `task`'s behaviour descriptor.
    pub fn resolve(def: &VarietyDef, task: &LoadedTask) -> Result<MapSpec, Issue> {
        def.check("variety")?;
        let names = task.behaviour_spec().names();
        let mut axes = Vec::with_capacity(def.axes.len());
        for (i, a) in def.axes.iter().enumerate() {
            let measure = measure_named(&a.measure, names).ok_or_else(|| {
                let fixed: Vec<&str> = MEASURE_NAMES.iter().map(|(n, _)| *n).collect();
                Issue::new(
                    format!("variety.axes[{i}].measure"),
                    format!(
                        "unknown measure '{}'; use one of {}, or a joint's mean angle as in '{}'",
                        a.measure,
                        fixed.join(", "),
                        names
                            .get(crate::model::FIXED_COMPONENTS.len())
                            .map(String::as_str)
                            .unwrap_or("hip.mean_x")
                    ),
                )
            })?;
            axes.push(MapAxis {
                name: a.measure.clone(),
                measure,
                min: a.min,
                max: a.max,
                bins: a.bins as usize,
            });
        }
        Ok(MapSpec { axes })
    }

    /// Number of cells.
    pub fn cells(&self) -> usize {
        self.axes.iter().map(|a| a.bins).product()
    }

    /// The axis values of an evaluation, in axis order.
    pub fn values(&self, e: &Evaluation) -> Vec<f64> {
        self.axes.iter().map(|a| value_of(a.measure, e)).collect()
    }

    /// The cell of axis values, `None` when one is not finite.
    pub fn cell_of(&self, values: &[f64]) -> Option<usize> {
        let mut cell = 0usize;
        for (a, &v) in self.axes.iter().zip(values) {
            cell = cell * a.bins + a.bin(v)?;
        }
        Some(cell)
    }

    /// The bins of cell `cell`, in axis order.
    pub fn bins_of(&self, mut cell: usize) -> Vec<usize> {
        let mut out = vec![0; self.axes.len()];
        for (slot, a) in out.iter_mut().zip(&self.axes).rev() {
            *slot = cell % a.bins;
            cell /= a.bins;
        }
        out
    }

    /// Euclidean distance of two value vectors, each axis scaled to 0…1
    /// over its range (so "0.2 apart" means a fifth of the map's width).
    pub fn distance(&self, a: &[f64], b: &[f64]) -> f64 {
        self.axes
            .iter()
            .zip(a.iter().zip(b))
            .map(|(ax, (x, y))| {
                let d = ax.unit(*x) - ax.unit(*y);
                d * d
            })
            .sum::<f64>()
            .sqrt()
    }

    /// The grid as a task file writes it.
    pub fn to_def(&self) -> VarietyDef {
        VarietyDef {
            axes: self
                .axes
                .iter()
                .map(|a| MapAxisDef {
                    measure: a.name.clone(),
                    min: a.min,
                    max: a.max,
                    bins: a.bins as u32,
                })
                .collect(),
        }
    }
}

fn measure_named(name: &str, components: &[String]) -> Option<Measure> {
    let gait = |m| Some(Measure::Gait(m));
    match name {
        "mean_speed_m_s" => gait(GaitMeasure::MeanSpeedMS),
        "step_frequency_hz" => gait(GaitMeasure::StepFrequencyHz),
        "duty_factor" => gait(GaitMeasure::DutyFactor),
        "effort_j" => gait(GaitMeasure::EffortJ),
        "cost_of_transport" => gait(GaitMeasure::CostOfTransport),
        "body_height_m" => Some(Measure::BodyHeight),
        "body_tilt_deg" => Some(Measure::BodyTilt),
        "lateral_drift_m" => Some(Measure::LateralDrift),
        _ => components
            .iter()
            .enumerate()
            .skip(crate::model::FIXED_COMPONENTS.len())
            .find(|(_, c)| c.as_str() == name)
            .map(|(i, _)| Measure::Component(i)),
    }
}

fn value_of(m: Measure, e: &Evaluation) -> f64 {
    let component = |i: usize| e.behaviour.get(i).copied().unwrap_or(f64::NAN);
    match m {
        Measure::Gait(g) => gait_value(g, &e.gait),
        Measure::BodyHeight => component(MEAN_Y),
        Measure::BodyTilt => libm::acos(component(MEAN_UP_Y).clamp(-1.0, 1.0)).to_degrees(),
        Measure::LateralDrift => component(DZ),
        Measure::Component(i) => component(i),
    }
}

/// The default grid (module docs): duty factor × body height.
fn default_grid(task: &LoadedTask) -> VarietyDef {
    let plan = task.body_plan();
    let rest = plan.rest_poses();
    let root_height = rest
        .first()
        .map(|p| f64::from(p.translation.y - plan.lowest_y(&rest)))
        .filter(|h| h.is_finite() && *h > 0.01)
        .unwrap_or(0.3);
    VarietyDef {
        axes: vec![
            MapAxisDef {
                measure: "duty_factor".into(),
                min: 0.0,
                max: 1.0,
                bins: 10,
            },
            MapAxisDef {
                measure: "body_height_m".into(),
                min: round_down(0.5 * root_height),
                max: round_up(1.5 * root_height),
                bins: 10,
            },
        ],
    }
}

/// `x` rounded up to two significant digits, so a default range reads well.
fn round_up(x: f64) -> f64 {
    let scale = libm::pow(10.0, libm::floor(libm::log10(x)) - 1.0);
    libm::ceil(x / scale) * scale
}

/// `x` rounded down to two significant digits.
fn round_down(x: f64) -> f64 {
    let scale = libm::pow(10.0, libm::floor(libm::log10(x)) - 1.0);
    libm::floor(x / scale) * scale
}
