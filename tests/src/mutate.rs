//! A seeded, coverage-less mutation engine for fuzzing on stable Rust (no cargo-fuzz, no
//! instrumentation): byte-level mutations (bit flips, interesting values, insertions,
//! deletions, duplications, splices between corpus entries) plus grammar-aware XML mutations
//! (attribute values replaced by edge cases, elements deleted/duplicated/moved/renamed, deep
//! nesting, entity and CDATA tricks) and zip-aware ones (mutations aimed at local headers,
//! the central directory and the end record).
//!
//! Dependency-free on purpose: `master/tests/hardening_*.rs` include this file with
//! `#[path]`, and the fuzz crate (`tests/fuzz`) uses it through `system_tests::mutate`.
//! Iteration `i` of a campaign with seed `s` always produces the same input
//! ([`Rng::for_iteration`]), so any finding is reproducible from `(s, i)` alone.

/// SplitMix64: tiny, fast, good enough to drive mutations; not for models (those use Pcg64).
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Rng {
        Rng(seed ^ 0x9e37_79b9_7f4a_7c15)
    }
    /// The generator of iteration `i` of a campaign seeded with `seed` (independent streams).
    pub fn for_iteration(seed: u64, i: u64) -> Rng {
        let mut r = Rng::new(seed.wrapping_mul(0x2545_f491_4f6c_dd1d) ^ i);
        r.next_u64();
        r
    }
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in `0..n` (`n > 0`).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }
    /// True with probability `1/n`.
    pub fn one_in(&mut self, n: usize) -> bool {
        self.below(n) == 0
    }
    /// A random element.
    pub fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len())]
    }
}

/// Strings that break parsers of numbers, booleans, names and references.
pub const INTERESTING_VALUES: &[&str] = &[
    "",
    " ",
    "0",
    "-0",
    "1",
    "-1",
    "2.0",
    "1e309",
    "-1e309",
    "1e-400",
    "NaN",
    "nan",
    "inf",
    "-Infinity",
    "0x10",
    "4294967295",
    "4294967296",
    "-2147483649",
    "18446744073709551616",
    "99999999999999999999999999",
    "1.7976931348623157e308",
    "true",
    "false",
    "TRUE",
    "2",
    "input",
    "output",
    "parameter",
    "calculatedParameter",
    "local",
    "independent",
    "fixed",
    "tunable",
    "discrete",
    "continuous",
    "exact",
    "approx",
    "calculated",
    "x[1]",
    "x[0]",
    "x[",
    "]",
    "a.b.c",
    "resources/Passthrough.fmu",
    "file:resources/Passthrough.fmu",
    "resources/../resources/Passthrough.fmu",
    "/dev/null",
    "/nonexistent.fmu",
    "resources/",
    "p1",
    "p2",
    "u",
    "y",
    "gain",
    "jacobi",
    "gauss-seidel",
    "p1,p2",
    "p1,p1",
    ",",
    "&amp;",
    "&lt;&gt;",
    "&#0;",
    "&#x110000;",
    "&#xD800;",
    "&#9999999999;",
    "&unknown;",
    "&",
    "%s%n%x",
    "\u{0}",
    "\u{feff}",
    "\u{1F600}",
    "\u{202e}",
    "{8a37a2c6-c537-5d7d-aa4f-183f89a786d6}",
];

/// Byte values that matter to XML, zip and binary lengths.
const INTERESTING_BYTES: &[u8] = &[
    0, 1, 0x7f, 0x80, 0xff, 0xfe, b'<', b'>', b'/', b'"', b'\'', b'=', b'&', b';', b'!', b'?',
    b':', b'[', b']', b'\n', b' ', b'-',
];

/// What kind of input a mutation works on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Opaque bytes.
    Bytes,
    /// XML text (byte mutations too, but mostly grammar-aware ones).
    Xml,
    /// A zip archive (byte mutations aimed at its headers).
    Zip,
}

/// The mutation engine over a seed corpus.
#[derive(Clone, Debug)]
pub struct Mutator {
    /// Seed inputs (never empty).
    pub corpus: Vec<Vec<u8>>,
    /// Largest input produced (inputs are truncated to it, except deep nesting).
    pub max_len: usize,
}

impl Mutator {
    /// A mutator over `corpus` (panics if empty).
    pub fn new(corpus: Vec<Vec<u8>>) -> Mutator {
        assert!(!corpus.is_empty(), "empty seed corpus");
        let max_len = corpus.iter().map(Vec::len).max().unwrap() * 2 + 4096;
        Mutator { corpus, max_len }
    }

