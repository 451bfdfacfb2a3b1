//! A binary list of genomes: how a browser environment worker hands a chunk
//! of its generation to a helper worker (one transferable `Uint8Array`).
//!
//! Layout: magic `CFGL`, varint version (1), varint count, then each genome
//! as a length-prefixed blob in NEAT's binary genome form (`CFGN`). Reading
//! treats the bytes as hostile: the count is bounded, every genome is
//! validated by NEAT, and errors give the byte offset.

use neat::binary::{ByteReader, ByteWriter};
use neat::limits::MAX_POPULATION;
use neat::{FormatError, Genome, NeatError};

/// Magic header.
pub const MAGIC: &[u8; 4] = b"CFGL";
/// Format version.
pub const VERSION: u64 = 1;
/// Largest genome blob accepted, in bytes.
const MAX_GENOME_BYTES: usize = 64 << 20;
/// What errors call this format.
const WHAT: &str = "genome list (binary)";

/// Encodes `genomes` in order.
pub fn encode(genomes: &[Genome]) -> Vec<u8> {
    let mut w = ByteWriter::new();
    w.bytes(MAGIC);
    w.varint(VERSION);
    w.varint(genomes.len() as u64);
    for g in genomes {
        w.blob(&g.to_bytes());
    }
    w.into_bytes()
}

/// Decodes and validates a list made by [`encode`].
pub fn decode(bytes: &[u8]) -> Result<Vec<Genome>, NeatError> {
    let mut r = ByteReader::new(bytes, WHAT);
    r.expect_bytes(MAGIC, "magic")?;
    let v = r.varint("version")?;
    if v != VERSION {
        return Err(r
            .error(
                "version",
                format!("unsupported version {v} (this build reads {VERSION})"),
            )
            .into());
    }
    let n = r.count("count", MAX_POPULATION, 1)?;
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let at = r.position();
        let blob = r.blob(&format!("genomes[{i}]"), MAX_GENOME_BYTES)?;
        let g = Genome::from_bytes(blob).map_err(|e| {
            NeatError::Format(FormatError {
                what: WHAT.to_string(),
                location: format!("genomes[{i}] at byte {at}"),
                message: e.to_string(),
            })
        })?;
        out.push(g);
    }
    r.finish()?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use neat::{NeatConfig, Population};

    #[test]
    fn round_trip_and_hostile_bytes() {
        let pop = Population::new(
            NeatConfig {
                population_size: 5,
                ..NeatConfig::default()
            },
            3,
            4,
            9,
        )
        .expect("pop");
        let bytes = encode(pop.genomes());
        assert_eq!(decode(&bytes).expect("decode"), pop.genomes());
        assert_eq!(decode(&encode(&[])).expect("empty"), Vec::<Genome>::new());
        let err = decode(&bytes[..bytes.len() - 3]).unwrap_err().to_string();
        assert!(err.contains("genome list"), "{err}");
        let mut bad = bytes.clone();
        bad[0] = b'X';
        assert!(decode(&bad).unwrap_err().to_string().contains("magic"));
        let mut huge = ByteWriter::new();
        huge.bytes(MAGIC);
        huge.varint(VERSION);
        huge.varint(u64::MAX);
        assert!(decode(&huge.into_bytes()).is_err());
        // A corrupted genome inside is reported with its index.
        let mut w = ByteWriter::new();
        w.bytes(MAGIC);
        w.varint(VERSION);
        w.varint(3);
        w.blob(&pop.genomes()[0].to_bytes());
        w.blob(&pop.genomes()[1].to_bytes());
        w.blob(b"junk");
        let err = decode(&w.into_bytes()).unwrap_err().to_string();
        assert!(err.contains("genomes[2]"), "{err}");
    }
}
