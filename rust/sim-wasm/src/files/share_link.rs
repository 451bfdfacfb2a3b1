//! Share links: a champion, its task and everything needed to replay it
//! exactly, packed into the URL fragment of a link (nothing goes to a server).
//!
//! A link's payload is a small binary record (magic `CFSL`, a varint version,
//! then the fields below, written with NEAT's [`ByteWriter`]), compressed with
//! raw DEFLATE (`miniz_oxide`, the pure-Rust port of miniz) and written as
//! base64url without padding, so it survives chat tools and address bars.
//! The record names a built-in task or creature file by name and content hash
//! (the page checks that its copy is the one the link was made with), or
//! embeds the whole file text when the user changed it; it carries the
//! evaluator source when edited, the NEAT overrides, the run seed and the
//! champion: its genome in the binary genome format, the seed of the episode
//! it was scored on, and its raw fitness bits, so the page can recompute the
//! fitness and show that it matches bit for bit.
//!
//! Links come from strangers. [`ShareLink::decode`] bounds the text
//! ([`MAX_LINK_CHARS`]), stops inflating at [`MAX_INFLATED_BYTES`] (a small
//! link can inflate to gigabytes), bounds every string, validates the genome
//! and never panics; every error names what is wrong and where (character or
//! byte offset). Whether the genome fits the task, the evaluator compiles and
//! the overrides apply is checked when the link is opened against its task.

use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use base64::Engine as _;
use neat::binary::{ByteReader, ByteWriter};
use neat::Genome;
use std::fmt;

/// Magic header of the record inside a link.
pub const LINK_MAGIC: &[u8; 4] = b"CFSL";
/// The version this build writes and reads.
pub const LINK_VERSION: u64 = 1;
/// Longest link payload accepted, in characters (Chrome accepts URLs of about
/// 2 MB, Firefox about 1 MB; a real link is a few thousand characters).
pub const MAX_LINK_CHARS: usize = 1 << 20;
/// Inflation stops here: more than this many bytes of record is refused.
pub const MAX_INFLATED_BYTES: usize = 1 << 20;
/// Longest embedded task or creature file (the loaders' own limit).
pub const MAX_EMBEDDED_FILE_BYTES: usize = 512 * 1024;
/// Longest evaluator source (the task loader's limit).
pub const MAX_EVALUATOR_BYTES: usize = 32 * 1024;
/// Longest NEAT overrides object text.
pub const MAX_OVERRIDES_BYTES: usize = 64 * 1024;
/// Longest built-in file name.
pub const MAX_BUILTIN_NAME_BYTES: usize = 64;
/// DEFLATE level: the best ratio; links are small, so its time does not matter.
const DEFLATE_LEVEL: u8 = 10;
/// What errors call the record.
const WHAT: &str = "share link";

/// A task or creature file: a built-in one by name and content hash, or the
/// whole text of a file the user changed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum FileRef {
    /// A file shipped with the page (`web/public/creatures/`).
    Builtin {
        /// Its name without suffix, e.g. `quadbot-stand`.
        name: String,
        /// [`content_hash`] of its text when the link was made.
        hash: u64,
    },
    /// The whole file text.
    Embedded(String),
}

/// Everything a shared creature view needs to replay a champion exactly.
#[derive(Debug, Clone, PartialEq)]
pub struct ShareLink {
    /// The task file.
    pub task: FileRef,
    /// The creature file.
    pub creature: FileRef,
    /// The evaluator source, when it differs from the task file's.
    pub evaluator: Option<String>,
    /// NEAT overrides on top of the task's config (a JSON object text, `""` for none).
    pub neat_overrides: String,
    /// The run seed (so *Evolve from this* can continue with the same settings).
    pub run_seed: u64,
    /// The generation the champion was evaluated in.
    pub generation: u64,
    /// The seed of the episode it was scored on (a replay uses it).
    pub episode_seed: u64,
    /// Its raw fitness, compared bit for bit with the recomputed one.
    pub fitness: f64,
    /// Its evaluation flags (bit 1 solved, 2 broken, 4 ended early, 8 non-finite score).
    pub flags: u8,
    /// The champion.
    pub genome: Genome,
}

/// Why a link could not be read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LinkError {
    /// What is wrong, and where.
    pub message: String,
}

impl LinkError {
    fn new(message: impl Into<String>) -> LinkError {
        LinkError {
            message: message.into(),
        }
    }
}

impl fmt::Display for LinkError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{WHAT}: {}", self.message)
    }
}

impl std::error::Error for LinkError {}

impl From<neat::FormatError> for LinkError {
    fn from(e: neat::FormatError) -> LinkError {
        // FormatError already starts with "share link: ".
        let text = e.to_string();
        let message = text
            .strip_prefix(WHAT)
            .and_then(|t| t.strip_prefix(": "))
            .unwrap_or(&text);
        LinkError::new(message)
    }
}

/// The content hash that pins a built-in file: 64-bit FNV-1a of its UTF-8
/// text (the importer's, which also pins a creature's source model). Not a
/// security measure (a link can embed any file); it tells the page whether
/// its copy of the file is the one the link was made with.
pub fn content_hash(text: &str) -> u64 {
    gltf_import::content_hash(text.as_bytes())
}

