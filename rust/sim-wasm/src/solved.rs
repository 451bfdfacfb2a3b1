//! The typed `solved` criterion of a task and the code that checks it.
//!
//! A task is solved when a person watching would agree: the quad bot *stands*
//! (body high over the last 2 s), the spider *walks* (moved 2 m, three body lengths, and
//! never flipped). Such statements are conditions on per-frame slot values
//! (`body.y`, `thorax.up_y`), all of which must hold, and only an episode that
//! ran its full length unbroken can be solved. [`SolvedTracker`] checks them
//! streaming, one frame at a time, without allocating; [`SolvedCriterion::check_series`]
//! does the same over recorded values.

use crate::check;
use crate::error::Issue;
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
}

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
            crate::bounds::MAX_DESCRIPTION_LEN,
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

/// A condition resolved against a slot layout.
#[derive(Debug, Clone, PartialEq)]
enum Condition {
    Hold {
        slot: usize,
        other: Option<usize>,
        threshold: f64,
        window_frames: u32,
    },
    Gain {
        slot: usize,
        at_least: f64,
    },
    Always {
        slot: usize,
        at_least: f64,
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
}

/// A solved criterion with slot names resolved to indices.
#[derive(Debug, Clone, PartialEq)]
pub struct SolvedCriterion {
    conditions: Vec<Condition>,
    slot_count: usize,
    frames: u32,
}

impl SolvedCriterion {
    /// Resolves `def` against `slot_names`; `dt_s` and `frames` give the window lengths.
    pub fn resolve(
        def: &SolvedDef,
        at: &str,
        slot_names: &[String],
        dt_s: f64,
        frames: u32,
    ) -> Result<Self, Issue> {
        let find = |i: usize, field: &str, name: &str| {
            slot_names.iter().position(|s| s == name).ok_or_else(|| {
                Issue::new(format!("{at}.all[{i}].{field}"), format!("no slot is named '{name}' (slots are like 'body.y', 'hip.angle_x', 'time')"))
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
                ConditionDef::Gain { slot, at_least } => Condition::Gain {
                    slot: find(i, "slot", slot)?,
                    at_least: *at_least,
                },
                ConditionDef::Always { slot, at_least } => Condition::Always {
                    slot: find(i, "slot", slot)?,
                    at_least: *at_least,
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
            });
        }
        Ok(SolvedCriterion {
            conditions,
            slot_count: slot_names.len(),
            frames,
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

    /// A fresh tracker for one episode.
    pub fn tracker(&self) -> SolvedTracker {
        SolvedTracker {
            initial: vec![0.0; self.conditions.len()],
            latest: vec![0.0; self.conditions.len()],
            last_fail: vec![None; self.conditions.len()],
            ever_failed: vec![false; self.conditions.len()],
            frames_seen: 0,
            last_frame: 0,
        }
    }

    /// Checks recorded slot rows (`series.len() = rows × slot_count`, row 0 the
    /// initial state, row k the state after step k); `completed` says the
    /// episode ran its full length unbroken.
    pub fn check_series(&self, series: &[f64], completed: bool) -> SolvedOutcome {
        let mut t = self.tracker();
        if self.slot_count > 0 {
            for (frame, row) in series.chunks_exact(self.slot_count).enumerate() {
                t.observe(self, frame as u32, row);
            }
        }
        t.finish(self, completed)
    }
}

/// The verdict: whether the task is solved and which conditions held.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct SolvedOutcome {
    /// All conditions held and the episode completed.
    pub solved: bool,
    /// Per condition, in file order.
    pub met: Vec<bool>,
}

/// Streaming state for checking one episode.
#[derive(Debug, Clone)]
pub struct SolvedTracker {
    initial: Vec<f64>,
    latest: Vec<f64>,
    last_fail: Vec<Option<u32>>,
    ever_failed: Vec<bool>,
    frames_seen: u32,
    last_frame: u32,
}

impl SolvedTracker {
    /// Feeds the slot values of `frame` (0 = before the first step). Allocation-free.
    pub fn observe(&mut self, crit: &SolvedCriterion, frame: u32, slots: &[f64]) {
        let get = |i: usize| slots.get(i).copied().unwrap_or(f64::NAN);
        for (k, c) in crit.conditions.iter().enumerate() {
            let ok = match *c {
                Condition::Hold {
                    slot,
                    other,
                    threshold,
                    ..
                } => {
                    let base = other.map_or(0.0, get);
                    get(slot) >= base + threshold
                }
                Condition::Gain { slot, .. } => {
                    let v = get(slot);
                    if self.frames_seen == 0 {
                        self.initial[k] = v;
                    }
                    self.latest[k] = v;
                    v.is_finite()
                }
                Condition::Always { slot, at_least } => get(slot) >= at_least,
                Condition::HoldRange { slot, min, max, .. }
                | Condition::AlwaysRange { slot, min, max } => {
                    let v = get(slot);
                    v >= min && v <= max
                }
                Condition::GainOver {
                    slot,
                    window_frames,
                    ..
                } => {
                    let v = get(slot);
                    if frame <= crit.frames.saturating_sub(window_frames) || self.frames_seen == 0 {
                        // The latest value at or before the window start.
                        self.initial[k] = v;
                    }
                    self.latest[k] = v;
                    v.is_finite()
                }
            };
            if !ok {
                self.last_fail[k] = Some(frame);
                self.ever_failed[k] = true;
            }
        }
        self.frames_seen += 1;
        self.last_frame = frame;
    }

    /// The verdict after the last frame.
    pub fn finish(&self, crit: &SolvedCriterion, completed: bool) -> SolvedOutcome {
        let complete = completed && self.frames_seen > 0 && self.last_frame >= crit.frames;
        let met: Vec<bool> = crit
            .conditions
            .iter()
            .enumerate()
            .map(|(k, c)| {
                complete
                    && match *c {
                        Condition::Hold { window_frames, .. }
                        | Condition::HoldRange { window_frames, .. } => {
                            let window_start = self.last_frame.saturating_sub(window_frames);
                            self.last_fail[k].is_none_or(|f| f <= window_start)
                        }
                        Condition::Gain { at_least, .. } => {
                            !self.ever_failed[k] && self.latest[k] - self.initial[k] >= at_least
                        }
                        Condition::Always { .. } | Condition::AlwaysRange { .. } => {
                            !self.ever_failed[k]
                        }
                        Condition::GainOver { at_least, .. } => {
                            !self.ever_failed[k] && self.latest[k] - self.initial[k] >= at_least
                        }
                    }
            })
            .collect();
        SolvedOutcome {
            solved: complete && met.iter().all(|m| *m),
            met,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn crit(json: &str, frames: u32) -> SolvedCriterion {
        let def: SolvedDef = serde_json::from_str(json).expect("valid json");
        let names: Vec<String> = ["a", "b"].iter().map(|s| s.to_string()).collect();
        SolvedCriterion::resolve(&def, "solved", &names, 0.5, frames).expect("resolves")
    }

    #[test]
    fn hold_above_needs_the_whole_window() {
        // 10 frames of 0.5 s; window 2 s = 4 frames (7..=10).
        let c = crit(
            r#"{"all":[{"type":"hold_above","slot":"a","value":1.0,"last_seconds":2}]}"#,
            10,
        );
        let mut rows = Vec::new();
        for f in 0..=10 {
            rows.extend_from_slice(&[if f >= 7 { 1.5 } else { 0.0 }, 0.0]);
        }
        assert!(c.check_series(&rows, true).solved);
        // Fail at frame 7 → not held over frames 7..=10.
        rows[7 * 2] = 0.9;
        assert!(!c.check_series(&rows, true).solved);
        // An incomplete episode is never solved.
        rows[7 * 2] = 1.5;
        assert!(!c.check_series(&rows, false).solved);
        assert!(!c.check_series(&rows[..8 * 2], true).solved);
    }

    #[test]
    fn ranges_and_window_gain() {
        // 4 frames of 0.5 s; windows of 1 s = 2 frames (3..=4).
        let c = crit(
            r#"{"all":[{"type":"hold_between","slot":"a","min":-1,"max":1,"last_seconds":1},{"type":"always_between","slot":"b","min":0,"max":2}]}"#,
            4,
        );
        let rows = [9.0, 1.0, 9.0, 1.0, 0.5, 1.0, -0.5, 2.0, 1.0, 0.0];
        assert_eq!(c.check_series(&rows, true).met, vec![true, true]);
        let rows = [9.0, 1.0, 9.0, 1.0, 0.5, 1.0, -1.5, 2.0, 1.0, 0.0];
        assert_eq!(c.check_series(&rows, true).met, vec![false, true]);
        let rows = [9.0, 1.0, 9.0, 3.0, 0.5, 1.0, -0.5, 2.0, 1.0, 0.0];
        assert_eq!(c.check_series(&rows, true).met, vec![true, false]);
        let g = crit(
            r#"{"all":[{"type":"gain_over","slot":"a","at_least":1,"last_seconds":1}]}"#,
            4,
        );
        // Window starts at frame 2 (value 5): 5 -> 6 is a gain of 1.
        assert!(
            g.check_series(&[0.0, 0.0, 4.0, 0.0, 5.0, 0.0, 5.5, 0.0, 6.0, 0.0], true)
                .solved
        );
        // A big early lunge does not count: 0 -> 5 before the window, then 0.5.
        assert!(
            !g.check_series(&[0.0, 0.0, 5.0, 0.0, 5.0, 0.0, 5.2, 0.0, 5.5, 0.0], true)
                .solved
        );
        let bad: SolvedDef = serde_json::from_str(
            r#"{"all":[{"type":"always_between","slot":"a","min":2,"max":1}]}"#,
        )
        .expect("json");
        let e = bad.check("solved", 10.0).unwrap_err();
        assert_eq!(e.path, "solved.all[0].min");
    }

    #[test]
    fn gain_and_always() {
        let c = crit(
            r#"{"all":[{"type":"gain","slot":"a","at_least":2},{"type":"always","slot":"b","at_least":0}]}"#,
            3,
        );
        let rows = [1.0, 0.5, 2.0, 0.2, 2.5, 0.1, 3.1, 0.0];
        let out = c.check_series(&rows, true);
        assert_eq!(out.met, vec![true, true]);
        let rows = [1.0, 0.5, 2.0, -0.2, 2.5, 0.1, 3.1, 0.0];
        assert_eq!(c.check_series(&rows, true).met, vec![true, false]);
        let rows = [1.0, 0.5, 2.0, 0.2, 2.5, 0.1, 2.9, 0.0];
        assert_eq!(c.check_series(&rows, true).met, vec![false, true]);
    }

    #[test]
    fn hold_above_slot_compares_two_slots() {
        let c = crit(
            r#"{"all":[{"type":"hold_above_slot","slot":"a","other":"b","margin":0.1,"last_seconds":0.5}]}"#,
            2,
        );
        assert!(c.check_series(&[0.0, 0.0, 0.0, 0.0, 1.2, 1.0], true).solved);
        assert!(
            !c.check_series(&[0.0, 0.0, 0.0, 0.0, 1.05, 1.0], true)
                .solved
        );
        // NaN never satisfies a condition.
        assert!(
            !c.check_series(&[0.0, 0.0, 0.0, 0.0, f64::NAN, 1.0], true)
                .solved
        );
    }

    #[test]
    fn unknown_slot_is_an_error_with_path() {
        let def: SolvedDef =
            serde_json::from_str(r#"{"all":[{"type":"gain","slot":"zz","at_least":1}]}"#)
                .expect("json");
        let e = SolvedCriterion::resolve(&def, "solved", &["a".to_string()], 0.1, 10).unwrap_err();
        assert_eq!(e.path, "solved.all[0].slot");
        assert!(e.reason.contains("'zz'"));
    }
}
