//! Checking a task's solved criterion while an episode runs: [`SolvedTracker`]
//! sees every frame's slot values without allocating and gives the verdict
//! at the end; [`check_series`] does the same over recorded values.

use super::gait_tracker::{gait_value, Gait, GaitTracker};
use crate::model::{Condition, SolvedCriterion};
use serde::Serialize;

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
    /// Per condition: an `EverAbove` has been met on some frame.
    reached: Vec<bool>,
    frames_seen: u32,
    last_frame: u32,
    gait: GaitTracker,
}

impl SolvedTracker {
    /// A fresh tracker for one episode of `crit`.
    pub fn new(crit: &SolvedCriterion) -> SolvedTracker {
        let n = crit.conditions.len();
        SolvedTracker {
            initial: vec![0.0; n],
            latest: vec![0.0; n],
            last_fail: vec![None; n],
            ever_failed: vec![false; n],
            reached: vec![false; n],
            frames_seen: 0,
            last_frame: 0,
            gait: GaitTracker::new(&crit.gait),
        }
    }

    /// Feeds the slot values of `frame` (0 = before the first step). Allocation-free.
    pub fn observe(&mut self, crit: &SolvedCriterion, frame: u32, slots: &[f64]) {
        let get = |i: usize| slots.get(i).copied().unwrap_or(f64::NAN);
        for (k, c) in crit.conditions.iter().enumerate() {
            let ok = match c {
                &Condition::Hold {
                    slot,
                    other,
                    threshold,
                    ..
                } => {
                    let base = other.map_or(0.0, get);
                    get(slot) >= base + threshold
                }
                &Condition::HoldRange { slot, min, max, .. }
                | &Condition::AlwaysRange { slot, min, max } => {
                    let v = get(slot);
                    v >= min && v <= max
                }
                Condition::EverAbove { slots, threshold } => {
                    // Never a failure: it only has to happen once.
                    if slots.iter().all(|&s| get(s) >= *threshold) {
                        self.reached[k] = true;
                    }
                    true
                }
                &Condition::GainOver {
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
                // Judged on the whole episode in `finish`.
                Condition::Gait { .. } | Condition::FootGait { .. } => true,
            };
            if !ok {
                self.last_fail[k] = Some(frame);
                self.ever_failed[k] = true;
            }
        }
        self.gait.observe(&crit.gait, slots);
        self.frames_seen += 1;
        self.last_frame = frame;
    }

    /// The gait descriptors of the frames seen (`part_names` in creature order).
    pub fn gait(&self, crit: &SolvedCriterion, part_names: &[&str]) -> Gait {
        self.gait.finish(&crit.gait, part_names)
    }

    /// The verdict after the last frame.
    pub fn finish(&self, crit: &SolvedCriterion, completed: bool) -> SolvedOutcome {
        let complete = completed && self.frames_seen > 0 && self.last_frame >= crit.frames;
        let has_gait = crit
            .conditions
            .iter()
            .any(|c| matches!(c, Condition::Gait { .. }));
        let gait = if has_gait {
            self.gait(crit, &[])
        } else {
            Gait::default()
        };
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
                        Condition::AlwaysRange { .. } => !self.ever_failed[k],
                        Condition::GainOver { at_least, .. } => {
                            !self.ever_failed[k] && self.latest[k] - self.initial[k] >= at_least
                        }
                        Condition::EverAbove { .. } => self.reached[k],
                        Condition::Gait { measure, min, max } => {
                            let v = gait_value(measure, &gait);
                            v >= min && v <= max
                        }
                        Condition::FootGait {
                            measure,
                            ref parts,
                            min,
                            max,
                        } => parts.iter().all(|&p| {
                            let v = self.gait.foot_value(&crit.gait, p, measure);
                            v >= min && v <= max
                        }),
                    }
            })
            .collect();
        SolvedOutcome {
            solved: complete && met.iter().all(|m| *m),
            met,
        }
    }
}

