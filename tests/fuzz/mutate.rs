//! Byte-level mutations (format-blind): bit flips, byte insertion, deletion and duplication,
//! splices of two corpus files, dictionary tokens, huge digit strings, BOM, NUL, CR.

use crate::rng::Rng;

/// Tokens every target's dictionary holds: the words of the formats, hostile numbers and
/// the bytes that break naive readers.
pub const COMMON_TOKENS: &[&str] = &[
    "\"polygon\"",
    "\"polygons\"",
    "\"pieces\"",
    "\"vertices\"",
    "\"parts\"",
    "\"name\"",
    "\"contacts\"",
    "\"dimension\"",
    "\"rows\"",
    "\"normal\"",
    "\"point\"",
    "\"type\"",
    "o ",
    "g ",
    "f ",
    "v ",
    "p cnf",
    "p cnf 1000000000 0",
    "p cnf 2147483647 1",
    "1e4000",
    "-1e4000",
    "1e-4000",
    "1e3999",
    "-0",
    "1/0",
    "0/0",
    "-1/3",
    "1/-3",
    "0.1",
    "1e-10",
    "1e308",
    "2e308",
    "4.9e-324",
    "9223372036854775807",
    "9223372036854775808",
    "-9223372036854775809",
    "18446744073709551616",
    "2147483647",
    "2147483648",
    "-2147483648",
    "4294967296",
    "\u{feff}",
    "\0",
    "\r",
    "\r\n",
    "\n",
    "\t",
    " ",
    "null",
    "true",
    "false",
    "[]",
    "{}",
    "[[",
    "]]",
    "{\"",
    "\"\"",
    "\"\\n\"",
    "\"\\u0000\"",
    "\"\\ud800\"",
    ",",
    ":",
    "%",
    "c ",
    " 0\n",
    "#",
    "/",
    "e",
    "E",
    "+",
    ".",
    "..",
    "NaN",
    "inf",
    "-inf",
    "Infinity",
    "\\",
    "\"a\nb\"",
    "\u{2028}",
    "é",
    "💥",
];

/// A hostile number as text (the same list serves every format).
pub fn extreme_number(rng: &mut Rng) -> String {
    match rng.below(24) {
        0 => "1e4000".into(),
        1 => "-1e4000".into(),
        2 => "1e-4000".into(),
        3 => format!("1e{}", rng.range(3990, 4010)),
        4 => format!("1e-{}", rng.range(3990, 4010)),
        5 => huge_digits(rng, 400),
        6 => format!("-{}", huge_digits(rng, 400)),
        7 => format!("0.{}1", "0".repeat(400)),
        8 => format!("1/{}", huge_digits(rng, 400)),
        9 => format!("{}/{}", huge_digits(rng, 60), huge_digits(rng, 60)),
        10 => "-0".into(),
        11 => "0".into(),
        12 => "-1".into(),
        13 => "0.1".into(),
        14 => "1e308".into(),
        15 => "9223372036854775808".into(),
        16 => "-9223372036854775809".into(),
        17 => "2147483648".into(),
        18 => "1e-10".into(),
        19 => "3/4".into(),
        20 => {
            let n = [20, 40, 80, 1000, 10_000][rng.below(5)];
            huge_digits(rng, n)
        }
        21 => {
            let n = if rng.chance(1, 8) { 200_000 } else { 4000 };
            huge_digits(rng, n)
        }
        22 => format!(
            "{}e{}",
            huge_digits(rng, 30),
            rng.range(0, 5000) as i64 - 2500
        ),
        _ => {
            let (int, n) = (rng.below(1000), rng.range(1, 120));
            format!("{int}.{}", huge_digits(rng, n))
        }
    }
}

/// A string of `n` decimal digits not starting with 0.
pub fn huge_digits(rng: &mut Rng, n: usize) -> String {
    let mut s = String::with_capacity(n);
    s.push((b'1' + rng.below(9) as u8) as char);
    for _ in 1..n {
        s.push((b'0' + rng.below(10) as u8) as char);
    }
    s
}

