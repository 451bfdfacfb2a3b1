//! A task's `driven_axes`: per controlled joint, the axes the network
//! drives (`"z"`, `"yz"`); the joint's other free axes hold rest. Checked
//! here on its own; against the creature (is the axis free, is the joint
//! controlled) in `model::LoadedTask`.

use super::bounds::MAX_JOINTS;
use super::errors::Issue;
use std::collections::BTreeMap;

/// Every entry names some of `x`, `y`, `z`, each once; at most
/// [`MAX_JOINTS`] entries; only with the compact mapping (`compact`).
pub(super) fn check(axes: &BTreeMap<String, String>, compact: bool) -> Result<(), Issue> {
    for (name, letters) in axes {
        check_letters(&format!("driven_axes.{name}"), letters)?;
    }
    if axes.len() > MAX_JOINTS {
        return Err(Issue::new(
            "driven_axes",
            format!("{} joints; at most {MAX_JOINTS}", axes.len()),
        ));
    }
    if !compact {
        return Err(Issue::new(
            "driven_axes",
            "needs \"motor_mapping\": \"compact\" (the paper mapping has 6 outputs per joint whatever it drives)",
        ));
    }
    Ok(())
}

/// `letters` is a non-empty set of distinct axes among `x`, `y`, `z`.
fn check_letters(at: &str, letters: &str) -> Result<(), Issue> {
    let mut seen = [false; 3];
    for c in letters.chars() {
        let i = match c {
            'x' => 0,
            'y' => 1,
            'z' => 2,
            _ => {
                return Err(Issue::new(
                    at,
                    format!("'{c}' is not an axis: list some of x, y, z (e.g. \"z\")"),
                ))
            }
        };
        if seen[i] {
            return Err(Issue::new(at, format!("axis '{c}' is listed twice")));
        }
        seen[i] = true;
    }
    if letters.is_empty() {
        return Err(Issue::new(at, "list at least one axis (x, y, z)"));
    }
    Ok(())
}
