//! Reading glTF models for the importer's tools (`import`, `bench_import`,
//! `fuzz_decoders`): the size cap is checked before a byte is read.

use std::path::{Path, PathBuf};

/// The example models kept in the repository (`web/public/models`, with
/// their licences in `LICENSES.md` there): the page offers them as "try an
/// example model", the tests and benchmarks import them.
pub fn example_models_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../web/public/models")
}

/// Reads one model, refusing files over the importer's 64 MiB cap.
pub fn read_model(path: &Path) -> Result<Vec<u8>, String> {
    let cap = gltf_import::container::MAX_FILE_BYTES;
    let meta = std::fs::metadata(path).map_err(|e| format!("{}: {e}", path.display()))?;
    if meta.len() > cap as u64 {
        return Err(format!(
            "{}: {} bytes; models over {} MiB are refused",
            path.display(),
            meta.len(),
            cap >> 20
        ));
    }
    std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))
}

/// Every `.glb`/`.gltf` in `dir`, sorted by file name: (file name, bytes).
pub fn read_models(dir: &Path) -> Result<Vec<(String, Vec<u8>)>, String> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| {
            p.extension()
                .is_some_and(|x| x.eq_ignore_ascii_case("glb") || x.eq_ignore_ascii_case("gltf"))
        })
        .collect();
    paths.sort();
    paths
        .iter()
        .map(|p| {
            let name = p
                .file_name()
                .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
            read_model(p).map(|b| (name, b))
        })
        .collect()
}
