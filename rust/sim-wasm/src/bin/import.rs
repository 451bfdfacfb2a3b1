//! `import`: a rigged glTF model (`.glb`, or a self-contained `.gltf`)
//! becomes a creature file, through the same importer the page uses.
//!
//! `npm run import -- model.glb --out web/public/creatures/NAME.creature.json
//! [--merge-threshold X] [--density D] [--task-templates] [--raise PART]`
//!
//! Prints the report (bones, weighted bones, parts, joints, warnings). With
//! `--task-templates` it also writes `NAME-stand`, `NAME-stand-up`, `NAME-walk` and
//! `NAME-raise` task files beside the creature. Exit code 1 when the model
//! is refused (the message says why), 2 on a usage or file error.

use clap::Parser;
use sim::cli::read_model;
use sim::files::CREATURE_SUFFIX;
use sim::model::{import_creature, task_templates, ImportFailure, ImportOptions};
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
    /// Weight share a bone must move to get its own body (0 to 0.5)
    #[arg(long, value_name = "X", default_value_t = ImportOptions::default().min_weight_share)]
    merge_threshold: f64,
    /// Body density, kg/m³
    #[arg(long, value_name = "D", default_value_t = ImportOptions::default().density_kg_m3)]
    density: f64,
    /// Also write stand, stand-up (from lying), walk and raise task templates beside the creature
    #[arg(long)]
    task_templates: bool,
    /// The part the raise template lifts (default: the highest leaf part)
    #[arg(long, value_name = "PART", requires = "task_templates")]
    raise: Option<String>,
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
        min_weight_share: args.merge_threshold,
        density_kg_m3: args.density,
        ..ImportOptions::default()
    };
    let imported = match import_creature(&bytes, &options) {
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
    for w in &r.warnings {
        println!("warning: {w}");
    }
    let mut written = vec![(args.out.clone(), imported.result.creature_json.clone())];
    if args.task_templates {
        match task_templates(&imported.creature, &imported.plan, args.raise.as_deref()) {
            Ok(ts) => {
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