    /// A new input: a corpus entry with 1..=8 stacked mutations of `kind`.
    pub fn generate(&self, rng: &mut Rng, kind: Kind) -> Vec<u8> {
        let mut data = rng.pick(&self.corpus).clone();
        let cap = if rng.one_in(4) { 8 } else { 2 };
        let n = 1 + rng.below(cap);
        for _ in 0..n {
            self.mutate(rng, kind, &mut data);
        }
        data
    }

    /// One mutation of `kind` applied to `data` in place.
    pub fn mutate(&self, rng: &mut Rng, kind: Kind, data: &mut Vec<u8>) {
        match kind {
            Kind::Bytes => self.byte_mutation(rng, data, None),
            Kind::Xml => {
                if rng.one_in(4) {
                    self.byte_mutation(rng, data, None)
                } else {
                    self.xml_mutation(rng, data)
                }
            }
            Kind::Zip => {
                let focus = zip_header_offsets(data);
                if focus.is_empty() || rng.one_in(5) {
                    self.byte_mutation(rng, data, None)
                } else {
                    let at = *rng.pick(&focus);
                    self.byte_mutation(rng, data, Some((at, 64)))
                }
            }
        }
        if data.len() > self.max_len && !rng.one_in(50) {
            data.truncate(self.max_len);
        }
    }

    /// A position in `data` (or in `window` = (start, len) when given), `0..=len`.
    fn pos(rng: &mut Rng, len: usize, window: Option<(usize, usize)>) -> usize {
        match window {
            Some((s, w)) if s < len => (s + rng.below(w)).min(len),
            _ => rng.below(len + 1),
        }
    }

    /// Classic byte-level mutations.
    pub fn byte_mutation(&self, rng: &mut Rng, data: &mut Vec<u8>, window: Option<(usize, usize)>) {
        let len = data.len();
        let p = Self::pos(rng, len, window);
        match rng.below(11) {
            0 if len > 0 => {
                let p = p.min(len - 1);
                data[p] ^= 1 << rng.below(8);
            }
            1 if len > 0 => {
                let p = p.min(len - 1);
                data[p] = rng.next_u64() as u8;
            }
            2 if len > 0 => {
                let p = p.min(len - 1);
                data[p] = *rng.pick(INTERESTING_BYTES);
            }
            3 => {
                let n = 1 + rng.below(16);
                let ins: Vec<u8> = (0..n).map(|_| rng.next_u64() as u8).collect();
                data.splice(p..p, ins);
            }
            4 if len > 0 => {
                let cap = if rng.one_in(8) { len } else { 32.min(len) };
                let n = 1 + rng.below(cap);
                let end = (p + n).min(len);
                data.drain(p.min(end)..end);
            }
            5 if len > 0 => {
                // Duplicate a range.
                let n = 1 + rng.below(64.min(len));
                let s = rng.below(len);
                let e = (s + n).min(len);
                let chunk = data[s..e].to_vec();
                data.splice(p..p, chunk);
            }
            6 => {
                // Splice with another corpus entry.
                let other = rng.pick(&self.corpus);
                if !other.is_empty() {
                    let s = rng.below(other.len());
                    let e = (s + 1 + rng.below(256)).min(other.len());
                    if rng.one_in(2) {
                        data.truncate(p);
                        data.extend_from_slice(&other[s..]);
                    } else {
                        data.splice(p..p, other[s..e].iter().copied());
                    }
                }
            }
            7 if len >= 4 => {
                // Interesting little-endian integers (lengths, counts, offsets).
                let p = p.min(len - 4);
                let vals: [u32; 9] = [
                    0,
                    1,
                    0x7f,
                    0xff,
                    0xffff,
                    0x7fff_ffff,
                    0x8000_0000,
                    0xffff_ffff,
                    len as u32,
                ];
                let v = if rng.one_in(3) {
                    u32::from_le_bytes(data[p..p + 4].try_into().unwrap())
                        .wrapping_add(rng.below(33) as u32)
                        .wrapping_sub(16)
                } else {
                    *rng.pick(&vals)
                };
                data[p..p + 4].copy_from_slice(&v.to_le_bytes());
            }
            8 if len >= 8 => {
                let p = p.min(len - 8);
                let vals: [u64; 6] = [0, 1, u64::MAX, 1 << 32, 1 << 62, (len as u64) * 2];
                data[p..p + 8].copy_from_slice(&rng.pick(&vals).to_le_bytes());
            }
            9 => data.truncate(p),
            _ => {
                // A run of one byte.
                let n = 1 + rng.below(128);
                let b = *rng.pick(INTERESTING_BYTES);
                data.splice(p..p, std::iter::repeat_n(b, n));
            }
        }
    }

