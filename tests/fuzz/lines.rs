//! Line-level mutations of the line formats: OBJ (drop, duplicate, permute lines; bad,
//! negative and huge indices; huge numbers; stray statements) and DIMACS (headers declaring
//! huge counts, literals out of range, missing terminators, repeated clauses).

use crate::mutate::{extreme_number, huge_digits};
use crate::rng::Rng;

fn split(text: &[u8]) -> Vec<String> {
    String::from_utf8_lossy(text)
        .lines()
        .map(str::to_string)
        .collect()
}

fn join(rng: &mut Rng, lines: &[String]) -> Vec<u8> {
    let eol = match rng.below(12) {
        0 => "\r\n",
        1 => "\r",
        _ => "\n",
    };
    let mut s = lines.join(eol);
    if rng.chance(4, 5) {
        s.push_str(eol);
    }
    s.into_bytes()
}

/// Generic line operations shared by the line formats.
fn line_op(rng: &mut Rng, lines: &mut Vec<String>) {
    let n = lines.len();
    if n == 0 {
        lines.push(String::new());
        return;
    }
    match rng.below(6) {
        0 => {
            lines.remove(rng.below(n));
        }
        1 => {
            let i = rng.below(n);
            let times = (*rng.pick(&[1, 1, 2, 10, 1000]))
                .min((4 << 20) / (lines[i].len() + 1))
                .max(1);
            for _ in 0..times {
                lines.insert(i, lines[i].clone());
            }
        }
        2 => {
            let (i, j) = (rng.below(n), rng.below(n));
            lines.swap(i, j);
        }
        3 => {
            // shuffle a window
            let i = rng.below(n);
            let k = rng.small_len(n - i);
            for a in (1..k).rev() {
                let b = rng.below(a + 1);
                lines.swap(i + a, i + b);
            }
        }
        4 => {
            // move a block elsewhere
            let i = rng.below(n);
            let k = rng.small_len(n - i);
            let block: Vec<String> = lines.drain(i..i + k).collect();
            let at = rng.below(lines.len() + 1);
            lines.splice(at..at, block);
        }
        _ => {
            let i = rng.below(n);
            lines[i] = match rng.below(4) {
                0 => format!(" \t{}\t ", lines[i]),
                1 => lines[i].replace(' ', "\t"),
                2 => format!("{} \\", lines[i]),
                _ => lines[i].replace(' ', "  "),
            };
        }
    }
}

/// Mutates an OBJ text (1–3 operations).
///
/// `mild` keeps the model plausible: exact translations and scalings of the vertices, faces
/// with their vertex lists rotated or reversed, faces of one piece reordered.
pub fn mutate_obj(rng: &mut Rng, text: &[u8], mild: bool) -> Vec<u8> {
    let mut lines = split(text);
    let rounds = 1 + rng.below(3);
    for _ in 0..rounds {
        if mild {
            obj_mild(rng, &mut lines);
        } else {
            obj_op(rng, &mut lines);
        }
    }
    let mut out = join(rng, &lines);
    if !mild && rng.chance(1, 20) {
        out.splice(0..0, "\u{feff}".bytes());
    }
    out
}

fn obj_mild(rng: &mut Rng, lines: &mut [String]) {
    let faces: Vec<usize> = (0..lines.len())
        .filter(|&i| lines[i].trim_start().starts_with("f "))
        .collect();
    match rng.below(4) {
        0 | 1 if !faces.is_empty() => {
            let i = *rng.pick(&faces);
            let t: Vec<&str> = lines[i].split_whitespace().collect();
            let mut idx: Vec<&str> = t[1..].to_vec();
            if idx.is_empty() {
                return;
            }
            if rng.chance(1, 2) {
                let k = rng.below(idx.len());
                idx.rotate_left(k);
            } else {
                idx.reverse();
            }
            lines[i] = format!("f {}", idx.join(" "));
        }
        2 if faces.len() > 1 => {
            // swap two consecutive faces (of one piece when they are adjacent lines)
            let k = rng.below(faces.len() - 1);
            let (a, b) = (faces[k], faces[k + 1]);
            if b == a + 1 {
                lines.swap(a, b);
            }
        }
        _ => translate_vertices(rng, lines),
    }
}

fn translate_vertices(rng: &mut Rng, lines: &mut [String]) {
    let (off, scale) = match rng.below(4) {
        0 => ("0.1", false),
        1 => ("1000000000000", true),
        2 => ("0.000001", true),
        _ => ("12345678901234567890", false),
    };
    let d = apart::exact::parse_rational(off).expect("valid");
    for l in lines.iter_mut() {
        if !l.trim_start().starts_with("v ") {
            continue;
        }
        let mut t: Vec<String> = l.split_whitespace().map(str::to_string).collect();
        for x in t.iter_mut().skip(1) {
            if x.len() < 60 {
                if let Ok(v) = apart::exact::parse_rational(x) {
                    let y = if scale { v * &d } else { v + &d };
                    *x = decimal(&y);
                }
            }
        }
        *l = t.join(" ");
    }
}

