//! A small byte writer and a bounds-checked reader for the compact binary forms
//! (share links, checkpoints): LEB128 varints, little-endian floats, length-
//! prefixed strings. The reader never panics and never allocates more than the
//! input could hold: every count is checked against the bytes left.

use crate::error::FormatError;

/// Appends encoded values to a byte vector.
#[derive(Default)]
pub struct ByteWriter {
    buf: Vec<u8>,
}

impl ByteWriter {
    /// An empty writer.
    pub fn new() -> Self {
        ByteWriter { buf: Vec::new() }
    }

    /// The bytes written.
    pub fn into_bytes(self) -> Vec<u8> {
        self.buf
    }

    /// Raw bytes (magic headers).
    pub fn bytes(&mut self, b: &[u8]) {
        self.buf.extend_from_slice(b);
    }

    /// One byte.
    pub fn u8(&mut self, v: u8) {
        self.buf.push(v);
    }

    /// An unsigned LEB128 varint.
    pub fn varint(&mut self, mut v: u64) {
        loop {
            let byte = (v & 0x7f) as u8;
            v >>= 7;
            if v == 0 {
                self.buf.push(byte);
                return;
            }
            self.buf.push(byte | 0x80);
        }
    }

    /// An `f32`, 4 bytes little-endian (bit-exact).
    pub fn f32(&mut self, v: f32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    /// An `f64`, 8 bytes little-endian (bit-exact).
    pub fn f64(&mut self, v: f64) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    /// A `u64`, 8 bytes little-endian.
    pub fn u64(&mut self, v: u64) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    /// A UTF-8 string: varint length then bytes.
    pub fn str(&mut self, s: &str) {
        self.varint(s.len() as u64);
        self.buf.extend_from_slice(s.as_bytes());
    }

    /// A byte blob (e.g. an embedded file): varint length then bytes.
    pub fn blob(&mut self, b: &[u8]) {
        self.varint(b.len() as u64);
        self.buf.extend_from_slice(b);
    }
}

/// Reads encoded values, reporting the byte offset of any problem.
pub struct ByteReader<'a> {
    data: &'a [u8],
    pos: usize,
    what: &'static str,
}

impl<'a> ByteReader<'a> {
    /// A reader over `data`; `what` names the file kind in errors.
    pub fn new(data: &'a [u8], what: &'static str) -> Self {
        ByteReader { data, pos: 0, what }
    }

    /// Current byte offset.
    pub fn position(&self) -> usize {
        self.pos
    }

    /// Bytes not yet read.
    pub fn remaining(&self) -> usize {
        self.data.len() - self.pos
    }

    /// An error at the current offset about `field`.
    pub fn error(&self, field: &str, message: impl Into<String>) -> FormatError {
        FormatError::new(
            self.what,
            format!("{field} at byte {}", self.pos),
            message.into(),
        )
    }

    fn take(&mut self, n: usize, field: &str) -> Result<&'a [u8], FormatError> {
        if self.remaining() < n {
            return Err(self.error(
                field,
                format!("truncated: needs {n} more bytes, {} left", self.remaining()),
            ));
        }
        let s = &self.data[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }

    /// Exactly `b.len()` bytes equal to `b` (a magic header).
    pub fn expect_bytes(&mut self, b: &[u8], field: &str) -> Result<(), FormatError> {
        let got = self.take(b.len(), field)?;
        if got != b {
            self.pos -= b.len();
            return Err(self.error(field, "wrong magic header: not a file of this kind"));
        }
        Ok(())
    }

    /// One byte.
    pub fn u8(&mut self, field: &str) -> Result<u8, FormatError> {
        Ok(self.take(1, field)?[0])
    }

    /// A boolean byte (0 or 1).
    pub fn bool(&mut self, field: &str) -> Result<bool, FormatError> {
        match self.u8(field)? {
            0 => Ok(false),
            1 => Ok(true),
            v => {
                self.pos -= 1;
                Err(self.error(field, format!("expected 0 or 1, got {v}")))
            }
        }
    }

    /// An unsigned LEB128 varint of at most 64 bits (10 bytes).
    pub fn varint(&mut self, field: &str) -> Result<u64, FormatError> {
        let start = self.pos;
        let mut v: u64 = 0;
        for shift in (0..64).step_by(7) {
            let byte = self.u8(field)?;
            let part = u64::from(byte & 0x7f);
            if shift == 63 && part > 1 {
                self.pos = start;
                return Err(self.error(field, "varint overflows 64 bits"));
            }
            v |= part << shift;
            if byte & 0x80 == 0 {
                return Ok(v);
            }
        }
        self.pos = start;
        Err(self.error(field, "varint longer than 10 bytes"))
    }

    /// A varint that must fit in `u32`.
    pub fn varint_u32(&mut self, field: &str) -> Result<u32, FormatError> {
        let v = self.varint(field)?;
        u32::try_from(v).map_err(|_| self.error(field, format!("{v} does not fit in 32 bits")))
    }

