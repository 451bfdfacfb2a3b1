//! The evaluator language of Creature Farm: what users type to score a
//! creature, evaluated every physics frame to accumulate its fitness, as the
//! evaluators of the NEATAnim paper do:
//!
//! ```text
//! fitness += (torso.x - last.torso.x) * time   # walk forward (paper eq. 2)
//! fitness += right_hand.y * time               # raise a hand (eq. 3; y is up)
//! end if torso.up_y < 0                        # stop once fallen over
//! ```
//!
//! [`compile`] checks a text against the names the simulation offers and
//! either returns every problem as a [`Diagnostic`] (1-based line:column
//! spans, a message for beginners) or a [`Program`]: flat bytecode that
//! [`Program::step`] evaluates once per frame without allocating. The
//! language has no loops, no recursion and no way to reach anything but the
//! read-only values it is given, and every size is bounded ([`limits`]).
//! The language itself is described in this crate's `README.md`.

#![warn(missing_docs)]

mod builtins;
mod compiler;
mod diagnostic;
mod lexer;
pub mod limits;
mod program;
mod suggest;

pub use builtins::{builtin_functions, BUILTIN_CONSTANTS};
pub use compiler::compile;
pub use diagnostic::{render_all, Diagnostic};
pub use lexer::is_valid_name;
pub use program::{NonFiniteEvent, Program, ProgramState, StepOutcome};

/// The reserved words of the language (for syntax highlighting); none of
/// them can name a value or a local.
pub fn keywords() -> &'static [&'static str] {
    &lexer::KEYWORDS
}
