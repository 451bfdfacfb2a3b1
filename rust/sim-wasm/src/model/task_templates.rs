//! Task templates for any creature (an imported one above all): *stand*
//! (hold standing), *stand up* (from lying), *walk forward* and *raise a
//! chosen part*, written as
//! ordinary task files from the creature's rest pose and size, so nobody has
//! to hand-edit slot names or heights before evolving a new model.
//!
//! Heights are measured the way an episode places the creature (its lowest
//! point on the ground at rest); distances scale with the creature's
//! largest horizontal extent. The CLI (`import --task-templates`) and the
//! page (`importGltf`) both call [`task_templates`].

use super::body_figures::body_figures;
use super::body_plan::BodyPlan;
use super::template_scale::{TemplateScale, STAND_CLEARANCE_SHARE, STAND_REST_SHARE};
use super::template_turn::{turn_fields, TURN_SECONDS};
use super::template_walk::{walk_fields, WALK_SECONDS};
use crate::files::bounds::MAX_NAME_LEN;
use crate::files::{CreatureDef, TaskDef, TASK_SUFFIX};
use serde_json::json;

/// Which template.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TemplateKind {
    /// Hold standing: the root's height, for the whole episode.
    Stand,
    /// Stand up from lying: the episode starts with the creature tilted
    /// onto its front (a tall creature) or its back (a wide one).
    StandUp,
    /// Walk forward (+x) in a lane, without falling.
    Walk,
    /// Turn in place a quarter turn to the left and hold the heading.
    Turn,
    /// Raise one part (a hand, a leg) high, driving only the joints between
    /// it and the root; the others hold rest.
    Raise,
}

impl TemplateKind {
    /// Every template, in the order the page lists them.
    pub const ALL: [TemplateKind; 5] = [
        TemplateKind::Stand,
        TemplateKind::StandUp,
        TemplateKind::Walk,
        TemplateKind::Turn,
        TemplateKind::Raise,
    ];

    /// The suffix of the task name (`figure-stand`).
    pub fn key(self) -> &'static str {
        match self {
            TemplateKind::Stand => "stand",
            TemplateKind::StandUp => "stand-up",
            TemplateKind::Walk => "walk",
            TemplateKind::Turn => "turn",
            TemplateKind::Raise => "raise",
        }
    }
}

/// One generated task file.
#[derive(Debug, Clone, PartialEq)]
pub struct TaskTemplate {
    /// Which template.
    pub kind: TemplateKind,
    /// Task name (`<creature>-<kind>`, shortened to fit the name limit).
    pub name: String,
    /// The task file's text (validates with [`TaskDef::from_json`]).
    pub json: String,
}

/// The part the *raise* template lifts when none is chosen: of the leaf parts
/// at least two joints from the root, the one resting nearest the root's
/// height (a hand rather than the head or a foot; a spider's leg tip), else
/// the nearest leaf.
pub fn default_raise_part(creature: &CreatureDef, plan: &BodyPlan) -> String {
    let Ok(f) = body_figures(creature, plan, Some(&[])) else {
        return creature.parts[0].name.clone();
    };
    let depth = |mut part: usize| {
        let mut d = 0;
        while let Some(j) = plan.joints.iter().find(|j| j.child == part) {
            part = j.parent;
            d += 1;
        }
        d
    };
    let leaves: Vec<usize> = (1..creature.parts.len())
        .filter(|&i| !plan.joints.iter().any(|j| j.parent == i))
        .collect();
    let off = |i: usize| (f.part_heights_m[i] - f.root_height_m).abs();
    let nearest = |list: &mut dyn Iterator<Item = usize>| {
        list.min_by(|&a, &b| off(a).total_cmp(&off(b)).then(b.cmp(&a)))
    };
    nearest(&mut leaves.iter().copied().filter(|&i| depth(i) >= 2))
        .or_else(|| nearest(&mut leaves.iter().copied()))
        .map_or_else(
            || creature.parts[0].name.clone(),
            |i| creature.parts[i].name.clone(),
        )
}

/// Numbers in task text as people write them (millimetres for lengths).
fn mm(v: f64) -> f64 {
    (v * 1000.0).round() / 1000.0
}

fn task_name(creature: &str, kind: TemplateKind) -> String {
    let keep = MAX_NAME_LEN - kind.key().len() - 1;
    let base = creature
        .get(..creature.len().min(keep))
        .unwrap_or(creature)
        .trim_end_matches('-');
    format!("{base}-{}", kind.key())
}

