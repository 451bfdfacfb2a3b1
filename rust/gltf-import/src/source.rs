//! What to build bodies from: the bones (or rigid mesh nodes) and the vertices each one moves.
//!
//! Skinned files: the skin moving the most vertices is used (a file can hold
//! several, e.g. a body and a separate prop rig). Its joints are the bones;
//! a bone's parent is its nearest ancestor node that is also a joint of that
//! skin, so helper nodes between bones are transparent. Vertices are skinned
//! into the default pose (`Σ wᵢ · jointWorldᵢ · inverseBindᵢ · v`) and each is
//! owned by the bone with the largest weight. Unskinned meshes hanging under
//! a bone (a helmet under the head) ride with that bone.
//!
//! Files without a usable skin but with two or more mesh nodes are a rigid
//! hierarchy (robots, mechanical models): every mesh node is a bone owning
//! its own vertices, parented to its nearest mesh-node ancestor.

use crate::accessor;
use crate::container::Container;
use crate::error::{ErrorKind, ImportError, Result};
use crate::math::{v3, Affine, V3};
use crate::scene::{node_name, Scene};
use gltf::json::mesh::Semantic;
use gltf::json::validation::Checked;

/// Most bones (skin joints or rigid mesh nodes) accepted.
pub const MAX_BONES: usize = 256;
/// Most vertices considered over all meshes.
pub const MAX_VERTICES: usize = 4_000_000;

/// One bone of the source rig.
#[derive(Debug, Clone)]
pub struct Bone {
    /// glTF node index.
    pub node: usize,
    /// The node's name as in the file.
    pub name: String,
    /// Parent bone (index into `Model::bones`).
    pub parent: Option<usize>,
    /// World transform in the default pose (file units, glTF axes).
    pub world: Affine,
    /// Whether any vertex gives this bone a weight above 1e-4.
    pub weighted: bool,
}

/// The rig and its vertices in the default pose.
pub struct Model {
    /// Bones, parents before children.
    pub bones: Vec<Bone>,
    /// Vertex positions (world, file units, glTF axes).
    pub verts: Vec<V3>,
    /// Owning (dominant) bone of each vertex.
    pub owner: Vec<u32>,
    /// The skin used, or `None` for a rigid hierarchy.
    pub skin: Option<usize>,
    /// Notes for the report.
    pub warnings: Vec<String>,
}

fn positions(c: &Container, acc: usize, what: &str) -> Result<Vec<V3>> {
    let (n, data) = accessor::read(&c.root, &c.buffers, acc, what)?;
    if n != 3 {
        return Err(ImportError::new(
            ErrorKind::BadData,
            format!("accessor {acc} ({what}) is not VEC3"),
        ));
    }
    Ok(data.chunks_exact(3).map(|p| v3(p[0], p[1], p[2])).collect())
}

fn attr(p: &gltf::json::mesh::Primitive, s: Semantic) -> Option<usize> {
    p.attributes.get(&Checked::Valid(s)).map(|i| i.value())
}

/// Counts the skinned vertices each skin moves (meshes on in-scene nodes).
fn skinned_vertex_counts(c: &Container, scene: &Scene) -> Vec<u64> {
    let mut counts = vec![0u64; c.root.skins.len()];
    for (i, node) in c.root.nodes.iter().enumerate() {
        let (Some(s), Some(m)) = (node.skin, node.mesh) else {
            continue;
        };
        if !scene.in_scene[i] {
            continue;
        }
        let Some(mesh) = c.root.meshes.get(m.value()) else {
            continue;
        };
        for p in &mesh.primitives {
            if attr(p, Semantic::Joints(0)).is_none() || attr(p, Semantic::Weights(0)).is_none() {
                continue;
            }
            if let Some(a) = attr(p, Semantic::Positions).and_then(|a| c.root.accessors.get(a)) {
                if let Some(x) = counts.get_mut(s.value()) {
                    *x += a.count.0;
                }
            }
        }
    }
    counts
}

