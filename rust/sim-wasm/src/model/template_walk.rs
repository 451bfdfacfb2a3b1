//! The *walk forward* template: the lessons of the walk challenges
//! (docs/tasks.md, `quadbot-walk`) written for any body's feet and size.
//!
//! The fitness pays what a person keeps (forward progress, ten times over
//! while the body is up and level; a step of every foot; feet in the air
//! rather than dragged) and prices what they would throw away: a touch-down
//! after too short a flight or a lift-off after too short a stance (a
//! chattering foot or a scurry: no foot that avoids both steps faster than
//! the cap), a foot planted too long, and the effort. The episode ends on
//! a hop, a leg held up, a body down or tilted, or leaving the lane: each of
//! those is a condition of the criterion, which checks exactly what the
//! fitness pays. A creature without feet (a snake) gets a crawl: progress,
//! lane and effort only, and the description says so.

use super::body_figures::BodyFigures;
use super::template_scale::{TemplateScale, MIN_FOOT_STEP_HZ};
use serde_json::{json, Value};

/// Simulated seconds of a walk episode.
pub const WALK_SECONDS: f64 = 10.0;
/// The share of the distance still asked in the last 5 s (kept walking).
const LATE_SHARE: f64 = 0.4;

/// `f(foot)` for every foot joined by `sep` (`+`, `, `).
fn each(feet: &[&str], sep: &str, f: impl Fn(&str) -> String) -> String {
    feet.iter().map(|n| f(n)).collect::<Vec<_>>().join(sep)
}

/// Evaluator lines that define `taps` (touch-downs after less than
/// [`TemplateScale::min_phase_s`] in the air) and `flicks` (lift-offs after
/// less than that on the ground) and price both: a chattering foot, or a
/// scurry (a foot that avoids both steps at most at the cap). None without feet.
pub fn chatter_lines(feet: &[&str], s: &TemplateScale) -> Vec<String> {
    if feet.is_empty() {
        return Vec::new();
    }
    let ph = s.min_phase_s;
    let taps = each(feet, " + ", |n| {
        format!("({n}.contact > last.{n}.contact and last.{n}.since_contact < {ph})")
    });
    let flicks = each(feet, " + ", |n| {
        format!("({n}.contact < last.{n}.contact and last.{n}.contact_seconds < {ph})")
    });
    vec![
        format!("let taps = {taps}   # touch-downs after less than {ph} s in the air"),
        format!("let flicks = {flicks}   # lift-offs after less than {ph} s on the ground"),
        format!(
            "fitness -= {} * (taps + flicks)   # a chattering foot or a scurry",
            s.chatter_price
        ),
    ]
}

/// Evaluator lines that define `downs` (touch-downs this frame), the
/// chatter price ([`chatter_lines`]) and pay [`TemplateScale::step_bonus`]
/// per touch-down that is not a tap: a step of every foot pays (walk and
/// turn). None without feet.
pub fn step_lines(feet: &[&str], s: &TemplateScale) -> Vec<String> {
    if feet.is_empty() {
        return Vec::new();
    }
    let downs = each(feet, " + ", |n| format!("({n}.contact > last.{n}.contact)"));
    let mut lines = vec![format!("let downs = {downs}   # touch-downs this frame")];
    lines.extend(chatter_lines(feet, s));
    lines.push(format!(
        "fitness += {} * (downs - taps)   # a step of every foot pays",
        s.step_bonus
    ));
    lines
}

/// The evaluator line that defines `walking`: up (the `up` the line before
/// defines), level and a foot down (touched within the hop time). Progress
/// pays fully only then, so a leap earns nothing (walk and turn). `feet`
/// must not be empty.
pub fn foot_down_line(feet: &[&str], s: &TemplateScale) -> String {
    let since = each(feet, ", ", |n| format!("{n}.since_contact"));
    format!(
        "let walking = up and min({since}) < {}   # up, level and a foot down",
        s.hop_s
    )
}

/// Evaluator lines that add `progress` times `factors` (`"full : else"`):
/// the full factor while `walking` ([`foot_down_line`]), or while `up` for
/// a body without feet; `comment` ends the line.
pub fn paid_progress(
    feet: &[&str],
    s: &TemplateScale,
    progress: &str,
    factors: &str,
    comment: &str,
) -> Vec<String> {
    if feet.is_empty() {
        return vec![format!("fitness += {progress} * (up ? {factors}){comment}")];
    }
    vec![
        foot_down_line(feet, s),
        format!("fitness += {progress} * (walking ? {factors}){comment}"),
    ]
}

