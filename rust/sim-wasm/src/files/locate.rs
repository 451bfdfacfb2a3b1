//! Finds where a field path (`joints[3].limits_deg.x`) sits in JSON text.
//!
//! serde reports line:column only for syntax and type errors; range checks run
//! after parsing, on plain values. To point those at the right line too we
//! re-scan the (already valid) text along the path. The scan is linear in the
//! text and iterative apart from one frame per path segment, so hostile input
//! cannot make it slow or deep. When a segment is missing (a required field
//! that was never written) the position of the enclosing value is returned.

/// One step of a field path.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Segment {
    Key(String),
    Index(usize),
}

/// Splits `a.b[2].c` into segments; unparsable pieces end the path early.
fn parse_path(path: &str) -> Vec<Segment> {
    let mut out = Vec::new();
    for piece in path.split('.') {
        let mut rest = piece;
        if let Some(open) = rest.find('[') {
            if open > 0 {
                out.push(Segment::Key(rest[..open].to_string()));
            }
            rest = &rest[open..];
            while let Some(stripped) = rest.strip_prefix('[') {
                let Some(close) = stripped.find(']') else {
                    return out;
                };
                match stripped[..close].parse::<usize>() {
                    Ok(i) => out.push(Segment::Index(i)),
                    Err(_) => return out,
                }
                rest = &stripped[close + 1..];
            }
        } else if !rest.is_empty() {
            out.push(Segment::Key(rest.to_string()));
        }
    }
    out
}

/// 1-based (line, column) of byte `offset`; columns count characters.
pub(crate) fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = &text.as_bytes()[..offset];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let line_start = before
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |p| p + 1);
    let column = text
        .get(line_start..offset)
        .map_or(1, |s| s.chars().count() + 1);
    (line, column)
}

/// The (line, column) of the value at `path`, or of its deepest existing ancestor.
pub(crate) fn locate_path(text: &str, path: &str) -> (usize, usize) {
    let segments = parse_path(path);
    let bytes = text.as_bytes();
    let mut pos = skip_ws(bytes, 0);
    for seg in &segments {
        match find_child(bytes, pos, seg) {
            Some(child) => pos = child,
            None => break,
        }
    }
    line_column(text, pos)
}

fn skip_ws(b: &[u8], mut i: usize) -> usize {
    while i < b.len() && matches!(b[i], b' ' | b'\t' | b'\n' | b'\r') {
        i += 1;
    }
    i
}

/// Index just past the string starting at `i` (which holds `"`).
fn skip_string(b: &[u8], mut i: usize) -> usize {
    i += 1;
    while i < b.len() {
        match b[i] {
            b'\\' => i += 2,
            b'"' => return i + 1,
            _ => i += 1,
        }
    }
    b.len()
}

/// Index just past the value starting at `i`.
fn skip_value(b: &[u8], i: usize) -> usize {
    if i >= b.len() {
        return b.len();
    }
    match b[i] {
        b'"' => skip_string(b, i),
        b'{' | b'[' => {
            let mut depth = 0usize;
            let mut j = i;
            while j < b.len() {
                match b[j] {
                    b'"' => {
                        j = skip_string(b, j);
                        continue;
                    }
                    b'{' | b'[' => depth += 1,
                    b'}' | b']' => {
                        depth = depth.saturating_sub(1);
                        if depth == 0 {
                            return j + 1;
                        }
                    }
                    _ => {}
                }
                j += 1;
            }
            b.len()
        }
        _ => {
            let mut j = i;
            while j < b.len() && !matches!(b[j], b',' | b'}' | b']' | b' ' | b'\t' | b'\n' | b'\r')
            {
                j += 1;
            }
            j
        }
    }
}

/// The decoded key of the string at `i` (simple escapes only; keys we look for are ASCII).
fn read_key(b: &[u8], i: usize) -> (String, usize) {
    let end = skip_string(b, i);
    let raw_end = if end >= i + 2 && b[end - 1] == b'"' {
        end - 1
    } else {
        end
    };
    let raw = &b[(i + 1).min(raw_end)..raw_end];
    let mut key = String::new();
    let mut k = 0;
    while k < raw.len() {
        if raw[k] == b'\\' && k + 1 < raw.len() {
            key.push(match raw[k + 1] {
                b'n' => '\n',
                b't' => '\t',
                other => other as char,
            });
            k += 2;
        } else {
            key.push(raw[k] as char);
            k += 1;
        }
    }
    (key, end)
}

/// Start of the child value `seg` of the container starting at `pos`.
fn find_child(b: &[u8], pos: usize, seg: &Segment) -> Option<usize> {
    match (b.get(pos)?, seg) {
        (b'{', Segment::Key(want)) => {
            let mut i = skip_ws(b, pos + 1);
            while i < b.len() && b[i] == b'"' {
                let (key, after) = read_key(b, i);
                i = skip_ws(b, after);
                if b.get(i) != Some(&b':') {
                    return None;
                }
                let value = skip_ws(b, i + 1);
                if &key == want {
                    return Some(value);
                }
                i = skip_ws(b, skip_value(b, value));
                if b.get(i) == Some(&b',') {
                    i = skip_ws(b, i + 1);
                }
            }
            None
        }
        (b'[', Segment::Index(want)) => {
            let mut i = skip_ws(b, pos + 1);
            let mut n = 0;
            while i < b.len() && b[i] != b']' {
                if n == *want {
                    return Some(i);
                }
                i = skip_ws(b, skip_value(b, i));
                if b.get(i) == Some(&b',') {
                    i = skip_ws(b, i + 1);
                }
                n += 1;
            }
            None
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "{\n  \"a\": 1,\n  \"joints\": [\n    {\"name\": \"x\"},\n    {\"name\": \"y\", \"limits\": {\"x\": [50, 10]}}\n  ]\n}";

    #[test]
    fn finds_nested_values() {
        assert_eq!(locate_path(TEXT, "a"), (2, 8));
        assert_eq!(locate_path(TEXT, "joints[1].name"), (5, 14));
        assert_eq!(locate_path(TEXT, "joints[1].limits.x"), (5, 35));
    }

    #[test]
    fn missing_segment_points_at_the_deepest_ancestor() {
        assert_eq!(locate_path(TEXT, "joints[1].motor"), (5, 5));
        assert_eq!(locate_path(TEXT, "joints[7]"), (3, 13));
        assert_eq!(locate_path(TEXT, ""), (1, 1));
    }

    #[test]
    fn path_parsing() {
        assert_eq!(
            parse_path("a[2][3].b"),
            vec![
                Segment::Key("a".into()),
                Segment::Index(2),
                Segment::Index(3),
                Segment::Key("b".into())
            ]
        );
    }
}