fn obj_op(rng: &mut Rng, lines: &mut Vec<String>) {
    let verts = lines
        .iter()
        .filter(|l| l.trim_start().starts_with("v "))
        .count();
    let idx = |rng: &mut Rng, s: &str| -> String {
        match rng.below(12) {
            0 => "0".into(),
            1 => "-1".into(),
            2 => format!("-{}", verts + 1),
            3 => (verts + 1).to_string(),
            4 => "2147483648".into(),
            5 => "9223372036854775808".into(),
            6 => huge_digits(rng, 40),
            7 => format!("{s}/{s}/{s}"),
            8 => format!("{s}//1"),
            9 => "a".into(),
            10 => format!("-{}", rng.range(1, verts.max(1))),
            _ => rng.range(1, verts.max(1)).to_string(),
        }
    };
    let pick_line = |rng: &mut Rng, lines: &[String], prefix: &str| -> Option<usize> {
        let c: Vec<usize> = (0..lines.len())
            .filter(|&i| lines[i].trim_start().starts_with(prefix))
            .collect();
        if c.is_empty() {
            None
        } else {
            Some(c[rng.below(c.len())])
        }
    };
    match rng.below(12) {
        0..=2 => line_op(rng, lines),
        3 | 4 => {
            if let Some(i) = pick_line(rng, lines, "f ") {
                let mut t: Vec<String> = lines[i].split_whitespace().map(str::to_string).collect();
                match rng.below(4) {
                    0 if t.len() > 1 => {
                        let k = rng.range(1, t.len() - 1);
                        t[k] = idx(rng, &t[k].clone());
                    }
                    1 if t.len() > 2 => {
                        t.truncate(rng.range(1, 3));
                    }
                    2 if t.len() > 1 => {
                        let k = rng.range(1, t.len() - 1);
                        let dup = t[k].clone();
                        t.insert(k, dup);
                    }
                    _ => {
                        // every index negative (relative)
                        let total = verts as i64;
                        for x in t.iter_mut().skip(1) {
                            if let Ok(v) = x.split('/').next().unwrap_or("").parse::<i64>() {
                                if v > 0 {
                                    *x = (v - total - 1).to_string();
                                }
                            }
                        }
                    }
                }
                lines[i] = t.join(" ");
            }
        }
        5 | 6 => {
            if let Some(i) = pick_line(rng, lines, "v ") {
                let mut t: Vec<String> = lines[i].split_whitespace().map(str::to_string).collect();
                match rng.below(4) {
                    0 if t.len() > 1 => {
                        t.pop();
                    }
                    1 => t.push(if rng.chance(1, 2) {
                        "1".into()
                    } else {
                        extreme_number(rng)
                    }),
                    _ if t.len() > 1 => {
                        let k = rng.range(1, t.len() - 1);
                        t[k] = extreme_number(rng);
                    }
                    _ => {}
                }
                lines[i] = t.join(" ");
            }
        }
        7 => {
            let stmts = [
                "o X".to_string(),
                "g X".to_string(),
                "o".to_string(),
                "g".to_string(),
                format!("o {}", "n".repeat(rng.range(1, 100_000))),
                "o a b\tc".to_string(),
                "s 1".to_string(),
                "s off".to_string(),
                "usemtl m".to_string(),
                "mtllib x.mtl".to_string(),
                "vt 0 0".to_string(),
                "vn 0 0 1".to_string(),
                "l 1 2".to_string(),
                "p 1".to_string(),
                "# comment".to_string(),
                "f".to_string(),
                "v".to_string(),
                "vp 1".to_string(),
                "v 0 0 0".to_string(),
                "f 1 2 3".to_string(),
                "\u{feff}o BOM".to_string(),
                "O X".to_string(),
                "\0".to_string(),
            ];
            let s = rng.pick(&stmts).clone();
            let at = rng.below(lines.len() + 1);
            lines.insert(at, s);
        }
        8 => {
            // duplicate a whole g block (a repeated piece) or drop it
            if let Some(i) = pick_line(rng, lines, "g") {
                let mut e = i + 1;
                while e < lines.len() && !lines[e].starts_with('g') && !lines[e].starts_with('o') {
                    e += 1;
                }
                let block: Vec<String> = lines[i..e].to_vec();
                if rng.chance(1, 2) {
                    lines.drain(i..e);
                } else {
                    lines.splice(e..e, block);
                }
            }
        }
        9 => translate_vertices(rng, lines),
        10 => {
            // a name shared by two parts or pieces
            if let (Some(a), Some(b)) = (pick_line(rng, lines, "o "), pick_line(rng, lines, "o ")) {
                lines[b] = lines[a].clone();
            } else if let (Some(a), Some(b)) =
                (pick_line(rng, lines, "g "), pick_line(rng, lines, "g "))
            {
                lines[b] = lines[a].clone();
            }
        }
        _ => {
            // drop every o line (each g becomes a part), or every g line
            let p = if rng.chance(1, 2) { "o" } else { "g" };
            lines.retain(|l| !l.starts_with(p));
        }
    }
}

