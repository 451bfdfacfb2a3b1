//! Embeds the built-in creature and task files (`web/public/creatures`) in
//! native builds, so the command-line tools and the Python package find them
//! wherever they run, not only beside the checkout that built them.
//!
//! Writes `$OUT_DIR/builtin_files.rs`: a sorted list of `(file name,
//! include_str!(absolute path))`, read by `src/files/builtin.rs`. The WASM
//! module gets an empty list and no `rerun-if-changed` on the folder: the page
//! fetches the same files itself, and an edited task file must not rebuild the
//! module (fat LTO, minutes).

use std::env;
use std::fs;
use std::path::{Path, PathBuf};

const SUFFIXES: [&str; 2] = [".task.json", ".creature.json"];

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let out = PathBuf::from(env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    let wasm = env::var("CARGO_CFG_TARGET_ARCH").is_ok_and(|a| a == "wasm32");
    let mut list = String::from("&[\n");
    if !wasm {
        let manifest = PathBuf::from(env::var("CARGO_MANIFEST_DIR").expect("cargo sets it"));
        let dir = manifest.join("../../web/public/creatures");
        // A folder: cargo reruns this when any file in it changes, is added or removed.
        println!("cargo:rerun-if-changed={}", dir.display());
        for (name, path) in builtin_files(&dir) {
            list.push_str(&format!(
                "    ({name:?}, include_str!({:?})),\n",
                path.display().to_string()
            ));
        }
    }
    list.push_str("]\n");
    fs::write(out.join("builtin_files.rs"), list).expect("cannot write builtin_files.rs");
}

/// The task and creature files of `dir`, sorted by name, with absolute paths.
fn builtin_files(dir: &Path) -> Vec<(String, PathBuf)> {
    let dir = fs::canonicalize(dir).unwrap_or_else(|e| {
        panic!(
            "sim-wasm embeds the built-in creatures of {}: {e}",
            dir.display()
        )
    });
    let entries =
        fs::read_dir(&dir).unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display()));
    let mut files: Vec<(String, PathBuf)> = entries
        .map(|e| e.unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display())))
        .filter_map(|e| {
            let name = e.file_name().into_string().ok()?;
            SUFFIXES
                .iter()
                .any(|s| name.ends_with(s))
                .then(|| (name, e.path()))
        })
        .collect();
    files.sort();
    files
}
