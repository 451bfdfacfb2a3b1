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

use super::body_plan::BodyPlan;
use crate::files::bounds::MAX_NAME_LEN;
use crate::files::{CreatureDef, TaskDef, TASK_SUFFIX};
use rapier3d::math::Vector;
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
    /// Raise one part (a hand, a leg) high, driving only the joints between
    /// it and the root; the others hold rest.
    Raise,
}

impl TemplateKind {
    /// Every template, in the order the page lists them.
    pub const ALL: [TemplateKind; 4] = [
        TemplateKind::Stand,
        TemplateKind::StandUp,
        TemplateKind::Walk,
        TemplateKind::Raise,
    ];

    /// The suffix of the task name (`figure-stand`).
    pub fn key(self) -> &'static str {
        match self {
            TemplateKind::Stand => "stand",
            TemplateKind::StandUp => "stand-up",
            TemplateKind::Walk => "walk",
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

/// What the templates measure from the rest pose.
struct RestFigures {
    /// Root centre above the ground at rest, m.
    root_height_m: f64,
    /// The root's up axis' vertical component at rest.
    root_up_y: f64,
    /// Largest horizontal extent of the part centres plus their bounding radii, m.
    size_m: f64,
    /// Height of the highest part top above the ground at rest, m.
    height_m: f64,
    /// Each part's centre above the ground at rest, m.
    part_heights_m: Vec<f64>,
}

fn rest_figures(creature: &CreatureDef, plan: &BodyPlan) -> RestFigures {
    let poses = plan.rest_poses();
    let ground = plan.lowest_y(&poses) as f64;
    let part_heights_m: Vec<f64> = poses
        .iter()
        .map(|p| p.translation.y as f64 - ground)
        .collect();
    let root_up_y = poses
        .first()
        .map_or(1.0, |p| (p.rotation * Vector::Y).y as f64);
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    let mut top = 0.0f64;
    for (p, def) in poses.iter().zip(&creature.parts) {
        let r = def.shape.bounding_radius();
        top = top.max(p.translation.y as f64 - ground + r);
        for (k, c) in [p.translation.x as f64, p.translation.z as f64]
            .into_iter()
            .enumerate()
        {
            lo[k] = lo[k].min(c - r);
            hi[k] = hi[k].max(c + r);
        }
    }
    RestFigures {
        root_height_m: part_heights_m.first().copied().unwrap_or(0.0),
        root_up_y,
        size_m: (hi[0] - lo[0]).max(hi[1] - lo[1]).max(0.05),
        height_m: top,
        part_heights_m,
    }
}

/// The part the *raise* template lifts when none is chosen: of the leaf parts
/// at least two joints from the root, the one resting nearest the root's
/// height (a hand rather than the head or a foot; a spider's leg tip), else
/// the nearest leaf.
pub fn default_raise_part(creature: &CreatureDef, plan: &BodyPlan) -> String {
    let f = rest_figures(creature, plan);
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

/// One template for `creature` (`raise_part`: the part *raise* lifts; `None`
/// picks [`default_raise_part`]). Errors name the problem (an unknown part).
pub fn task_template(
    kind: TemplateKind,
    creature: &CreatureDef,
    plan: &BodyPlan,
    raise_part: Option<&str>,
) -> Result<TaskTemplate, String> {
    let f = rest_figures(creature, plan);
    let root = creature.parts[0].name.as_str();
    let name = task_name(&creature.name, kind);
    let h = f.root_height_m;
    let up = mm(0.85 * f.root_up_y);
    let task = match kind {
        TemplateKind::Stand => json!({
            "name": name,
            "description": format!("Hold standing: '{root}' starts {:.2} m above the ground (the rest pose); fitness adds its height times the elapsed time. Generated from the creature's rest pose.", h),
            "creature": creature.name,
            "episode_seconds": 5,
            "population": 60,
            "evaluator": format!("fitness += {root}.y * time"),
            "sensors": [{"type": "walk"}, {"type": "up", "part": root}, {"type": "joint_orientation", "scale": "limits"}],
            "motor_mapping": "paper",
            "solved": {
                "description": format!("Stayed standing: for the last 3 s '{root}' stays at or above 80% of its rest height ({:.3} m) and as upright as at rest (up axis at least 85% as vertical).", mm(0.8 * h)),
                "all": [
                    {"type": "hold_above", "slot": format!("{root}.y"), "value": mm(0.8 * h), "last_seconds": 3},
                    {"type": "hold_above", "slot": format!("{root}.up_y"), "value": up, "last_seconds": 3}
                ]
            }
        }),
        TemplateKind::StandUp => {
            // A creature taller than it is wide (a biped) lies on its front,
            // face down (tilted -90 degrees about its side axis); a wide one
            // (a spider, a quadruped) on its back, legs up (rolled 180).
            let tall = f.height_m > f.size_m;
            let (pitch, roll, lying) = if tall {
                (-90, 0, "on its front (face down)")
            } else {
                (0, 180, "on its back (legs up)")
            };
            // Height alone would pay a creature lifted on its back: where
            // the root's up axis is vertical at rest, only its upright share
            // counts.
            let (evaluator, pays) = if f.root_up_y >= 0.5 {
                (
                    format!("fitness += {root}.y * max(0, {root}.up_y) * time"),
                    "height times how upright it is (its up axis' vertical part, 0 when tipped past horizontal)",
                )
            } else {
                (format!("fitness += {root}.y * time"), "height")
            };
            json!({
                "name": name,
                "description": format!("Stand up from lying {lying}: fitness adds '{root}''s {pays} times the elapsed time, so getting up early pays most. The rest pose has '{root}' {:.2} m above the ground. Generated from the creature's rest pose and shape ({:.2} m tall, {:.2} m wide).", h, f.height_m, f.size_m),
                "creature": creature.name,
                "episode_seconds": 6,
                "population": 60,
                "evaluator": evaluator,
                "sensors": [{"type": "walk"}, {"type": "up", "part": root}, {"type": "height", "part": root, "scale": mm(h.max(0.05))}, {"type": "joint_orientation", "scale": "limits"}],
                "motor_mapping": "paper",
                "start": {"pitch_deg": pitch, "roll_deg": roll},
                "solved": {
                    "description": format!("Stood up: for the last 2 s '{root}' stays at or above 80% of its rest height ({:.3} m) and as upright as at rest (up axis at least 85% as vertical).", mm(0.8 * h)),
                    "all": [
                        {"type": "hold_above", "slot": format!("{root}.y"), "value": mm(0.8 * h), "last_seconds": 2},
                        {"type": "hold_above", "slot": format!("{root}.up_y"), "value": up, "last_seconds": 2}
                    ]
                }
            })
        }
        TemplateKind::Walk => {
            let lane = mm(f.size_m.max(0.5));
            let goal = mm(3.0 * f.size_m);
            json!({
                "name": name,
                "description": format!("Walk forward (+x): fitness adds each frame's forward progress of '{root}' times the elapsed time (the paper's eq. 2); the episode ends when it leaves a {:.2} m wide lane, tips past 60° or drops below half its rest height. Generated from the creature's size ({:.2} m).", 2.0 * lane, f.size_m),
                "creature": creature.name,
                "episode_seconds": 10,
                "population": 80,
                "evaluator": format!("fitness += ({root}.x - last.{root}.x) * time\nend if abs({root}.z) > {lane} or {root}.up_y < {} or {root}.y < {}", mm(0.5 * f.root_up_y), mm(0.5 * h)),
                "sensors": [{"type": "walk"}, {"type": "joint_orientation", "scale": "limits"}],
                "motor_mapping": "paper",
                "solved": {
                    "description": format!("Walked: '{root}' gained {goal} m (three body lengths) in x, still gained a third of that in the last 5 s, and stayed in the lane."),
                    "all": [
                        {"type": "gain", "slot": format!("{root}.x"), "at_least": goal},
                        {"type": "gain_over", "slot": format!("{root}.x"), "at_least": mm(goal / 3.0), "last_seconds": 5},
                        {"type": "always_between", "slot": format!("{root}.z"), "min": -lane, "max": lane}
                    ]
                }
            })
        }
        TemplateKind::Raise => {
            let part = match raise_part {
                Some(p) => p.to_string(),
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
            json!({
                "name": name,
                "description": format!("Raise '{part}': only the joints from the root to it ({}) are driven, the others hold rest; fitness adds its height times the elapsed time. Generated from the creature's rest pose ('{part}' rests {:.2} m high).", chain.join(", "), f.part_heights_m[index]),
                "creature": creature.name,
                "episode_seconds": 5,
                "population": 60,
                "evaluator": format!("fitness += {part}.y * time"),
                "sensors": [{"type": "walk"}, {"type": "joint_orientation", "joints": chain, "scale": "limits"}],
                "controlled_joints": chain,
                "motor_mapping": "paper",
                "solved": {
                    "description": format!("'{part}' held at least {target} m high (a quarter of the creature's size above rest) for the last 2 s, and '{root}' never dropped below half its rest height."),
                    "all": [
                        {"type": "hold_above", "slot": format!("{part}.y"), "value": target, "last_seconds": 2},
                        {"type": "always", "slot": format!("{root}.y"), "at_least": mm(0.5 * h)}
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

/// All four templates for `creature` (see [`task_template`]).
pub fn task_templates(
    creature: &CreatureDef,
    plan: &BodyPlan,
    raise_part: Option<&str>,
) -> Result<Vec<TaskTemplate>, String> {
    TemplateKind::ALL
        .iter()
        .map(|&k| task_template(k, creature, plan, raise_part))
        .collect()
}
