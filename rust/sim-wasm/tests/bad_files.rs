//! Every file in `tests/bad-files/` must be rejected with a message containing
//! each line of its `.expected` file (file name, field path, line:column, reason).
//!
//! Creature files are loaded with `CreatureDef::from_json` and given their
//! body plan (`BodyPlan::of`, the geometric checks); task files with
//! `TaskDef::from_json` and then combined with their creature from
//! `web/public/creatures/`, so cross-file errors are covered too.

use sim::files::{builtin_creature, read_bounded};
use sim::files::{CreatureDef, TaskDef};
use sim::model::{BodyPlan, LoadedTask};
use std::path::Path;

fn error_for(path: &Path) -> Option<String> {
    let file = path.file_name()?.to_str()?.to_string();
    let text = match read_bounded(path) {
        Ok(t) => t,
        Err(e) => return Some(e.to_string()),
    };
    if file.ends_with(".creature.json") {
        return CreatureDef::from_json(&text, &file)
            .and_then(|c| BodyPlan::of(&c))
            .err()
            .map(|e| e.to_string());
    }
    let task = match TaskDef::from_json(&text, &file) {
        Ok(t) => t,
        Err(e) => return Some(e.to_string()),
    };
    let creature = match builtin_creature(&task.creature) {
        Ok(c) => c,
        Err(e) => return Some(e.to_string()),
    };
    LoadedTask::new(task, creature).err().map(|e| e.to_string())
}

#[test]
fn every_bad_file_is_rejected_with_its_expected_message() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad-files");
    let mut entries: Vec<_> = std::fs::read_dir(&dir)
        .expect("bad-files folder")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    entries.sort();
    assert!(
        entries.len() >= 40,
        "expected the bad-file collection, found {}",
        entries.len()
    );
    let mut failures = Vec::new();
    for path in &entries {
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or_default()
            .to_string();
        let stem = name
            .trim_end_matches(".creature.json")
            .trim_end_matches(".task.json");
        let expected_path = dir.join(format!("{stem}.expected"));
        let expected = std::fs::read_to_string(&expected_path)
            .unwrap_or_else(|_| panic!("{name} has no {stem}.expected"));
        match error_for(path) {
            None => failures.push(format!("{name}: was accepted")),
            Some(msg) => {
                if std::env::var_os("SHOW_BAD_FILES").is_some() {
                    println!("{msg}");
                }
                for fragment in expected.lines().filter(|l| !l.trim().is_empty()) {
                    if !msg.contains(fragment) {
                        failures.push(format!(
                            "{name}: message\n    {msg}\n  lacks\n    {fragment}"
                        ));
                    }
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
