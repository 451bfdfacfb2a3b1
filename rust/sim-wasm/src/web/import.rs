//! Bring your own creature: `importGltf` runs the importer on a dropped
//! model (in the page's import worker, never on the main thread) and returns
//! everything the panel shows. Thin: the work is in
//! `crate::episode::import_with_detail` (the creature, its body detail and
//! rest-pose warning) and `crate::evolution::import_task_templates`.

use super::convert::js;
use crate::episode::{import_with_detail, DetailedImport};
use crate::evolution::import_task_templates;
use crate::files::TaskDef;
use crate::model::{
    body_figures, default_raise_part, size_warning, ImportOptions, LoadedTask, TemplateOptions,
};
use serde::Deserialize;
use wasm_bindgen::prelude::*;

/// The panel's options (every field optional; the importer's defaults otherwise).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase")]
struct PageImportOptions {
    name: Option<String>,
    file_name: Option<String>,
    merge_threshold: Option<f64>,
    density: Option<f64>,
    limit_scale: Option<f64>,
    scale: Option<f64>,
    raise_part: Option<String>,
    feet: Option<Vec<String>>,
}

/// Imports a `.glb` / self-contained `.gltf` as a creature. `optionsJson`:
/// `{"name", "fileName", "mergeThreshold", "density", "limitScale", "scale",
/// "raisePart", "feet"}` (all optional; a raise part the creature lacks, or its
/// root, falls back to the default; so do feet it lacks: detected). Returns JSON `{"creature": text, "report":
/// {bones, weightedBones, parts, joints, hinges, skinned, unitScale,
/// scaleReason, sizeM, massKg, vertices, warnings}, "partShapes": [...],
/// "restPoses": [x, y, z, qx, qy, qz, qw per part, standing on y = 0],
/// "lift": metres the creature was raised to stand, "templates": [{kind,
/// name, json}], "raisePart", "partNames", "feet": [part names], "legMetres",
/// "sizeWarning": text or null, "suggestedScale": number or null, "detail":
/// {mergeThreshold, holds, summary} or null}`; `detail` says which threshold was chosen
/// when none was given (the finest whose rig holds its rest pose, see
/// `crate::episode::import_holding_rest`). Throws an Error with the
/// importer's message for a refused file.
#[wasm_bindgen(js_name = importGltf)]
pub fn import_gltf(bytes: &[u8], options_json: &str) -> Result<String, JsError> {
    let o: PageImportOptions =
        serde_json::from_str(options_json).map_err(|e| js(format!("import options: {e}")))?;
    let d = ImportOptions::default();
    let options = ImportOptions {
        name: o.name.unwrap_or(d.name),
        file_name: o.file_name.unwrap_or(d.file_name),
        density_kg_m3: o.density.unwrap_or(d.density_kg_m3),
        limit_scale: o.limit_scale.unwrap_or(d.limit_scale),
        scale: o.scale.unwrap_or(d.scale),
        ..d
    };
    // No threshold given: the finest rig that holds its rest pose.
    let DetailedImport {
        imported,
        detail,
        rest_warning,
        feet,
    } = import_with_detail(bytes, &options, o.merge_threshold, o.feet.as_deref()).map_err(js)?;
    let (creature, plan) = (&imported.creature, &imported.plan);
    // A part chosen before a re-import may be gone (merged): then the default.
    let raise = o
        .raise_part
        .filter(|p| creature.part_index(p).is_some_and(|i| i > 0))
        .unwrap_or_else(|| default_raise_part(creature, plan));
    // Feet chosen before a re-import may be gone too: `feet` is then `None` (detected).
    let figures = body_figures(creature, plan, feet.as_deref()).map_err(js)?;
    let template_options = TemplateOptions {
        raise_part: Some(raise.clone()),
        feet,
        stand_tip_deg: None,
    };
    // Stand starts tipped until standing takes a controller.
    let (templates, stand_note) =
        import_task_templates(creature, plan, &template_options).map_err(js)?;
    let stand = templates.first().ok_or_else(|| js("no task template"))?;
    let task = TaskDef::from_json(&stand.json, "stand.task.json").map_err(js)?;
    let loaded = LoadedTask::new(task, creature.clone()).map_err(js)?;
    let poses = plan.rest_poses();
    let lift = -plan.lowest_y(&poses);
    let rest: Vec<f32> = poses
        .iter()
        .flat_map(|p| {
            let (t, q) = (p.translation, p.rotation);
            [t.x, t.y + lift, t.z, q.x, q.y, q.z, q.w]
        })
        .collect();
    let r = &imported.result.report;
    let warning = size_warning(&figures, r.mass_kg, options.scale);
    let mut warnings = r.warnings.clone();
    warnings.extend(stand_note);
    warnings.extend(rest_warning);
    Ok(serde_json::json!({
        "creature": imported.result.creature_json,
        "report": {
            "bones": r.bones,
            "weightedBones": r.weighted_bones,
            "parts": r.parts,
            "joints": r.joints,
            "hinges": r.hinges,
            "skinned": r.skinned,
            "unitScale": r.unit_scale,
            "scaleReason": r.scale_reason,
            "sizeM": r.size_m,
            "massKg": r.mass_kg,
            "vertices": r.vertices,
            "warnings": warnings,
        },
        "partShapes": loaded.part_shapes(),
        "restPoses": rest,
        "lift": lift,
        "templates": templates.iter().map(|t| serde_json::json!({
            "kind": t.kind.key(),
            "name": t.name,
            "json": t.json,
        })).collect::<Vec<_>>(),
        "raisePart": raise,
        "partNames": creature.parts.iter().map(|p| p.name.as_str()).collect::<Vec<_>>(),
        "feet": figures.feet.iter().map(|&i| creature.parts[i].name.as_str()).collect::<Vec<_>>(),
        "legMetres": figures.leg_m,
        "detail": detail.map(|d| serde_json::json!({
            "mergeThreshold": d.threshold,
            "holds": d.holds,
            "summary": d.summary(r.parts),
        })),
        "sizeWarning": warning.as_ref().map(|w| w.0.as_str()),
        "suggestedScale": warning.as_ref().map(|w| w.1),
    })
    .to_string())
}
