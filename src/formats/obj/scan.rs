//! A pass over the OBJ text before tobj sees it, for what tobj cannot tell us: the line of an error
//! and the names that `usemtl` asks for.
//!
//! tobj reports errors without a line number, and resolves face indices with unchecked arithmetic
//! (`vt * 2 + 1` on an index from the file), which overflows and panics on an index such as
//! `1/-9/1` or `1/99999999999/1`. So this pass checks every face index against the counts defined
//! above it, exactly as tobj resolves them, and names the line; tobj then only meets indices in
//! range. For tobj's own errors (malformed numbers and the like), [`first_failing_line`] finds the
//! line by parsing prefixes of the file.

/// A face index that points at no element: the line (1-based) and what it named.
#[derive(Debug, PartialEq)]
pub(super) struct BadIndex {
    pub line: usize,
    /// Byte offset of the start of that line.
    pub offset: usize,
    /// "vertex", "texture coordinate" or "normal".
    pub kind: &'static str,
    /// The index as written in the file (1-based, or negative = relative).
    pub index: i64,
    /// How many elements of that kind the file defines above this line.
    pub count: usize,
}

/// What the pass found in a file whose indices are all in range.
#[derive(Debug, Default, PartialEq)]
pub(super) struct Scan {
    /// Every material name given to `usemtl`, in first-use order, with the line of first use.
    pub materials_used: Vec<(String, usize)>,
}

/// Checks every `f` line's indices and collects the `usemtl` names.
///
/// Tokens that are not integers are left alone: tobj rejects them with a parse error, whose line
/// [`first_failing_line`] finds.
pub(super) fn scan(text: &str) -> Result<Scan, BadIndex> {
    const KINDS: [&str; 3] = ["vertex", "texture coordinate", "normal"];
    let mut counts = [0usize; 3];
    let mut scan = Scan::default();
    let mut offset = 0;
    for (number, line) in text
        .split_inclusive('\n')
        .enumerate()
        .map(|(i, l)| (i + 1, l))
    {
        let start = offset;
        offset += line.len();
        let mut words = line.split_whitespace();
        match words.next() {
            Some("v") => counts[0] += 1,
            Some("vt") => counts[1] += 1,
            Some("vn") => counts[2] += 1,
            Some("f") => {
                for corner in words {
                    for (slot, part) in corner.split('/').take(3).enumerate() {
                        let Ok(index) = part.parse::<i64>() else {
                            continue;
                        };
                        if resolve(index, counts[slot]).is_none() {
                            return Err(BadIndex {
                                line: number,
                                offset: start,
                                kind: KINDS[slot],
                                index,
                                count: counts[slot],
                            });
                        }
                    }
                }
            }
            Some("usemtl") => {
                let name = line.trim_start()["usemtl".len()..].trim();
                if !name.is_empty() && !scan.materials_used.iter().any(|(n, _)| n == name) {
                    scan.materials_used.push((name.to_owned(), number));
                }
            }
            _ => {}
        }
    }
    Ok(scan)
}

/// The 0-based element an OBJ index names when `count` elements are defined so far: `1..=count`
/// counts from the first, `-1..=-count` back from the last; 0 names nothing.
fn resolve(index: i64, count: usize) -> Option<usize> {
    let count = i64::try_from(count).ok()?;
    let zero_based = if index < 0 { count + index } else { index - 1 };
    (0..count)
        .contains(&zero_based)
        .then_some(zero_based as usize)
}

/// The 1-based line at which `fails` first holds for the text up to and including that line, or
/// `None` if it does not hold for the whole text.
///
/// Meant for parsers that fail on the line they cannot read (so failing is monotonic in the prefix);
/// a binary search needs about log2(lines) parses, paid only when a file is broken.
pub(super) fn first_failing_line(text: &str, fails: impl Fn(&str) -> bool) -> Option<usize> {
    // Byte offset just past each line, so that text[..ends[k]] holds lines 1..=k+1.
    let mut ends: Vec<usize> = text.match_indices('\n').map(|(i, _)| i + 1).collect();
    if ends.last() != Some(&text.len()) {
        ends.push(text.len());
    }
    if !fails(text) {
        return None;
    }
    let k = ends.partition_point(|&end| !fails(&text[..end]));
    Some(k.min(ends.len() - 1) + 1)
}

/// The first line whose `v`, `vt` or `vn` numbers include a NaN or infinity (which Rust's float
/// parser, and so tobj, accepts as `nan` or `inf`).
pub(super) fn first_not_finite(text: &str) -> Option<usize> {
    text.lines()
        .position(|line| {
            let mut words = line.split_whitespace();
            matches!(words.next(), Some("v" | "vt" | "vn"))
                && words.any(|w| w.parse::<f32>().is_ok_and(|x| !x.is_finite()))
        })
        .map(|i| i + 1)
}

/// The 1-based line holding byte `offset` of `bytes`.
pub(super) fn line_of(bytes: &[u8], offset: usize) -> usize {
    1 + bytes[..offset.min(bytes.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indices_resolve_as_obj_defines_them() {
        assert_eq!(resolve(1, 3), Some(0));
        assert_eq!(resolve(3, 3), Some(2));
        assert_eq!(resolve(-1, 3), Some(2));
        assert_eq!(resolve(-3, 3), Some(0));
        for bad in [0, 4, -4, i64::MAX, i64::MIN] {
            assert_eq!(resolve(bad, 3), None, "{bad}");
        }
    }

    #[test]
    fn bad_index_names_its_line_kind_and_count() {
        let text = "v 0 0 0\nv 1 0 0\nvt 0 0\nv 0 1 0\nf 1/1 2/1 3/1\nf 1/1 2/-2 3/1\n";
        let bad = scan(text).unwrap_err();
        assert_eq!(
            bad,
            BadIndex {
                line: 6,
                offset: 45,
                kind: "texture coordinate",
                index: -2,
                count: 1
            }
        );
        // A face may only use what is defined above it.
        assert_eq!(scan("f 1 2 3\nv 0 0 0\n").unwrap_err().line, 1);
    }

    #[test]
    fn usemtl_names_are_collected_once_in_order() {
        let text = "usemtl b\nusemtl a\n  usemtl  b \nusemtl\n";
        let names = scan(text).unwrap().materials_used;
        assert_eq!(names, [("b".to_owned(), 1), ("a".to_owned(), 2)]);
    }

    #[test]
    fn first_failing_line_bisects() {
        let text = "ok\nok\nbad\nok\nbad";
        let fails = |prefix: &str| prefix.contains("bad");
        assert_eq!(first_failing_line(text, fails), Some(3));
        assert_eq!(first_failing_line("ok\nok\n", fails), None);
        assert_eq!(first_failing_line("bad", fails), Some(1));
        assert_eq!(line_of(b"a\nb\nc", 4), 3);
    }

    #[test]
    fn not_finite_coordinates_are_found() {
        assert_eq!(first_not_finite("v 0 0 0\nvt 0 inf\nv nan 0 0\n"), Some(2));
        assert_eq!(first_not_finite("v 0 0 0\n# nan\n"), None);
    }
}