/// What the user may choose for the templates.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TemplateOptions {
    /// The part *raise* lifts (`None`: [`default_raise_part`]).
    pub raise_part: Option<String>,
    /// The feet (part names; `None`: detected, see [`body_figures`]).
    pub feet: Option<Vec<String>>,
    /// How far *stand* starts tipped onto its side, degrees (`None`:
    /// [`default_stand_tip_deg`]); the import raises it until holding rest
    /// no longer stands (`evolution::calibrated_stand`).
    pub stand_tip_deg: Option<f64>,
}

/// The tip *stand* starts from unless told: 40° with four or more legs, 15° with fewer.
pub fn default_stand_tip_deg(legs: usize) -> f64 {
    if legs >= 4 {
        40.0
    } else {
        15.0
    }
}

/// One template for `creature` (`raise_part`: the part *raise* lifts; `None`
/// picks [`default_raise_part`]). Errors name the problem (an unknown part).
pub fn task_template(
    kind: TemplateKind,
    creature: &CreatureDef,
    plan: &BodyPlan,
    raise_part: Option<&str>,
) -> Result<TaskTemplate, String> {
    let options = TemplateOptions {
        raise_part: raise_part.map(str::to_string),
        ..TemplateOptions::default()
    };
    task_template_with(kind, creature, plan, &options)
}

/// "standing": the root high and level (and, with feet, every foot down
/// within the last half second): the one predicate the stand templates'
/// fitness pays per frame and their criteria hold.
fn standing(root: &str, feet: &[&str], height: f64, up: f64) -> String {
    let mut text = format!("{root}.y >= {height} and {root}.up_y >= {up}");
    if !feet.is_empty() {
        let since: Vec<String> = feet.iter().map(|n| format!("{n}.since_contact")).collect();
        text.push_str(&format!(" and max({}) <= {FEET_DOWN_S}", since.join(", ")));
    }
    text
}

/// How the stand height was chosen, for the description: 80 % of rest, or
/// (a body resting on its belly) the underside lifted clear of the ground.
fn lift_text(s: &TemplateScale, rest: f64, rest_sole: f64) -> String {
    let (height, leg) = (s.stand_height_m, s.leg_m);
    if s.stand_lifts_body {
        format!(
            ", its underside {:.3} m clear of the ground (at rest it is {:.3} m; {STAND_CLEARANCE_SHARE} of its {leg} m leg is asked)",
            height - (rest - rest_sole),
            rest_sole
        )
    } else {
        format!(
            ", {:.0}% of its {rest:.2} m rest height",
            100.0 * STAND_REST_SHARE
        )
    }
}

/// A foot counts as down when it touched within this many seconds (stand templates).
const FEET_DOWN_S: f64 = 0.5;

/// The stand templates' criterion: [`standing`] on every frame of the last `last` s.
fn standing_conditions(
    root: &str,
    feet: &[&str],
    height: f64,
    up: f64,
    last: f64,
) -> Vec<serde_json::Value> {
    let mut all = vec![
        json!({"type": "hold_above", "slot": format!("{root}.y"), "value": height, "last_seconds": last}),
        json!({"type": "hold_above", "slot": format!("{root}.up_y"), "value": up, "last_seconds": last}),
    ];
    for n in feet {
        all.push(json!({"type": "hold_between", "slot": format!("{n}.since_contact"), "min": 0, "max": FEET_DOWN_S, "last_seconds": last}));
    }
    all
}