/// Extracts the rig to build the ragdoll from.
pub fn extract(c: &Container, scene: &Scene) -> Result<Model> {
    let counts = skinned_vertex_counts(c, scene);
    let best = counts
        .iter()
        .enumerate()
        .filter(|(_, n)| **n > 0)
        .max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(&a.0)))
        .map(|(i, _)| i);
    let mut warnings = Vec::new();
    match best {
        Some(s) => {
            if counts.iter().filter(|n| **n > 0).count() > 1 {
                warnings.push(format!(
                    "the file has {} skins with vertices; using skin {s} ('{}'), which moves the most ({} vertices)",
                    counts.iter().filter(|n| **n > 0).count(),
                    c.root.skins[s].name.clone().unwrap_or_default(),
                    counts[s]
                ));
            }
            skinned(c, scene, s, warnings)
        }
        None => rigid(c, scene, warnings),
    }
}

/// Bones in parent-before-child order given each bone's nearest bone ancestor.
fn order_bones(nodes: &[usize], scene: &Scene, root: &gltf::json::Root) -> Vec<Bone> {
    let is_bone = |n: usize| nodes.iter().position(|&b| b == n);
    let parent_bone = |n: usize| {
        let mut cur = scene.parent[n];
        while let Some(p) = cur {
            if let Some(b) = is_bone(p) {
                return Some(b);
            }
            cur = scene.parent[p];
        }
        None
    };
    let parents: Vec<Option<usize>> = nodes.iter().map(|&n| parent_bone(n)).collect();
    // Depth of each bone; sort by depth (stable) so parents come first.
    let depth = |mut b: usize| {
        let mut d = 0;
        while let Some(p) = parents[b] {
            b = p;
            d += 1;
            if d > nodes.len() {
                break;
            }
        }
        d
    };
    let mut order: Vec<usize> = (0..nodes.len()).collect();
    order.sort_by_key(|&b| depth(b));
    let new_index = |old: usize| order.iter().position(|&o| o == old);
    order
        .iter()
        .map(|&old| Bone {
            node: nodes[old],
            name: node_name(root, nodes[old]),
            parent: parents[old].and_then(new_index),
            world: scene.world[nodes[old]],
            weighted: false,
        })
        .collect()
}

