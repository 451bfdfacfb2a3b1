//! The progress bar of a long run: indicatif on stderr, drawn only when
//! stderr is a terminal (logs stay clean), with the generation's numbers as
//! its message. Lines for stdout go through [`indicatif::ProgressBar::suspend`].

use indicatif::{ProgressBar, ProgressStyle};

/// A bar counting generations to `total`: `[####----] 12/60 eta 30s  message`.
pub fn progress_bar(total: u64) -> ProgressBar {
    let bar = ProgressBar::new(total.max(1));
    if let Ok(style) = ProgressStyle::with_template("[{bar:30}] {pos}/{len} eta {eta:>4}  {msg}") {
        bar.set_style(style.progress_chars("#-"));
    }
    bar
}