    /// Grammar-aware mutations of XML text.
    pub fn xml_mutation(&self, rng: &mut Rng, data: &mut Vec<u8>) {
        let tags = tag_spans(data);
        let attrs = attr_value_spans(data);
        match rng.below(12) {
            0..=2 if !attrs.is_empty() => {
                // Replace an attribute value with an edge case (or another value of the doc).
                let (s, e) = *rng.pick(&attrs);
                let v: Vec<u8> = if rng.one_in(4) {
                    let (s2, e2) = *rng.pick(&attrs);
                    data[s2..e2].to_vec()
                } else if rng.one_in(20) {
                    vec![b'9'; 1 + rng.below(5000)]
                } else {
                    rng.pick(INTERESTING_VALUES).as_bytes().to_vec()
                };
                data.splice(s..e, v);
            }
            3 if !tags.is_empty() => {
                // Delete a tag.
                let (s, e) = *rng.pick(&tags);
                data.drain(s..e);
            }
            4 if !tags.is_empty() => {
                // Duplicate a tag (or a whole range of tags) somewhere else.
                let (s, _) = *rng.pick(&tags);
                let (_, e) = tags[(tags.iter().position(|t| t.0 == s).unwrap() + rng.below(6))
                    .min(tags.len() - 1)];
                let chunk = data[s..e].to_vec();
                let at = rng.pick(&tags).0;
                data.splice(at..at, chunk);
            }
            5 if tags.len() >= 2 => {
                // Swap two tags.
                let a = rng.below(tags.len());
                let b = rng.below(tags.len());
                let (a, b) = (a.min(b), a.max(b));
                if a != b {
                    let (ta, tb) = (tags[a], tags[b]);
                    let (x, y) = (data[ta.0..ta.1].to_vec(), data[tb.0..tb.1].to_vec());
                    data.splice(tb.0..tb.1, x);
                    data.splice(ta.0..ta.1, y);
                }
            }
            6 if !attrs.is_empty() => {
                // Remove or duplicate a whole attribute `name="value"`.
                let (s, e) = *rng.pick(&attrs);
                let name_start = data[..s.saturating_sub(2)]
                    .iter()
                    .rposition(|&b| b == b' ' || b == b'\n' || b == b'\t')
                    .map_or(0, |p| p + 1);
                let whole = name_start..(e + 1).min(data.len());
                if rng.one_in(2) {
                    data.drain(whole);
                } else {
                    let mut a = b" ".to_vec();
                    a.extend_from_slice(&data[whole.clone()]);
                    data.splice(whole.end..whole.end, a);
                }
            }
            7 if !tags.is_empty() => {
                // Rename an element to the name of another one.
                let (s, e) = *rng.pick(&tags);
                let (s2, e2) = *rng.pick(&tags);
                if let (Some(n1), Some(n2)) = (tag_name(data, s, e), tag_name(data, s2, e2)) {
                    let new = data[n2.0..n2.1].to_vec();
                    data.splice(n1.0..n1.1, new);
                }
            }
            8 => {
                // Deep nesting at a tag boundary (stack depth of tree builders and drops).
                let depth = if rng.one_in(4) {
                    50_000 + rng.below(250_000)
                } else {
                    1 + rng.below(2000)
                };
                let at = tags.get(rng.below(tags.len().max(1))).map_or(0, |t| t.0);
                let mut ins = Vec::with_capacity(depth * 8);
                for _ in 0..depth {
                    ins.extend_from_slice(b"<a>");
                }
                if !rng.one_in(3) {
                    for _ in 0..depth {
                        ins.extend_from_slice(b"</a>");
                    }
                }
                data.splice(at..at, ins);
            }
            9 => {
                // Constructs parsers handle specially.
                const SNIPPETS: &[&str] = &[
                    "<!-- c -->",
                    "<!-- unterminated",
                    "<![CDATA[<x>]]>",
                    "<![CDATA[",
                    "<?pi x?>",
                    "<?xml version=\"1.0\"?>",
                    "<!DOCTYPE a [<!ENTITY e \"&e;&e;\">]>",
                    "<!DOCTYPE a SYSTEM \"file:///etc/passwd\">",
                    "&e;",
                    "</a>",
                    "</>",
                    "<>",
                    "<a",
                    "<a/>",
                    "<a b=\"1\" b=\"2\"/>",
                    "<a b=c/>",
                    "<ns:a xmlns:ns=\"u\"/>",
                    "<:a/>",
                    "<a:/>",
                    "\u{feff}",
                    "\0",
                    "text",
                ];
                let at = tags.get(rng.below(tags.len().max(1))).map_or(0, |t| t.1);
                let s = rng.pick(SNIPPETS).as_bytes().to_vec();
                data.splice(at.min(data.len())..at.min(data.len()), s);
            }
            10 => {
                // Splice a range of elements from another corpus entry.
                let other = rng.pick(&self.corpus);
                let ot = tag_spans(other);
                if !ot.is_empty() && !tags.is_empty() {
                    let i = rng.below(ot.len());
                    let j = (i + rng.below(20)).min(ot.len() - 1);
                    let chunk = other[ot[i].0..ot[j].1].to_vec();
                    let at = rng.pick(&tags).1;
                    data.splice(at..at, chunk);
                }
            }
            _ => self.byte_mutation(rng, data, None),
        }
    }
}

