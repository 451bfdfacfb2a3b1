//! The `solved` section of a task file as written: conditions on slot names,
//! checked for ranges here; `model::SolvedCriterion` resolves them
//! against a task's slots and `scoring::SolvedTracker` checks them.
//!
//! The typed `solved` criterion of a task:
//!
//! A task is solved when a person watching would agree: the quad bot *stands*
//! (body high over the last 2 s), the spider *walks* (moved 2 m, three body lengths, and
//! never flipped). Such statements are conditions on per-frame slot values
//! (`body.y`, `thorax.up_y`), all of which must hold, and only an episode that
//! ran its full length unbroken can be solved. [`SolvedTracker`] checks them
//! streaming, one frame at a time, without allocating; [`SolvedCriterion::check_series`]
//! does the same over recorded values.

use super::check;
use super::errors::Issue;
use serde::{Deserialize, Serialize};

/// The `solved` section of a task file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolvedDef {
    /// The criterion in words, shown to people.
    #[serde(default)]
    pub description: String,
    /// Conditions that must all hold.
    pub all: Vec<ConditionDef>,
}

/// One condition on slot values (slot names as in `Episode::slot_names`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum ConditionDef {
    /// `slot ≥ value` on every frame of the last `last_seconds`.
    HoldAbove {
        /// Slot name.
        slot: String,
        /// Threshold.
        value: f64,
        /// Window at the end of the episode, seconds.
        last_seconds: f64,
    },
    /// `slot ≥ other + margin` on every frame of the last `last_seconds`.
    HoldAboveSlot {
        /// Slot name.
        slot: String,
        /// The slot it must stay above.
        other: String,
        /// Extra height over `other`.
        #[serde(default)]
        margin: f64,
        /// Window at the end of the episode, seconds.
        last_seconds: f64,
    },
    /// `final − initial ≥ at_least` for the slot.
    Gain {
        /// Slot name.
        slot: String,
        /// Required increase.
        at_least: f64,
    },
    /// `slot ≥ at_least` on every frame of the episode.
    Always {
        /// Slot name.
        slot: String,
        /// Lower bound.
        at_least: f64,
    },
    /// `min ≤ slot ≤ max` on every frame of the last `last_seconds` (e.g. a
    /// raised hand held still: its speed components near 0).
    HoldBetween {
        /// Slot name.
        slot: String,
        /// Lower bound.
        min: f64,
        /// Upper bound.
        max: f64,
        /// Window at the end of the episode, seconds.
        last_seconds: f64,
    },
    /// `min ≤ slot ≤ max` on every frame of the episode (e.g. a walker that
    /// never strays sideways).
    AlwaysBetween {
        /// Slot name.
        slot: String,
        /// Lower bound.
        min: f64,
        /// Upper bound.
        max: f64,
    },
    /// `final − value at the start of the last last_seconds ≥ at_least`:
    /// progress kept up to the end, not one early lunge.
    GainOver {
        /// Slot name.
        slot: String,
        /// Required increase within the window.
        at_least: f64,
        /// Window at the end of the episode, seconds.
        last_seconds: f64,
    },
    /// At some frame every listed slot is at least `value` at once (a jump:
    /// every part's centre high enough that the whole creature is off the ground).
    EverAbove {
        /// Slot names, 1 to [`MAX_EVER_SLOTS`].
        slots: Vec<String>,
        /// Threshold.
        value: f64,
    },
    /// A gait descriptor of the whole episode is at most `value` (e.g. step
    /// frequency ≤ 3 Hz: a walk, not a scurry).
    GaitAtMost {
        /// Which descriptor.
        measure: GaitMeasure,
        /// Upper bound, in the measure's unit.
        value: f64,
    },
    /// A gait descriptor of the whole episode is at least `value`.
    GaitAtLeast {
        /// Which descriptor.
        measure: GaitMeasure,
        /// Lower bound, in the measure's unit.
        value: f64,
    },
    /// Every listed part's own gait measure is at least `value` over the
    /// episode (e.g. each shin steps at least 0.5 times a second: no foot
    /// stays planted and slides while the others walk). A listed part that
    /// never touched the ground counts 0.
    GaitEachFootAtLeast {
        /// Which per-foot descriptor.
        measure: FootMeasure,
        /// Part names, 1 to [`MAX_FOOT_PARTS`].
        parts: Vec<String>,
        /// Lower bound, in the measure's unit.
        value: f64,
    },
    /// Every listed part's own gait measure is at most `value` over the
    /// episode (e.g. no foot steps faster than 3 Hz: a walk, not a scurry,
    /// judged on the feet only, not on a knee or a tail brushing the ground).
    GaitEachFootAtMost {
        /// Which per-foot descriptor.
        measure: FootMeasure,
        /// Part names, 1 to [`MAX_FOOT_PARTS`].
        parts: Vec<String>,
        /// Upper bound, in the measure's unit.
        value: f64,
    },
}