fn skinned(c: &Container, scene: &Scene, s: usize, mut warnings: Vec<String>) -> Result<Model> {
    let root = &c.root;
    let skin = &root.skins[s];
    let joints: Vec<usize> = skin.joints.iter().map(|j| j.value()).collect();
    if joints.len() > MAX_BONES {
        return Err(ImportError::new(
            ErrorKind::TooManyBones,
            format!(
                "skin {s} has {} bones; at most {MAX_BONES} are accepted",
                joints.len()
            ),
        ));
    }
    if joints.is_empty() {
        return Err(ImportError::new(
            ErrorKind::NothingToArticulate,
            format!("skin {s} has no joints"),
        ));
    }
    if let Some(&bad) = joints.iter().find(|&&n| n >= root.nodes.len()) {
        return Err(ImportError::new(
            ErrorKind::InvalidGltf,
            format!("skin {s} lists joint node {bad}, which does not exist"),
        ));
    }
    let mut dedup = joints.clone();
    dedup.sort_unstable();
    dedup.dedup();
    if dedup.len() != joints.len() {
        return Err(ImportError::new(
            ErrorKind::InvalidGltf,
            format!("skin {s} lists the same joint node twice"),
        ));
    }
    let mut bones = order_bones(&joints, scene, root);
    // Skin-joint index → bone index.
    let bone_of: Vec<usize> = joints
        .iter()
        .map(|&n| bones.iter().position(|b| b.node == n).unwrap_or(0))
        .collect();
    let ibm: Vec<Affine> = match skin.inverse_bind_matrices {
        Some(a) => {
            let (n, data) = accessor::read(
                root,
                &c.buffers,
                a.value(),
                &format!("inverse bind matrices of skin {s}"),
            )?;
            if n != 16 || data.len() / 16 < joints.len() {
                return Err(ImportError::new(
                    ErrorKind::BadData,
                    format!("skin {s}: the inverse bind matrices are not one MAT4 per joint"),
                ));
            }
            data.chunks_exact(16)
                .map(|m| {
                    let f: [f32; 16] = core::array::from_fn(|i| m[i] as f32);
                    Affine::from_cols16(&f)
                })
                .collect()
        }
        None => vec![Affine::IDENTITY; joints.len()],
    };
    let skin_mats: Vec<Affine> = joints
        .iter()
        .zip(&ibm)
        .map(|(&n, m)| scene.world[n].mul(m))
        .collect();
    let mut verts = Vec::new();
    let mut owner = Vec::new();
    let mut weighted = vec![false; bones.len()];
    let mut ignored_meshes = 0usize;
    let mut other_skin_meshes = 0usize;
    for (ni, node) in root.nodes.iter().enumerate() {
        let Some(m) = node.mesh else { continue };
        if !scene.in_scene[ni] {
            continue;
        }
        let Some(mesh) = root.meshes.get(m.value()) else {
            continue;
        };
        let what = |p: usize, a: &str| format!("{a} of mesh {} primitive {p}", m.value());
        if node.skin.map(|x| x.value()) == Some(s) {
            for (pi, p) in mesh.primitives.iter().enumerate() {
                let (Some(pa), Some(ja), Some(wa)) = (
                    attr(p, Semantic::Positions),
                    attr(p, Semantic::Joints(0)),
                    attr(p, Semantic::Weights(0)),
                ) else {
                    continue;
                };
                let pos = positions(c, pa, &what(pi, "POSITION"))?;
                let mut sets = vec![(ja, wa)];
                let mut k = 1;
                while let (Some(j), Some(w)) =
                    (attr(p, Semantic::Joints(k)), attr(p, Semantic::Weights(k)))
                {
                    sets.push((j, w));
                    k += 1;
                    if k > 8 {
                        break;
                    }
                }
                let mut set_data = Vec::new();
                for (j, w) in &sets {
                    let (nj, jd) = accessor::read(root, &c.buffers, *j, &what(pi, "JOINTS"))?;
                    let (nw, wd) = accessor::read(root, &c.buffers, *w, &what(pi, "WEIGHTS"))?;
                    if nj != 4 || nw != 4 || jd.len() < pos.len() * 4 || wd.len() < pos.len() * 4 {
                        return Err(ImportError::new(
                            ErrorKind::BadData,
                            format!("mesh {} primitive {pi}: JOINTS/WEIGHTS are not VEC4 with one entry per vertex", m.value()),
                        ));
                    }
                    set_data.push((jd, wd));
                }
                if verts.len() + pos.len() > MAX_VERTICES {
                    return Err(ImportError::new(
                        ErrorKind::TooLarge,
                        format!("more than {MAX_VERTICES} vertices"),
                    ));
                }
                for (vi, v) in pos.iter().enumerate() {
                    let mut sum_w = 0.0;
                    let mut p_acc = V3::ZERO;
                    let mut best = (0.0f64, usize::MAX);
                    for (jd, wd) in &set_data {
                        for k in 0..4 {
                            let w = wd[vi * 4 + k];
                            if w <= 0.0 {
                                continue;
                            }
                            let j = jd[vi * 4 + k];
                            if j < 0.0 || j as usize >= joints.len() || j.fract() != 0.0 {
                                return Err(ImportError::new(
                                    ErrorKind::BadData,
                                    format!(
                                        "mesh {} primitive {pi}: vertex {vi} refers to joint {j}, but skin {s} has {} joints",
                                        m.value(),
                                        joints.len()
                                    ),
                                ));
                            }
                            let j = j as usize;
                            sum_w += w;
                            p_acc = p_acc + skin_mats[j].point(*v) * w;
                            if w > 1e-4 {
                                weighted[bone_of[j]] = true;
                            }
                            if w > best.0 {
                                best = (w, j);
                            }
                        }
                    }
                    if sum_w <= 1e-6 || best.1 == usize::MAX {
                        continue;
                    }
                    let p = p_acc * (1.0 / sum_w);
                    if !p.is_finite()
                        || p.x.abs().max(p.y.abs()).max(p.z.abs()) > accessor::MAX_MAGNITUDE
                    {
                        return Err(ImportError::new(
                            ErrorKind::BadData,
                            format!("mesh {} primitive {pi}: skinning vertex {vi} gives a non-finite or huge position", m.value()),
                        ));
                    }
                    verts.push(p);
                    owner.push(bone_of[best.1] as u32);
                }
            }
        } else if node.skin.is_some() {
            other_skin_meshes += 1;
        } else {
            // A rigid mesh riding on a bone: owned by its nearest bone ancestor.
            let mut cur = Some(ni);
            let mut bone = None;
            while let Some(x) = cur {
                if let Some(b) = bones.iter().position(|b| b.node == x) {
                    bone = Some(b);
                    break;
                }
                cur = scene.parent[x];
            }
            let Some(b) = bone else {
                ignored_meshes += 1;
                continue;
            };
            for (pi, p) in mesh.primitives.iter().enumerate() {
                let Some(pa) = attr(p, Semantic::Positions) else {
                    continue;
                };
                let pos = positions(c, pa, &what(pi, "POSITION"))?;
                if verts.len() + pos.len() > MAX_VERTICES {
                    return Err(ImportError::new(
                        ErrorKind::TooLarge,
                        format!("more than {MAX_VERTICES} vertices"),
                    ));
                }
                for v in pos {
                    verts.push(scene.world[ni].point(v));
                    owner.push(b as u32);
                }
                weighted[b] = true;
            }
        }
    }
    if ignored_meshes > 0 {
        warnings.push(format!("{ignored_meshes} unskinned mesh node(s) outside the skeleton were ignored (props, ground planes)"));
    }
    if other_skin_meshes > 0 {
        warnings.push(format!(
            "{other_skin_meshes} mesh node(s) bound to other skins were ignored"
        ));
    }
    for (b, w) in bones.iter_mut().zip(weighted) {
        b.weighted = w;
    }
    if verts.is_empty() {
        return Err(ImportError::new(
            ErrorKind::NothingToArticulate,
            format!("skin {s}: no vertex has a positive weight"),
        ));
    }
    if bones.iter().filter(|b| b.parent.is_none()).count() > 1 {
        warnings.push(format!(
            "the skeleton has {} root bones; extra roots are attached to the main body",
            bones.iter().filter(|b| b.parent.is_none()).count()
        ));
    }
    Ok(Model {
        bones,
        verts,
        owner,
        skin: Some(s),
        warnings,
    })
}

