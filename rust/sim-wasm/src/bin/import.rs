//! `import`: a rigged glTF model (`.glb`, or a self-contained `.gltf`)
//! becomes a creature file, through the same importer the page uses.
//!
//! `npm run import -- model.glb --out web/public/creatures/NAME.creature.json
//! [--merge-threshold X] [--density D] [--scale S] [--task-templates] [--raise PART]
//! [--feet A,B] [--parts]`
//!
//! Without `--merge-threshold` the body detail is chosen: the finest
//! threshold whose rig holds its rest pose (`sim::episode::import_with_detail`).
//!
//! Prints the report (bones, weighted bones, parts, joints, warnings), the
//! feet the templates found and, when the body is far from the usual size
//! of its kind, a warning with the `--scale` that fixes it. With
//! `--task-templates` it also writes `NAME-stand`, `NAME-stand-up`, `NAME-walk` and
//! `NAME-raise` task files beside the creature. Exit code 1 when the model
//! is refused (the message says why), 2 on a usage or file error.

use clap::Parser;
use sim::cli::read_model;
use sim::episode::{import_with_detail, DetailedImport};
use sim::evolution::import_task_templates;
use sim::files::CREATURE_SUFFIX;
use sim::model::{body_figures, size_warning, ImportFailure, ImportOptions, TemplateOptions};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Imports a rigged glTF model as a Creature Farm creature.
#[derive(Debug, Parser)]
#[command(name = "import")]
struct Args {
    /// The model: .glb, or .gltf with its buffers as data: URIs
    model: PathBuf,
    /// Where to write the creature file (NAME.creature.json; NAME becomes its name)
    #[arg(long, value_name = "PATH")]
    out: PathBuf,
    /// Weight share a bone must move to get its own body (0 to 0.5); default: the finest of 0.02, 0.03, 0.04, 0.06, 0.08 whose rig holds its rest pose
    #[arg(long, value_name = "X")]
    merge_threshold: Option<f64>,
    /// Body density, kg/m³
    #[arg(long, value_name = "D", default_value_t = ImportOptions::default().density_kg_m3)]
    density: f64,
    /// Scale on top of the inferred unit (a model built 4x too large: 0.25)
    #[arg(long, value_name = "S", default_value_t = 1.0)]
    scale: f64,
    /// Also write stand, stand-up (from lying), walk and raise task templates beside the creature
    #[arg(long)]
    task_templates: bool,
    /// The part the raise template lifts (default: the highest leaf part)
    #[arg(long, value_name = "PART", requires = "task_templates")]
    raise: Option<String>,
    /// List every part's rest figures (height of its lowest point, forward and side offsets from the root), to choose --feet
    #[arg(long)]
    parts: bool,
    /// The feet the templates use, comma-separated part names (default: detected)
    #[arg(
        long,
        value_name = "A,B",
        value_delimiter = ',',
        requires = "task_templates"
    )]
    feet: Option<Vec<String>>,
}

fn file_name(p: &Path) -> String {
    p.file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned())
}

fn main() -> ExitCode {
    let args = Args::parse();
    let out_name = file_name(&args.out);
    let Some(name) = out_name.strip_suffix(CREATURE_SUFFIX) else {
        eprintln!("import: --out must name a file ending in {CREATURE_SUFFIX}, not '{out_name}'");
        return ExitCode::from(2);
    };
    let bytes = match read_model(&args.model) {
        Ok(b) => b,
        Err(e) => {
            eprintln!("import: {e}");
            return ExitCode::from(2);
        }
    };
    let options = ImportOptions {
        name: name.to_string(),
        file_name: file_name(&args.model),
        density_kg_m3: args.density,
        scale: args.scale,
        ..ImportOptions::default()
    };
    let DetailedImport {
        imported,
        detail,
        rest_warning,
        ..
    } = match import_with_detail(&bytes, &options, args.merge_threshold, args.feet.as_deref()) {
        Ok(i) => i,
        Err(e @ ImportFailure::Import(_)) => {
            eprintln!("import: {}: {e}", args.model.display());
            return ExitCode::from(1);
        }
        Err(e) => {
            eprintln!("import: {}: {e}", args.model.display());
            return ExitCode::from(2);
        }
    };
    let r = &imported.result.report;
    println!(
        "{}: {} bones ({} weighted{}) -> {} parts, {} joints ({} hinges); {:.2} m across, {:.1} kg; units: {}",
        args.model.display(),
        r.bones,
        r.weighted_bones,
        if r.skinned { ", skinned" } else { ", rigid mesh nodes" },
        r.parts,
        r.joints,
        r.hinges,
        r.size_m,
        r.mass_kg,
        r.scale_reason
    );
    if let Some(choice) = &detail {
        println!("{}", choice.summary(r.parts));
    }
    for w in &r.warnings {
        println!("warning: {w}");
    }
    let (creature, plan) = (&imported.creature, &imported.plan);
    let figures = match body_figures(creature, plan, args.feet.as_deref()) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("import: {e}");
            return ExitCode::from(2);
        }
    };
    let feet: Vec<&str> = figures
        .feet
        .iter()
        .map(|&i| creature.parts[i].name.as_str())
        .collect();
    println!(
        "feet ({} legs, {:.2} m long): {}; {:.2} m long, {:.2} m wide, {:.2} m tall",
        feet.len(),
        figures.leg_m,
        if feet.is_empty() {
            "none".to_string()
        } else {
            feet.join(", ")
        },
        figures.length_m,
        figures.width_m,
        figures.height_m
    );
    if args.parts {
        println!("part                     sole m  forward m   side m  parent");
        for (i, p) in creature.parts.iter().enumerate() {
            let parent = plan
                .joints
                .iter()
                .find(|j| j.child == i)
                .map_or("-", |j| creature.parts[j.parent].name.as_str());
            println!(
                "{:<24} {:>7.3} {:>10.3} {:>8.3}  {parent}{}",
                p.name,
                figures.part_soles_m[i],
                figures.part_forward_m[i],
                figures.part_side_m[i],
                if figures.feet.contains(&i) {
                    "  (foot)"
                } else {
                    ""
                }
            );
        }
    }
    if let Some((w, _)) = size_warning(&figures, r.mass_kg, args.scale) {
        println!("warning: {w}");
    }
    if let Some(w) = &rest_warning {
        println!("warning: {w}");
    }
    let mut written = vec![(args.out.clone(), imported.result.creature_json.clone())];
    if args.task_templates {
        let options = TemplateOptions {
            raise_part: args.raise.clone(),
            feet: args.feet.clone(),
            stand_tip_deg: None,
        };
        match import_task_templates(creature, plan, &options) {
            Ok((ts, note)) => {
                if let Some(note) = note {
                    println!("{note}");
                }
                let dir = args.out.parent().unwrap_or(Path::new("."));
                for t in ts {
                    written.push((dir.join(format!("{}.task.json", t.name)), t.json));
                }
            }
            Err(e) => {
                eprintln!("import: {e}");
                return ExitCode::from(2);
            }
        }
    }
    for (path, text) in written {
        if let Err(e) = std::fs::write(&path, text) {
            eprintln!("import: cannot write {}: {e}", path.display());
            return ExitCode::from(2);
        }
        println!("wrote {}", path.display());
    }
    ExitCode::SUCCESS
}
