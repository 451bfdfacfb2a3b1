//! The `variety` section of a task file: the grid of a quality-diversity
//! map (MAP-Elites) over behaviour descriptors, checked on its own here; the
//! measure names are resolved against the creature by `variety::MapSpec`.
//!
//! ```json
//! "variety": { "axes": [
//!   { "measure": "step_frequency_hz", "min": 0, "max": 4, "bins": 8 },
//!   { "measure": "body_height_m", "min": 0.1, "max": 0.5, "bins": 8 }
//! ] }
//! ```

use super::check;
use super::errors::Issue;
use serde::{Deserialize, Serialize};

/// Fewest axes of a map (a one-axis "map" is a ranking, not variety).
pub const MIN_MAP_AXES: usize = 2;
/// Most axes of a map (the issue's "two, optionally three").
pub const MAX_MAP_AXES: usize = 3;
/// Most bins along one axis.
pub const MAX_MAP_BINS: u32 = 64;
/// Most cells of a map (bins multiplied over the axes): bounds the archive's
/// memory at this many genomes.
pub const MAX_MAP_CELLS: u64 = 4096;
/// Longest measure name (a joint component is `<joint>.mean_<axis>`).
pub const MAX_MEASURE_NAME: usize = 80;

/// The grid of a task's quality-diversity map.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VarietyDef {
    /// Two or three behaviour descriptors, each cut into bins.
    pub axes: Vec<MapAxisDef>,
}

/// One axis of the map: a measure of an episode and its range.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapAxisDef {
    /// What is measured: one of `variety::MEASURE_NAMES`, or a controlled
    /// joint's mean angle as the behaviour descriptor names it
    /// (`hip_fl.mean_x`, scaled −1 at the lower limit to +1 at the upper).
    pub measure: String,
    /// Lower edge of the first bin (values below fall in the first bin).
    pub min: f64,
    /// Upper edge of the last bin (values above fall in the last bin).
    pub max: f64,
    /// Number of bins, 1 to [`MAX_MAP_BINS`].
    pub bins: u32,
}

impl VarietyDef {
    /// Checks the grid's shape (the measure names are checked against the
    /// creature later); `path` is the section's field path (`variety`).
    pub(crate) fn check(&self, path: &str) -> Result<(), Issue> {
        let n = self.axes.len();
        if !(MIN_MAP_AXES..=MAX_MAP_AXES).contains(&n) {
            return Err(Issue::new(
                format!("{path}.axes"),
                format!("{n} axes; a map has {MIN_MAP_AXES} or {MAX_MAP_AXES}"),
            ));
        }
        let mut cells = 1u64;
        for (i, a) in self.axes.iter().enumerate() {
            let at = format!("{path}.axes[{i}]");
            if a.measure.is_empty() || a.measure.len() > MAX_MEASURE_NAME {
                return Err(Issue::new(
                    format!("{at}.measure"),
                    format!("name a measure (1 to {MAX_MEASURE_NAME} characters)"),
                ));
            }
            check::in_range(&format!("{at}.min"), a.min, -1e6, 1e6, "")?;
            check::in_range(&format!("{at}.max"), a.max, -1e6, 1e6, "")?;
            if a.max <= a.min {
                return Err(Issue::new(
                    format!("{at}.max"),
                    format!(
                        "max {} is not above min {}",
                        check::num(a.max),
                        check::num(a.min)
                    ),
                ));
            }
            if a.bins == 0 || a.bins > MAX_MAP_BINS {
                return Err(Issue::new(
                    format!("{at}.bins"),
                    format!("{} bins; allowed 1 to {MAX_MAP_BINS}", a.bins),
                ));
            }
            cells *= u64::from(a.bins);
        }
        if cells > MAX_MAP_CELLS {
            return Err(Issue::new(
                format!("{path}.axes"),
                format!("{cells} cells; at most {MAX_MAP_CELLS} (use fewer bins)"),
            ));
        }
        Ok(())
    }
}