/// A gait descriptor of one foot (`scoring::FootGait`), as
/// `gait_each_foot_at_least` names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FootMeasure {
    /// The foot's touch-downs per second after its first one (Hz).
    StepFrequencyHz,
    /// Fraction of frames the foot touches the world (0…1).
    DutyFactor,
}

impl FootMeasure {
    /// The measure's name as task files write it.
    pub fn name(self) -> &'static str {
        match self {
            FootMeasure::StepFrequencyHz => "step_frequency_hz",
            FootMeasure::DutyFactor => "duty_factor",
        }
    }
}

/// Most parts one `gait_each_foot_at_least` condition may list.
pub const MAX_FOOT_PARTS: usize = 64;

/// A gait descriptor of a whole episode (`scoring::Gait`), as solved
/// conditions name it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GaitMeasure {
    /// Touch-downs per second, the largest over the foot-like parts (Hz).
    StepFrequencyHz,
    /// Fraction of frames a foot touches the world, mean over the feet (0…1).
    DutyFactor,
    /// The root's horizontal displacement over the episode's seconds (m/s).
    #[serde(rename = "mean_speed_m_s")]
    MeanSpeedMS,
    /// Effort / (mass · g · distance), dimensionless; undefined (the
    /// condition fails) when the root moved less than 1 cm.
    CostOfTransport,
    /// Σ |motor torque · joint angular velocity| · dt over the episode (J).
    #[serde(rename = "effort_j")]
    EffortJ,
}

impl GaitMeasure {
    /// The measure's name as task files write it.
    pub fn name(self) -> &'static str {
        match self {
            GaitMeasure::StepFrequencyHz => "step_frequency_hz",
            GaitMeasure::DutyFactor => "duty_factor",
            GaitMeasure::MeanSpeedMS => "mean_speed_m_s",
            GaitMeasure::CostOfTransport => "cost_of_transport",
            GaitMeasure::EffortJ => "effort_j",
        }
    }
}

/// Most slots one `ever_above` condition may list.
pub const MAX_EVER_SLOTS: usize = 64;

impl ConditionDef {
    /// The condition in a few words (`thorax.x gains >= 1.3`), for logs.
    pub fn summary(&self) -> String {
        match self {
            ConditionDef::HoldAbove {
                slot,
                value,
                last_seconds,
            } => format!("{slot} >= {value} over the last {last_seconds} s"),
            ConditionDef::HoldAboveSlot {
                slot,
                other,
                margin,
                last_seconds,
            } => format!("{slot} >= {other} + {margin} over the last {last_seconds} s"),
            ConditionDef::Gain { slot, at_least } => format!("{slot} gains >= {at_least}"),
            ConditionDef::Always { slot, at_least } => format!("{slot} >= {at_least} always"),
            ConditionDef::HoldBetween {
                slot,
                min,
                max,
                last_seconds,
            } => format!("{min} <= {slot} <= {max} over the last {last_seconds} s"),
            ConditionDef::AlwaysBetween { slot, min, max } => {
                format!("{min} <= {slot} <= {max} always")
            }
            ConditionDef::GainOver {
                slot,
                at_least,
                last_seconds,
            } => format!("{slot} gains >= {at_least} in the last {last_seconds} s"),
            ConditionDef::EverAbove { slots, value } => {
                format!("{} >= {value} at once, at some frame", slots.join(", "))
            }
            ConditionDef::GaitAtMost { measure, value } => {
                format!("{} <= {value} over the episode", measure.name())
            }
            ConditionDef::GaitAtLeast { measure, value } => {
                format!("{} >= {value} over the episode", measure.name())
            }
            ConditionDef::GaitEachFootAtLeast {
                measure,
                parts,
                value,
            } => format!(
                "{} >= {value} for each of {} over the episode",
                measure.name(),
                parts.join(", ")
            ),
            ConditionDef::GaitEachFootAtMost {
                measure,
                parts,
                value,
            } => format!(
                "{} <= {value} for each of {} over the episode",
                measure.name(),
                parts.join(", ")
            ),
        }
    }
}

