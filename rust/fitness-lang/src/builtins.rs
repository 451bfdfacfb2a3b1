//! Built-in functions, operators and constants, and their exact arithmetic.
//!
//! The same functions run when the compiler folds constants and when a
//! program is evaluated each frame, so a folded `sin(1)` has the very bits the
//! unfolded one would have. Transcendental functions go through `libm`, so
//! native and WebAssembly builds agree bit for bit.
//!
//! Truth values are numbers: comparisons and `and`/`or`/`not` give 1.0 for
//! true and 0.0 for false, and a value counts as true when it is neither zero
//! nor NaN. `min`, `max` and `clamp` propagate NaN (unlike `f64::max`, which
//! would hide it) so that broken sensors show up in the non-finite counter.

/// Operators and functions of one argument.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Un {
    Neg,
    Not,
    Abs,
    Sign,
    Floor,
    Ceil,
    Round,
    Trunc,
    Sqrt,
    Exp,
    Ln,
    Log2,
    Log10,
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Sinh,
    Cosh,
    Tanh,
}

/// Operators and functions of two arguments.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Bin {
    Add,
    Sub,
    Mul,
    Div,
    Mod,
    Pow,
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
    And,
    Or,
    Min,
    Max,
    Atan2,
    Hypot,
}

/// How a built-in function compiles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum FnKind {
    Un(Un),
    Bin(Bin),
    /// Two or more arguments folded left with the operator (`min`, `max`).
    Variadic(Bin),
    /// `if(cond, a, b)`.
    Select,
    /// `clamp(x, low, high)`.
    Clamp,
}

impl FnKind {
    /// Accepted argument counts: (minimum, maximum).
    pub fn arity(self) -> (usize, usize) {
        match self {
            FnKind::Un(_) => (1, 1),
            FnKind::Bin(_) => (2, 2),
            FnKind::Variadic(_) => (2, usize::MAX),
            FnKind::Select | FnKind::Clamp => (3, 3),
        }
    }
}

/// One built-in function: its name, how it compiles, its signature (used in
/// arity messages) and a one-line help text for the editor's autocomplete.
struct Builtin {
    name: &'static str,
    kind: FnKind,
    signature: &'static str,
    help: &'static str,
}

/// Builds a table row; `help` is `"signature: doc"`.
macro_rules! builtin {
    ($name:literal, $kind:expr, $sig:literal, $doc:literal) => {
        Builtin {
            name: $name,
            kind: $kind,
            signature: $sig,
            help: concat!($sig, ": ", $doc),
        }
    };
}

const TABLE: [Builtin; 29] = [
    builtin!("abs", FnKind::Un(Un::Abs), "abs(x)", "absolute value"),
    builtin!(
        "sign",
        FnKind::Un(Un::Sign),
        "sign(x)",
        "-1, 0 or 1 by the sign of x"
    ),
    builtin!(
        "floor",
        FnKind::Un(Un::Floor),
        "floor(x)",
        "largest whole number <= x"
    ),
    builtin!(
        "ceil",
        FnKind::Un(Un::Ceil),
        "ceil(x)",
        "smallest whole number >= x"
    ),
    builtin!(
        "round",
        FnKind::Un(Un::Round),
        "round(x)",
        "nearest whole number, halves away from zero"
    ),
    builtin!(
        "trunc",
        FnKind::Un(Un::Trunc),
        "trunc(x)",
        "x without its fractional part"
    ),
    builtin!(
        "sqrt",
        FnKind::Un(Un::Sqrt),
        "sqrt(x)",
        "square root (NaN below 0)"
    ),
    builtin!("exp", FnKind::Un(Un::Exp), "exp(x)", "e to the power x"),
    builtin!("ln", FnKind::Un(Un::Ln), "ln(x)", "natural logarithm"),
    builtin!(
        "log",
        FnKind::Un(Un::Ln),
        "log(x)",
        "natural logarithm (same as ln)"
    ),
    builtin!("log2", FnKind::Un(Un::Log2), "log2(x)", "base-2 logarithm"),
    builtin!(
        "log10",
        FnKind::Un(Un::Log10),
        "log10(x)",
        "base-10 logarithm"
    ),
    builtin!("sin", FnKind::Un(Un::Sin), "sin(x)", "sine, x in radians"),
    builtin!("cos", FnKind::Un(Un::Cos), "cos(x)", "cosine, x in radians"),
    builtin!(
        "tan",
        FnKind::Un(Un::Tan),
        "tan(x)",
        "tangent, x in radians"
    ),
    builtin!(
        "asin",
        FnKind::Un(Un::Asin),
        "asin(x)",
        "arc sine, in radians"
    ),
    builtin!(
        "acos",
        FnKind::Un(Un::Acos),
        "acos(x)",
        "arc cosine, in radians"
    ),
    builtin!(
        "atan",
        FnKind::Un(Un::Atan),
        "atan(x)",
        "arc tangent, in radians"
    ),
    builtin!("sinh", FnKind::Un(Un::Sinh), "sinh(x)", "hyperbolic sine"),
    builtin!("cosh", FnKind::Un(Un::Cosh), "cosh(x)", "hyperbolic cosine"),
    builtin!(
        "tanh",
        FnKind::Un(Un::Tanh),
        "tanh(x)",
        "hyperbolic tangent, in (-1, 1)"
    ),
    builtin!(
        "atan2",
        FnKind::Bin(Bin::Atan2),
        "atan2(y, x)",
        "angle of the point (x, y), in radians"
    ),
    builtin!(
        "hypot",
        FnKind::Bin(Bin::Hypot),
        "hypot(x, y)",
        "length sqrt(x^2 + y^2)"
    ),
    builtin!(
        "pow",
        FnKind::Bin(Bin::Pow),
        "pow(x, y)",
        "x to the power y (same as x ^ y)"
    ),
    builtin!(
        "mod",
        FnKind::Bin(Bin::Mod),
        "mod(x, y)",
        "remainder with the sign of y (same as x % y)"
    ),
    builtin!(
        "min",
        FnKind::Variadic(Bin::Min),
        "min(a, b, ...)",
        "smallest argument"
    ),
    builtin!(
        "max",
        FnKind::Variadic(Bin::Max),
        "max(a, b, ...)",
        "largest argument"
    ),
    builtin!(
        "clamp",
        FnKind::Clamp,
        "clamp(x, low, high)",
        "x limited to [low, high]"
    ),
    builtin!(
        "if",
        FnKind::Select,
        "if(condition, a, b)",
        "a when condition is true (not 0), else b"
    ),
];

