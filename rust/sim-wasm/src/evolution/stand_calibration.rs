//! The *stand* template's start, tipped until standing takes a controller.
//!
//! *Stand* starts dropped and tipped onto one side (40° with four or more
//! legs) so that standing is a recovery. On a rig that holds its rest pose
//! (docs/creatures.md, *Body detail*), holding rest alone rights a wide
//! creature from 40°: the example dog and spider "solved" stand at
//! generation 0, so the template asked nothing and the clip it gave was the
//! rest pose. [`calibrated_stand`] tips the start further, step by step,
//! until neither a brain that does nothing nor any genome of a first
//! generation meets the criterion from it, then [`TIP_MARGIN_DEG`] more.
//! When no tip up to [`MAX_TIP_DEG`] asks for a controller, the default tip
//! is kept and the import says so. (The flat spider righted itself from
//! 85° until its stand asked the body lifted clear of the ground:
//! `TemplateScale::stand_height_m`.)

use super::evolution_loop::{evaluate_genomes, Evolution};
use super::evolution_task::EvolutionTask;
use crate::episode::{run_episode, ConstantBrain};
use crate::files::{CreatureDef, TaskDef};
use crate::model::{
    body_figures, default_stand_tip_deg, task_template_with, BodyPlan, LoadedTask, TaskTemplate,
    TemplateKind, TemplateOptions,
};
use crate::scoring::ProgramScorer;

/// Degrees added to the tip per step, and the most it is raised to.
pub const TIP_STEP_DEG: f64 = 15.0;
/// Degrees past the first tip that asks for a controller (when the tip was
/// raised): at the dog's first, 55°, generation 0 of seed 5 still stood
/// (its pose noise let it fall back onto its feet); at 60° none of ten
/// seeds' did (docs/tasks.md, *A stand the dog learns*).
pub const TIP_MARGIN_DEG: f64 = 5.0;
/// The largest tip tried, degrees (beyond it the creature lies on its side: *stand up*).
pub const MAX_TIP_DEG: f64 = 85.0;
/// Genomes of the first generation probed (its first ones: they are drawn
/// alike, and the whole population would cost the page's import seconds).
pub const FIRST_GENERATION_SAMPLE: usize = 24;
/// Episode seeds (the start's pose noise) each probe runs.
pub const PROBE_SEEDS: [u64; 3] = [1, 2, 3];

/// The calibrated *stand* template.
#[derive(Debug, Clone, PartialEq)]
pub struct CalibratedStand {
    /// The template, started at `tip_deg`.
    pub template: TaskTemplate,
    /// The tip it starts from, degrees.
    pub tip_deg: f64,
    /// `false` when even at [`MAX_TIP_DEG`] it stands without learning.
    pub asks: bool,
    /// Whether the tip was raised from where it started.
    pub raised: bool,
}

impl CalibratedStand {
    /// One line for the import report when the tip was raised or stand asks
    /// little; `None` when the default tip already asks for a controller.
    pub fn summary(&self) -> Option<String> {
        if !self.asks {
            Some(format!(
                "stand template: tipped up to {MAX_TIP_DEG}°, the body still stands without learning (holding rest or at generation 0), so stand asks little of a controller; it starts tipped {}°",
                self.tip_deg
            ))
        } else if self.raised {
            Some(format!(
                "stand template: starts tipped {}°, because from a smaller tip the body stands without learning (holding rest or at generation 0)",
                self.tip_deg
            ))
        } else {
            None
        }
    }
}