    /// A count at most `max`, and such that `count * min_bytes_each` bytes are
    /// still available: a hostile count cannot cause a huge allocation.
    pub fn count(
        &mut self,
        field: &str,
        max: usize,
        min_bytes_each: usize,
    ) -> Result<usize, FormatError> {
        let v = self.varint(field)?;
        if v > max as u64 {
            return Err(self.error(field, format!("count {v} exceeds the limit of {max}")));
        }
        let v = v as usize;
        if v.saturating_mul(min_bytes_each) > self.remaining() {
            return Err(self.error(
                field,
                format!(
                    "count {v} needs at least {} bytes but only {} are left (truncated?)",
                    v.saturating_mul(min_bytes_each),
                    self.remaining()
                ),
            ));
        }
        Ok(v)
    }

    /// A little-endian `f32`.
    pub fn f32(&mut self, field: &str) -> Result<f32, FormatError> {
        let b = self.take(4, field)?;
        Ok(f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }

    /// A little-endian `f64`.
    pub fn f64(&mut self, field: &str) -> Result<f64, FormatError> {
        let b = self.take(8, field)?;
        let mut a = [0u8; 8];
        a.copy_from_slice(b);
        Ok(f64::from_le_bytes(a))
    }

    /// A little-endian `u64`.
    pub fn u64(&mut self, field: &str) -> Result<u64, FormatError> {
        let b = self.take(8, field)?;
        let mut a = [0u8; 8];
        a.copy_from_slice(b);
        Ok(u64::from_le_bytes(a))
    }

    /// A length-prefixed UTF-8 string of at most `max` bytes.
    pub fn str(&mut self, field: &str, max: usize) -> Result<&'a str, FormatError> {
        let len = self.count(field, max, 1)?;
        let start = self.pos;
        let b = self.take(len, field)?;
        std::str::from_utf8(b).map_err(|_| {
            self.pos = start;
            self.error(field, "not valid UTF-8")
        })
    }

    /// A length-prefixed byte blob of at most `max` bytes (see [`ByteWriter::blob`]).
    pub fn blob(&mut self, field: &str, max: usize) -> Result<&'a [u8], FormatError> {
        let len = self.count(field, max, 1)?;
        self.take(len, field)
    }

    /// Fails unless every byte was consumed.
    pub fn finish(&self) -> Result<(), FormatError> {
        if self.remaining() != 0 {
            return Err(self.error(
                "end",
                format!("{} unexpected trailing bytes", self.remaining()),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip() {
        let mut w = ByteWriter::new();
        for v in [0u64, 1, 127, 128, 300, u32::MAX as u64, u64::MAX] {
            w.varint(v);
        }
        w.f32(-0.0);
        w.f64(f64::MIN_POSITIVE);
        w.str("héllo");
        w.blob(&[7, 0, 255]);
        w.u8(1);
        let bytes = w.into_bytes();
        let mut r = ByteReader::new(&bytes, "test");
        for v in [0u64, 1, 127, 128, 300, u32::MAX as u64, u64::MAX] {
            assert_eq!(r.varint("v").expect("varint"), v);
        }
        assert_eq!(r.f32("f").expect("f32").to_bits(), (-0.0f32).to_bits());
        assert_eq!(r.f64("d").expect("f64"), f64::MIN_POSITIVE);
        assert_eq!(r.str("s", 100).expect("str"), "héllo");
        assert_eq!(r.blob("blob", 3).expect("blob"), &[7, 0, 255]);
        let mut w2 = ByteWriter::new();
        w2.blob(&[1, 2, 3]);
        let b2 = w2.into_bytes();
        assert!(ByteReader::new(&b2, "test").blob("blob", 2).is_err());
        assert!(ByteReader::new(&b2[..3], "test").blob("blob", 9).is_err());
        assert!(r.bool("b").expect("bool"));
        r.finish().expect("all read");
    }

    #[test]
    fn hostile_input() {
        let mut r = ByteReader::new(&[0xff; 20], "test");
        assert!(r.varint("v").unwrap_err().message.contains("overflows"));
        let mut r = ByteReader::new(&[0x80], "test");
        assert!(r.varint("v").unwrap_err().message.contains("truncated"));
        // A count of 2^32 with 3 bytes left.
        let mut w = ByteWriter::new();
        w.varint(1 << 32);
        w.bytes(&[1, 2, 3]);
        let b = w.into_bytes();
        let mut r = ByteReader::new(&b, "test");
        assert!(r
            .count("n", usize::MAX, 1)
            .unwrap_err()
            .message
            .contains("needs at least"));
        let mut r = ByteReader::new(&b, "test");
        assert!(r
            .count("n", 1000, 1)
            .unwrap_err()
            .message
            .contains("exceeds the limit"));
        let mut r = ByteReader::new(&[2], "test");
        assert_eq!(
            r.bool("b").unwrap_err().to_string(),
            "test: b at byte 0: expected 0 or 1, got 2"
        );
    }
}