/// The walk task's evaluator, sensors and solved criterion for `root` and
/// `feet` (names), as JSON fields to merge into the task.
pub fn walk_fields(
    root: &str,
    feet: &[&str],
    f: &BodyFigures,
    s: &TemplateScale,
    effort_price: f64,
) -> (String, Value, String, Vec<Value>) {
    let goal = (s.walk_speed_m_s * WALK_SECONDS * 1000.0).round() / 1000.0;
    let late = (goal * LATE_SHARE * 1000.0).round() / 1000.0;
    let tip = (0.5 * f.root_up_y * 1000.0).round() / 1000.0;
    let (uh, uy, lane, ph) = (s.up_height_m, s.up_y, s.lane_half_m, s.min_phase_s);
    let top = s.leap_height_m;
    let mut ev = vec![format!(
        "let up = {root}.y > {uh} and {root}.y < {top} and {root}.up_y > {uy}   # standing (not in the air), level"
    )];
    // A leap in the first second (before a hop ends the episode) would
    // otherwise pay ten times over: the dog with knees learned to jump
    // 0.5 m and stop, and never walked.
    ev.extend(paid_progress(
        feet,
        s,
        &format!("({root}.x - last.{root}.x)"),
        "10 : 1",
        "",
    ));
    let mut all = vec![
        json!({"type": "gain", "slot": format!("{root}.x"), "at_least": goal}),
        json!({"type": "gain_over", "slot": format!("{root}.x"), "at_least": late, "last_seconds": 5}),
        json!({"type": "always_between", "slot": format!("{root}.z"), "min": -lane, "max": lane}),
        json!({"type": "hold_between", "slot": format!("{root}.y"), "min": uh, "max": top, "last_seconds": WALK_SECONDS - 1.0}),
        json!({"type": "hold_above", "slot": format!("{root}.up_y"), "value": uy, "last_seconds": WALK_SECONDS - 1.0}),
    ];
    let gait_text = if feet.is_empty() {
        "It has no feet (no paired parts rest on the ground), so this is a crawl: only progress, the lane and effort count.".to_string()
    } else {
        let air = each(feet, " + ", |n| format!("(1 - {n}.contact)"));
        let since = each(feet, ", ", |n| format!("{n}.since_contact"));
        let planted = each(feet, " + ", |n| {
            format!("max(0, {n}.contact_seconds - {})", s.planted_s)
        });
        ev.extend(step_lines(feet, s));
        ev.extend([
            match s.carry_height_m {
                None => format!(
                    "fitness += {} * ({air}) * dt   # feet in the air, not dragged",
                    s.air_bonus
                ),
                Some(carry) => format!(
                    "fitness += ({root}.y > {carry} ? {} : 0) * ({air}) * dt   # feet in the air while the body is carried, not dragged",
                    s.air_bonus
                ),
            },
            format!(
                "end if time > 1 and min({since}) > {}   # a hop or a leap",
                s.hop_s
            ),
            format!(
                "end if time > 1 and max({since}) > {}   # a leg held up",
                s.leg_up_s
            ),
        ]);
        ev.push("end if time > 1 and not up   # fell, crouched, tilted or leapt".to_string());
        ev.push(format!(
            "fitness -= {} * dt * ({planted})   # a foot planted too long",
            s.air_bonus
        ));
        let parts: Vec<&str> = feet.to_vec();
        all.push(json!({"type": "gait_each_foot_at_most", "measure": "step_frequency_hz", "parts": parts, "value": s.step_cap_hz}));
        all.push(json!({"type": "gait_each_foot_at_least", "measure": "step_frequency_hz", "parts": parts, "value": MIN_FOOT_STEP_HZ}));
        for n in feet {
            all.push(json!({"type": "hold_between", "slot": format!("{n}.since_contact"), "min": 0, "max": s.leg_up_s, "last_seconds": WALK_SECONDS - 1.0}));
        }
        format!(
            "Feet: {} ({} legs, {:.2} m long). Fitness adds {} per step of any foot, {} per second each foot is in the air{}, takes {} off a touch-down after less than {ph} s in the air or a lift-off after less than {ph} s on the ground (a chattering foot, a scurry: no foot steps faster than {} Hz without paying), and {} per second per second a foot stands beyond {} s. The episode ends, after the first second, when no foot has touched for {} s (a hop), a foot has been up {} s, or the body is down, tilted or in the air. Inputs include a {} Hz clock (sine and cosine) to step to.",
            feet.join(", "),
            feet.len(),
            s.leg_m,
            s.step_bonus,
            s.air_bonus,
            s.carry_height_m.map_or_else(String::new, |c| format!(
                " while '{root}' is above {c} m (halfway up from rest to standing: lying on its belly, a body lifts its feet for free)"
            )),
            s.chatter_price,
            s.step_cap_hz,
            s.air_bonus,
            s.planted_s,
            s.hop_s,
            s.leg_up_s,
            s.clock_hz
        )
    };
    ev.push(format!(
        "end if abs({root}.z) > {lane} or {root}.up_y < {tip}   # left the lane or tipped over"
    ));
    ev.push(format!(
        "fitness -= {effort_price} * frame_effort   # effort, in body weights lifted a metre"
    ));
    let description = format!(
        "Walk forward (+x) along a {:.2} m lane: fitness adds each frame's forward progress of '{root}', ten times over while it is up (above {uh} m, 70% of rest, and below {top} m, rest + half a leg: higher is a leap) and level{}; takes off the effort (joules over body weight). {gait_text} Solved: {goal} m gained in {WALK_SECONDS} s (Froude-scaled speed {} m/s), {late} m of it in the last 5 s, in the lane, up and level from 1 s on{}. Generated from the body's size (docs/creatures.md, Task templates).",
        2.0 * lane,
        if feet.is_empty() {
            ""
        } else {
            " with a foot down (a leap pays once over)"
        },
        s.walk_speed_m_s,
        if feet.is_empty() {
            String::new()
        } else {
            format!(
                ", every foot stepping between {MIN_FOOT_STEP_HZ} and {} Hz",
                s.step_cap_hz
            )
        }
    );
    let sensors = json!([
        {"type": "walk"},
        {"type": "joint_orientation", "scale": "limits"},
        {"type": "clock", "frequency_hz": s.clock_hz},
        {"type": "clock", "frequency_hz": s.clock_hz, "phase_deg": 90}
    ]);
    (ev.join("\n"), sensors, description, all)
}
