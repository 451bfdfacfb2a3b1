//! A saved champion a new run starts from (`evolve --from`, Python's
//! `Evolution.from_champion`; native only): a run file (its champion), a NEAT
//! genome file, or a share link (its text in a file, or given on the command
//! line; a whole URL or just the payload after `c=`). Every input is decoded
//! by the bounded decoders the browser uses.

use super::run_file::{RunFile, MAX_RUN_FILE_BYTES, RUN_FORMAT};
use crate::files::{read_bounded_to, ShareLink};
use neat::Genome;
use std::path::Path;

/// A champion read from a file or link, and what it came from (for the log).
#[derive(Debug, Clone)]
pub struct SavedChampion {
    /// The genome.
    pub genome: Genome,
    /// What it is, for people ("the champion of run file x (generation 12)").
    pub origin: String,
}

/// The payload of a share link given as a whole URL or as the payload alone.
fn link_payload(text: &str) -> &str {
    let text = text.trim();
    match text.rfind("c=") {
        Some(i) if text.contains("://") || text.starts_with('#') => {
            let rest = &text[i + 2..];
            rest.split(['&', '#']).next().unwrap_or(rest)
        }
        _ => text,
    }
}

/// The champion in a share link's text (a URL or the payload after `c=`).
pub fn champion_from_link(text: &str) -> Result<SavedChampion, String> {
    let link = ShareLink::decode(link_payload(text)).map_err(|e| e.to_string())?;
    Ok(SavedChampion {
        origin: format!("the shared champion of generation {}", link.generation),
        genome: link.genome,
    })
}

/// The champion in `path`: a run file (`"format": "creature-farm/run"`), a
/// genome file, or a file holding a share link.
pub fn champion_from_file(path: &Path) -> Result<SavedChampion, String> {
    let text = read_bounded_to(path, MAX_RUN_FILE_BYTES).map_err(|e| e.to_string())?;
    champion_from_text(&text, &path.display().to_string())
}

/// The champion in a text that is a run file, a genome file or a share link
/// (what [`champion_from_file`] reads; Python's `Evolution.from_champion`
/// takes the text). `shown` names it in messages.
pub fn champion_from_text(text: &str, shown: &str) -> Result<SavedChampion, String> {
    if text.len() > MAX_RUN_FILE_BYTES {
        return Err(format!(
            "{shown}: {} bytes, more than the {MAX_RUN_FILE_BYTES} read",
            text.len()
        ));
    }
    if !text.trim_start().starts_with('{') {
        return champion_from_link(text).map_err(|e| format!("{shown}: {e}"));
    }
    let format = serde_json::from_str::<serde_json::Value>(text)
        .ok()
        .and_then(|v| v.get("format").and_then(|f| f.as_str()).map(str::to_string));
    if format.as_deref() == Some(RUN_FORMAT) {
        let run = RunFile::from_json(text, shown).map_err(|e| e.to_string())?;
        return Ok(SavedChampion {
            origin: format!(
                "the champion of run file {shown} (generation {}, fitness {:.3})",
                run.champion.generation, run.champion.fitness
            ),
            genome: run.champion.genome.0,
        });
    }
    let genome = Genome::from_json(text).map_err(|e| format!("{shown}: {e}"))?;
    Ok(SavedChampion {
        genome,
        origin: format!("the genome file {shown}"),
    })
}

#[cfg(test)]
mod tests {
    use super::link_payload;

    #[test]
    fn a_link_payload_is_found_in_a_url_or_stands_alone() {
        assert_eq!(link_payload(" abc_-9 \n"), "abc_-9");
        assert_eq!(
            link_payload("https://farm.example/#/play?c=abc_-9&x=1"),
            "abc_-9"
        );
        assert_eq!(link_payload("#/play?c=xyz"), "xyz");
    }
}