/// [`task_template`] with every choice ([`TemplateOptions`]).
pub fn task_template_with(
    kind: TemplateKind,
    creature: &CreatureDef,
    plan: &BodyPlan,
    options: &TemplateOptions,
) -> Result<TaskTemplate, String> {
    let f = body_figures(creature, plan, options.feet.as_deref())?;
    let s = TemplateScale::of(&f);
    let root = creature.parts[0].name.as_str();
    let feet: Vec<&str> = f
        .feet
        .iter()
        .map(|&i| creature.parts[i].name.as_str())
        .collect();
    let feet_text = if feet.is_empty() {
        "no feet found".to_string()
    } else {
        format!("feet {}", feet.join(", "))
    };
    let name = task_name(&creature.name, kind);
    let h = f.root_height_m;
    let up = s.up_y;
    // Effort in body weights lifted one leg length (walk: one metre, the
    // unit of its progress term), so the price means the same on any size;
    // a tenth (a fifth for the walk) of a unit of fitness each: enough to
    // prefer the calmer of two solutions, not so much that doing nothing
    // wins (measured: at a full unit the dog's mean stand fitness was negative).
    let weight = (f.mass_kg * 9.81).max(1e-6);
    let stand_price = mm4(STAND_EFFORT_PRICE / (weight * s.leg_m));
    let stand_height = s.stand_height_m;
    let task = match kind {
        TemplateKind::Stand | TemplateKind::StandUp => {
            let lying = kind == TemplateKind::StandUp;
            let ok = standing(root, &feet, stand_height, up);
            let (episode, last) = if lying { (6, 2.0) } else { (5, 3.0) };
            // A creature taller than it is wide (a biped) lies on its front,
            // face down (tilted -90 degrees about its side axis); a wide one
            // (a spider, a quadruped) on its back, legs up (rolled 180). The
            // stand starts dropped from a fifth of a leg, tipped onto one
            // side (40 degrees with four or more legs, 15 with fewer) with
            // every rest angle off by up to 20 degrees, so standing is a
            // recovery (measured: untipped, the dog's generation 0 already
            // had a genome that met the criterion).
            let tall = f.height_m > f.size_m;
            let tip = options
                .stand_tip_deg
                .unwrap_or_else(|| default_stand_tip_deg(f.legs()));
            let (start, from) = if !lying {
                (
                    json!({"position": [0, mm(0.2 * s.leg_m), 0], "roll_deg": tip, "pose_noise_deg": 20}),
                    format!(
                        "dropped from {:.2} m, tipped {tip}° onto its side, every rest angle off by up to 20°",
                        0.2 * s.leg_m
                    ),
                )
            } else if tall {
                (
                    json!({"pitch_deg": -90, "roll_deg": 0}),
                    "lying on its front (face down)".to_string(),
                )
            } else {
                (
                    json!({"pitch_deg": 0, "roll_deg": 180}),
                    "lying on its back (legs up)".to_string(),
                )
            };
            json!({
                "name": name,
                "description": format!("{}: the creature starts {from}. Fitness adds the elapsed time on every frame it stands ('{root}' at least {stand_height} m high{}, level{}), up to {STAND_WAY_PER_S} per second for height × uprightness on the way, and takes off its effort (joules over body weight × leg). Solved when it stands so for the last {last} s. Generated from the body ({feet_text}; docs/creatures.md, Task templates).",
                    if lying { "Stand up from lying" } else { "Stand" },
                    lift_text(&s, h, f.part_soles_m[0]),
                    if feet.is_empty() { String::new() } else { format!(", every foot down within {FEET_DOWN_S} s") }),
                "creature": creature.name,
                "episode_seconds": episode,
                "population": 60,
                "evaluator": format!("let standing = {ok}\nfitness += (standing ? time : 0) * dt\nfitness += {STAND_WAY_PER_S} * min({root}.y / {}, 1) * max(0, {root}.up_y) * dt   # on the way up\nfitness -= {stand_price} * frame_effort   # effort", mm(h.max(stand_height).max(0.01))),
                "sensors": [{"type": "walk"}, {"type": "up", "part": root}, {"type": "height", "part": root, "scale": mm(h.max(0.05))}, {"type": "joint_orientation", "scale": "limits"}],
                "motor_mapping": "compact",
                "start": start,
                "solved": {
                    "description": format!("Stood: for the last {last} s '{root}' at least {stand_height} m high and level (up axis at least {up} vertical){}.", if feet.is_empty() { String::new() } else { format!(", each foot down within {FEET_DOWN_S} s") }),
                    "all": standing_conditions(root, &feet, stand_height, up, last)
                }
            })
        }
        TemplateKind::Walk => {
            let (evaluator, sensors, description, all) =
                walk_fields(root, &feet, &f, &s, mm4(WALK_EFFORT_PRICE / weight));
            json!({
                "name": name,
                "description": description,
                "creature": creature.name,
                "episode_seconds": WALK_SECONDS,
                "population": 80,
                "evaluator": evaluator,
                "sensors": sensors,
                "motor_mapping": "compact",
                "solved": {
                    "description": format!("Walked: the criterion checks what the fitness pays ({} conditions; see the task description).", all.len()),
                    "all": all
                }
            })
        }
        TemplateKind::Turn => {
            let (evaluator, description, all) = turn_fields(root, &feet, &f, &s, stand_price);
            json!({
                "name": name,
                "description": description,
                "creature": creature.name,
                "episode_seconds": TURN_SECONDS,
                "population": 80,
                "evaluator": evaluator,
                "sensors": [
                    {"type": "walk"},
                    {"type": "up", "part": root},
                    {"type": "forward", "part": root},
                    {"type": "joint_orientation", "scale": "limits"},
                    {"type": "clock", "frequency_hz": s.clock_hz},
                    {"type": "clock", "frequency_hz": s.clock_hz, "phase_deg": 90}
                ],
                "motor_mapping": "compact",
                "solved": {
                    "description": format!("Turned: the criterion checks what the fitness pays ({} conditions; see the task description).", all.len()),
                    "all": all
                }
            })
        }
        TemplateKind::Raise => {
            let part = match &options.raise_part {
                Some(p) => p.clone(),
                None => default_raise_part(creature, plan),
            };
            let Some(index) = creature.part_index(&part) else {
                return Err(format!(
                    "raise template: the creature '{}' has no part named '{part}'",
                    creature.name
                ));
            };
            if index == 0 {
                return Err(format!(
                    "raise template: '{part}' is the root; choose a part hanging from a joint"
                ));
            }
            let mut chain = Vec::new();
            let mut cur = index;
            while let Some(j) = plan.joints.iter().position(|j| j.child == cur) {
                chain.push(creature.joints[j].name.clone());
                cur = plan.joints[j].parent;
            }
            chain.reverse();
            let target = mm(f.part_heights_m[index] + 0.25 * f.size_m.max(h));
            let floor = mm(0.5 * h);
            json!({
                "name": name,
                "description": format!("Raise '{part}': only the joints from the root to it ({}) are driven, the others hold rest. Fitness adds the elapsed time on every frame '{part}' is at least {target} m high (a quarter of the creature's size above its {:.2} m rest height), a little for its height on the way, and takes off the effort; the episode ends if '{root}' drops below half its rest height ({floor} m). Solved when it holds the part there for the last 2 s. Generated from the creature's rest pose.", chain.join(", "), f.part_heights_m[index]),
                "creature": creature.name,
                "episode_seconds": 5,
                "population": 60,
                "evaluator": format!("fitness += ({part}.y >= {target} ? time : 0) * dt\nfitness += 0.1 * min({part}.y / {target}, 1) * dt   # on the way up\nend if {root}.y < {floor}   # the body fell\nfitness -= {stand_price} * frame_effort   # effort"),
                "sensors": [{"type": "walk"}, {"type": "joint_orientation", "joints": chain, "scale": "limits"}],
                "controlled_joints": chain,
                "motor_mapping": "paper",
                "solved": {
                    "description": format!("'{part}' held at least {target} m high for the last 2 s, and '{root}' never below {floor} m."),
                    "all": [
                        {"type": "hold_above", "slot": format!("{part}.y"), "value": target, "last_seconds": 2},
                        {"type": "always", "slot": format!("{root}.y"), "at_least": floor}
                    ]
                }
            })
        }
    };
    let text = serde_json::to_string_pretty(&task).map_err(|e| e.to_string())?;
    // Check it like any task file, so a template that would not load is
    // caught here with the loader's message.
    TaskDef::from_json(&text, &format!("{name}{TASK_SUFFIX}")).map_err(|e| e.to_string())?;
    Ok(TaskTemplate {
        kind,
        name,
        json: text + "\n",
    })
}

