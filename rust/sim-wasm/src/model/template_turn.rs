//! The *turn in place* template: yaw a quarter turn to the left (+90°
//! about y, so the root's forward axis ends pointing along −z) and hold
//! that heading, stepping, without leaving a small circle around the
//! start, falling or tipping.
//!
//! The heading is read from the root's forward axis (`fwd_z = −sin yaw`
//! for a level body): facing within [`TURN_TOLERANCE_DEG`] of the target
//! means `fwd_z ≤ −cos(tolerance)`. The fitness pays the elapsed time on
//! every frame the body faces so, is up and level (the same predicate the
//! criterion holds over the last seconds), the turn made on the way as the
//! walk pays progress (ten for the quarter turn, with a foot down), a step
//! of any foot, and prices a chattering foot (the walk's lesson: no
//! vibrating shuffle) and the effort; the criterion also asks every foot to
//! step ([`TURN_FOOT_STEP_HZ`]: no feet skated round). Leaving the circle,
//! a body down or tilted, end the episode: each of those is a condition of
//! the criterion too.

use super::body_figures::BodyFigures;
use super::template_scale::TemplateScale;
use super::template_walk::{paid_progress, step_lines};
use serde_json::{json, Value};

/// Simulated seconds of a turn episode.
pub const TURN_SECONDS: f64 = 8.0;
/// The heading asked for, degrees to the left (about +y).
pub const TURN_TARGET_DEG: f64 = 90.0;
/// How far from the target heading still counts as facing it, degrees.
pub const TURN_TOLERANCE_DEG: f64 = 25.0;
/// Each foot steps at least this often over a turn, Hz: two touch-downs in
/// its 8 s. A quadruped that pivots on planted feet skates them round (the
/// dog's first solved turns had duty factors of 0.9 to 0.95), which an
/// animator throws away.
pub const TURN_FOOT_STEP_HZ: f64 = 0.25;
/// The heading is held over the last this many seconds.
const HOLD_S: f64 = 3.0;

fn r3(v: f64) -> f64 {
    (v * 1000.0).round() / 1000.0
}

/// The turn task's evaluator, description and solved conditions for `root`
/// and `feet`, scaled by `s`; `effort_price` per joule.
pub fn turn_fields(
    root: &str,
    feet: &[&str],
    f: &BodyFigures,
    s: &TemplateScale,
    effort_price: f64,
) -> (String, String, Vec<Value>) {
    let facing = r3(-libm::cos(TURN_TOLERANCE_DEG.to_radians()));
    // "In place": the root stays within half a body size (at least a leg) of the start.
    let radius = r3((0.5 * f.size_m).max(s.leg_m));
    let (uh, uy) = (s.up_height_m, s.up_y);
    let mut ev = vec![
        format!("let up = {root}.y > {uh} and {root}.up_y > {uy}   # standing, level"),
        format!("let facing = {root}.fwd_z <= {facing} and up   # within {TURN_TOLERANCE_DEG}° of a quarter turn left"),
        format!("fitness += (facing ? time : 0) * dt"),
    ];
    // The turn made on the way pays like a walk's progress: ten for the
    // quarter turn (fwd_z from 0 to -1), and only with a foot down, so a
    // leap that spins the body earns nothing (the walk's lesson). The old
    // 0.1 per second of heading left the quarter turn worth under one.
    ev.extend(paid_progress(
        feet,
        s,
        &format!("10 * (last.{root}.fwd_z - {root}.fwd_z)"),
        "1 : 0",
        "   # the turn made on the way",
    ));
    ev.extend(step_lines(feet, s));
    ev.push("end if time > 1 and not up   # fell, crouched or tilted".to_string());
    ev.push(format!(
        "end if abs({root}.x) > {radius} or abs({root}.z) > {radius}   # walked away: not in place"
    ));
    ev.push(format!(
        "fitness -= {effort_price} * frame_effort   # effort"
    ));
    let after_first = TURN_SECONDS - 1.0;
    let mut all = vec![
        json!({"type": "hold_between", "slot": format!("{root}.fwd_z"), "min": -1.01, "max": facing, "last_seconds": HOLD_S}),
        json!({"type": "hold_above", "slot": format!("{root}.y"), "value": uh, "last_seconds": after_first}),
        json!({"type": "hold_above", "slot": format!("{root}.up_y"), "value": uy, "last_seconds": after_first}),
        json!({"type": "always_between", "slot": format!("{root}.x"), "min": -radius, "max": radius}),
        json!({"type": "always_between", "slot": format!("{root}.z"), "min": -radius, "max": radius}),
    ];
    if !feet.is_empty() {
        all.push(json!({"type": "gait_each_foot_at_least", "measure": "step_frequency_hz", "parts": feet, "value": TURN_FOOT_STEP_HZ}));
    }
    let chatter = if feet.is_empty() {
        String::new()
    } else {
        format!(
            " Adds {} per step of any foot and takes {} off a touch-down after less than {ph} s in the air or a lift-off after less than {ph} s on the ground (a chattering foot: turning by vibration, not by steps).",
            s.step_bonus,
            s.chatter_price,
            ph = s.min_phase_s
        )
    };
    let description = format!(
        "Turn in place: a quarter turn to the left ({TURN_TARGET_DEG}°, '{root}''s forward axis from +x to −z), held. Fitness adds the elapsed time on every frame it faces within {TURN_TOLERANCE_DEG}° of that heading while up (above {uh} m, 70% of rest) and level, 10 for the whole quarter turn made on the way (while up and level{}), and takes off the effort.{chatter} The episode ends, after the first second, when the body is down or tilted, and when '{root}' leaves a {radius} m square around the start. Solved: facing so for the last {HOLD_S} s, up and level from 1 s on, never out of the square{}. Generated from the body's size (docs/creatures.md, Task templates).",
        if feet.is_empty() { "" } else { ", with a foot down" },
        if feet.is_empty() {
            String::new()
        } else {
            format!(", every foot stepping at least {TURN_FOOT_STEP_HZ} Hz (two steps; no feet skated round)")
        }
    );
    (ev.join("\n"), description, all)
}
