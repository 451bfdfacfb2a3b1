//! Bad input: each case gives an `ImportError` of the right kind with a
//! message naming the problem, and a fuzz loop over the real files never panics.

mod import_util;

use gltf_import::{import_gltf, ErrorKind, ImportOptions};
use import_util::*;
use serde_json::json;

fn opts() -> ImportOptions {
    ImportOptions::default()
}

fn fails(bytes: &[u8], kind: ErrorKind, words: &[&str]) {
    match import_gltf(bytes, &opts()) {
        Ok(r) => panic!(
            "expected {kind:?}, got a creature with {} parts",
            r.report.parts
        ),
        Err(e) => {
            println!("{kind:?}: {e}");
            assert_eq!(e.kind, kind, "{e}");
            for w in words {
                assert!(e.message.contains(w), "message lacks '{w}': {e}");
            }
        }
    }
}

#[test]
fn not_gltf() {
    fails(b"hello, world", ErrorKind::NotGltf, &["not a glTF file"]);
    fails(b"", ErrorKind::NotGltf, &["not a glTF file"]);
    let mut png = model("RiggedFigure.glb");
    png[..4].copy_from_slice(b"\x89PNG");
    fails(&png, ErrorKind::NotGltf, &["GLB magic"]);
}

#[test]
fn flipped_magic_and_version() {
    let mut b = model("RiggedFigure.glb");
    b[3] = b'G';
    fails(&b, ErrorKind::NotGltf, &["not a glTF file"]);
    let mut b = model("RiggedFigure.glb");
    b[4] = 1;
    fails(&b, ErrorKind::BadContainer, &["version 1"]);
}

#[test]
fn truncated_glb() {
    let b = model("RiggedFigure.glb");
    fails(
        &b[..b.len() / 2],
        ErrorKind::BadContainer,
        &["truncated GLB", "announces"],
    );
    fails(&b[..10], ErrorKind::BadContainer, &["truncated GLB"]);
    fails(&b[..30], ErrorKind::BadContainer, &["truncated GLB"]);
}

#[test]
fn gltf_with_data_uri_imports_like_the_glb() {
    let glb = model("RiggedFigure.glb");
    let (json, _) = glb_to_gltf(&glb);
    let text = serde_json::to_vec(&json).expect("json");
    let a = import_gltf(&glb, &opts()).expect("glb");
    let b = import_gltf(&text, &opts()).expect("gltf");
    // The same creature; only the source file's size and hash differ.
    assert_eq!(
        without_source(&a.creature_json),
        without_source(&b.creature_json)
    );
}

#[test]
fn external_buffer_and_image_refused() {
    let (mut json, bin) = split_glb(&model("RiggedFigure.glb"));
    json["buffers"][0]["uri"] = json!("RiggedFigure0.bin");
    let text = serde_json::to_vec(&json).expect("json");
    fails(
        &text,
        ErrorKind::ExternalResource,
        &["buffer 0", "RiggedFigure0.bin", "nothing is fetched"],
    );
    json["buffers"][0]["uri"] = json!("https://example.com/x.bin");
    fails(
        &join_glb(&json, &bin),
        ErrorKind::ExternalResource,
        &["https://example.com/x.bin"],
    );
    let (mut json, bin) = split_glb(&model("RiggedFigure.glb"));
    json["images"] = json!([{"uri": "skin.png"}]);
    fails(
        &join_glb(&json, &bin),
        ErrorKind::ExternalResource,
        &["image 0", "skin.png"],
    );
}

#[test]
fn no_skin_and_no_hierarchy() {
    let (mut json, bin) = split_glb(&model("RiggedFigure.glb"));
    json.as_object_mut().expect("object").remove("skins");
    for n in json["nodes"].as_array_mut().expect("nodes") {
        n.as_object_mut().expect("node").remove("skin");
    }
    fails(
        &join_glb(&json, &bin),
        ErrorKind::NothingToArticulate,
        &["no skin", "1 mesh node"],
    );
}