/// Checks recorded slot rows (`series.len() = rows × slot_count`, row 0 the
/// initial state, row k the state after step k); `completed` says the
/// episode ran its full length unbroken.
pub fn check_series(crit: &SolvedCriterion, series: &[f64], completed: bool) -> SolvedOutcome {
    let mut t = SolvedTracker::new(crit);
    if crit.slot_count > 0 {
        for (frame, row) in series.chunks_exact(crit.slot_count).enumerate() {
            t.observe(crit, frame as u32, row);
        }
    }
    t.finish(crit, completed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::files::SolvedDef;
    use crate::model::{GaitSpec, SlotLayout};

    /// A layout with no parts: the gait conditions see no feet.
    fn no_gait() -> GaitSpec {
        GaitSpec {
            layout: SlotLayout {
                parts: 0,
                joints: 0,
                inputs: 0,
            },
            dt_s: 0.5,
            gravity_m_s2: 9.81,
            mass_kg: 1.0,
        }
    }

    fn crit(json: &str, frames: u32) -> SolvedCriterion {
        let def: SolvedDef = serde_json::from_str(json).expect("valid json");
        let names: Vec<String> = ["a", "b"].iter().map(|s| s.to_string()).collect();
        SolvedCriterion::resolve(&def, "solved", &names, 0.5, frames, no_gait()).expect("resolves")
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
        assert!(check_series(&c, &rows, true).solved);
        // Fail at frame 7 → not held over frames 7..=10.
        rows[7 * 2] = 0.9;
        assert!(!check_series(&c, &rows, true).solved);
        // An incomplete episode is never solved.
        rows[7 * 2] = 1.5;
        assert!(!check_series(&c, &rows, false).solved);
        assert!(!check_series(&c, &rows[..8 * 2], true).solved);
    }

    #[test]
    fn ranges_and_window_gain() {
        // 4 frames of 0.5 s; windows of 1 s = 2 frames (3..=4).
        let c = crit(
            r#"{"all":[{"type":"hold_between","slot":"a","min":-1,"max":1,"last_seconds":1},{"type":"always_between","slot":"b","min":0,"max":2}]}"#,
            4,
        );
        let rows = [9.0, 1.0, 9.0, 1.0, 0.5, 1.0, -0.5, 2.0, 1.0, 0.0];
        assert_eq!(check_series(&c, &rows, true).met, vec![true, true]);
        let rows = [9.0, 1.0, 9.0, 1.0, 0.5, 1.0, -1.5, 2.0, 1.0, 0.0];
        assert_eq!(check_series(&c, &rows, true).met, vec![false, true]);
        let rows = [9.0, 1.0, 9.0, 3.0, 0.5, 1.0, -0.5, 2.0, 1.0, 0.0];
        assert_eq!(check_series(&c, &rows, true).met, vec![true, false]);
        let g = crit(
            r#"{"all":[{"type":"gain_over","slot":"a","at_least":1,"last_seconds":1}]}"#,
            4,
        );
        // Window starts at frame 2 (value 5): 5 -> 6 is a gain of 1.
        assert!(
            check_series(
                &g,
                &[0.0, 0.0, 4.0, 0.0, 5.0, 0.0, 5.5, 0.0, 6.0, 0.0],
                true
            )
            .solved
        );
        // A big early lunge does not count: 0 -> 5 before the window, then 0.5.
        assert!(
            !check_series(
                &g,
                &[0.0, 0.0, 5.0, 0.0, 5.0, 0.0, 5.2, 0.0, 5.5, 0.0],
                true
            )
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
        let out = check_series(&c, &rows, true);
        assert_eq!(out.met, vec![true, true]);
        let rows = [1.0, 0.5, 2.0, -0.2, 2.5, 0.1, 3.1, 0.0];
        assert_eq!(check_series(&c, &rows, true).met, vec![true, false]);
        let rows = [1.0, 0.5, 2.0, 0.2, 2.5, 0.1, 2.9, 0.0];
        assert_eq!(check_series(&c, &rows, true).met, vec![false, true]);
    }

    #[test]
    fn hold_above_slot_compares_two_slots() {
        let c = crit(
            r#"{"all":[{"type":"hold_above_slot","slot":"a","other":"b","margin":0.1,"last_seconds":0.5}]}"#,
            2,
        );
        assert!(check_series(&c, &[0.0, 0.0, 0.0, 0.0, 1.2, 1.0], true).solved);
        assert!(!check_series(&c, &[0.0, 0.0, 0.0, 0.0, 1.05, 1.0], true).solved);
        // NaN never satisfies a condition.
        assert!(!check_series(&c, &[0.0, 0.0, 0.0, 0.0, f64::NAN, 1.0], true).solved);
    }

    #[test]
    fn ever_above_needs_every_slot_high_on_one_frame() {
        let c = crit(
            r#"{"all":[{"type":"ever_above","slots":["a","b"],"value":1.0}]}"#,
            3,
        );
        // Frame 2: both at least 1 at once (after a and b were high on different frames).
        assert!(check_series(&c, &[0.0, 0.0, 1.5, 0.5, 1.0, 1.2, 0.0, 0.0], true).solved);
        // a and b high, but never together.
        assert!(!check_series(&c, &[0.0, 0.0, 1.5, 0.5, 0.5, 1.5, 0.0, 0.0], true).solved);
        assert!(!check_series(&c, &[0.0, 0.0, 1.5, f64::NAN, 0.5, 1.5, 0.0, 0.0], true).solved);
        let empty: SolvedDef =
            serde_json::from_str(r#"{"all":[{"type":"ever_above","slots":[],"value":1}]}"#)
                .expect("json");
        assert_eq!(
            empty.check("solved", 10.0).unwrap_err().path,
            "solved.all[0].slots"
        );
    }

    #[test]
    fn unknown_slot_is_an_error_with_path() {
        let def: SolvedDef =
            serde_json::from_str(r#"{"all":[{"type":"gain","slot":"zz","at_least":1}]}"#)
                .expect("json");
        let e = SolvedCriterion::resolve(&def, "solved", &["a".to_string()], 0.1, 10, no_gait())
            .unwrap_err();
        assert_eq!(e.path, "solved.all[0].slot");
        assert!(e.reason.contains("'zz'"));
    }
}
