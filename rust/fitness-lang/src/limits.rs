//! Hard limits on evaluator programs.
//!
//! Evaluator text comes from users, task files and shared links, so every
//! dimension that could make compilation or the per-frame evaluation slow or
//! memory hungry is bounded here, and exceeding a bound is a diagnostic, never
//! a panic or a hang.

/// Longest accepted source text, in bytes (UTF-8). Far more than any
/// sensible evaluator, small enough that compiling it takes microseconds.
pub const MAX_SOURCE_BYTES: usize = 16 * 1024;

/// Deepest accepted nesting of parentheses, function calls, unary operators,
/// `^` chains and `?:` branches. The parser recurses once per level, so this
/// also bounds its native stack use (a few hundred bytes per level).
pub const MAX_NESTING_DEPTH: usize = 64;

/// Most statements (lines that do something) in one program.
pub const MAX_STATEMENTS: usize = 256;

/// Most `let` locals in one program.
pub const MAX_LOCALS: usize = 128;

/// Most bytecode instructions after constant folding; bounds the work of one
/// frame evaluation (roughly one nanosecond per instruction).
pub const MAX_INSTRUCTIONS: usize = 4096;

/// Longest accepted name (dotted, e.g. `knee_l.angle_x`), in characters.
pub const MAX_NAME_CHARS: usize = 64;

/// Most diagnostics returned from one compilation; past this the compiler
/// stops, since later errors are usually consequences of earlier ones.
pub const MAX_DIAGNOSTICS: usize = 50;