fn write_file_ref(w: &mut ByteWriter, f: &FileRef) {
    match f {
        FileRef::Builtin { name, hash } => {
            w.u8(0);
            w.str(name);
            w.u64(*hash);
        }
        FileRef::Embedded(text) => {
            w.u8(1);
            w.str(text);
        }
    }
}

fn read_file_ref(r: &mut ByteReader, field: &str) -> Result<FileRef, LinkError> {
    match r.u8(field)? {
        0 => {
            let name = r.str(&format!("{field}.name"), MAX_BUILTIN_NAME_BYTES)?;
            if name.is_empty()
                || !name
                    .chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
            {
                return Err(r
                    .error(
                        &format!("{field}.name"),
                        "a built-in file name is lower-case letters, digits and '-'",
                    )
                    .into());
            }
            let name = name.to_string();
            let hash = r.u64(&format!("{field}.hash"))?;
            Ok(FileRef::Builtin { name, hash })
        }
        1 => Ok(FileRef::Embedded(
            r.str(&format!("{field}.text"), MAX_EMBEDDED_FILE_BYTES)?
                .to_string(),
        )),
        k => Err(r
            .error(field, format!("unknown kind {k} (0 built-in, 1 embedded)"))
            .into()),
    }
}

impl ShareLink {
    /// The record before compression (exposed for the fuzzer and tests).
    pub fn to_record(&self) -> Vec<u8> {
        let mut w = ByteWriter::new();
        w.bytes(LINK_MAGIC);
        w.varint(LINK_VERSION);
        write_file_ref(&mut w, &self.task);
        write_file_ref(&mut w, &self.creature);
        match &self.evaluator {
            Some(source) => {
                w.u8(1);
                w.str(source);
            }
            None => w.u8(0),
        }
        w.str(&self.neat_overrides);
        w.u64(self.run_seed);
        w.varint(self.generation);
        w.u64(self.episode_seed);
        w.f64(self.fitness);
        w.u8(self.flags);
        w.blob(&self.genome.to_bytes());
        w.into_bytes()
    }

    /// The link payload: the record, deflated, in base64url without padding.
    /// The same bits on every platform (pure-Rust DEFLATE at a fixed level).
    pub fn encode(&self) -> String {
        let packed = miniz_oxide::deflate::compress_to_vec(&self.to_record(), DEFLATE_LEVEL);
        URL_SAFE_NO_PAD.encode(packed)
    }

    /// Reads a record (already inflated).
    pub fn from_record(bytes: &[u8]) -> Result<ShareLink, LinkError> {
        let mut r = ByteReader::new(bytes, WHAT);
        r.expect_bytes(LINK_MAGIC, "magic")?;
        let version = r.varint("version")?;
        if version != LINK_VERSION {
            return Err(LinkError::new(format!(
                "version {version} is not supported (this page reads version {LINK_VERSION}); \
                 the link was made by a {} build",
                if version > LINK_VERSION {
                    "newer"
                } else {
                    "different"
                }
            )));
        }
        let task = read_file_ref(&mut r, "task")?;
        let creature = read_file_ref(&mut r, "creature")?;
        let evaluator = if r.bool("evaluator")? {
            Some(r.str("evaluator.source", MAX_EVALUATOR_BYTES)?.to_string())
        } else {
            None
        };
        let neat_overrides = r.str("neat_overrides", MAX_OVERRIDES_BYTES)?.to_string();
        let run_seed = r.u64("run_seed")?;
        let generation = r.varint("generation")?;
        let episode_seed = r.u64("episode_seed")?;
        let fitness = r.f64("fitness")?;
        let flags = r.u8("flags")?;
        let at = r.position();
        let genome_bytes = r.blob("genome", MAX_INFLATED_BYTES)?;
        let genome = Genome::from_bytes(genome_bytes)
            .map_err(|e| LinkError::new(format!("genome at byte {at}: {e}")))?;
        r.finish()?;
        Ok(ShareLink {
            task,
            creature,
            evaluator,
            neat_overrides,
            run_seed,
            generation,
            episode_seed,
            fitness,
            flags,
            genome,
        })
    }

