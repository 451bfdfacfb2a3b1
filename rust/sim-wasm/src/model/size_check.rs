//! Is an imported creature the size of its kind? A model exported in the
//! wrong unit, or built at an arbitrary size, imports as a giant (a 4.5 m
//! humanoid of 10 t, a 4.6 m cat) that the physics then treats as one: slow
//! steps, huge torques. The importer cannot know the intended size, but the
//! feet say the kind (docs/creatures.md, *Task templates*), and each kind
//! has a usual range; outside it the import says so and offers the scale
//! that brings the body to a typical size (`import --scale`, the import
//! panel's *Scale* field).

use super::body_figures::BodyFigures;

/// A kind's usual size: which measure, its range and a typical value (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KindSize {
    /// The kind in words ("two-legged").
    pub kind: &'static str,
    /// Which extent is compared ("tall", "long").
    pub measure: &'static str,
    /// Usual range, m.
    pub range: (f64, f64),
    /// The size the offered scale aims for, m.
    pub typical: f64,
}

/// The usual size of a creature with `legs` legs: two legs (a person, a
/// bird, a dinosaur) 0.1–2.5 m tall, typically 1.7 m; four (a cat to a
/// horse) 0.1–3.5 m long, typically 1 m; six or more (a spider, a crab)
/// 0.02–1.5 m across, typically 0.5 m; none (a snake) 0.1–10 m long,
/// typically 1.5 m. Other counts take the nearest of these.
pub fn kind_size(legs: usize) -> KindSize {
    match legs {
        0 => KindSize {
            kind: "legless",
            measure: "long",
            range: (0.1, 10.0),
            typical: 1.5,
        },
        1..=3 => KindSize {
            kind: "two-legged",
            measure: "tall",
            range: (0.1, 2.5),
            typical: 1.7,
        },
        4 | 5 => KindSize {
            kind: "four-legged",
            measure: "long",
            range: (0.1, 3.5),
            typical: 1.0,
        },
        _ => KindSize {
            kind: "many-legged",
            measure: "across",
            range: (0.02, 1.5),
            typical: 0.5,
        },
    }
}

/// The warning and the offered scale, or `None` when the size is usual.
/// `scale`: the scale this import was made with (1 unless the user gave
/// one); the offered scale replaces it (it is not a factor on top).
pub fn size_warning(f: &BodyFigures, mass_kg: f64, scale: f64) -> Option<(String, f64)> {
    let current = scale;
    let k = kind_size(f.legs());
    let size = match k.measure {
        "tall" => f.height_m,
        _ => f.size_m,
    };
    if size >= k.range.0 && size <= k.range.1 {
        return None;
    }
    let scale = current * k.typical / size;
    let scale = libm::round(scale * 1000.0) / 1000.0;
    Some((
        format!(
            "a {} creature ({} feet) is usually {}–{} m {}; this one is {size:.2} m {} and {mass_kg:.0} kg. If that is not meant, import again with scale {scale} (about {} m; `--scale {scale}`, or the panel's Scale field)",
            k.kind,
            f.legs(),
            k.range.0,
            k.range.1,
            k.measure,
            k.measure,
            k.typical
        ),
        scale,
    ))
}