const INTERESTING: &[u8] = b"\0\xff\x7f\x80 09-+./eE\"[]{},:\n\r\tovgfpc%#\\";

/// Applies one to a few stacked byte-level mutations to `buf`, splicing from `pool` and
/// inserting tokens of `dict`; the result is at most `max_len` bytes.
pub fn mutate_bytes(
    rng: &mut Rng,
    buf: &mut Vec<u8>,
    pool: &[&[u8]],
    dict: &[String],
    max_len: usize,
) {
    let rounds = 1 + rng.below(4);
    for _ in 0..rounds {
        one(rng, buf, pool, dict, max_len);
    }
    buf.truncate(max_len);
}

fn pos(rng: &mut Rng, buf: &[u8]) -> usize {
    rng.below(buf.len() + 1)
}

fn one(rng: &mut Rng, buf: &mut Vec<u8>, pool: &[&[u8]], dict: &[String], max_len: usize) {
    let n = buf.len();
    match rng.below(20) {
        0 | 1 if n > 0 => {
            let i = rng.below(n);
            buf[i] ^= 1 << rng.below(8);
        }
        2 if n > 0 => {
            let i = rng.below(n);
            buf[i] = *rng.pick(INTERESTING);
        }
        3 => {
            let i = pos(rng, buf);
            let k = rng.small_len(16);
            let bytes: Vec<u8> = (0..k).map(|_| rng.below(256) as u8).collect();
            buf.splice(i..i, bytes);
        }
        4 | 5 if n > 0 => {
            let i = rng.below(n);
            let k = rng.small_len(n - i);
            buf.drain(i..i + k);
        }
        6 if n > 0 => {
            // duplicate a chunk (once, or many times)
            let i = rng.below(n);
            let k = rng.small_len((n - i).min(4096));
            let chunk = buf[i..i + k].to_vec();
            let times = if rng.chance(1, 6) {
                rng.range(2, 2000)
            } else {
                1
            };
            let at = if rng.chance(1, 2) {
                i + k
            } else {
                pos(rng, buf)
            };
            let mut ins = Vec::with_capacity(chunk.len() * times);
            for _ in 0..times {
                if ins.len() + chunk.len() > max_len {
                    break;
                }
                ins.extend_from_slice(&chunk);
            }
            buf.splice(at..at, ins);
        }
        7 | 8 if !pool.is_empty() => {
            // splice: our prefix, another file's suffix
            let other = *rng.pick(pool);
            let cut = pos(rng, buf);
            let from = rng.below(other.len() + 1);
            buf.truncate(cut);
            buf.extend_from_slice(&other[from..]);
        }
        9 if !pool.is_empty() => {
            let other = *rng.pick(pool);
            if !other.is_empty() {
                let i = rng.below(other.len());
                let k = rng.small_len(other.len() - i);
                let at = pos(rng, buf);
                buf.splice(at..at, other[i..i + k].iter().copied());
            }
        }
        10..=12 if !dict.is_empty() => {
            let t = rng.pick(dict).clone();
            let at = boundary(rng, buf);
            if rng.chance(1, 3) && at < n {
                // overwrite instead of insert
                let end = (at + t.len()).min(n);
                buf.splice(at..end, t.bytes());
            } else {
                buf.splice(at..at, t.bytes());
            }
        }
        13 => replace_number(rng, buf),
        14 => {
            let bom = "\u{feff}".as_bytes();
            if rng.chance(3, 4) {
                buf.splice(0..0, bom.iter().copied());
            } else {
                let at = boundary(rng, buf);
                buf.splice(at..at, bom.iter().copied());
            }
        }
        15 => {
            // line endings: CRLF everywhere, lone CRs, or a NUL
            match rng.below(3) {
                0 => {
                    let mut out = Vec::with_capacity(buf.len() + buf.len() / 16);
                    for &b in buf.iter() {
                        if b == b'\n' {
                            out.push(b'\r');
                        }
                        out.push(b);
                    }
                    *buf = out;
                }
                1 => {
                    for b in buf.iter_mut() {
                        if *b == b'\n' {
                            *b = b'\r';
                        }
                    }
                }
                _ => {
                    let at = pos(rng, buf);
                    buf.insert(at, 0);
                }
            }
        }
        16 if n > 0 => {
            let cut = rng.below(n);
            buf.truncate(cut);
        }
        17 => {
            // a very long token: a name, a line or a number run
            let at = boundary(rng, buf);
            let k = [100, 1000, 65_536, 300_000][rng.below(4)].min(max_len / 2);
            let byte = *rng.pick(b"a09 \n[");
            buf.splice(at..at, std::iter::repeat_n(byte, k));
        }
        18 if n > 1 => {
            // swap two chunks
            let i = rng.below(n);
            let j = rng.below(n);
            let (a, b) = (i.min(j), i.max(j));
            let k = rng.small_len(b - a + 1).min(n - b).max(1);
            if a + k <= b {
                let ca = buf[a..a + k].to_vec();
                let cb = buf[b..b + k].to_vec();
                buf[a..a + k].copy_from_slice(&cb);
                buf[b..b + k].copy_from_slice(&ca);
            }
        }
        _ => arith(rng, buf),
    }
}

