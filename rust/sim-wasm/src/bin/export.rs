//! `export`: a run file's champion as a glTF 2.0 animation (`.glb`) that
//! plays without the physics (Blender, game engines, three.js).
//!
//! `npm run export -- --run runs/quadbot-stand-seed1.run.json --out champion.glb`
//! (= `cargo run --release -p sim-wasm --bin export -- ...`). The champion is
//! replayed on its generation's episode with the run's evaluator (its fitness
//! checked against the stored one, as a share link's), then written by the
//! same code as the page's *Export animation* (`sim::export::export_replay`):
//! one node per part with its mesh, one clip sampled at the physics rate or
//! `--fps`, keys dropped while the clip stays within `--max-error-mm` and
//! `--max-error-deg` of the recording (0 keeps every key).
//!
//! For an imported creature, `--model model.glb` writes the ORIGINAL model
//! (mesh, skin, materials unchanged) with one more clip driving its bones
//! (`sim::export::export_rig_clip`, the page's *Export animation* on an
//! imported creature); the model's hash must match the creature's
//! `source.hash`, or the model is a file this command wrote on it (so
//! several clips go into one file: `--model walk.glb --name stand`).
//!
//! `--loop` cuts whole cycles of the champion's steady gait so that the
//! clip's last frame flows into its first (its closure is printed);
//! `--in-place` leaves the root's horizontal travel out (root motion for
//! the engine to drive); `--name` names the clip (default: the task).
//!
//! `--map FILE.map.json --pack K` writes a **variety pack** instead: the K
//! most different elites of a quality-diversity map (`npm run map`; the
//! fittest first, each next one far from those taken; `--solved-only`
//! keeps to elites that meet the task's criterion; `--cells 12,40` names
//! them instead), each replayed and checked like a champion, as K clips
//! `<name>-1` … `<name>-K` in one file (on the original rig with
//! `--model`), and with `--links FILE` their share links, one per line.

use clap::Parser;
use sim::cli::read_model;
use sim::evolution::{open_run_champion, RunFile, MAX_RUN_FILE_BYTES};
use sim::export::{export_replay, export_rig_clip, ExportOptions, FPS_RANGE};
use sim::files::read_bounded_to;
use sim::variety::{
    export_pack, open_pack, pack_cells, MapFile, MAX_MAP_FILE_BYTES, MAX_PACK_CLIPS,
};
use std::path::PathBuf;
use std::process::ExitCode;

/// Writes a run file's champion as a .glb animation clip.
#[derive(Debug, Parser)]
#[command(name = "export")]
struct Args {
    /// The run file (version 1 or 2)
    #[arg(
        long,
        value_name = "FILE.run.json",
        required_unless_present = "map",
        conflicts_with = "map"
    )]
    run: Option<PathBuf>,
    /// A map file (`npm run map`): write a variety pack of its elites instead of a champion
    #[arg(long, value_name = "FILE.map.json")]
    map: Option<PathBuf>,
    /// With --map: how many elites, the most different ones, fittest first
    #[arg(long, value_name = "K", default_value_t = 6, requires = "map", conflicts_with = "cells",
          value_parser = clap::value_parser!(u64).range(1..=MAX_PACK_CLIPS as u64))]
    pack: u64,
    /// With --map: only elites that meet the task's solved criterion
    #[arg(long, requires = "map")]
    solved_only: bool,
    /// With --map: these cells (comma-separated indices, as the map file lists them) instead
    #[arg(
        long,
        value_name = "LIST",
        requires = "map",
        value_delimiter = ',',
        conflicts_with = "solved_only"
    )]
    cells: Option<Vec<usize>>,
    /// With --map: also write each clip's share link (`#/play?c=…`), one line per clip
    #[arg(long, value_name = "FILE.txt", requires = "map")]
    links: Option<PathBuf>,
    /// The .glb to write (default: the run file's name with .glb, a map's with .pack.glb)
    #[arg(long, value_name = "FILE.glb")]
    out: Option<PathBuf>,
    /// The model an imported creature came from: write the clip on its original rig
    #[arg(long, value_name = "MODEL.glb")]
    model: Option<PathBuf>,
    /// Clip frame rate: a number of frames per second, or `physics` for the physics rate
    #[arg(long, value_name = "N|physics", default_value = "physics", value_parser = parse_fps)]
    fps: Fps,
    /// Largest position error a dropped key may leave, in millimetres (0 keeps every key)
    #[arg(long, value_name = "MM", default_value_t = 1.0)]
    max_error_mm: f64,
    /// Largest rotation error a dropped key may leave, in degrees (0 keeps every key)
    #[arg(long, value_name = "DEG", default_value_t = 0.5)]
    max_error_deg: f64,
    /// Cut a loop: whole cycles of the steady gait, the last frame flowing into the first
    #[arg(long = "loop")]
    loop_clip: bool,
    /// Leave the root's horizontal travel out of the clip (root motion for the engine)
    #[arg(long)]
    in_place: bool,
    /// The clip's name (default: the task's name)
    #[arg(long, value_name = "NAME")]
    name: Option<String>,
    /// On the original rig: how far a bone may turn from its body's rotation to take up
    /// the joints' separations, in degrees (default: half of --max-error-deg)
    #[arg(long, value_name = "DEG")]
    absorb_deg: Option<f64>,
}

/// `--fps`: `None` is the physics rate.
#[derive(Debug, Clone, Copy)]
struct Fps(Option<f64>);

