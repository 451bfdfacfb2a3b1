//! The evaluator language wired in: a task's evaluator text compiled against
//! its slot names, and the compiled program as an episode's [`Scorer`].
//!
//! The names an evaluator may read are exactly the episode's slot names
//! ([`crate::model::SlotLayout`]: `time`, `body.y`, `hip_fr.angle_x`, `input_0`, …), in
//! slot order, so the program indexes the episode's slot array directly;
//! `last.NAME` reads the previous frame's array. Compilation happens when a
//! task is loaded, so a typo is reported with its line:column, prefixed by
//! the task file, before any run starts.

use super::scorer::Scorer;
use crate::files::{Issue, LoadError};
use crate::model::LoadedTask;
use fitness_lang::{Diagnostic, Program, ProgramState};
use std::fmt;
use std::sync::Arc;

/// Compiles `source` against `task`'s slot names.
pub fn compile_evaluator(task: &LoadedTask, source: &str) -> Result<Program, Vec<Diagnostic>> {
    let names: Vec<&str> = task.slot_names().iter().map(String::as_str).collect();
    fitness_lang::compile(source, &names)
}

/// An evaluator that does not compile: where it sits and what is wrong.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EvaluatorError {
    /// The task file (or, for text typed in the playground, what the caller named it).
    pub file: String,
    /// 1-based line:column of the `evaluator` field in the task file (0 when unknown).
    pub line: usize,
    /// See `line`.
    pub column: usize,
    /// The evaluator text.
    pub source: String,
    /// Every problem, with line:column inside the evaluator text.
    pub diagnostics: Vec<Diagnostic>,
}

impl EvaluatorError {
    /// Locates `diagnostics` of the evaluator of `task` (its own text, or
    /// `source` when given) in the task file.
    pub fn new(task: &LoadedTask, source: &str, diagnostics: Vec<Diagnostic>) -> EvaluatorError {
        let at: LoadError = task.task().source.error(Issue::new("evaluator", ""));
        EvaluatorError {
            file: at.file,
            line: at.line,
            column: at.column,
            source: source.to_string(),
            diagnostics,
        }
    }

    /// The diagnostics rendered with carets under the evaluator text, each
    /// headed by the file location (for the command line).
    pub fn render(&self) -> String {
        let mut out = String::new();
        for d in &self.diagnostics {
            out.push_str(&self.headline(d));
            out.push('\n');
            let rendered = d.render(&self.source);
            // Skip the first line of `render` (position + message): the headline says it.
            for line in rendered.lines().skip(1) {
                out.push_str("    ");
                out.push_str(line);
                out.push('\n');
            }
        }
        out
    }

    fn headline(&self, d: &Diagnostic) -> String {
        let place = if self.line > 0 {
            format!("{}:{}:{}", self.file, self.line, self.column)
        } else {
            self.file.clone()
        };
        format!(
            "{place}: evaluator line {}, column {}: {}",
            d.line, d.column, d.message
        )
    }
}

impl fmt::Display for EvaluatorError {
    /// One line per diagnostic: `task.json:L:C: evaluator line l, column c: message`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, d) in self.diagnostics.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{}", self.headline(d))?;
        }
        Ok(())
    }
}

impl std::error::Error for EvaluatorError {}

/// A compiled evaluator scoring one episode (the program is shared, the
/// state is this episode's own).
#[derive(Debug, Clone)]
pub struct ProgramScorer {
    program: Arc<Program>,
    state: ProgramState,
}

impl ProgramScorer {
    /// A scorer at fitness 0 for a new episode.
    pub fn new(program: Arc<Program>) -> ProgramScorer {
        let state = program.new_state();
        ProgramScorer { program, state }
    }

    /// Reuses a state (reset here), so a worker's episodes do not allocate.
    pub fn with_state(program: Arc<Program>, mut state: ProgramState) -> ProgramScorer {
        state.reset();
        ProgramScorer { program, state }
    }

    /// Gives the state back for reuse.
    pub fn into_state(self) -> ProgramState {
        self.state
    }
}

impl Scorer for ProgramScorer {
    fn step(&mut self, cur: &[f64], last: &[f64]) -> bool {
        self.program.step(cur, last, &mut self.state).end_requested
    }

    fn fitness(&self) -> f64 {
        self.state.fitness()
    }

    fn non_finite_count(&self) -> u32 {
        self.state.non_finite_count()
    }
}
