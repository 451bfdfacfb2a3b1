//! From bytes to a glTF document and its buffers, refusing anything outside the file.
//!
//! Checks happen before any heavy parsing: the size cap, the GLB magic or
//! JSON opening, then `gltf`'s own GLB and JSON parsing and its schema
//! validation. Buffers come only from the GLB binary chunk or `data:` URIs;
//! a buffer or image naming another file or a URL is refused with its name
//! (nothing is ever fetched, so the importer is safe in the page and the CLI
//! alike). Required extensions that change how geometry is stored (Draco,
//! meshopt) are refused; the rest only concern materials and are ignored.

use crate::error::{ErrorKind, ImportError, Result};
use base64::engine::general_purpose::{GeneralPurpose, GeneralPurposeConfig};
use base64::engine::DecodePaddingMode;
use base64::Engine as _;
use gltf::json;

/// `data:` URI payloads: the standard alphabet (RFC 4648 §4), with or without
/// the trailing `=` padding, since exporters differ on it. (`gltf`'s own
/// decoding sits behind its `import` feature, which also brings image
/// decoding and file access that an importer of untrusted bytes must not have.)
const DATA_URI_BASE64: GeneralPurpose = GeneralPurpose::new(
    &base64::alphabet::STANDARD,
    GeneralPurposeConfig::new().with_decode_padding_mode(DecodePaddingMode::Indifferent),
);

/// Largest input accepted, in bytes.
pub const MAX_FILE_BYTES: usize = 64 * 1024 * 1024;

/// Required extensions that store geometry in a way we cannot read.
const GEOMETRY_EXTENSIONS: &[&str] = &["KHR_draco_mesh_compression", "EXT_meshopt_compression"];

/// A parsed file: the glTF JSON and the bytes of each buffer (index-aligned).
pub struct Container {
    /// The glTF JSON.
    pub root: json::Root,
    /// Bytes of each buffer, in `root.buffers` order.
    pub buffers: Vec<Vec<u8>>,
}

fn err(kind: ErrorKind, msg: impl Into<String>) -> ImportError {
    ImportError::new(kind, msg)
}

/// Parses `bytes` (`.glb` or self-contained `.gltf`).
pub fn parse(bytes: &[u8]) -> Result<Container> {
    if bytes.len() > MAX_FILE_BYTES {
        return Err(err(
            ErrorKind::TooLarge,
            format!(
                "the file is {:.1} MiB; at most {} MiB are accepted",
                bytes.len() as f64 / (1024.0 * 1024.0),
                MAX_FILE_BYTES / (1024 * 1024)
            ),
        ));
    }
    let is_glb = bytes.starts_with(b"glTF");
    if is_glb {
        check_glb_header(bytes)?;
    } else {
        let first = bytes
            .iter()
            .find(|b| !b.is_ascii_whitespace() && **b != 0xEF && **b != 0xBB && **b != 0xBF);
        if first != Some(&b'{') {
            return Err(err(
                ErrorKind::NotGltf,
                "not a glTF file: it neither starts with the GLB magic 'glTF' nor is glTF JSON text",
            ));
        }
    }
    let gltf = gltf::Gltf::from_slice_without_validation(bytes).map_err(|e| describe(e, is_glb))?;
    let blob = gltf.blob;
    let root = gltf.document.into_json();
    validate(&root)?;
    let buffers = load_buffers(&root, blob)?;
    for (i, image) in root.images.iter().enumerate() {
        if let Some(uri) = &image.uri {
            if !uri.starts_with("data:") {
                return Err(err(
                    ErrorKind::ExternalResource,
                    format!(
                        "image {i} refers to the external file '{}'; only self-contained files are accepted (.glb, or .gltf with data: URIs); nothing is fetched",
                        shorten(uri)
                    ),
                ));
            }
        }
    }
    Ok(Container { root, buffers })
}