/// A rational as OBJ writes it: an integer or an exact decimal when there is one, else p/q.
fn decimal(x: &num_rational::BigRational) -> String {
    use num_traits::{One, Zero};
    let mut d = x.denom().clone();
    let mut k = 0usize;
    let two = num_bigint::BigInt::from(2);
    let five = num_bigint::BigInt::from(5);
    let (mut twos, mut fives) = (0usize, 0usize);
    while (&d % &two).is_zero() {
        d /= &two;
        twos += 1;
    }
    while (&d % &five).is_zero() {
        d /= &five;
        fives += 1;
    }
    if !d.is_one() {
        return apart::exact::format_rational(x);
    }
    k += twos.max(fives);
    if k == 0 {
        return x.numer().to_string();
    }
    let scaled =
        x * num_rational::BigRational::from_integer(num_bigint::BigInt::from(10).pow(k as u32));
    let n = scaled.to_integer();
    let neg = n < num_bigint::BigInt::zero();
    let digits = if neg { (-n).to_string() } else { n.to_string() };
    let digits = format!("{:0>width$}", digits, width = k + 1);
    let (int, frac) = digits.split_at(digits.len() - k);
    format!("{}{}.{}", if neg { "-" } else { "" }, int, frac)
}

/// Mutates a DIMACS text (1–3 operations).
///
/// `mild` keeps the formula valid: a literal negated or moved to another variable of the
/// header, a clause added or removed with the header's count adjusted.
pub fn mutate_dimacs(rng: &mut Rng, text: &[u8], mild: bool) -> Vec<u8> {
    let mut lines = split(text);
    let rounds = 1 + rng.below(3);
    for _ in 0..rounds {
        if mild {
            dimacs_mild(rng, &mut lines);
        } else {
            dimacs_op(rng, &mut lines);
        }
    }
    join(rng, &lines)
}

fn dimacs_mild(rng: &mut Rng, lines: &mut Vec<String>) {
    let Some(h) = lines.iter().position(|l| l.trim_start().starts_with("p ")) else {
        return;
    };
    let t: Vec<&str> = lines[h].split_whitespace().collect();
    let (Some(Ok(n)), Some(Ok(m))) = (
        t.get(2).map(|x| x.parse::<i64>()),
        t.get(3).map(|x| x.parse::<i64>()),
    ) else {
        return;
    };
    if n < 1 || n > 1000 {
        return;
    }
    let clause_lines: Vec<usize> = (h + 1..lines.len())
        .filter(|&i| {
            let l = lines[i].trim();
            !l.is_empty() && !l.starts_with('c') && !l.starts_with('%') && l.ends_with(" 0")
        })
        .collect();
    match rng.below(4) {
        0 | 1 if !clause_lines.is_empty() => {
            let i = *rng.pick(&clause_lines);
            let mut lits: Vec<i64> = lines[i]
                .split_whitespace()
                .filter_map(|x| x.parse().ok())
                .collect();
            let k = rng.below(lits.len().saturating_sub(1).max(1));
            if lits.get(k).is_some_and(|&l| l != 0) {
                lits[k] = if rng.chance(1, 2) {
                    -lits[k]
                } else {
                    (rng.range(1, n as usize) as i64) * if rng.chance(1, 2) { 1 } else { -1 }
                };
            }
            lines[i] = lits
                .iter()
                .map(i64::to_string)
                .collect::<Vec<_>>()
                .join(" ");
        }
        2 => {
            let k = rng.range(1, 3.min(n as usize));
            let c: Vec<String> = (0..k)
                .map(|_| {
                    ((rng.range(1, n as usize) as i64) * if rng.chance(1, 2) { 1 } else { -1 })
                        .to_string()
                })
                .collect();
            lines.push(format!("{} 0", c.join(" ")));
            lines[h] = format!("p cnf {n} {}", m + 1);
        }
        _ if !clause_lines.is_empty() => {
            let i = *rng.pick(&clause_lines);
            lines.remove(i);
            lines[h] = format!("p cnf {n} {}", (m - 1).max(0));
        }
        _ => {}
    }
}

