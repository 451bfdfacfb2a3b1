//! Names: bone names turned into creature identifiers, and what a name says about a bone.
//!
//! Creature part and joint names must be `[a-z_][a-z0-9_]*`, at most 40
//! bytes, unique across parts and joints (the evaluator reads `thigh_l.y`).
//! Bone names arrive as `mixamorig:LeftUpLeg`, `Bip01 L Thigh`, `leg_a_1.L`:
//! words are split at separators and lower→upper case changes, joined with
//! `_`, and a prefix shared by every bone (`mixamorig:`) is dropped.
//! Name hints are matched on those words, never on substrings, so `rear`
//! is not an `ear` and `machine` no `shin`.

/// The words of a bone name, lower-case (`LeftUpLeg` → `left`, `up`, `leg`).
pub fn words(name: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut prev_lower = false;
    for ch in name.chars() {
        if ch.is_ascii_alphanumeric() {
            let upper = ch.is_ascii_uppercase();
            let digit = ch.is_ascii_digit();
            let prev_digit = cur.chars().last().is_some_and(|c| c.is_ascii_digit());
            if (upper && prev_lower) || (digit != prev_digit && !cur.is_empty()) {
                out.push(core::mem::take(&mut cur));
            }
            cur.push(ch.to_ascii_lowercase());
            prev_lower = ch.is_ascii_lowercase();
        } else {
            if !cur.is_empty() {
                out.push(core::mem::take(&mut cur));
            }
            prev_lower = false;
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// The prefix (up to and including a `:`) that every name shares, if any.
pub fn common_namespace(names: &[&str]) -> Option<String> {
    let first = names.first()?;
    let colon = first.find(':')?;
    let prefix = &first[..=colon];
    (names.len() > 1 && names.iter().all(|n| n.starts_with(prefix))).then(|| prefix.to_string())
}

/// An identifier for the creature format from a bone name.
pub fn identifier(name: &str, namespace: Option<&str>) -> String {
    let stripped = namespace.and_then(|p| name.strip_prefix(p)).unwrap_or(name);
    let mut s = words(stripped).join("_");
    if s.is_empty() {
        s = "part".to_string();
    }
    if s.starts_with(|c: char| c.is_ascii_digit()) {
        s = format!("b_{s}");
    }
    truncate(&s, 32)
}

fn truncate(s: &str, max: usize) -> String {
    if s.len() <= max {
        s.to_string()
    } else {
        s[..max].trim_end_matches('_').to_string()
    }
}

/// Makes `base` unique against `taken` (`_2`, `_3`, … appended) and claims it.
pub fn unique(base: &str, taken: &mut Vec<String>) -> String {
    let mut name = truncate(base, 36);
    let mut k = 2;
    while taken.contains(&name) {
        name = format!("{}_{k}", truncate(base, 33));
        k += 1;
    }
    taken.push(name.clone());
    name
}

/// A file-style creature name (`[a-z0-9][a-z0-9-]*`).
pub fn file_name(name: &str) -> String {
    let w = words(name).join("-");
    let w = if w.is_empty() {
        "imported".to_string()
    } else {
        w
    };
    truncate(&w, 40).trim_end_matches('-').to_string()
}

fn has(words: &[String], list: &[&str]) -> bool {
    words.iter().any(|w| list.contains(&w.as_str()))
}

/// `a` and `b` next to each other in either order: `LowerLeg` and the
/// animal rigs' `Leg_Lower` name the same bone.
fn adjacent(words: &[String], a: &str, b: &str) -> bool {
    words
        .windows(2)
        .any(|w| (w[0] == a && w[1] == b) || (w[0] == b && w[1] == a))
}

/// Bones that never get a body of their own, whatever their weights:
/// twist/roll bones, fingers and toes, faces, IK and helper bones.
pub fn never_a_body(words: &[String]) -> bool {
    has(
        words,
        &[
            "twist", "roll", "finger", "fingers", "thumb", "index", "middle", "ring", "pinky",
            "little", "toe", "toes", "toebase", "eye", "eyes", "eyelid", "jaw", "brow", "lip",
            "lips", "cheek", "tongue", "ear", "anchor", "teeth", "tooth", "fang", "ik", "pole",
            "target", "ctrl", "helper", "socket", "prop", "weapon", "nub", "end",
        ],
    )
}

/// The words of the mirror-image bone (`l` ↔ `r`, `left` ↔ `right`), if the
/// name has a side.
pub fn mirror_of(words: &[String]) -> Option<Vec<String>> {
    let mut changed = false;
    let out = words
        .iter()
        .map(|w| {
            let m = match w.as_str() {
                "l" => "r",
                "r" => "l",
                "left" => "right",
                "right" => "left",
                "lf" => "rt",
                "rt" => "lf",
                other => other,
            };
            if m != w {
                changed = true;
            }
            m.to_string()
        })
        .collect();
    changed.then_some(out)
}

/// Which way a joint named so bends when it is a hinge.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HingeHint {
    /// A knee: the lower segment swings backward (−x).
    Knee,
    /// An elbow: the lower segment swings forward (+x).
    Elbow,
}

/// Whether the bone below a joint names a knee or an elbow.
pub fn hinge_hint(words: &[String]) -> Option<HingeHint> {
    let pair = |a: &str, b: &str| adjacent(words, a, b);
    if has(
        words,
        &["knee", "shin", "calf", "tibia", "shank", "lowerleg"],
    ) || pair("lower", "leg")
        || pair("low", "leg")
    {
        return Some(HingeHint::Knee);
    }
    if has(words, &["elbow", "forearm", "lowerarm"]) || pair("lower", "arm") || pair("fore", "arm")
    {
        return Some(HingeHint::Elbow);
    }
    None
}

/// What the joint below a bone named so is: below a thigh (`thigh`,
/// `UpLeg`, `upper_leg`) sits a knee, below an upper arm an elbow. Catches
/// rigs whose shin is just `Leg` (Mixamo) or whose forearm has no telling name.
pub fn below_hint(parent_words: &[String]) -> Option<HingeHint> {
    let w = parent_words;
    let pair = |a: &str, b: &str| adjacent(w, a, b);
    if has(w, &["thigh", "upleg", "upperleg", "femur"]) || pair("up", "leg") || pair("upper", "leg")
    {
        return Some(HingeHint::Knee);
    }
    if has(w, &["upperarm", "humerus"]) || pair("upper", "arm") {
        return Some(HingeHint::Elbow);
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_split_case_and_separators() {
        assert_eq!(
            words("mixamorig:LeftUpLeg"),
            ["mixamorig", "left", "up", "leg"]
        );
        assert_eq!(words("leg_a_1.L"), ["leg", "a", "1", "l"]);
        assert_eq!(
            identifier("mixamorig:LeftForeArm", Some("mixamorig:")),
            "left_fore_arm"
        );
        assert_eq!(identifier("3D Bone", None), "b_3_d_bone");
        assert_eq!(hinge_hint(&words("LeftForeArm")), Some(HingeHint::Elbow));
        assert_eq!(hinge_hint(&words("calf_l")), Some(HingeHint::Knee));
        assert!(!never_a_body(&words("rear_leg")));
        assert_eq!(
            below_hint(&words("mixamorig:LeftUpLeg")),
            Some(HingeHint::Knee)
        );
        assert_eq!(below_hint(&words("upper_arm.L")), Some(HingeHint::Elbow));
        assert_eq!(below_hint(&words("spine")), None);
        // Animal rigs name the part first and the segment after it.
        assert_eq!(
            below_hint(&words("Back_Leg_Upper_L")),
            Some(HingeHint::Knee)
        );
        assert_eq!(
            hinge_hint(&words("Front_Leg_Lower_R")),
            Some(HingeHint::Knee)
        );
        assert!(never_a_body(&words("upperarm_twist_01_l")));
    }

    #[test]
    fn unique_names() {
        let mut taken = vec![];
        assert_eq!(unique("a", &mut taken), "a");
        assert_eq!(unique("a", &mut taken), "a_2");
    }
}
