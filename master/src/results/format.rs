//! The text of numbers and names in result tables: quoted names, numbers that read back bit for
//! bit, times rounded as fmpy prints them, and a per-column cache of a number's text.

use std::io::Write;

/// A CSV field: quoted, with embedded quotes doubled.
pub fn quote(name: &str) -> String {
    format!("\"{}\"", name.replace('"', "\"\""))
}

/// Writes a number so that it reads back as the same f64 (integral values without ".0"):
/// how [`CsvWriter`](super::CsvWriter) writes values (public so that other tables write
/// numbers alike).
pub fn write_number(w: &mut impl Write, v: f64) -> std::io::Result<()> {
    // Whole numbers print without ".0" (integer and boolean columns), but -0.0 keeps its sign:
    // results must round-trip bit for bit.
    let i = v as i64;
    if i as f64 == v && v.abs() < 1e15 && !(v == 0.0 && v.is_sign_negative()) {
        w.write_all(itoa::Buffer::new().format(i).as_bytes())
    } else if v.is_finite() {
        // Shortest round-trip digits (Żmij), several times faster than `{:?}`.
        w.write_all(zmij::Buffer::new().format_finite(v).as_bytes())
    } else {
        write!(w, "{v:?}")
    }
}

/// Significant digits of a finite, non-zero shortest-digits output ("1.2345e-7" → 5).
fn significant_digits(s: &str) -> usize {
    let mantissa = s.split(['e', 'E']).next().unwrap_or(s);
    let digits = mantissa.bytes().filter(u8::is_ascii_digit);
    let mut count = 0;
    let mut significant = 0;
    for d in digits.skip_while(|&d| d == b'0') {
        count += 1;
        if d != b'0' {
            significant = count;
        }
    }
    significant
}

/// The time rounded to 15 significant digits, as fmpy prints it: communication points
/// t0 + n*h carry rounding noise (3 * 0.1 = 0.30000000000000004) that is not information.
pub(super) fn write_time(w: &mut impl Write, t: f64) -> std::io::Result<()> {
    if t.is_finite() {
        if t == t.trunc() && t.abs() < 1e15 {
            return write_number(w, t);
        }
        let mut b = zmij::Buffer::new();
        let s = b.format_finite(t);
        if significant_digits(s) <= 15 {
            return w.write_all(s.as_bytes());
        }
    }
    let mut buf = [0u8; 48];
    let mut cur = std::io::Cursor::new(&mut buf[..]);
    write!(cur, "{t:.14e}")?;
    let n = cur.position() as usize;
    let rounded = std::str::from_utf8(&buf[..n])
        .ok()
        .and_then(|s| s.parse::<f64>().ok())
        .unwrap_or(t);
    write_number(w, rounded)
}

/// A number and its CSV text (the longest shortest-digits f64 is 24 bytes).
#[derive(Clone, Copy)]
pub(super) struct CachedNumber {
    bits: u64,
    len: u8,
    text: [u8; 24],
}

impl CachedNumber {
    pub(super) const EMPTY: CachedNumber = CachedNumber {
        bits: 0,
        len: 0,
        text: [0; 24],
    };

    /// Appends the text of `v` to `line`.
    #[inline]
    pub(super) fn append(&mut self, v: f64, line: &mut Vec<u8>) {
        if self.len == 0 || self.bits != v.to_bits() {
            let mut cur = std::io::Cursor::new(&mut self.text[..]);
            write_number(&mut cur, v).expect("an f64 fits in 24 bytes");
            self.len = cur.position() as u8;
            self.bits = v.to_bits();
        }
        // A copy of constant length (inlined as a few moves, no memcpy call), then cut.
        let at = line.len();
        line.extend_from_slice(&self.text);
        line.truncate(at + self.len as usize);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference_time(t: f64) -> f64 {
        format!("{t:.14e}").parse().unwrap()
    }

    fn text(f: impl Fn(&mut Vec<u8>)) -> String {
        let mut v = Vec::new();
        f(&mut v);
        String::from_utf8(v).unwrap()
    }

    #[test]
    fn numbers_round_trip_bit_for_bit() {
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut values = vec![
            0.0,
            -0.0,
            1.0,
            -3.0,
            0.1,
            1e-7,
            1e300,
            5e-324,
            f64::MAX,
            123456.5,
        ];
        for _ in 0..20_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let v = f64::from_bits(x);
            if v.is_finite() {
                values.push(v);
            }
        }
        for v in values {
            let s = text(|w| write_number(w, v).unwrap());
            let back: f64 = s.parse().unwrap();
            assert_eq!(back.to_bits(), v.to_bits(), "{v:?} written as {s}");
        }
        assert_eq!(text(|w| write_number(w, 3.0).unwrap()), "3");
        assert_eq!(text(|w| write_number(w, -0.0).unwrap()), "-0.0");
        assert_eq!(text(|w| write_number(w, f64::NAN).unwrap()), "NaN");
    }

    #[test]
    fn times_are_rounded_to_15_digits() {
        for h in [0.1, 0.01, 1e-3, 0.05, 1.0 / 3.0, 0.7] {
            for n in 0..3000u32 {
                let t = n as f64 * h;
                let s = text(|w| write_time(w, t).unwrap());
                let got: f64 = s.parse().unwrap();
                assert_eq!(got.to_bits(), reference_time(t).to_bits(), "t = {t:?}: {s}");
            }
        }
        assert_eq!(text(|w| write_time(w, 3.0 * 0.1).unwrap()), "0.3");
        assert_eq!(text(|w| write_time(w, 2.0).unwrap()), "2");
    }
}