#[test]
fn degenerate_bones() {
    // Zero scale on the armature: every skinned vertex collapses.
    let (mut json, bin) = split_glb(&model("RiggedFigure.glb"));
    let joints: Vec<usize> = json["skins"][0]["joints"]
        .as_array()
        .expect("joints")
        .iter()
        .map(|v| v.as_u64().expect("index") as usize)
        .collect();
    let root = joints[0];
    json["nodes"][root]["scale"] = json!([0.0, 0.0, 0.0]);
    fails(
        &join_glb(&json, &bin),
        ErrorKind::Degenerate,
        &["degenerate"],
    );
    // Every bone at its parent's position: zero-length bones.
    let (mut json, bin) = split_glb(&model("RiggedFigure.glb"));
    for &j in &joints[1..] {
        json["nodes"][j]["translation"] = json!([0.0, 0.0, 0.0]);
    }
    fails(
        &join_glb(&json, &bin),
        ErrorKind::Degenerate,
        &["zero-length bones"],
    );
}

fn position_offset(json: &serde_json::Value) -> usize {
    let mesh = &json["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
    let acc = &json["accessors"][mesh.as_u64().expect("pos") as usize];
    let view = &json["bufferViews"][acc["bufferView"].as_u64().expect("view") as usize];
    (view["byteOffset"].as_u64().unwrap_or(0) + acc["byteOffset"].as_u64().unwrap_or(0)) as usize
}

#[test]
fn nan_and_huge_values() {
    let (json, bin) = split_glb(&model("RiggedFigure.glb"));
    let at = position_offset(&json);
    let mut nan = bin.clone();
    nan[at..at + 4].copy_from_slice(&f32::NAN.to_le_bytes());
    fails(
        &join_glb(&json, &nan),
        ErrorKind::BadData,
        &["POSITION", "non-finite"],
    );
    let mut inf = bin.clone();
    inf[at + 8..at + 12].copy_from_slice(&f32::INFINITY.to_le_bytes());
    fails(&join_glb(&json, &inf), ErrorKind::BadData, &["non-finite"]);
    let mut huge = bin.clone();
    huge[at + 4..at + 8].copy_from_slice(&1.0e30f32.to_le_bytes());
    fails(&join_glb(&json, &huge), ErrorKind::BadData, &["huge value"]);
    // A node transform of 1e30, and one beyond f32 (refused by the parser).
    let (mut json, bin) = split_glb(&model("RiggedFigure.glb"));
    json["nodes"][0]["translation"] = json!([1e30, 0.0, 0.0]);
    json["nodes"][0]
        .as_object_mut()
        .expect("node")
        .remove("matrix");
    fails(
        &join_glb(&json, &bin),
        ErrorKind::BadData,
        &["node 0", "non-finite or huge"],
    );
    json["nodes"][0]["translation"] = json!([1e300, 0.0, 0.0]);
    fails(
        &join_glb(&json, &bin),
        ErrorKind::InvalidGltf,
        &["number out of range"],
    );
}

#[test]
fn out_of_bounds_accessor() {
    let (mut json, bin) = split_glb(&model("RiggedFigure.glb"));
    let pos = json["meshes"][0]["primitives"][0]["attributes"]["POSITION"]
        .as_u64()
        .expect("pos") as usize;
    json["accessors"][pos]["count"] = json!(100_000);
    fails(&join_glb(&json, &bin), ErrorKind::BadData, &["do not fit"]);
}

#[test]
fn too_many_bones() {
    let (mut json, bin) = split_glb(&model("RiggedFigure.glb"));
    let first = json["nodes"].as_array().expect("nodes").len();
    let extra: Vec<usize> = (first..first + 300).collect();
    for _ in &extra {
        json["nodes"]
            .as_array_mut()
            .expect("nodes")
            .push(json!({"name": "extra"}));
    }
    let mut joints = json["skins"][0]["joints"]
        .as_array()
        .expect("joints")
        .clone();
    joints.extend(extra.iter().map(|&i| json!(i)));
    json["skins"][0]["joints"] = json!(joints);
    json["scenes"][0]["nodes"]
        .as_array_mut()
        .expect("scene")
        .extend(extra.iter().map(|&i| json!(i)));
    fails(
        &join_glb(&json, &bin),
        ErrorKind::TooManyBones,
        &["319 bones", "at most 256"],
    );
}

#[test]
fn too_large() {
    let mut b = vec![0u8; 65 * 1024 * 1024];
    b[..4].copy_from_slice(b"glTF");
    fails(&b, ErrorKind::TooLarge, &["65.0 MiB", "at most 64 MiB"]);
}

#[test]
fn required_compression_refused() {
    let (mut json, bin) = split_glb(&model("RiggedFigure.glb"));
    json["extensionsRequired"] = json!(["KHR_draco_mesh_compression"]);
    json["extensionsUsed"] = json!(["KHR_draco_mesh_compression"]);
    fails(
        &join_glb(&json, &bin),
        ErrorKind::UnsupportedExtension,
        &["KHR_draco_mesh_compression"],
    );
}

#[test]
fn too_many_significant_parts() {
    // 80 equal boxes on one root, heaped on a small circle: every one is
    // nearly as large as the model, so raising the thresholds cannot merge them.
    let mut boxes = vec![([0.0, 0.5, 0.0], [0.5, 0.5, 0.5], None)];
    for i in 0..80 {
        let a = i as f32 * 0.0785;
        boxes.push((
            [0.2 * a.cos(), 0.5, 0.2 * a.sin()],
            [0.5, 0.5, 0.5],
            Some(0),
        ));
    }
    let text = rigid_gltf(&boxes, 1.0);
    fails(
        text.as_bytes(),
        ErrorKind::TooManyParts,
        &["significant bones", "creature limit is 64"],
    );
}

#[test]
fn options_checked() {
    let b = model("RiggedSimple.glb");
    let o = ImportOptions {
        max_parts: 100,
        ..ImportOptions::default()
    };
    let e = import_gltf(&b, &o).expect_err("max_parts 100");
    assert_eq!(e.kind, ErrorKind::BadOptions);
}

/// A few thousand random mutations of the real files: byte flips anywhere,
/// truncations, and edits of the JSON's digits (indices, counts, offsets).
#[test]
fn fuzz_never_panics() {
    let files = [
        "RiggedSimple.glb",
        "RiggedFigure.glb",
        "spider-animations.glb",
    ];
    let originals: Vec<Vec<u8>> = files.iter().map(|f| model(f)).collect();
    let mut rng = Rng(std::env::var("FUZZ_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0x9E37_79B9_7F4A_7C15));
    let mut ok = 0;
    let mut errors = 0;
    // FUZZ_ROUNDS=30000 for a longer run.
    let rounds: usize = std::env::var("FUZZ_ROUNDS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(3000);
    for round in 0..rounds {
        let which = round % files.len();
        let src = &originals[which];
        let mut b = src.clone();
        match rng.below(4) {
            0 => {
                for _ in 0..1 + rng.below(8) {
                    let i = rng.below(b.len());
                    b[i] ^= 1 << rng.below(8);
                }
            }
            1 => {
                let n = rng.below(b.len());
                b.truncate(n);
            }
            2 => {
                // Replace a digit in the JSON chunk (same length, so the GLB stays framed).
                let jl = u32::from_le_bytes([b[12], b[13], b[14], b[15]]) as usize;
                for _ in 0..1 + rng.below(4) {
                    let i = 20 + rng.below(jl);
                    if b[i].is_ascii_digit() {
                        b[i] = b'0' + rng.below(10) as u8;
                    }
                }
            }
            _ => {
                // Random words into the binary chunk (geometry, weights, matrices).
                let jl = u32::from_le_bytes([b[12], b[13], b[14], b[15]]) as usize;
                let start = 28 + jl;
                if start + 4 < b.len() {
                    for _ in 0..1 + rng.below(16) {
                        let i = start + rng.below(b.len() - start - 4);
                        let v = rng.next().to_le_bytes();
                        b[i..i + 4].copy_from_slice(&v[..4]);
                    }
                }
            }
        }
        let r = std::panic::catch_unwind(|| import_gltf(&b, &ImportOptions::default()));
        match r {
            Ok(Ok(res)) => {
                ok += 1;
                // Whatever imports must still be a valid creature.
                if let Err(e) =
                    sim::files::CreatureDef::from_json(&res.creature_json, "fuzz.creature.json")
                {
                    panic!(
                        "round {round} ({}): imported but the loader refused it: {e}",
                        files[which]
                    );
                }
            }
            Ok(Err(_)) => errors += 1,
            Err(_) => panic!("round {round} ({}): the importer panicked", files[which]),
        }
    }
    println!("fuzz: {rounds} mutations, {ok} imported (and validated), {errors} refused, 0 panics");
    assert_eq!(ok + errors, rounds);
}

/// Found by the fuzz loop: a dangling POSITION index made `gltf-json`'s own
/// validation panic; it is checked before.
#[test]
fn dangling_accessor_index() {
    let (mut json, bin) = split_glb(&model("RiggedSimple.glb"));
    json["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = json!(99);
    fails(
        &join_glb(&json, &bin),
        ErrorKind::InvalidGltf,
        &["refers to accessor 99"],
    );
}