/// Stand fitness per second for the root's height share × uprightness,
/// standing or not: the way up pays. At 0.1 the dog tipped onto its side
/// (55°) learned nothing on seeds 2 and 3 in 150 generations (best fitness
/// about 0: a solve came only from an episode whose pose noise let it fall
/// back onto its feet); at 1 it rolls up and is solved at 44 and 17.
const STAND_WAY_PER_S: f64 = 1.0;

/// Share of a unit of stand fitness one body weight lifted one leg length costs.
const STAND_EFFORT_PRICE: f64 = 0.1;
/// Share of a unit of walk fitness one body weight lifted one metre costs.
const WALK_EFFORT_PRICE: f64 = 0.2;

/// Four significant decimals for prices (they can be small).
fn mm4(v: f64) -> f64 {
    let mag = libm::floor(libm::log10(v.abs().max(1e-12)));
    let unit = libm::pow(10.0, mag - 3.0);
    (v / unit).round() * unit
}

/// All four templates for `creature` (see [`task_template`]).
pub fn task_templates(
    creature: &CreatureDef,
    plan: &BodyPlan,
    raise_part: Option<&str>,
) -> Result<Vec<TaskTemplate>, String> {
    let options = TemplateOptions {
        raise_part: raise_part.map(str::to_string),
        ..TemplateOptions::default()
    };
    task_templates_with(creature, plan, &options)
}

/// All four templates with every choice ([`TemplateOptions`]).
pub fn task_templates_with(
    creature: &CreatureDef,
    plan: &BodyPlan,
    options: &TemplateOptions,
) -> Result<Vec<TaskTemplate>, String> {
    TemplateKind::ALL
        .iter()
        .map(|&k| task_template_with(k, creature, plan, options))
        .collect()
}
