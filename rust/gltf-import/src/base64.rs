//! Standard base64 decoding for `data:` URIs (RFC 4648, padding optional).
//!
//! Our own twenty lines instead of a dependency: `gltf`'s decoding sits
//! behind its `import` feature, which also pulls in image decoding and file
//! system access that an importer of untrusted bytes must not have.

/// Decodes base64 text; `None` on any character outside the alphabet or a
/// dangling final sextet.
pub fn decode(text: &str) -> Option<Vec<u8>> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len() / 4 * 3 + 3);
    let mut acc: u32 = 0;
    let mut bits = 0u32;
    let mut padding = false;
    for &c in bytes {
        let v = match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' | b'-' => 62,
            b'/' | b'_' => 63,
            b'=' => {
                padding = true;
                continue;
            }
            b'\r' | b'\n' | b' ' | b'\t' => continue,
            _ => return None,
        };
        if padding {
            return None;
        }
        acc = (acc << 6) | v as u32;
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
            acc &= (1 << bits) - 1;
        }
    }
    if bits >= 6 {
        return None;
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    #[test]
    fn decodes_with_and_without_padding() {
        assert_eq!(super::decode("aGVsbG8=").as_deref(), Some(&b"hello"[..]));
        assert_eq!(super::decode("aGVsbG8").as_deref(), Some(&b"hello"[..]));
        assert_eq!(super::decode("AAEC").as_deref(), Some(&[0u8, 1, 2][..]));
        assert!(super::decode("a*b").is_none());
    }
}