/// Whether `task` is met without learning: by a brain that does nothing
/// (holding rest, or a network without connections: every output 0.5) on
/// any of [`PROBE_SEEDS`], or by any of [`FIRST_GENERATION_SAMPLE`] genomes
/// of a first generation (run seed 1, evaluated as a run evaluates it).
fn stands_without_learning(task: &EvolutionTask) -> bool {
    let loaded: &LoadedTask = task.loaded();
    let brains = [
        ConstantBrain::hold_rest(loaded),
        ConstantBrain {
            outputs: vec![0.5; loaded.output_count()],
        },
    ];
    let passive = brains.iter().any(|brain| {
        PROBE_SEEDS.iter().any(|&seed| {
            let mut b = brain.clone();
            let mut scorer = ProgramScorer::new(task.program_arc());
            run_episode(loaded, &mut b, &mut scorer, seed, false).solved
        })
    });
    passive
        || Evolution::new(task.clone(), 1).ok().is_some_and(|e| {
            let genomes = e.population().genomes();
            let sample = &genomes[..genomes.len().min(FIRST_GENERATION_SAMPLE)];
            evaluate_genomes(task, sample, e.evaluation_seed())
                .is_ok_and(|evals| evals.iter().any(|v| v.solved()))
        })
}

/// The *stand* template for `creature`, its start tipped from the default
/// by [`TIP_STEP_DEG`] until a passive brain no longer stands (`options`'
/// own `stand_tip_deg` is where it starts). Errors are the template's.
pub fn calibrated_stand(
    creature: &CreatureDef,
    plan: &BodyPlan,
    options: &TemplateOptions,
) -> Result<CalibratedStand, String> {
    let legs = body_figures(creature, plan, options.feet.as_deref())?.legs();
    let first = options
        .stand_tip_deg
        .unwrap_or_else(|| default_stand_tip_deg(legs));
    let mut tip = first;
    let mut first_template = None;
    loop {
        let (template, task) = stand_at(creature, plan, options, tip)?;
        let first_template = first_template.get_or_insert_with(|| template.clone());
        if !stands_without_learning(&task) {
            if tip > first {
                // Just past the tip the body stops righting itself, the
                // pose noise still lets a lucky episode fall back onto
                // its feet: go a little further when that too asks.
                let beyond = (tip + TIP_MARGIN_DEG).min(MAX_TIP_DEG);
                let (further, task) = stand_at(creature, plan, options, beyond)?;
                if beyond > tip && !stands_without_learning(&task) {
                    return Ok(CalibratedStand {
                        template: further,
                        tip_deg: beyond,
                        asks: true,
                        raised: true,
                    });
                }
            }
            return Ok(CalibratedStand {
                template,
                tip_deg: tip,
                asks: true,
                raised: tip > first,
            });
        }
        if tip >= MAX_TIP_DEG {
            return Ok(CalibratedStand {
                template: first_template.clone(),
                tip_deg: first,
                asks: false,
                raised: false,
            });
        }
        tip = (tip + TIP_STEP_DEG).min(MAX_TIP_DEG);
    }
}

/// The *stand* template started `tip` degrees over, and its task.
fn stand_at(
    creature: &CreatureDef,
    plan: &BodyPlan,
    options: &TemplateOptions,
    tip: f64,
) -> Result<(TaskTemplate, EvolutionTask), String> {
    let o = TemplateOptions {
        stand_tip_deg: Some(tip),
        ..options.clone()
    };
    let template = task_template_with(TemplateKind::Stand, creature, plan, &o)?;
    let def = TaskDef::from_json(&template.json, "stand.task.json").map_err(|e| e.to_string())?;
    let loaded = LoadedTask::new(def, creature.clone()).map_err(|e| e.to_string())?;
    let task = EvolutionTask::new(loaded).map_err(|e| e.to_string())?;
    Ok((template, task))
}

/// The task templates an import writes (CLI `import --task-templates` and
/// the page's `importGltf`): those of [`crate::model::task_templates_with`],
/// in its order, with *stand* [`calibrated_stand`]'s (the default stand is
/// never built), and that calibration's report line.
pub fn import_task_templates(
    creature: &CreatureDef,
    plan: &BodyPlan,
    options: &TemplateOptions,
) -> Result<(Vec<TaskTemplate>, Option<String>), String> {
    let stand = calibrated_stand(creature, plan, options)?;
    let note = stand.summary();
    let templates = TemplateKind::ALL
        .iter()
        .map(|&k| match k {
            TemplateKind::Stand => Ok(stand.template.clone()),
            _ => task_template_with(k, creature, plan, options),
        })
        .collect::<Result<_, _>>()?;
    Ok((templates, note))
}
