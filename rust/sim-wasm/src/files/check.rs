//! Small validation helpers shared by the creature and task checks.
//!
//! Each returns an [`Issue`] naming the field path, so the caller can locate it
//! in the file text. Numbers from JSON are `f64`; NaN cannot appear in JSON but
//! overflowing literals (`1e999`) arrive as infinities, so finiteness is checked.

use super::bounds::MAX_NAME_LEN;
use super::errors::Issue;

/// A number as people write it: at most 6 significant digits (`0.0666667`, not `0.06666666666666667`).
pub(crate) fn num(v: f64) -> String {
    let plain = format!("{v}");
    if plain.len() <= 10 {
        return plain;
    }
    let digits = (5 - libm::floor(libm::log10(v.abs())) as i32).clamp(0, 12) as usize;
    let s = format!("{v:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A finite number within `[lo, hi]`.
pub(crate) fn in_range(path: &str, v: f64, lo: f64, hi: f64, unit: &str) -> Result<(), Issue> {
    if !v.is_finite() {
        return Err(Issue::new(path, format!("{v} is not a finite number")));
    }
    if v < lo || v > hi {
        return Err(Issue::new(
            path,
            format!(
                "{}{unit} is out of range; allowed {}{unit} to {}{unit}",
                num(v),
                num(lo),
                num(hi)
            ),
        ));
    }
    Ok(())
}

/// A finite number strictly above `lo` and at most `hi`.
pub(crate) fn positive(path: &str, v: f64, lo: f64, hi: f64, unit: &str) -> Result<(), Issue> {
    if !v.is_finite() {
        return Err(Issue::new(path, format!("{v} is not a finite number")));
    }
    if v <= 0.0 {
        return Err(Issue::new(
            path,
            format!("must be positive, got {}{unit}", num(v)),
        ));
    }
    in_range(path, v, lo, hi, unit)
}

/// Three finite coordinates each within `±limit`.
pub(crate) fn vec3(path: &str, v: [f64; 3], limit: f64, unit: &str) -> Result<(), Issue> {
    for (i, c) in v.iter().enumerate() {
        in_range(&format!("{path}[{i}]"), *c, -limit, limit, unit)?;
    }
    Ok(())
}

/// A non-zero direction vector.
pub(crate) fn direction(path: &str, v: [f64; 3]) -> Result<(), Issue> {
    vec3(path, v, 1.0e6, "")?;
    let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if len < 1.0e-6 {
        return Err(Issue::new(path, "direction must not be the zero vector"));
    }
    Ok(())
}

/// An identifier the evaluator language can use: `[a-z_][a-z0-9_]*`, bounded.
pub(crate) fn identifier(path: &str, name: &str) -> Result<(), Issue> {
    if name.is_empty() {
        return Err(Issue::new(path, "name must not be empty"));
    }
    if name.len() > MAX_NAME_LEN {
        return Err(Issue::new(
            path,
            format!(
                "name is {} bytes long; at most {MAX_NAME_LEN} allowed",
                name.len()
            ),
        ));
    }
    let mut chars = name.chars();
    let first_ok = chars
        .next()
        .is_some_and(|c| c.is_ascii_lowercase() || c == '_');
    if !first_ok
        || !name
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
    {
        return Err(Issue::new(
            path,
            format!("name '{name}' must be lower-case letters, digits and '_', not starting with a digit"),
        ));
    }
    Ok(())
}

/// A file-style name for creatures and tasks: `[a-z0-9][a-z0-9-]*`, bounded.
pub(crate) fn file_name(path: &str, name: &str) -> Result<(), Issue> {
    let ok = !name.is_empty()
        && name.len() <= MAX_NAME_LEN
        && name.starts_with(|c: char| c.is_ascii_lowercase() || c.is_ascii_digit())
        && name
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-');
    if !ok {
        return Err(Issue::new(
            path,
            format!("name '{name}' must be 1 to {MAX_NAME_LEN} lower-case letters, digits and '-'"),
        ));
    }
    Ok(())
}

/// A text field no longer than `max` bytes.
pub(crate) fn text_len(path: &str, text: &str, max: usize) -> Result<(), Issue> {
    if text.len() > max {
        return Err(Issue::new(
            path,
            format!("text is {} bytes long; at most {max} allowed", text.len()),
        ));
    }
    Ok(())
}

/// A `#rrggbb` colour.
pub(crate) fn colour(path: &str, c: &str) -> Result<(), Issue> {
    let ok = c.len() == 7 && c.starts_with('#') && c[1..].chars().all(|ch| ch.is_ascii_hexdigit());
    if !ok {
        return Err(Issue::new(
            path,
            format!("colour '{c}' must look like \"#a0b1c2\""),
        ));
    }
    Ok(())
}
