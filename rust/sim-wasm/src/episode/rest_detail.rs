//! How much body detail an imported creature gets: the finest merge
//! threshold at which its rig carries its own weight at rest.
//!
//! A rig cut into many small bodies (the default 0.02 gives the example dog
//! 24 parts, five per leg) is a long chain of light links that Rapier's
//! solver does not hold together at the 1/60 s step every task uses: holding
//! its rest pose, the dog's joints give 100° and it falls on its nose. The
//! same rig with fewer, larger bodies holds within a few degrees (measured
//! per threshold in docs/creatures.md, "Body detail"). A creature that cannot
//! stand at rest cannot learn to walk, so when the user leaves the threshold
//! to the importer, it tries [`DETAIL_LADDER`] from fine to coarse and keeps
//! the first rig that passes [`imported_rest_warning`]'s test.

use super::rest_hold::imported_rest_warning;
use crate::model::{import_creature, ImportFailure, ImportOptions, ImportedCreature};
use gltf_import::{ErrorKind, ImportError};

/// The merge thresholds tried, finest first (the importer's default first).
pub const DETAIL_LADDER: [f64; 5] = [0.02, 0.03, 0.04, 0.06, 0.08];

/// Which threshold was kept, and what the finer ones did.
#[derive(Debug, Clone, PartialEq)]
pub struct DetailChoice {
    /// The merge threshold of the creature returned.
    pub threshold: f64,
    /// Whether that creature holds its rest pose (`false`: no threshold of
    /// the ladder gave one that does, and the finest import is returned).
    pub holds: bool,
    /// Every threshold tried before the one kept, with why it was passed
    /// over (its rest-pose warning, or the import's error).
    pub passed_over: Vec<(f64, String)>,
}

impl DetailChoice {
    /// One line for the import report.
    pub fn summary(&self, parts: usize) -> String {
        if !self.holds {
            return format!(
                "body detail: merge threshold {} ({parts} parts); no threshold up to {} gave a rig that holds its rest pose",
                self.threshold,
                DETAIL_LADDER[DETAIL_LADDER.len() - 1]
            );
        }
        if self.passed_over.is_empty() {
            return format!(
                "body detail: merge threshold {} ({parts} parts), the finest tried; it holds its rest pose",
                self.threshold
            );
        }
        let finer: Vec<String> = self
            .passed_over
            .iter()
            .map(|(t, _)| t.to_string())
            .collect();
        format!(
            "body detail: merge threshold {} ({parts} parts), chosen because the finer {} do not hold their rest pose (set a threshold to choose yourself)",
            self.threshold,
            finer.join(", ")
        )
    }
}

/// An import as the CLI and the page make it: the creature, the body detail
/// chosen (when no threshold was given) and its rest-pose warning.
#[derive(Debug, Clone)]
pub struct DetailedImport {
    /// The creature kept.
    pub imported: ImportedCreature,
    /// Which threshold was kept and why (`None`: the caller gave one).
    pub detail: Option<DetailChoice>,
    /// [`imported_rest_warning`] of the creature kept (`None`: it holds).
    pub rest_warning: Option<String>,
    /// The feet asked for, when every one is still a part of the creature
    /// kept (other than its root); `None`: the detected feet (feet chosen
    /// before a re-import may have been merged away). Its templates use these.
    pub feet: Option<Vec<String>>,
}

/// `feet` if every one is a part of `creature` other than its root, else
/// `None` (the detected feet): feet chosen before a re-import may be merged away.
fn feet_of<'a>(imported: &ImportedCreature, feet: Option<&'a [String]>) -> Option<&'a [String]> {
    feet.filter(|f| {
        f.iter()
            .all(|p| imported.creature.part_index(p).is_some_and(|i| i > 0))
    })
}

