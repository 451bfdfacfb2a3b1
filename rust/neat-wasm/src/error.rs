//! The engine's error type. Every failure says what was wrong and where (a
//! config key, a genome field path, a byte offset or line and column in a file).

use crate::config::ConfigError;
use crate::genome::GenomeError;
use std::fmt;

/// A malformed or hostile file: which file kind, where in it, and why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FormatError {
    /// The kind of file, e.g. `genome file (binary)`.
    pub what: String,
    /// Where: a field path, `byte 123`, or `line 3, column 7`.
    pub location: String,
    /// What is wrong.
    pub message: String,
}

impl FormatError {
    pub(crate) fn new(
        what: impl Into<String>,
        location: impl Into<String>,
        message: impl Into<String>,
    ) -> Self {
        FormatError {
            what: what.into(),
            location: location.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for FormatError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.location.is_empty() {
            write!(f, "{}: {}", self.what, self.message)
        } else {
            write!(f, "{}: {}: {}", self.what, self.location, self.message)
        }
    }
}

impl std::error::Error for FormatError {}

/// Any error of the engine.
#[derive(Clone, Debug, PartialEq)]
pub enum NeatError {
    /// A config key is unknown, mistyped or out of range.
    Config(ConfigError),
    /// A genome breaks an invariant.
    Genome(GenomeError),
    /// A file is malformed.
    Format(FormatError),
    /// `advance` got a number of fitness values different from the population
    /// size.
    FitnessCount {
        /// The population size.
        expected: usize,
        /// Values received.
        got: usize,
    },
    /// `advance` got a NaN or infinite fitness.
    Fitness {
        /// Index of the genome.
        index: usize,
        /// The offending value.
        value: f64,
    },
}

impl fmt::Display for NeatError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NeatError::Config(e) => write!(f, "{e}"),
            NeatError::Genome(e) => write!(f, "invalid genome: {e}"),
            NeatError::Format(e) => write!(f, "{e}"),
            NeatError::FitnessCount { expected, got } => write!(
                f,
                "expected {expected} fitness values (one per genome), got {got}"
            ),
            NeatError::Fitness { index, value } => write!(
                f,
                "fitness of genome {index} is {value}; fitness must be a finite number"
            ),
        }
    }
}

impl std::error::Error for NeatError {}

impl From<ConfigError> for NeatError {
    fn from(e: ConfigError) -> Self {
        NeatError::Config(e)
    }
}

impl From<GenomeError> for NeatError {
    fn from(e: GenomeError) -> Self {
        NeatError::Genome(e)
    }
}

impl From<FormatError> for NeatError {
    fn from(e: FormatError) -> Self {
        NeatError::Format(e)
    }
}
