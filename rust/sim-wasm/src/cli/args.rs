//! Arguments the tools share (parsed by clap in each binary): the motor
//! mapping choice.

use crate::files::MotorMapping;

/// `--mapping paper|compact`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum MappingArg {
    /// 6 outputs per joint (the paper's eq. 1).
    Paper,
    /// 2 outputs per degree of freedom.
    Compact,
}

impl From<MappingArg> for MotorMapping {
    fn from(m: MappingArg) -> MotorMapping {
        match m {
            MappingArg::Paper => MotorMapping::Paper,
            MappingArg::Compact => MotorMapping::Compact,
        }
    }
}