/// The one import path of the CLI `import` and the page's `importGltf`:
/// at `threshold` when given ([`import_creature`]), else the finest rung
/// that holds ([`import_holding_rest`]); the rest-pose test runs once per
/// creature either way.
pub fn import_with_detail(
    bytes: &[u8],
    options: &ImportOptions,
    threshold: Option<f64>,
    feet: Option<&[String]>,
) -> Result<DetailedImport, ImportFailure> {
    match threshold {
        Some(t) => {
            let o = ImportOptions {
                min_weight_share: t,
                ..options.clone()
            };
            let imported = import_creature(bytes, &o)?;
            let kept = feet_of(&imported, feet);
            let rest_warning = imported_rest_warning(&imported.creature, &imported.plan, kept);
            Ok(DetailedImport {
                feet: kept.map(<[String]>::to_vec),
                imported,
                detail: None,
                rest_warning,
            })
        }
        None => import_holding_rest(bytes, options, feet),
    }
}

/// Imports `bytes` at each threshold of [`DETAIL_LADDER`] (`options`'
/// own threshold is ignored) and returns the first creature that holds its
/// rest pose, tested with `feet` where the creature has them (else its
/// detected feet). When none holds, the finest creature that imported is
/// returned with `holds: false` and its warning; when none imports, the
/// finest rung's error. The kept rung's rest-pose test is not run again.
pub fn import_holding_rest(
    bytes: &[u8],
    options: &ImportOptions,
    feet: Option<&[String]>,
) -> Result<DetailedImport, ImportFailure> {
    let mut finest: Option<(ImportedCreature, f64, String, Option<Vec<String>>)> = None;
    let mut first_error: Option<ImportFailure> = None;
    let mut passed_over = Vec::new();
    for &threshold in &DETAIL_LADDER {
        let o = ImportOptions {
            min_weight_share: threshold,
            ..options.clone()
        };
        let imported = match import_creature(bytes, &o) {
            Ok(i) => i,
            Err(e) => {
                passed_over.push((threshold, e.to_string()));
                first_error.get_or_insert(e);
                continue;
            }
        };
        let kept = feet_of(&imported, feet).map(<[String]>::to_vec);
        match imported_rest_warning(&imported.creature, &imported.plan, kept.as_deref()) {
            None => {
                let detail = DetailChoice {
                    threshold,
                    holds: true,
                    passed_over,
                };
                return Ok(DetailedImport {
                    imported,
                    detail: Some(detail),
                    rest_warning: None,
                    feet: kept,
                });
            }
            Some(w) => {
                passed_over.push((threshold, w.clone()));
                if finest.is_none() {
                    finest = Some((imported, threshold, w, kept));
                }
            }
        }
    }
    let Some((imported, threshold, warning, kept)) = finest else {
        // No rung imported: the finest rung's error says why.
        return Err(first_error.unwrap_or_else(|| {
            ImportFailure::Import(ImportError::new(
                ErrorKind::Degenerate,
                "no merge threshold to try".to_string(),
            ))
        }));
    };
    passed_over.retain(|(t, _)| *t < threshold);
    Ok(DetailedImport {
        imported,
        detail: Some(DetailChoice {
            threshold,
            holds: false,
            passed_over,
        }),
        rest_warning: Some(warning),
        feet: kept,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn choice(threshold: f64, holds: bool, finer: &[f64]) -> DetailChoice {
        DetailChoice {
            threshold,
            holds,
            passed_over: finer.iter().map(|t| (*t, "sags".to_string())).collect(),
        }
    }

    #[test]
    fn the_summary_says_which_threshold_and_why() {
        let kept = choice(0.06, true, &[0.02, 0.03, 0.04]).summary(9);
        assert!(
            kept.contains(
                "merge threshold 0.06 (9 parts), chosen because the finer 0.02, 0.03, 0.04"
            ),
            "{kept}"
        );
        let finest = choice(0.02, true, &[]).summary(15);
        assert!(finest.contains("the finest tried; it holds"), "{finest}");
        // None held: never "holds", even with no finer rung passed over.
        let none = choice(0.02, false, &[]).summary(20);
        assert!(none.contains("no threshold up to 0.08"), "{none}");
        assert!(!none.contains("it holds"), "{none}");
    }
}