/// `(start, end)` byte spans of every `<...>` in `data` (naive: good enough to mutate).
pub fn tag_spans(data: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < data.len() {
        if data[i] == b'<' {
            if let Some(n) = data[i..].iter().position(|&b| b == b'>') {
                out.push((i, i + n + 1));
                i += n + 1;
                continue;
            }
        }
        i += 1;
    }
    out
}

/// `(start, end)` spans of attribute values (between the quotes of `="..."`).
pub fn attr_value_spans(data: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i + 1 < data.len() {
        if data[i] == b'=' && (data[i + 1] == b'"' || data[i + 1] == b'\'') {
            let q = data[i + 1];
            let s = i + 2;
            if let Some(n) = data.get(s..).and_then(|r| r.iter().position(|&b| b == q)) {
                out.push((s, s + n));
                i = s + n + 1;
                continue;
            }
        }
        i += 1;
    }
    out
}

/// The element name span inside the tag at `s..e` (`<name ...>` or `</name>`).
fn tag_name(data: &[u8], s: usize, e: usize) -> Option<(usize, usize)> {
    let mut a = s + 1;
    if data.get(a) == Some(&b'/') {
        a += 1;
    }
    let len = data[a.min(e)..e]
        .iter()
        .position(|&b| matches!(b, b' ' | b'>' | b'/' | b'\n' | b'\t'))?;
    (len > 0).then_some((a, a + len))
}

/// Offsets of zip signatures (local header, central directory, end record).
pub fn zip_header_offsets(data: &[u8]) -> Vec<usize> {
    let mut out = Vec::new();
    for i in 0..data.len().saturating_sub(3) {
        if data[i] == b'P'
            && data[i + 1] == b'K'
            && matches!(
                (data[i + 2], data[i + 3]),
                (3, 4) | (1, 2) | (5, 6) | (6, 6) | (6, 7)
            )
        {
            out.push(i);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_and_iteration_give_the_same_input() {
        let m = Mutator::new(vec![b"<a b=\"1\"><c d='2'/></a>".to_vec()]);
        for i in 0..200 {
            let a = m.generate(&mut Rng::for_iteration(7, i), Kind::Xml);
            let b = m.generate(&mut Rng::for_iteration(7, i), Kind::Xml);
            assert_eq!(a, b);
        }
        let distinct: std::collections::BTreeSet<Vec<u8>> = (0..200)
            .map(|i| m.generate(&mut Rng::for_iteration(7, i), Kind::Xml))
            .collect();
        assert!(
            distinct.len() > 100,
            "only {} distinct inputs",
            distinct.len()
        );
    }

    #[test]
    fn spans_find_tags_and_values() {
        let d = b"<a b=\"1\"><c d='22'/></a>";
        assert_eq!(tag_spans(d), vec![(0, 9), (9, 20), (20, 24)]);
        assert_eq!(attr_value_spans(d), vec![(6, 7), (15, 17)]);
    }
}
