//! The node tree: parents, and each node's world transform in the default pose.
//!
//! glTF promises a forest but a hostile file can list a node as the child of
//! two parents or build a cycle; both are refused here, before anything
//! recurses. Transforms are composed in `f64` and checked for NaN and
//! absurd magnitudes.

use crate::accessor::MAX_MAGNITUDE;
use crate::error::{ErrorKind, ImportError, Result};
use crate::math::Affine;
use gltf::json::Root;

/// Most nodes a file may have.
pub const MAX_NODES: usize = 100_000;

/// Parents and world transforms of every node.
pub struct Scene {
    /// Parent node of each node.
    pub parent: Vec<Option<usize>>,
    /// World transform of each node in the file's default pose (file units, glTF axes).
    pub world: Vec<Affine>,
    /// Nodes that belong to the scene being imported.
    pub in_scene: Vec<bool>,
}

/// A node's display name (`node 7` when it has none).
pub fn node_name(root: &Root, n: usize) -> String {
    root.nodes
        .get(n)
        .and_then(|node| node.name.clone())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| format!("node {n}"))
}

/// Builds the node forest of `root`.
pub fn build(root: &Root) -> Result<Scene> {
    let n = root.nodes.len();
    if n > MAX_NODES {
        return Err(ImportError::new(
            ErrorKind::InvalidGltf,
            format!("{n} nodes; at most {MAX_NODES} are accepted"),
        ));
    }
    let mut parent: Vec<Option<usize>> = vec![None; n];
    for (p, node) in root.nodes.iter().enumerate() {
        for c in node.children.iter().flatten() {
            let c = c.value();
            if c >= n {
                return Err(ImportError::new(
                    ErrorKind::InvalidGltf,
                    format!("node {p} lists child {c}, which does not exist"),
                ));
            }
            if parent[c].is_some() || c == p {
                return Err(ImportError::new(
                    ErrorKind::InvalidGltf,
                    format!("node {c} ('{}') has more than one parent: the node hierarchy is not a tree", node_name(root, c)),
                ));
            }
            parent[c] = Some(p);
        }
    }
    let local: Vec<Affine> = root
        .nodes
        .iter()
        .map(|node| match node.matrix {
            Some(m) => Affine::from_cols16(&m),
            None => Affine::from_trs(
                node.translation.unwrap_or([0.0; 3]),
                node.rotation.map_or([0.0, 0.0, 0.0, 1.0], |q| q.0),
                node.scale.unwrap_or([1.0; 3]),
            ),
        })
        .collect();
    for (i, l) in local.iter().enumerate() {
        let huge =
            l.m.c
                .iter()
                .chain([&l.t])
                .any(|c| c.x.abs().max(c.y.abs()).max(c.z.abs()) > MAX_MAGNITUDE);
        if !l.is_finite() || huge {
            return Err(ImportError::new(
                ErrorKind::BadData,
                format!(
                    "node {i} ('{}') has a non-finite or huge transform",
                    node_name(root, i)
                ),
            ));
        }
    }
    // Depth-first from every parentless node; anything left unvisited is on a cycle.
    let mut world = vec![Affine::IDENTITY; n];
    let mut visited = vec![false; n];
    let mut stack: Vec<usize> = (0..n).filter(|&i| parent[i].is_none()).collect();
    while let Some(i) = stack.pop() {
        visited[i] = true;
        world[i] = match parent[i] {
            Some(p) => world[p].mul(&local[i]),
            None => local[i],
        };
        for c in root.nodes[i].children.iter().flatten() {
            stack.push(c.value());
        }
    }
    if let Some(i) = visited.iter().position(|v| !v) {
        return Err(ImportError::new(
            ErrorKind::InvalidGltf,
            format!(
                "node {i} ('{}') is part of a cycle in the node hierarchy",
                node_name(root, i)
            ),
        ));
    }
    let scene_roots: Vec<usize> =
        match root.scene.map(|s| s.value()).or(if root.scenes.is_empty() {
            None
        } else {
            Some(0)
        }) {
            Some(s) => root
                .scenes
                .get(s)
                .map(|sc| {
                    sc.nodes
                        .iter()
                        .map(|x| x.value())
                        .filter(|&x| x < n)
                        .collect()
                })
                .unwrap_or_default(),
            None => (0..n).filter(|&i| parent[i].is_none()).collect(),
        };
    let mut in_scene = vec![false; n];
    let mut stack = scene_roots;
    while let Some(i) = stack.pop() {
        if in_scene[i] {
            continue;
        }
        in_scene[i] = true;
        for c in root.nodes[i].children.iter().flatten() {
            stack.push(c.value());
        }
    }
    Ok(Scene {
        parent,
        world,
        in_scene,
    })
}