fn rigid(c: &Container, scene: &Scene, warnings: Vec<String>) -> Result<Model> {
    let root = &c.root;
    let mesh_nodes: Vec<usize> = (0..root.nodes.len())
        .filter(|&i| scene.in_scene[i] && root.nodes[i].mesh.is_some())
        .collect();
    if mesh_nodes.len() < 2 {
        let has_skin = !root.skins.is_empty();
        return Err(ImportError::new(
            ErrorKind::NothingToArticulate,
            format!(
                "nothing to articulate: the file has {} and {} mesh node{} in its scene; it needs a skinned mesh with a skeleton, or a hierarchy of two or more mesh nodes",
                if has_skin { "no skin that moves any vertex" } else { "no skin" },
                mesh_nodes.len(),
                if mesh_nodes.len() == 1 { "" } else { "s" }
            ),
        ));
    }
    if mesh_nodes.len() > MAX_BONES {
        return Err(ImportError::new(
            ErrorKind::TooManyBones,
            format!(
                "{} mesh nodes; at most {MAX_BONES} rigid parts are accepted",
                mesh_nodes.len()
            ),
        ));
    }
    let mut bones = order_bones(&mesh_nodes, scene, root);
    let mut verts = Vec::new();
    let mut owner = Vec::new();
    for (b, bone) in bones.iter_mut().enumerate() {
        let node = &root.nodes[bone.node];
        let Some(mesh) = node.mesh.and_then(|m| root.meshes.get(m.value())) else {
            continue;
        };
        for (pi, p) in mesh.primitives.iter().enumerate() {
            let Some(pa) = attr(p, Semantic::Positions) else {
                continue;
            };
            let pos = positions(
                c,
                pa,
                &format!("POSITION of node {} primitive {pi}", bone.node),
            )?;
            if verts.len() + pos.len() > MAX_VERTICES {
                return Err(ImportError::new(
                    ErrorKind::TooLarge,
                    format!("more than {MAX_VERTICES} vertices"),
                ));
            }
            for v in pos {
                verts.push(bone.world.point(v));
                owner.push(b as u32);
            }
            bone.weighted = true;
        }
    }
    if verts.is_empty() {
        return Err(ImportError::new(
            ErrorKind::NothingToArticulate,
            "the mesh nodes hold no vertices",
        ));
    }
    Ok(Model {
        bones,
        verts,
        owner,
        skin: None,
        warnings,
    })
}
