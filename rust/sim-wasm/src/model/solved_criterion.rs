//! A task's solved criterion resolved against its slot layout: the
//! conditions of the task file's `solved` section with slot names turned into
//! indices and windows into frames, so checking them per frame is cheap
//! (`scoring::SolvedTracker`).

use super::behaviour_spec::GaitSpec;
use crate::files::{ConditionDef, FootMeasure, GaitMeasure, Issue, SolvedDef};

/// A condition resolved against a slot layout. The file's `gain` and
/// `always` are special cases: a `GainOver` whose window is the whole
/// episode and an `AlwaysRange` without an upper end.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Condition {
    Hold {
        slot: usize,
        other: Option<usize>,
        threshold: f64,
        window_frames: u32,
    },
    HoldRange {
        slot: usize,
        min: f64,
        max: f64,
        window_frames: u32,
    },
    AlwaysRange {
        slot: usize,
        min: f64,
        max: f64,
    },
    GainOver {
        slot: usize,
        at_least: f64,
        window_frames: u32,
    },
    /// Every listed slot `>= threshold` on one same frame, at least once.
    EverAbove {
        slots: Vec<usize>,
        threshold: f64,
    },
    /// A gait descriptor of the whole episode within `[min, max]`.
    Gait {
        measure: GaitMeasure,
        min: f64,
        max: f64,
    },
    /// Each listed part's (by index) own gait measure within `[min, max]`.
    FootGait {
        measure: FootMeasure,
        parts: Vec<usize>,
        min: f64,
        max: f64,
    },
}

/// A solved criterion with slot names resolved to indices.
#[derive(Debug, Clone, PartialEq)]
pub struct SolvedCriterion {
    pub(crate) conditions: Vec<Condition>,
    pub(crate) slot_count: usize,
    pub(crate) frames: u32,
    /// What the gait conditions need besides the slots.
    pub(crate) gait: GaitSpec,
}

impl SolvedCriterion {
    /// Resolves `def` against `slot_names`; `dt_s` and `frames` give the
    /// window lengths, `gait` the creature's mass and layout for the gait
    /// conditions.
    pub fn resolve(
        def: &SolvedDef,
        at: &str,
        slot_names: &[String],
        dt_s: f64,
        frames: u32,
        gait: GaitSpec,
    ) -> Result<Self, Issue> {
        let find = |i: usize, field: &str, name: &str| {
            slot_names.iter().position(|s| s == name).ok_or_else(|| {
                Issue::new(format!("{at}.all[{i}].{field}"), format!("no slot is named '{name}' (slots are like 'body.y', 'hip.angle_x', 'time')"))
            })
        };
        // A part's slots are named `<part>.<field>`, the part's first slot at `part_base`.
        let part = |i: usize, k: usize, name: &str| {
            (0..gait.layout.parts)
                .find(|&p| {
                    slot_names
                        .get(gait.layout.part_base(p))
                        .and_then(|s| s.strip_prefix(name))
                        .is_some_and(|rest| rest.starts_with('.'))
                })
                .ok_or_else(|| {
                    Issue::new(
                        format!("{at}.all[{i}].parts[{k}]"),
                        format!("no part is named '{name}'"),
                    )
                })
        };
        let window = |s: f64| ((s / dt_s).round() as u32).clamp(1, frames.max(1));
        let mut conditions = Vec::with_capacity(def.all.len());
        for (i, c) in def.all.iter().enumerate() {
            conditions.push(match c {
                ConditionDef::HoldAbove {
                    slot,
                    value,
                    last_seconds,
                } => Condition::Hold {
                    slot: find(i, "slot", slot)?,
                    other: None,
                    threshold: *value,
                    window_frames: window(*last_seconds),
                },
                ConditionDef::HoldAboveSlot {
                    slot,
                    other,
                    margin,
                    last_seconds,
                } => Condition::Hold {
                    slot: find(i, "slot", slot)?,
                    other: Some(find(i, "other", other)?),
                    threshold: *margin,
                    window_frames: window(*last_seconds),
                },
                // A gain over the whole episode: the window starts at frame 0.
                ConditionDef::Gain { slot, at_least } => Condition::GainOver {
                    slot: find(i, "slot", slot)?,
                    at_least: *at_least,
                    window_frames: frames,
                },
                // At least a value, always: a range without an upper end.
                ConditionDef::Always { slot, at_least } => Condition::AlwaysRange {
                    slot: find(i, "slot", slot)?,
                    min: *at_least,
                    max: f64::INFINITY,
                },
                ConditionDef::HoldBetween {
                    slot,
                    min,
                    max,
                    last_seconds,
                } => Condition::HoldRange {
                    slot: find(i, "slot", slot)?,
                    min: *min,
                    max: *max,
                    window_frames: window(*last_seconds),
                },
                ConditionDef::AlwaysBetween { slot, min, max } => Condition::AlwaysRange {
                    slot: find(i, "slot", slot)?,
                    min: *min,
                    max: *max,
                },
                ConditionDef::GainOver {
                    slot,
                    at_least,
                    last_seconds,
                } => Condition::GainOver {
                    slot: find(i, "slot", slot)?,
                    at_least: *at_least,
                    window_frames: window(*last_seconds),
                },
                ConditionDef::EverAbove { slots, value } => Condition::EverAbove {
                    slots: slots
                        .iter()
                        .enumerate()
                        .map(|(k, s)| find(i, &format!("slots[{k}]"), s))
                        .collect::<Result<_, _>>()?,
                    threshold: *value,
                },
                ConditionDef::GaitAtMost { measure, value } => Condition::Gait {
                    measure: *measure,
                    min: f64::NEG_INFINITY,
                    max: *value,
                },
                ConditionDef::GaitAtLeast { measure, value } => Condition::Gait {
                    measure: *measure,
                    min: *value,
                    max: f64::INFINITY,
                },
                ConditionDef::GaitEachFootAtLeast {
                    measure,
                    parts,
                    value,
                }
                | ConditionDef::GaitEachFootAtMost {
                    measure,
                    parts,
                    value,
                } => {
                    let at_most = matches!(c, ConditionDef::GaitEachFootAtMost { .. });
                    Condition::FootGait {
                        measure: *measure,
                        parts: parts
                            .iter()
                            .enumerate()
                            .map(|(k, n)| part(i, k, n))
                            .collect::<Result<_, _>>()?,
                        min: if at_most { f64::NEG_INFINITY } else { *value },
                        max: if at_most { *value } else { f64::INFINITY },
                    }
                }
            });
        }
        Ok(SolvedCriterion {
            conditions,
            slot_count: slot_names.len(),
            frames,
            gait,
        })
    }

    /// Number of conditions.
    pub fn len(&self) -> usize {
        self.conditions.len()
    }

    /// Whether there are no conditions (never true for a loaded task).
    pub fn is_empty(&self) -> bool {
        self.conditions.is_empty()
    }
}
