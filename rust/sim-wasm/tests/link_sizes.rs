//! Link size is part of the design (issue 9): the share link of each built-in
//! task's champion after 30 generations (seed 1) stays within 4,000
//! characters when it names the built-in files, and within 16,000 when it
//! embeds the task and creature texts (a custom creature or an edited task).
//!
//! The links in `tests/links/` were made by
//! `cargo run --release -p sim-wasm --bin bench_share -- --out DIR` (30
//! generations, seed 1; copy `DIR/<task>.link` and `DIR/<task>.embedded.link`;
//! `npm run bench:share -- --links` measures these files). They are real shared links:
//! besides their sizes, this test opens each against today's built-in files
//! and requires the recomputed fitness to have the stored bits, so a link
//! shared today still replays the same champion later (or the test says
//! which task's results moved and the fixtures are made again).

use sim::evolution::{builtin_names, open_link};
use sim::files::{builtin_tasks, builtin_text, FileRef, ShareLink, CREATURE_SUFFIX, TASK_SUFFIX};
use std::path::PathBuf;

/// Limit for a link naming the built-in files, in characters.
const BUILTIN_LINK_MAX_CHARS: usize = 4_000;
/// Limit for a link embedding the task and creature files, in characters.
const EMBEDDED_LINK_MAX_CHARS: usize = 16_000;
/// The paper's tasks, which must each have a fixture.
const PAPER_TASKS: [&str; 4] = [
    "quadbot-stand",
    "spiderbot-stand",
    "humanoid-arm",
    "spider-walk",
];

fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/links")
}

fn builtin(file: &str) -> String {
    builtin_text(file)
        .unwrap_or_else(|| panic!("{file}: not built in"))
        .to_string()
}

#[test]
fn thirty_generation_champion_links_fit_their_limits_and_still_replay() {
    let tasks = builtin_tasks();
    let mut checked = Vec::new();
    for task in &tasks {
        let path = fixtures().join(format!("{task}.link"));
        let Ok(text) = std::fs::read_to_string(&path) else {
            assert!(!PAPER_TASKS.contains(task), "no fixture {}", path.display());
            continue;
        };
        let text = text.trim();
        assert!(
            text.len() <= BUILTIN_LINK_MAX_CHARS,
            "{task}: {} characters",
            text.len()
        );
        let link = ShareLink::decode(text).unwrap_or_else(|e| panic!("{task}: {e}"));
        assert_eq!(
            link.generation, 29,
            "{task}: the 30th generation's champion"
        );
        assert_eq!(link.encode(), text, "{task}: encoding is stable");
        let (Some(task_name), Some(creature_name)) = builtin_names(&link) else {
            panic!("{task}: the fixture names its built-in files");
        };
        let task_json = builtin(&format!("{task_name}{TASK_SUFFIX}"));
        let creature_json = builtin(&format!("{creature_name}{CREATURE_SUFFIX}"));

        let mut embedded = link.clone();
        embedded.task = FileRef::Embedded(task_json.clone());
        embedded.creature = FileRef::Embedded(creature_json.clone());
        let embedded_text = embedded.encode();
        let embedded_path = fixtures().join(format!("{task}.embedded.link"));
        let embedded_fixture = std::fs::read_to_string(&embedded_path)
            .unwrap_or_else(|e| panic!("{}: {e}", embedded_path.display()));
        assert_eq!(
            embedded_fixture.trim(),
            embedded_text,
            "{task}: the embedded fixture is the same link with today's built-in files inside"
        );
        assert!(
            embedded_text.len() <= EMBEDDED_LINK_MAX_CHARS,
            "{task} embedded: {} characters",
            embedded_text.len()
        );

        let opened = open_link(link, &task_json, &creature_json).unwrap_or_else(|e| panic!("{e}"));
        assert!(
            opened.files_match,
            "{task}: the built-in files changed since the fixture was made"
        );
        assert!(
            opened.fitness_matches(),
            "{task}: stored fitness {} but the replay gives {}",
            opened.link.fitness,
            opened.replay.fitness
        );
        let reopened = open_link(ShareLink::decode(&embedded_text).expect("decodes"), "", "")
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            reopened.replay.fitness.to_bits(),
            opened.replay.fitness.to_bits()
        );
        checked.push(*task);
    }
    for paper in PAPER_TASKS {
        assert!(checked.contains(&paper), "{paper} was not checked");
    }
}

/// The custom creatures' fixtures: `<task>.embedded.link` files of tasks
/// that are not built in (made by `bench_share --custom`, e.g. RiggedFigure
/// imported with `npm run import -- --task-templates`, its stand template
/// evolved 30 generations). A link of an imported creature always embeds
/// both texts; it must fit the embedded limit and replay on its own texts
/// with its stored fitness bits.
#[test]
fn a_custom_creatures_link_fits_the_embedded_limit_and_replays_from_itself() {
    let builtins = builtin_tasks();
    let mut checked = 0;
    for entry in std::fs::read_dir(fixtures()).expect("fixtures") {
        let path = entry.expect("entry").path();
        let Some(task) = path
            .file_name()
            .and_then(|n| n.to_str())
            .and_then(|n| n.strip_suffix(".embedded.link"))
        else {
            continue;
        };
        if builtins.contains(&task) {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("reads");
        let text = text.trim();
        assert!(
            text.len() <= EMBEDDED_LINK_MAX_CHARS,
            "{task}: {} characters",
            text.len()
        );
        let link = ShareLink::decode(text).unwrap_or_else(|e| panic!("{task}: {e}"));
        assert_eq!(
            builtin_names(&link),
            (None, None),
            "{task}: embeds its files"
        );
        let opened = open_link(link, "", "").unwrap_or_else(|e| panic!("{task}: {e}"));
        assert!(
            opened.fitness_matches(),
            "{task}: stored fitness {} but the replay gives {}",
            opened.link.fitness,
            opened.replay.fitness
        );
        checked += 1;
    }
    assert!(
        checked >= 1,
        "no custom creature fixture in {}",
        fixtures().display()
    );
}