    /// Reads a link payload (the part after `c=`; surrounding whitespace is
    /// ignored). Never panics; bounded in time and memory by
    /// [`MAX_LINK_CHARS`] and [`MAX_INFLATED_BYTES`].
    pub fn decode(text: &str) -> Result<ShareLink, LinkError> {
        let text = text.trim();
        if text.is_empty() {
            return Err(LinkError::new("the link carries no data"));
        }
        if text.len() > MAX_LINK_CHARS {
            return Err(LinkError::new(format!(
                "{} characters is more than the {MAX_LINK_CHARS} accepted",
                text.len()
            )));
        }
        if let Some((i, c)) = text
            .char_indices()
            .find(|&(_, c)| !(c.is_ascii_alphanumeric() || c == '-' || c == '_'))
        {
            return Err(LinkError::new(format!(
                "character {} ({c:?}) is not base64url (A-Z, a-z, 0-9, '-', '_'); \
                 was the link cut or changed?",
                i + 1
            )));
        }
        let packed = URL_SAFE_NO_PAD.decode(text).map_err(|e| match e {
            base64::DecodeError::InvalidLength(n) => LinkError::new(format!(
                "{n} characters cannot be base64url data; was the link cut short?"
            )),
            e => LinkError::new(format!(
                "not valid base64url ({e}); was the link cut or changed?"
            )),
        })?;
        let record =
            miniz_oxide::inflate::decompress_to_vec_with_limit(&packed, MAX_INFLATED_BYTES)
                .map_err(|e| match e.status {
                    miniz_oxide::inflate::TINFLStatus::HasMoreOutput => LinkError::new(format!(
                        "it inflates to more than {MAX_INFLATED_BYTES} bytes; refused"
                    )),
                    miniz_oxide::inflate::TINFLStatus::FailedCannotMakeProgress => {
                        LinkError::new("the compressed data is truncated; was the link cut?")
                    }
                    _ => LinkError::new("the compressed data is corrupt; was the link changed?"),
                })?;
        ShareLink::from_record(&record)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use neat::{NeatConfig, Population};

    fn genome() -> Genome {
        let cfg = NeatConfig {
            population_size: 4,
            ..NeatConfig::default()
        };
        let pop = Population::new(cfg, 31, 60, 7).expect("population");
        pop.genomes()[0].clone()
    }

    fn sample() -> ShareLink {
        ShareLink {
            task: FileRef::Builtin {
                name: "spider-walk".into(),
                hash: content_hash("{}"),
            },
            creature: FileRef::Embedded("{\"name\":\"spider\"}".into()),
            evaluator: Some("fitness += thorax.x".into()),
            neat_overrides: "{\"weight_mutate_prob\":0.5}".into(),
            run_seed: 1,
            generation: 30,
            episode_seed: 0x1234_5678_9abc,
            fitness: 12.345_678_9,
            flags: 1,
            genome: genome(),
        }
    }

    #[test]
    fn round_trip_is_exact() {
        let link = sample();
        let text = link.encode();
        assert!(text
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_'));
        let back = ShareLink::decode(&text).expect("decodes");
        assert_eq!(back, link);
        assert_eq!(back.fitness.to_bits(), link.fitness.to_bits());
        assert_eq!(
            ShareLink::decode(&format!("  {text}\n")).expect("trimmed"),
            link
        );
    }

    #[test]
    fn content_hash_is_fnv1a() {
        // FNV-1a 64 reference values.
        assert_eq!(content_hash(""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(content_hash("a"), 0xaf63_dc4c_8601_ec8c);
    }

    fn err(text: &str) -> String {
        ShareLink::decode(text).expect_err("must fail").to_string()
    }

    #[test]
    fn hostile_links_say_what_is_wrong() {
        let good = sample().encode();
        assert_eq!(err(""), "share link: the link carries no data");
        assert!(err("abc%20def").contains("character 4 ('%') is not base64url"));
        // One base64 character cannot stand alone.
        assert!(
            err("A").contains("1 characters cannot be base64url"),
            "{}",
            err("A")
        );
        // Cut anywhere: the message says the link was cut (base64 length,
        // truncated DEFLATE stream, or a record that ends early).
        for cut in [good.len() / 2, good.len() / 2 + 1, good.len() - 1, 10] {
            let m = err(&good[..cut]);
            assert!(m.contains("cut") || m.contains("truncated"), "{cut}: {m}");
        }
        let long = "A".repeat(MAX_LINK_CHARS + 1);
        assert!(err(&long).contains("more than the 1048576 accepted"));
    }

    fn pack(record: &[u8]) -> String {
        URL_SAFE_NO_PAD.encode(miniz_oxide::deflate::compress_to_vec(record, 6))
    }

    #[test]
    fn hostile_records_say_what_is_wrong() {
        let mut record = sample().to_record();
        record[0] = b'X';
        assert!(err(&pack(&record)).contains("wrong magic header"));
        let mut record = sample().to_record();
        record[4] = 2;
        assert!(err(&pack(&record)).contains("version 2 is not supported"));
        let record = sample().to_record();
        let m = err(&pack(&record[..record.len() - 3]));
        assert!(m.contains("truncated"), "{m}");
        let mut record = sample().to_record();
        record.push(0);
        assert!(
            err(&pack(&record)).contains("trailing"),
            "{}",
            err(&pack(&record))
        );
    }

    #[test]
    fn decompression_bombs_stop_at_the_cap() {
        let zeros = vec![0u8; 8 * MAX_INFLATED_BYTES];
        let bomb = pack(&zeros);
        assert!(bomb.len() < 20_000, "{}", bomb.len());
        assert!(err(&bomb).contains("inflates to more than 1048576 bytes"));
    }

    #[test]
    fn oversized_fields_are_refused() {
        let mut link = sample();
        link.evaluator = Some("x".repeat(MAX_EVALUATOR_BYTES + 1));
        let m = err(&link.encode());
        assert!(m.contains("evaluator.source"), "{m}");
    }
}
