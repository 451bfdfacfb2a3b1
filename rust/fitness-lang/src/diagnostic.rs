//! Diagnostics: what went wrong in an evaluator's text, and where.
//!
//! Positions are 1-based lines and columns, where a column counts Unicode
//! scalar values (Rust `char`s), not bytes, because the browser editor places
//! squiggles by character. A span's end is exclusive: it is the position just
//! after the last character of the offending text, so a zero-width span (end
//! equal to start) marks a point such as the end of a line.

use core::fmt;
use serde::Serialize;

/// A position in the source: 1-based line and column (in `char`s).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) struct Pos {
    pub line: u32,
    pub column: u32,
}

/// A range of source text, `start` inclusive, `end` exclusive.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Span {
    pub start: Pos,
    pub end: Pos,
}

impl Span {
    /// The zero-width span at 1:1, for problems with the text as a whole.
    pub const START: Span = Span {
        start: Pos { line: 1, column: 1 },
        end: Pos { line: 1, column: 1 },
    };

    /// The span covering both `self` and `other` (which must come later).
    pub fn to(self, other: Span) -> Span {
        Span {
            start: self.start,
            end: other.end,
        }
    }

    /// A zero-width span at the start of `self`.
    pub fn point(self) -> Span {
        Span {
            start: self.start,
            end: self.start,
        }
    }
}

/// One problem found in an evaluator before it runs.
///
/// `line`/`column` are where the problem starts and `end_line`/`end_column`
/// where it ends (exclusive), all 1-based, columns in Unicode characters.
/// Serialises with these field names for the web editor.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Diagnostic {
    /// Line of the first character of the problem (1-based).
    pub line: u32,
    /// Column of the first character of the problem (1-based, in chars).
    pub column: u32,
    /// Line of the end of the problem (1-based).
    pub end_line: u32,
    /// Column just after the last character of the problem (1-based, in
    /// chars); equal to `column` on the same line for a point.
    pub end_column: u32,
    /// What is wrong, in words a beginner understands, often with a fix.
    pub message: String,
}

impl Diagnostic {
    pub(crate) fn new(span: Span, message: impl Into<String>) -> Self {
        Diagnostic {
            line: span.start.line,
            column: span.start.column,
            end_line: span.end.line,
            end_column: span.end.column,
            message: message.into(),
        }
    }

    /// Renders the diagnostic like a compiler would: the position and
    /// message, then the offending source line with carets under the span.
    /// Tabs in the echoed line become single spaces so the carets line up.
    pub fn render(&self, source: &str) -> String {
        let mut out = format!("{self}\n");
        let Some(text) = source.lines().nth(self.line.saturating_sub(1) as usize) else {
            return out;
        };
        let text: String = text
            .chars()
            .map(|c| if c.is_control() { ' ' } else { c })
            .collect();
        let gutter = self.line.to_string();
        let pad = " ".repeat(gutter.len());
        out.push_str(&format!("{gutter} | {text}\n"));
        let len = text.chars().count() as u32;
        let start = self.column.max(1);
        let end = if self.end_line == self.line {
            self.end_column.max(start + 1)
        } else {
            (len + 1).max(start + 1)
        };
        let carets = "^".repeat((end - start) as usize);
        let spaces = " ".repeat((start - 1) as usize);
        out.push_str(&format!("{pad} | {spaces}{carets}"));
        out
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}: {}", self.line, self.column, self.message)
    }
}

impl std::error::Error for Diagnostic {}

/// Renders a list of diagnostics against their source, one after another
/// (for command-line tools and test failure messages).
pub fn render_all(diagnostics: &[Diagnostic], source: &str) -> String {
    diagnostics
        .iter()
        .map(|d| d.render(source))
        .collect::<Vec<_>>()
        .join("\n")
}
