//! A variety pack: K elites of a map, chosen to look different (or named by
//! cell), each replayed on the episode seed it was scored with, its fitness
//! checked bit for bit against the map's, and written as K named clips in
//! one `.glb`, on the original rig for an imported creature, with a share
//! link each. This is what an animator takes home from a map: six walks for
//! six wolves of a pack, in one file their engine opens.

use super::archive::{Archive, DISTINCT_DISTANCE};
use super::map_file::{CellEntry, MapFile};
use crate::evolution::{open_link, OpenedLink};
use crate::export::{export_replays, export_rig_clip, ClipSummary, ExportOptions};
use crate::files::{FileRef, ShareLink};

/// Most clips a pack holds (a pack of more than a grid row or two is a
/// map, not a choice; each clip is a whole replayed episode).
pub const MAX_PACK_CLIPS: usize = 64;
/// Longest clip name prefix, in characters (engines show clip names in
/// lists; the number after it is added).
pub const MAX_PACK_PREFIX_CHARS: usize = 60;

/// The cells of `archive` a pack of `k` takes: the fittest elite first,
/// then each next fittest that is farther than [`DISTINCT_DISTANCE`] (in
/// the grid's unit range) from every one taken; only solved elites when
/// `solved_only`. Fewer than `k` when the map holds fewer such elites.
pub fn pack_cells(archive: &Archive, k: usize, solved_only: bool) -> Vec<usize> {
    let mut cells = archive.most_different(DISTINCT_DISTANCE, solved_only);
    cells.truncate(k);
    cells
}

/// One elite of a pack, replayed.
#[derive(Debug, Clone)]
pub struct PackElite {
    /// Its clip's name.
    pub clip: String,
    /// Its cell in the map's file.
    pub entry: CellEntry,
    /// Its replay, with the task it ran on and the fitness check.
    pub opened: OpenedLink,
}

impl PackElite {
    /// The share link payload (`#/play?c=<payload>` opens it in the page).
    pub fn link(&self) -> String {
        self.opened.link.encode()
    }
}

/// The link of one of `map`'s elites: its task and creature (`files`, the
/// map's definitions as text) embedded as the map ran them, the map's seed,
/// the iteration that found it as its generation.
fn elite_link(map: &MapFile, files: &(String, String), entry: &CellEntry) -> ShareLink {
    ShareLink {
        task: FileRef::Embedded(files.0.clone()),
        creature: FileRef::Embedded(files.1.clone()),
        evaluator: None,
        neat_overrides: String::new(),
        run_seed: map.seed,
        generation: entry.iteration,
        episode_seed: entry.seed,
        fitness: entry.fitness,
        flags: entry.flags,
        genome: entry.genome.0.clone(),
    }
}

/// Replays the elites of `cells` of `map`, named `<prefix>-1`, `<prefix>-2`,
/// … in that order. A cell with no elite, a repeated cell or more than
/// [`MAX_PACK_CLIPS`] cells is refused, naming it.
pub fn open_pack(map: &MapFile, cells: &[usize], prefix: &str) -> Result<Vec<PackElite>, String> {
    if cells.is_empty() {
        return Err("the pack has no cells: the map has no elite of the kind asked".into());
    }
    if cells.len() > MAX_PACK_CLIPS {
        return Err(format!(
            "a pack holds at most {MAX_PACK_CLIPS} clips, {} asked",
            cells.len()
        ));
    }
    let prefix = prefix.trim();
    if prefix.is_empty() || prefix.chars().count() > MAX_PACK_PREFIX_CHARS {
        return Err(format!(
            "the clips' name must have 1 to {MAX_PACK_PREFIX_CHARS} characters"
        ));
    }
    let files = (
        serde_json::to_string_pretty(&map.task_definition)
            .map_err(|e| format!("the map's task: {e}"))?,
        serde_json::to_string_pretty(&map.creature_definition)
            .map_err(|e| format!("the map's creature: {e}"))?,
    );
    let mut out: Vec<PackElite> = Vec::with_capacity(cells.len());
    for (i, &cell) in cells.iter().enumerate() {
        if cells[..i].contains(&cell) {
            return Err(format!("cell {cell} is asked twice"));
        }
        let entry = map
            .cells
            .iter()
            .find(|c| c.cell == cell)
            .ok_or_else(|| format!("cell {cell} of the map holds no elite"))?;
        let opened = open_link(elite_link(map, &files, entry), "", "")
            .map_err(|e| format!("cell {cell}: {}", e.replacen("the link's", "the map's", 1)))?;
        out.push(PackElite {
            clip: format!("{prefix}-{}", i + 1),
            entry: entry.clone(),
            opened,
        });
    }
    Ok(out)
}

/// The pack's `.glb`: one clip per elite under its name, cut and reduced as
/// `options` say (its `name` is the scene's for a shapes-only file). With
/// `model` (the bytes of the model the creature was imported from), the
/// clips go onto that original rig, one after another.
pub fn export_pack(
    elites: &[PackElite],
    model: Option<&[u8]>,
    options: &ExportOptions,
) -> Result<(Vec<u8>, Vec<ClipSummary>), String> {
    let Some(first) = elites.first() else {
        return Err("the pack has no clips".into());
    };
    let named: Vec<ExportOptions> = elites
        .iter()
        .map(|e| ExportOptions {
            name: e.clip.clone(),
            ..options.clone()
        })
        .collect();
    let task = &first.opened.task;
    match model {
        None => {
            let recordings: Vec<(&[f32], &ExportOptions)> = elites
                .iter()
                .zip(&named)
                .map(|(e, o)| (&e.opened.replay.poses[..], o))
                .collect();
            export_replays(task, &recordings, options.name.trim()).map_err(|e| e.to_string())
        }
        Some(bytes) => {
            let mut file = bytes.to_vec();
            let mut clips = Vec::with_capacity(elites.len());
            for (e, o) in elites.iter().zip(&named) {
                let s = export_rig_clip(task, &e.opened.replay.poses, &file, o)
                    .map_err(|err| format!("clip '{}': {err}", e.clip))?;
                file = s.glb;
                clips.push(s.clip);
            }
            Ok((file, clips))
        }
    }
}