const MAX_CONDITIONS: usize = 32;
const MAX_THRESHOLD: f64 = 1.0e6;

impl SolvedDef {
    pub(crate) fn check(&self, at: &str, episode_s: f64) -> Result<(), Issue> {
        check::text_len(
            &format!("{at}.description"),
            &self.description,
            super::bounds::MAX_DESCRIPTION_LEN,
        )?;
        if self.all.is_empty() {
            return Err(Issue::new(
                format!("{at}.all"),
                "list at least one condition",
            ));
        }
        if self.all.len() > MAX_CONDITIONS {
            return Err(Issue::new(
                format!("{at}.all"),
                format!(
                    "{} conditions; at most {MAX_CONDITIONS} allowed",
                    self.all.len()
                ),
            ));
        }
        for (i, c) in self.all.iter().enumerate() {
            let p = format!("{at}.all[{i}]");
            let window = |w: f64| {
                check::positive(&format!("{p}.last_seconds"), w, 0.0, episode_s, " s").map_err(
                    |e| {
                        Issue::new(
                            e.path,
                            format!("{} (the episode lasts {episode_s} s)", e.reason),
                        )
                    },
                )
            };
            let num = |field: &str, v: f64| {
                check::in_range(
                    &format!("{p}.{field}"),
                    v,
                    -MAX_THRESHOLD,
                    MAX_THRESHOLD,
                    "",
                )
            };
            match c {
                ConditionDef::HoldAbove {
                    value,
                    last_seconds,
                    ..
                } => {
                    num("value", *value)?;
                    window(*last_seconds)?;
                }
                ConditionDef::HoldAboveSlot {
                    margin,
                    last_seconds,
                    ..
                } => {
                    num("margin", *margin)?;
                    window(*last_seconds)?;
                }
                ConditionDef::Gain { at_least, .. } | ConditionDef::Always { at_least, .. } => {
                    num("at_least", *at_least)?;
                }
                ConditionDef::HoldBetween {
                    min,
                    max,
                    last_seconds,
                    ..
                } => {
                    between(&p, *min, *max)?;
                    window(*last_seconds)?;
                }
                ConditionDef::AlwaysBetween { min, max, .. } => between(&p, *min, *max)?,
                ConditionDef::GainOver {
                    at_least,
                    last_seconds,
                    ..
                } => {
                    num("at_least", *at_least)?;
                    window(*last_seconds)?;
                }
                ConditionDef::EverAbove { slots, value } => {
                    num("value", *value)?;
                    if slots.is_empty() || slots.len() > MAX_EVER_SLOTS {
                        return Err(Issue::new(
                            format!("{p}.slots"),
                            format!("{} slots; list 1 to {MAX_EVER_SLOTS}", slots.len()),
                        ));
                    }
                }
                ConditionDef::GaitAtMost { value, .. }
                | ConditionDef::GaitAtLeast { value, .. } => {
                    num("value", *value)?;
                }
                ConditionDef::GaitEachFootAtLeast { parts, value, .. }
                | ConditionDef::GaitEachFootAtMost { parts, value, .. } => {
                    num("value", *value)?;
                    if parts.is_empty() || parts.len() > MAX_FOOT_PARTS {
                        return Err(Issue::new(
                            format!("{p}.parts"),
                            format!("{} parts; list 1 to {MAX_FOOT_PARTS}", parts.len()),
                        ));
                    }
                }
            }
        }
        Ok(())
    }
}

/// Checks a `[min, max]` pair of a condition at path `p`.
fn between(p: &str, min: f64, max: f64) -> Result<(), Issue> {
    for (field, v) in [("min", min), ("max", max)] {
        check::in_range(
            &format!("{p}.{field}"),
            v,
            -MAX_THRESHOLD,
            MAX_THRESHOLD,
            "",
        )?;
    }
    if min > max {
        return Err(Issue::new(
            format!("{p}.min"),
            format!("min {min} is above max {max}"),
        ));
    }
    Ok(())
}
