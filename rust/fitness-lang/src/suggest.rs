//! "Did you mean …?" suggestions by edit distance.
//!
//! Uses the optimal-string-alignment distance (Levenshtein plus swapping two
//! neighbouring characters), so `tiem` is one edit from `time`. Candidates are
//! tried in the order given and the first closest one wins, which keeps the
//! suggestion deterministic.

/// How many edits a suggestion may be away from what was typed: short names
/// allow one typo, longer ones more.
fn allowed_edits(typed_chars: usize) -> usize {
    match typed_chars {
        0..=4 => 1,
        5..=10 => 2,
        _ => 3,
    }
}

/// Edit distance between `a` and `b` in chars, or `None` if above `limit`.
/// Both are short (names are at most 64 chars), so the quadratic table is
/// cheap; it lives in three rolling rows.
pub(crate) fn distance(a: &str, b: &str, limit: usize) -> Option<usize> {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    if a.len().abs_diff(b.len()) > limit {
        return None;
    }
    let width = b.len() + 1;
    let mut before: Vec<usize> = vec![0; width];
    let mut prev: Vec<usize> = (0..width).collect();
    let mut row: Vec<usize> = vec![0; width];
    for i in 1..=a.len() {
        row[0] = i;
        let mut row_min = row[0];
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut d = (prev[j] + 1).min(row[j - 1] + 1).min(prev[j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                d = d.min(before[j - 2] + 1);
            }
            row[j] = d;
            row_min = row_min.min(d);
        }
        if row_min > limit {
            return None;
        }
        core::mem::swap(&mut before, &mut prev);
        core::mem::swap(&mut prev, &mut row);
    }
    let d = prev[b.len()];
    (d <= limit).then_some(d)
}

/// The candidate closest to `typed`, if one is close enough. An exact match
/// ignoring ASCII case beats everything else.
pub(crate) fn closest<'a>(
    typed: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<&'a str> {
    let limit = allowed_edits(typed.chars().count());
    let mut best: Option<(usize, &'a str)> = None;
    for cand in candidates {
        if cand == typed {
            continue;
        }
        if cand.eq_ignore_ascii_case(typed) {
            return Some(cand);
        }
        let bound = best.map_or(limit, |(d, _)| d.saturating_sub(1));
        if let Some(d) = distance(typed, cand, bound) {
            if best.is_none_or(|(bd, _)| d < bd) {
                best = Some((d, cand));
            }
        }
    }
    best.map(|(_, c)| c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances() {
        assert_eq!(distance("torso.z", "torso.x", 3), Some(1));
        assert_eq!(distance("tiem", "time", 3), Some(1));
        assert_eq!(distance("", "abc", 3), Some(3));
        assert_eq!(distance("abc", "", 2), None);
        assert_eq!(distance("kitten", "sitting", 3), Some(3));
        assert_eq!(distance("kitten", "sitting", 2), None);
        assert_eq!(distance("same", "same", 0), Some(0));
    }

    #[test]
    fn closest_prefers_first_of_equals_and_case() {
        let names = ["torso.x", "torso.y", "TIME", "time"];
        assert_eq!(closest("torso.z", names), Some("torso.x"));
        assert_eq!(closest("Time", names), Some("TIME"));
        assert_eq!(closest("speed", names), None);
    }
}