/// A position just before or after a token (a byte that is not alphanumeric), or anywhere.
fn boundary(rng: &mut Rng, buf: &[u8]) -> usize {
    if buf.is_empty() || rng.chance(1, 4) {
        return pos(rng, buf);
    }
    let start = rng.below(buf.len());
    for i in start..buf.len() {
        if !buf[i].is_ascii_alphanumeric() {
            return i + usize::from(rng.chance(1, 2));
        }
    }
    buf.len()
}

/// Digit runs `[start, end)` of `buf` (with a leading `-`).
fn digit_runs(buf: &[u8]) -> Vec<(usize, usize)> {
    let mut runs = Vec::new();
    let mut i = 0;
    while i < buf.len() {
        if buf[i].is_ascii_digit() {
            let s = if i > 0 && buf[i - 1] == b'-' {
                i - 1
            } else {
                i
            };
            let mut e = i;
            while e < buf.len() && (buf[e].is_ascii_digit() || buf[e] == b'.') {
                e += 1;
            }
            runs.push((s, e));
            i = e;
        } else {
            i += 1;
        }
    }
    runs
}

fn replace_number(rng: &mut Rng, buf: &mut Vec<u8>) {
    let runs = digit_runs(buf);
    if runs.is_empty() {
        let at = boundary(rng, buf);
        let x = extreme_number(rng);
        buf.splice(at..at, x.bytes());
        return;
    }
    let (s, e) = *rng.pick(&runs);
    let x = extreme_number(rng);
    buf.splice(s..e, x.bytes());
}

/// Small arithmetic on one number: ±1, ×10, negation, a zero.
fn arith(rng: &mut Rng, buf: &mut Vec<u8>) {
    let runs = digit_runs(buf);
    if runs.is_empty() {
        return;
    }
    let (s, e) = *rng.pick(&runs);
    let text = String::from_utf8_lossy(&buf[s..e]).to_string();
    let Ok(v) = text.parse::<i64>() else {
        buf.splice(s..e, b"0".iter().copied());
        return;
    };
    let w = match rng.below(7) {
        0 => v.wrapping_add(1),
        1 => v.wrapping_sub(1),
        2 => v.wrapping_mul(10),
        3 => v.wrapping_neg(),
        4 => 0,
        5 => v.wrapping_mul(1_000_000_007),
        _ => v ^ (1 << rng.below(63)),
    };
    buf.splice(s..e, w.to_string().bytes());
}