fn parse_fps(text: &str) -> Result<Fps, String> {
    if text == "physics" {
        return Ok(Fps(None));
    }
    let fps: f64 = text
        .parse()
        .map_err(|_| format!("`{text}` is neither a number nor `physics`"))?;
    if !(FPS_RANGE.0..=FPS_RANGE.1).contains(&fps) {
        return Err(format!(
            "{fps} frames per second is outside {} to {}",
            FPS_RANGE.0, FPS_RANGE.1
        ));
    }
    Ok(Fps(Some(fps)))
}

fn run(args: &Args) -> Result<(), String> {
    let Some(path) = &args.run else {
        return pack(args);
    };
    let text = read_bounded_to(path, MAX_RUN_FILE_BYTES).map_err(|e| e.to_string())?;
    let shown = path.display().to_string();
    let run = RunFile::from_json(&text, &shown).map_err(|e| e.to_string())?;
    let opened = open_run_champion(&run)?;
    println!(
        "champion of {shown}: generation {}, {}",
        run.champion.generation,
        opened.verdict()
    );
    let options = options(args, opened.task.name());
    let summary = match &args.model {
        Some(path) => {
            let bytes = read_model(path)?;
            export_rig_clip(&opened.task, &opened.replay.poses, &bytes, &options)
                .map_err(|e| format!("{}: {e}", path.display()))?
        }
        None => {
            rig_hint(opened.task.loaded().creature());
            export_replay(&opened.task, &opened.replay.poses, &options)
                .map_err(|e| e.to_string())?
        }
    };
    let out = args.out.clone().unwrap_or_else(|| {
        PathBuf::from(shown.trim_end_matches(".run.json")).with_extension("glb")
    });
    std::fs::write(&out, &summary.glb)
        .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    println!(
        "{}: {} bytes, {:.2} s, {} frames, {} of {} keys kept",
        out.display(),
        summary.glb.len(),
        summary.clip.duration_s,
        summary.clip.frames,
        summary.clip.keys_written,
        summary.clip.keys_sampled
    );
    println!("clip '{}': {}", options.name, summary.note());
    Ok(())
}

/// The export options the arguments ask for, the clip named `default_name`
/// unless `--name` says otherwise.
fn options(args: &Args, default_name: &str) -> ExportOptions {
    let mut options = ExportOptions::from_units(
        args.fps.0,
        args.max_error_mm,
        args.max_error_deg,
        args.name.as_deref().unwrap_or(default_name),
    );
    options.loop_clip = args.loop_clip;
    options.in_place = args.in_place;
    options.absorb_deg = args.absorb_deg;
    options
}

/// Says how to write the clips on the original rig when the creature was
/// imported from a model and `--model` was not given.
fn rig_hint(creature: &sim::files::CreatureDef) {
    if let Some(source) = &creature.model_source {
        println!(
            "note: '{}' was imported from {}: add --model {} to write the clips on its original rig (these are its part shapes)",
            creature.name, source.file, source.file
        );
    }
}

/// `--map`: the variety pack.
fn pack(args: &Args) -> Result<(), String> {
    let Some(path) = &args.map else {
        return Err("give --run FILE.run.json or --map FILE.map.json".into());
    };
    let shown = path.display().to_string();
    let text = read_bounded_to(path, MAX_MAP_FILE_BYTES).map_err(|e| e.to_string())?;
    let map = MapFile::from_json(&text, &shown).map_err(|e| e.to_string())?;
    let cells = match &args.cells {
        Some(list) => list.clone(),
        None => {
            let (run, _) = map.resume(&shown)?;
            pack_cells(run.archive(), args.pack as usize, args.solved_only)
        }
    };
    if cells.is_empty() && args.solved_only {
        return Err(format!(
            "{shown} has no solved elite yet ({} cells filled): leave out --solved-only, or run the map longer (`npm run map -- --resume {shown}`)",
            map.cells.len()
        ));
    }
    println!(
        "variety pack of {shown} (task {}, {} cells filled): {} elites, cells {cells:?}",
        map.task,
        map.cells.len(),
        cells.len()
    );
    let options = options(args, &map.task);
    let elites = open_pack(&map, &cells, &options.name)?;
    let model = match &args.model {
        Some(p) => Some(read_model(p)?),
        None => None,
    };
    if model.is_none() {
        rig_hint(&map.creature_definition);
    }
    let (glb, clips) = export_pack(&elites, model.as_deref(), &options)?;
    let axes: Vec<&str> = map.grid.axes.iter().map(|a| a.measure.as_str()).collect();
    let mut links = String::new();
    for (e, clip) in elites.iter().zip(&clips) {
        let values: Vec<String> = axes
            .iter()
            .zip(&e.entry.values)
            .map(|(a, v)| format!("{a} {v:.3}"))
            .collect();
        println!(
            "clip '{}': cell {} ({}), fitness {:.3}{}; {}; {}",
            clip.name,
            e.entry.cell,
            values.join(", "),
            e.entry.fitness,
            if e.entry.solved { ", solved" } else { "" },
            e.opened.verdict(),
            clip.note()
        );
        links.push_str(&format!("{}\t#/play?c={}\n", clip.name, e.link()));
    }
    let out = args.out.clone().unwrap_or_else(|| {
        PathBuf::from(format!("{}.pack.glb", shown.trim_end_matches(".map.json")))
    });
    std::fs::write(&out, &glb).map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    println!(
        "{}: {} bytes, {} clips",
        out.display(),
        glb.len(),
        clips.len()
    );
    if let Some(p) = &args.links {
        std::fs::write(p, links).map_err(|e| format!("cannot write {}: {e}", p.display()))?;
        println!(
            "{}: {} share links (open one as <page address>#/play?c=…)",
            p.display(),
            clips.len()
        );
    }
    Ok(())
}

fn main() -> ExitCode {
    match run(&Args::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("export: {e}");
            ExitCode::FAILURE
        }
    }
}
