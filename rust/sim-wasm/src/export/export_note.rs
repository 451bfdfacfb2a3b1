//! What an export wrote, in words and as JSON: the sentence the CLI prints
//! and the page shows (a loop's period and closure, where the travel went),
//! and the summary `exportReport()` gives the page and the benchmarks.

use super::clip_cut::{CLOSURE_DEG, CLOSURE_M};
use super::export_options::{ClipSummary, ExportSummary};

impl ExportSummary {
    /// Its clip's [`ClipSummary::note`].
    pub fn note(&self) -> String {
        self.clip.note()
    }

    /// Its clip's [`ClipSummary::report_json`].
    pub fn report_json(&self) -> String {
        self.clip.report_json()
    }
}

impl ClipSummary {
    /// What the clip holds, in a sentence for the export note and the CLI.
    pub fn note(&self) -> String {
        let cut = match &self.loop_cut {
            Some(c) => format!(
                "a loop of {} frames ({:.2} s) from {:.2} s into the episode, closing within {:.2}° / {:.2} cm relative to the root{}, blended out over the loop so that its last frame is its first pose",
                c.period,
                c.period as f64 * self.frame_s,
                c.start as f64 * self.frame_s,
                c.closure_deg,
                c.closure_m * 100.0,
                if c.closes() {
                    String::new()
                } else {
                    format!(
                        " (more than {CLOSURE_DEG}° / {} cm: the episode has no steady periodic gait)",
                        CLOSURE_M * 100.0
                    )
                }
            ),
            None => format!("the whole episode ({:.2} s)", self.duration_s),
        };
        let travel = if self.in_place {
            "in place: the root's horizontal travel is left out (root motion for the engine to drive)"
        } else {
            "the root's travel is on the root bone"
        };
        format!("{cut}; {travel}")
    }

    /// The summary for the page and the benchmarks, as JSON: `{"note",
    /// "inPlace", "frames", "durationS", "loop": null | {"start",
    /// "period" (recorded frames), "closureDeg", "closureM"}}`.
    pub fn report_json(&self) -> String {
        let cut = self.loop_cut.map(|c| {
            serde_json::json!({"start": c.start, "period": c.period,
                               "closureDeg": c.closure_deg, "closureM": c.closure_m})
        });
        serde_json::json!({"note": self.note(), "inPlace": self.in_place, "frames": self.frames,
                           "durationS": self.duration_s, "loop": cut})
        .to_string()
    }
}