fn dimacs_op(rng: &mut Rng, lines: &mut Vec<String>) {
    let header = lines.iter().position(|l| l.trim_start().starts_with('p'));
    let (n, m) = header
        .and_then(|h| {
            let t: Vec<&str> = lines[h].split_whitespace().collect();
            Some((
                t.get(2)?.parse::<i64>().ok()?,
                t.get(3)?.parse::<i64>().ok()?,
            ))
        })
        .unwrap_or((3, 1));
    let big = |rng: &mut Rng| -> String {
        match rng.below(10) {
            0 => "1000000000".into(),
            1 => "1000000".into(),
            2 => "2147483647".into(),
            3 => "2147483648".into(),
            4 => "9223372036854775807".into(),
            5 => huge_digits(rng, 25),
            6 => "-1".into(),
            7 => "100000".into(),
            8 => "20001".into(),
            _ => "0".into(),
        }
    };
    let clause_lines: Vec<usize> = (0..lines.len())
        .filter(|&i| {
            let t = lines[i].trim_start();
            !t.is_empty() && !t.starts_with('c') && !t.starts_with('p') && !t.starts_with('%')
        })
        .collect();
    match rng.below(12) {
        0..=2 => {
            let (a, b) = if rng.chance(1, 2) {
                (big(rng), m.to_string())
            } else {
                (n.to_string(), big(rng))
            };
            let h = format!("p cnf {a} {b}");
            match header {
                Some(i) => lines[i] = h,
                None => lines.insert(0, h),
            }
        }
        3 => {
            let h = [
                "p cnf",
                "p cnf 3",
                "p cnf 3 1 7",
                "p dnf 3 1",
                "p  cnf  3  1",
                "pcnf 3 1",
                "p cnf -3 1",
                "p cnf 3 -1",
                "P cnf 3 1",
            ];
            let h = rng.pick(&h).to_string();
            match header {
                Some(i) if rng.chance(2, 3) => lines[i] = h,
                _ => lines.insert(rng.below(lines.len() + 1), h),
            }
        }
        4 | 5 if !clause_lines.is_empty() => {
            let i = *rng.pick(&clause_lines);
            let mut t: Vec<String> = lines[i].split_whitespace().map(str::to_string).collect();
            if t.is_empty() {
                return;
            }
            let k = rng.below(t.len());
            t[k] = match rng.below(9) {
                0 => n.to_string(),
                1 => (-n).to_string(),
                2 => (n + 1).to_string(),
                3 => "2147483647".into(),
                4 => "-2147483648".into(),
                5 => "9223372036854775808".into(),
                6 => huge_digits(rng, 30),
                7 => "0".into(),
                _ => "x".into(),
            };
            lines[i] = t.join(" ");
        }
        6 if !clause_lines.is_empty() => {
            // a terminator removed, or an empty clause
            let i = *rng.pick(&clause_lines);
            if rng.chance(1, 2) {
                if let Some(p) = lines[i].rfind(" 0") {
                    lines[i].truncate(p);
                }
            } else {
                lines.insert(i, "0".into());
            }
        }
        7 if !clause_lines.is_empty() => {
            // one clause repeated many times (the header count adjusted or not)
            let i = *rng.pick(&clause_lines);
            let c = lines[i].clone();
            let times = (*rng.pick(&[2, 100, 10_000, 100_000]))
                .min((4 << 20) / (c.len() + 1))
                .max(1);
            lines.splice(i..i, std::iter::repeat_n(c, times));
            if rng.chance(1, 2) {
                if let Some(h) = header {
                    lines[h] = format!("p cnf {n} {}", m + times as i64);
                }
            }
        }
        8 => {
            // a long clause over many variables
            let vars = *rng.pick(&[30, 1000, 20_000, 100_000]);
            let c: Vec<String> = (1..=vars)
                .map(|v| if rng.chance(1, 2) { v } else { -v }.to_string())
                .collect();
            lines.push(format!("{} 0", c.join(" ")));
            if let Some(h) = header {
                lines[h] = format!("p cnf {} {}", n.max(vars), m + 1);
            }
        }
        9 => {
            let t = ["%", "0", "c", "c comment", "", "% 0", "\t", "1 -1 0"];
            let s = rng.pick(&t).to_string();
            lines.insert(rng.below(lines.len() + 1), s);
        }
        _ => line_op(rng, lines),
    }
}