const fn help_table() -> [(&'static str, &'static str); TABLE.len()] {
    let mut out = [("", ""); TABLE.len()];
    let mut i = 0;
    while i < TABLE.len() {
        out[i] = (TABLE[i].name, TABLE[i].help);
        i += 1;
    }
    out
}

static HELP: [(&str, &str); TABLE.len()] = help_table();

/// The built-in functions as (name, help) pairs, e.g.
/// `("clamp", "clamp(x, low, high): x limited to [low, high]")`, in a fixed
/// order, for the editor's autocomplete and help.
pub fn builtin_functions() -> &'static [(&'static str, &'static str)] {
    &HELP
}

/// Named constants, resolved after simulation names and locals.
pub const BUILTIN_CONSTANTS: [(&str, f64); 2] = [
    ("pi", core::f64::consts::PI),
    ("tau", core::f64::consts::TAU),
];

/// Finds a built-in function by name.
pub(crate) fn lookup(name: &str) -> Option<(FnKind, &'static str)> {
    TABLE
        .iter()
        .find(|b| b.name == name)
        .map(|b| (b.kind, b.signature))
}

/// Every built-in function name, for suggestions.
pub(crate) fn function_names() -> impl Iterator<Item = &'static str> {
    TABLE.iter().map(|b| b.name)
}

/// Whether `x` counts as true: not zero and not NaN.
#[inline(always)]
pub(crate) fn truthy(x: f64) -> bool {
    x != 0.0 && !x.is_nan()
}

#[inline(always)]
fn flag(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

/// `min` that propagates NaN.
#[inline(always)]
fn min_nan(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else if b < a {
        b
    } else {
        a
    }
}

/// `max` that propagates NaN.
#[inline(always)]
fn max_nan(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else if b > a {
        b
    } else {
        a
    }
}

/// Evaluates a one-argument operator or function.
#[inline(always)]
pub(crate) fn un(op: Un, x: f64) -> f64 {
    match op {
        Un::Neg => -x,
        Un::Not => flag(!truthy(x)),
        Un::Abs => x.abs(),
        Un::Sign => {
            if x.is_nan() {
                f64::NAN
            } else if x > 0.0 {
                1.0
            } else if x < 0.0 {
                -1.0
            } else {
                0.0
            }
        }
        Un::Floor => libm::floor(x),
        Un::Ceil => libm::ceil(x),
        Un::Round => libm::round(x),
        Un::Trunc => libm::trunc(x),
        Un::Sqrt => libm::sqrt(x),
        Un::Exp => libm::exp(x),
        Un::Ln => libm::log(x),
        Un::Log2 => libm::log2(x),
        Un::Log10 => libm::log10(x),
        Un::Sin => libm::sin(x),
        Un::Cos => libm::cos(x),
        Un::Tan => libm::tan(x),
        Un::Asin => libm::asin(x),
        Un::Acos => libm::acos(x),
        Un::Atan => libm::atan(x),
        Un::Sinh => libm::sinh(x),
        Un::Cosh => libm::cosh(x),
        Un::Tanh => libm::tanh(x),
    }
}

/// Evaluates a two-argument operator or function.
#[inline(always)]
pub(crate) fn bin(op: Bin, a: f64, b: f64) -> f64 {
    match op {
        Bin::Add => a + b,
        Bin::Sub => a - b,
        Bin::Mul => a * b,
        Bin::Div => a / b,
        Bin::Mod => {
            // Floored modulo: the result has the sign of `b`, so angles wrap
            // into [0, b) whatever the sign of `a`.
            let r = libm::fmod(a, b);
            if r != 0.0 && ((r < 0.0) != (b < 0.0)) {
                r + b
            } else {
                r
            }
        }
        Bin::Pow => libm::pow(a, b),
        Bin::Lt => flag(a < b),
        Bin::Le => flag(a <= b),
        Bin::Gt => flag(a > b),
        Bin::Ge => flag(a >= b),
        Bin::Eq => flag(a == b),
        Bin::Ne => flag(a != b),
        Bin::And => flag(truthy(a) && truthy(b)),
        Bin::Or => flag(truthy(a) || truthy(b)),
        Bin::Min => min_nan(a, b),
        Bin::Max => max_nan(a, b),
        Bin::Atan2 => libm::atan2(a, b),
        Bin::Hypot => libm::hypot(a, b),
    }
}

/// `if(c, a, b)` and `c ? a : b`.
#[inline(always)]
pub(crate) fn select(c: f64, a: f64, b: f64) -> f64 {
    if truthy(c) {
        a
    } else {
        b
    }
}

/// `clamp(x, low, high)`: `min(max(x, low), high)` with NaN propagation, so
/// `high` wins if `low > high`.
#[inline(always)]
pub(crate) fn clamp(x: f64, low: f64, high: f64) -> f64 {
    min_nan(max_nan(x, low), high)
}