/// GLB header and chunk table checks with specific messages (`gltf` reports
/// these too, but in terms of its internals).
fn check_glb_header(bytes: &[u8]) -> Result<()> {
    let u32_at = |o: usize| -> Option<u32> {
        let b = bytes.get(o..o + 4)?;
        Some(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    };
    let (Some(version), Some(length)) = (u32_at(4), u32_at(8)) else {
        return Err(err(
            ErrorKind::BadContainer,
            "truncated GLB: the 12-byte header is cut short",
        ));
    };
    if version != 2 {
        return Err(err(
            ErrorKind::BadContainer,
            format!("GLB version {version}; only glTF 2.0 (version 2) is supported"),
        ));
    }
    if (length as usize) > bytes.len() {
        return Err(err(
            ErrorKind::BadContainer,
            format!(
                "truncated GLB: the header announces {length} bytes but the file has {}",
                bytes.len()
            ),
        ));
    }
    let Some(json_len) = u32_at(12) else {
        return Err(err(ErrorKind::BadContainer, "truncated GLB: no JSON chunk"));
    };
    if u32_at(16) != Some(0x4E4F_534A) {
        return Err(err(
            ErrorKind::BadContainer,
            "malformed GLB: the first chunk is not JSON",
        ));
    }
    if 20 + json_len as usize > length as usize {
        return Err(err(
            ErrorKind::BadContainer,
            format!(
                "truncated GLB: the JSON chunk announces {json_len} bytes past the end of the file"
            ),
        ));
    }
    Ok(())
}

fn describe(e: gltf::Error, is_glb: bool) -> ImportError {
    match e {
        gltf::Error::Binary(b) => err(
            ErrorKind::BadContainer,
            format!("malformed GLB container: {b:?}"),
        ),
        gltf::Error::Deserialize(d) => err(
            ErrorKind::InvalidGltf,
            format!(
                "the {} is not valid glTF 2.0 JSON: {d}",
                if is_glb { "GLB's JSON chunk" } else { "file" }
            ),
        ),
        other => err(
            ErrorKind::InvalidGltf,
            format!("not a valid glTF 2.0 file: {other}"),
        ),
    }
}

/// Schema and index validation, except for the `extensionsRequired` list
/// (`gltf` refuses any extension it does not implement; most are about
/// materials, which the importer ignores).
fn validate(root: &json::Root) -> Result<()> {
    use json::validation::Validate;
    for ext in &root.extensions_required {
        if GEOMETRY_EXTENSIONS.contains(&ext.as_str()) {
            return Err(err(
                ErrorKind::UnsupportedExtension,
                format!("the file requires '{ext}' (compressed geometry), which the importer cannot read; export without mesh compression"),
            ));
        }
    }
    precheck(root)?;
    let mut errors: Vec<String> = Vec::new();
    root.validate(root, json::Path::new, &mut |path, error| {
        let p = path().to_string();
        if !p.starts_with("extensionsRequired") && errors.len() < 4 {
            errors.push(format!("{p}: {error}"));
        }
    });
    if errors.is_empty() {
        Ok(())
    } else {
        Err(err(
            ErrorKind::InvalidGltf,
            format!("the file is not valid glTF 2.0: {}", errors.join("; ")),
        ))
    }
}

/// Index checks `gltf-json` 1.4.1's own validation relies on but does not
/// make first: its primitive hook indexes `accessors[POSITION]` unchecked and
/// panics on a dangling index (found by the fuzz test).
fn precheck(root: &json::Root) -> Result<()> {
    let n = root.accessors.len();
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, prim) in mesh.primitives.iter().enumerate() {
            let attrs = prim.attributes.values().map(|a| a.value());
            let targets = prim.targets.iter().flatten().flat_map(|t| {
                [t.positions, t.normals, t.tangents]
                    .into_iter()
                    .flatten()
                    .map(|a| a.value())
            });
            let indices = prim.indices.map(|a| a.value());
            if let Some(bad) = attrs.chain(targets).chain(indices).find(|&a| a >= n) {
                return Err(err(
                    ErrorKind::InvalidGltf,
                    format!("the file is not valid glTF 2.0: mesh {m} primitive {p} refers to accessor {bad}, but the file has {n}"),
                ));
            }
        }
    }
    Ok(())
}

fn load_buffers(root: &json::Root, blob: Option<Vec<u8>>) -> Result<Vec<Vec<u8>>> {
    let mut blob = blob;
    let mut out = Vec::with_capacity(root.buffers.len());
    for (i, b) in root.buffers.iter().enumerate() {
        let declared = b.byte_length.0;
        let data = match &b.uri {
            None => blob.take().ok_or_else(|| {
                err(
                    ErrorKind::BadContainer,
                    format!("buffer {i} has no uri but the file has no (or already used) GLB binary chunk"),
                )
            })?,
            Some(uri) if uri.starts_with("data:") => {
                let Some(comma) = uri.find(',') else {
                    return Err(err(ErrorKind::BadData, format!("buffer {i}: malformed data: URI (no comma)")));
                };
                if !uri[..comma].ends_with(";base64") {
                    return Err(err(ErrorKind::BadData, format!("buffer {i}: data: URI is not base64-encoded")));
                }
                DATA_URI_BASE64.decode(&uri[comma + 1..]).map_err(|e| {
                    err(ErrorKind::BadData, format!("buffer {i}: the data: URI is not valid base64 ({e})"))
                })?
            }
            Some(uri) => {
                return Err(err(
                    ErrorKind::ExternalResource,
                    format!(
                        "buffer {i} refers to the external file '{}'; only self-contained files are accepted (.glb, or .gltf with data: URIs); nothing is fetched",
                        shorten(uri)
                    ),
                ))
            }
        };
        if (data.len() as u64) < declared {
            return Err(err(
                ErrorKind::BadData,
                format!(
                    "buffer {i} declares {declared} bytes but holds only {} (truncated file?)",
                    data.len()
                ),
            ));
        }
        out.push(data);
    }
    Ok(out)
}

/// A URI for a message: at most 80 characters.
fn shorten(uri: &str) -> String {
    if uri.chars().count() <= 80 {
        uri.to_string()
    } else {
        let s: String = uri.chars().take(77).collect();
        format!("{s}...")
    }
}
