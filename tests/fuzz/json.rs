//! Structure-aware JSON mutations: parse, replace or rearrange values, re-serialise.
//!
//! The document is held as [`J`], a JSON tree that keeps number text exactly (serde_json's
//! `arbitrary_precision` gives the original digits), allows duplicate keys (serde_json's
//! map cannot hold them) and can carry raw invalid tokens.

use crate::mutate::{extreme_number, huge_digits};
use crate::rng::Rng;
use num_rational::BigRational;
use serde_json::Value;

/// A JSON tree with number text kept, duplicate keys allowed and raw tokens.
#[derive(Clone, Debug)]
pub enum J {
    Null,
    Bool(bool),
    /// A number, as written.
    Num(String),
    Str(String),
    Arr(Vec<J>),
    /// Entries in order; keys may repeat.
    Obj(Vec<(String, J)>),
    /// Text written as is (invalid JSON on purpose: `NaN`, `01`, `1/0` unquoted).
    Raw(String),
}

impl J {
    /// The tree of a parsed value.
    pub fn from_value(v: &Value) -> J {
        match v {
            Value::Null => J::Null,
            Value::Bool(b) => J::Bool(*b),
            Value::Number(n) => J::Num(n.to_string()),
            Value::String(s) => J::Str(s.clone()),
            Value::Array(a) => J::Arr(a.iter().map(J::from_value).collect()),
            Value::Object(o) => J::Obj(
                o.iter()
                    .map(|(k, v)| (k.clone(), J::from_value(v)))
                    .collect(),
            ),
        }
    }

    /// Parses text (None when it is not JSON).
    pub fn parse(text: &[u8]) -> Option<J> {
        let v: Value = serde_json::from_slice(text).ok()?;
        Some(J::from_value(&v))
    }

    /// The text, compact or indented.
    pub fn to_text(&self, pretty: bool) -> String {
        let mut out = String::new();
        write(self, &mut out, if pretty { Some(0) } else { None });
        out
    }

    fn children(&self) -> usize {
        match self {
            J::Arr(a) => a.len(),
            J::Obj(o) => o.len(),
            _ => 0,
        }
    }

    fn child_mut(&mut self, i: usize) -> &mut J {
        match self {
            J::Arr(a) => &mut a[i],
            J::Obj(o) => &mut o[i].1,
            _ => unreachable!("a leaf has no children"),
        }
    }

    fn child(&self, i: usize) -> &J {
        match self {
            J::Arr(a) => &a[i],
            J::Obj(o) => &o[i].1,
            _ => unreachable!("a leaf has no children"),
        }
    }

    fn is_numeric(&self) -> bool {
        match self {
            J::Num(_) => true,
            J::Str(s) => s.len() < 100 && apart::exact::parse_rational(s).is_ok(),
            _ => false,
        }
    }
}

fn write(j: &J, out: &mut String, indent: Option<usize>) {
    let nl = |out: &mut String, level: usize| {
        out.push('\n');
        for _ in 0..level {
            out.push_str("  ");
        }
    };
    match j {
        J::Null => out.push_str("null"),
        J::Bool(b) => out.push_str(if *b { "true" } else { "false" }),
        J::Num(n) | J::Raw(n) => out.push_str(n),
        J::Str(s) => write_str(s, out),
        J::Arr(a) => {
            out.push('[');
            for (i, x) in a.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                if let Some(l) = indent {
                    nl(out, l + 1);
                }
                write(x, out, indent.map(|l| l + 1));
            }
            if let (Some(l), false) = (indent, a.is_empty()) {
                nl(out, l);
            }
            out.push(']');
        }
        J::Obj(o) => {
            out.push('{');
            for (i, (k, x)) in o.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                if let Some(l) = indent {
                    nl(out, l + 1);
                }
                write_str(k, out);
                out.push(':');
                if indent.is_some() {
                    out.push(' ');
                }
                write(x, out, indent.map(|l| l + 1));
            }
            if let (Some(l), false) = (indent, o.is_empty()) {
                nl(out, l);
            }
            out.push('}');
        }
    }
}

fn write_str(s: &str, out: &mut String) {
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
}

type Path = Vec<usize>;

/// Every node's path (at most 200,000 nodes, 300 deep: the paths of a deeply nested
/// document would otherwise take memory quadratic in its depth).
fn paths(j: &J, cur: &mut Path, out: &mut Vec<Path>) {
    out.push(cur.clone());
    if out.len() > 200_000 || cur.len() >= 300 {
        return;
    }
    for i in 0..j.children() {
        cur.push(i);
        paths(j.child(i), cur, out);
        cur.pop();
    }
}

fn at<'a>(j: &'a J, p: &[usize]) -> &'a J {
    p.iter().fold(j, |n, &i| n.child(i))
}

fn at_mut<'a>(j: &'a mut J, p: &[usize]) -> &'a mut J {
    p.iter().fold(j, |n, &i| n.child_mut(i))
}

/// A hostile number as a JSON value: a number token when it is valid JSON, else a string.
pub fn extreme_value(rng: &mut Rng) -> J {
    let s = extreme_number(rng);
    let valid_json_number = !s.contains('/') && !s.starts_with('.') && s != "-";
    if valid_json_number && rng.chance(2, 3) {
        J::Num(s)
    } else {
        J::Str(s)
    }
}

fn wrong_type(rng: &mut Rng) -> J {
    match rng.below(9) {
        0 => J::Null,
        1 => J::Bool(rng.chance(1, 2)),
        2 => J::Str(String::new()),
        3 => J::Str("x".into()),
        4 => J::Arr(vec![]),
        5 => J::Obj(vec![]),
        6 => J::Num("1".into()),
        7 => J::Arr(vec![J::Null]),
        _ => J::Obj(vec![("name".into(), J::Str("a".into()))]),
    }
}

fn hostile_string(rng: &mut Rng, doc_strings: &[String]) -> String {
    match rng.below(12) {
        0 => String::new(),
        1 => "a\nb".into(),
        2 => "line1\r\nline2".into(),
        3 => "quote\"d \\ back".into(),
        4 => "\0".into(),
        5 => "é💥\u{202e}\u{feff}".into(),
        6 => "x".repeat([1000, 100_000, 1_000_000][rng.below(3)]),
        7 => " ".into(),
        8 | 9 if !doc_strings.is_empty() => rng.pick(doc_strings).clone(),
        10 => "unknown_part".into(),
        _ => format!("{}\n{}", rng.below(100), "#".repeat(rng.below(50))),
    }
}

fn raw_token(rng: &mut Rng) -> J {
    let t = [
        "NaN",
        "Infinity",
        "-Infinity",
        "01",
        "+1",
        ".5",
        "1.",
        "1e",
        "--1",
        "0x10",
        "1/0",
        "1_000",
        "١٢",
    ];
    J::Raw(rng.pick(&t).to_string())
}

fn strings(j: &J, out: &mut Vec<String>) {
    match j {
        J::Str(s) if s.len() < 200 => out.push(s.clone()),
        J::Arr(a) => a.iter().for_each(|x| strings(x, out)),
        J::Obj(o) => o.iter().for_each(|(_, x)| strings(x, out)),
        _ => {}
    }
}

fn keys(j: &J, out: &mut Vec<String>) {
    match j {
        J::Arr(a) => a.iter().for_each(|x| keys(x, out)),
        J::Obj(o) => o.iter().for_each(|(k, x)| {
            out.push(k.clone());
            keys(x, out)
        }),
        _ => {}
    }
}

/// A random rational offset or factor as text.
fn small_rational(rng: &mut Rng) -> BigRational {
    let s = match rng.below(8) {
        0 => "1/3".to_string(),
        1 => "0.1".to_string(),
        2 => "1000000007".to_string(),
        3 => "-7/11".to_string(),
        4 => format!("1/{}", huge_digits(rng, 20)),
        5 => "1e-30".to_string(),
        6 => format!("{}/{}", rng.range(1, 1000), rng.range(1, 1000)),
        _ => format!("{}", rng.range(1, 100) as i64 - 50),
    };
    apart::exact::parse_rational(&s).expect("a valid rational")
}

/// Adds `delta` to (or, with `scale`, multiplies by it) every number under `j`.
fn shift_numbers(j: &mut J, delta: &BigRational, scale: bool, as_string: bool) {
    match j {
        J::Num(s) | J::Str(s) if s.len() < 100 => {
            if let Ok(x) = apart::exact::parse_rational(s) {
                let y = if scale { x * delta } else { x + delta };
                let t = apart::exact::format_rational(&y);
                *j = if as_string || t.contains('/') {
                    J::Str(t)
                } else {
                    J::Num(t)
                };
            }
        }
        J::Arr(a) => a
            .iter_mut()
            .for_each(|x| shift_numbers(x, delta, scale, as_string)),
        J::Obj(o) => o
            .iter_mut()
            .for_each(|(_, x)| shift_numbers(x, delta, scale, as_string)),
        _ => {}
    }
}

fn shift_under_key(j: &mut J, key: &str, delta: &BigRational, scale: bool, as_string: bool) {
    match j {
        J::Arr(a) => a
            .iter_mut()
            .for_each(|x| shift_under_key(x, key, delta, scale, as_string)),
        J::Obj(o) => o.iter_mut().for_each(|(k, x)| {
            if k == key {
                shift_numbers(x, delta, scale, as_string)
            } else {
                shift_under_key(x, key, delta, scale, as_string)
            }
        }),
        _ => {}
    }
}

/// Mutates JSON text structurally (`rounds` operations), with `partner` a second document for
/// subtree splices; None when `text` is not JSON. `mild` operations keep the document
/// plausible (exact translations and scalings, nudged numbers, repeated, removed, reversed
/// or rotated elements), so that more mutants pass validation and reach the planners.
pub fn mutate(
    rng: &mut Rng,
    text: &[u8],
    partner: Option<&[u8]>,
    rows: bool,
    rounds: usize,
    mild: bool,
) -> Option<Vec<u8>> {
    let mut doc = J::parse(text)?;
    let partner = partner.and_then(J::parse);
    for _ in 0..rounds {
        if rows && !mild && rng.chance(1, 2) {
            rows_op(rng, &mut doc);
        } else {
            op(rng, &mut doc, partner.as_ref(), mild);
        }
    }
    Some(doc.to_text(rng.chance(1, 3)).into_bytes())
}

/// A nearby number: ±1, ±1/2, doubled, negated, or moved by 10⁻⁹.
fn nudge(rng: &mut Rng, j: &mut J) {
    let (J::Num(s) | J::Str(s)) = j else { return };
    if s.len() >= 100 {
        return;
    }
    let Ok(x) = apart::exact::parse_rational(s) else {
        return;
    };
    let d = ["1", "-1", "1/2", "-1/2", "1/1000000000"][rng.below(5)];
    let d = apart::exact::parse_rational(d).expect("valid");
    let y = match rng.below(4) {
        0 => -x,
        1 => x * BigRational::from_integer(2.into()),
        _ => x + d,
    };
    let t = apart::exact::format_rational(&y);
    *j = if t.contains('/') {
        J::Str(t)
    } else {
        J::Num(t)
    };
}

fn op(rng: &mut Rng, doc: &mut J, partner: Option<&J>, mild: bool) {
    let mut all = Vec::new();
    paths(doc, &mut Vec::new(), &mut all);
    let pick_where = |rng: &mut Rng, pred: &dyn Fn(&J) -> bool| -> Option<Path> {
        let c: Vec<&Path> = all.iter().filter(|p| pred(at(doc, p))).collect();
        if c.is_empty() {
            None
        } else {
            Some(c[rng.below(c.len())].clone())
        }
    };
    let any = all[rng.below(all.len())].clone();
    let choice = if mild {
        *rng.pick(&[11, 13, 14, 20, 20, 22, 22, 22])
    } else {
        rng.below(22)
    };
    match choice {
        22 => {
            if let Some(p) = pick_where(rng, &|j| j.is_numeric()) {
                nudge(rng, at_mut(doc, &p));
            }
        }
        0..=3 => {
            let p = pick_where(rng, &|j| j.is_numeric()).unwrap_or(any);
            *at_mut(doc, &p) = extreme_value(rng);
        }
        4 | 5 => *at_mut(doc, &any) = wrong_type(rng),
        6 => {
            if let Some(p) = pick_where(rng, &|j| matches!(j, J::Arr(_) | J::Obj(_))) {
                let n = at_mut(doc, &p);
                *n = if matches!(n, J::Arr(_)) {
                    J::Arr(vec![])
                } else {
                    J::Obj(vec![])
                };
            }
        }
        7 => {
            let depth = *rng.pick(&[2, 10, 126, 127, 128, 129, 200, 300]);
            let n = at_mut(doc, &any);
            let mut v = std::mem::replace(n, J::Null);
            for _ in 0..depth {
                v = if rng.chance(1, 4) {
                    J::Obj(vec![("a".into(), v)])
                } else {
                    J::Arr(vec![v])
                };
            }
            *n = v;
        }
        8 => {
            // a duplicated key (the copy's value sometimes changed)
            if let Some(p) = pick_where(rng, &|j| matches!(j, J::Obj(o) if !o.is_empty())) {
                let dup = rng.chance(1, 2);
                let extreme = extreme_value(rng);
                let wt = wrong_type(rng);
                if let J::Obj(o) = at_mut(doc, &p) {
                    let i = rng.below(o.len());
                    let mut e = o[i].clone();
                    if !dup {
                        e.1 = if rng.chance(1, 2) { extreme } else { wt };
                    }
                    let at = rng.below(o.len() + 1);
                    o.insert(at, e);
                }
            }
        }
        9 => {
            if let Some(p) = pick_where(rng, &|j| matches!(j, J::Obj(o) if !o.is_empty())) {
                if let J::Obj(o) = at_mut(doc, &p) {
                    let i = rng.below(o.len());
                    o.remove(i);
                }
            }
        }
        10 => {
            // swap two arrays (or any two values) that are not nested in each other
            let a = pick_where(rng, &|j| matches!(j, J::Arr(_))).unwrap_or(any.clone());
            let b = pick_where(rng, &|j| matches!(j, J::Arr(_))).unwrap_or(any);
            let nested = a.starts_with(&b) || b.starts_with(&a);
            if !nested {
                let va = at(doc, &a).clone();
                let vb = std::mem::replace(at_mut(doc, &b), va);
                *at_mut(doc, &a) = vb;
            }
        }
        11 | 12 => {
            // a repeated element (a repeated vertex, part, contact …)
            if let Some(p) = pick_where(rng, &|j| matches!(j, J::Arr(a) if !a.is_empty())) {
                if let J::Arr(a) = at_mut(doc, &p) {
                    let i = rng.below(a.len());
                    let e = a[i].clone();
                    let to = if rng.chance(1, 2) {
                        i + 1
                    } else {
                        rng.below(a.len() + 1)
                    };
                    a.insert(to, e);
                }
            }
        }
        13 => {
            if let Some(p) = pick_where(rng, &|j| matches!(j, J::Arr(a) if !a.is_empty())) {
                if let J::Arr(a) = at_mut(doc, &p) {
                    let i = rng.below(a.len());
                    a.remove(i);
                }
            }
        }
        14 => {
            if let Some(p) = pick_where(rng, &|j| matches!(j, J::Arr(a) if a.len() > 1)) {
                if let J::Arr(a) = at_mut(doc, &p) {
                    match rng.below(3) {
                        0 => a.reverse(),
                        1 => {
                            let k = rng.below(a.len());
                            a.rotate_left(k)
                        }
                        _ => {
                            let (i, j) = (rng.below(a.len()), rng.below(a.len()));
                            a.swap(i, j)
                        }
                    }
                }
            }
        }
        15 => {
            // an index or count out of range
            let p = pick_where(
                rng,
                &|j| matches!(j, J::Num(s) if s.len() < 20 && !s.contains(['.', 'e', 'E'])),
            )
            .unwrap_or(any);
            let len = all.len();
            let v = match rng.below(8) {
                0 => "-1".to_string(),
                1 => "0".to_string(),
                2 => (len + 1).to_string(),
                3 => "2147483647".to_string(),
                4 => "4294967296".to_string(),
                5 => "18446744073709551615".to_string(),
                6 => "1000000000".to_string(),
                _ => huge_digits(rng, 30),
            };
            *at_mut(doc, &p) = J::Num(v);
        }
        16 | 17 => {
            let mut ss = Vec::new();
            strings(doc, &mut ss);
            let p = pick_where(rng, &|j| matches!(j, J::Str(_))).unwrap_or(any);
            *at_mut(doc, &p) = J::Str(hostile_string(rng, &ss));
        }
        18 => {
            // a subtree of another document, under the same key when there is one
            if let Some(other) = partner {
                let mut op = Vec::new();
                paths(other, &mut Vec::new(), &mut op);
                let src = at(other, &op[rng.below(op.len())]).clone();
                *at_mut(doc, &any) = src;
            }
        }
        19 => {
            // grow: an array's elements repeated many times
            if let Some(p) = pick_where(rng, &|j| matches!(j, J::Arr(a) if !a.is_empty())) {
                let times = *rng.pick(&[2, 3, 10, 50, 300, 3000]);
                if let J::Arr(a) = at_mut(doc, &p) {
                    let orig = a.clone();
                    let bytes = J::Arr(orig.clone()).to_text(false).len() + 1;
                    let cap = (200_000 / (orig.len() + 1)).min((4 << 20) / bytes);
                    for _ in 1..times.min(cap.max(1)) {
                        a.extend(orig.iter().cloned());
                    }
                }
            }
        }
        20 => {
            // translate or scale every number under one key by an exact rational
            let mut ks = Vec::new();
            keys(doc, &mut ks);
            if !ks.is_empty() {
                let k = rng.pick(&ks).clone();
                let d = small_rational(rng);
                let scale = rng.chance(1, 3);
                let as_string = rng.chance(1, 2);
                shift_under_key(doc, &k, &d, scale, as_string);
            }
        }
        _ => {
            // a new key, or a raw invalid token
            if rng.chance(1, 4) {
                *at_mut(doc, &any) = raw_token(rng);
            } else if let Some(p) = pick_where(rng, &|j| matches!(j, J::Obj(_))) {
                let key = [
                    "name",
                    "parts",
                    "polygon",
                    "polygons",
                    "pieces",
                    "vertices",
                    "contacts",
                    "dimension",
                    "rows",
                    "normal",
                    "point",
                    "type",
                    "comment",
                    "unknown",
                    "",
                ];
                let k = rng.pick(&key).to_string();
                let v = if rng.chance(1, 2) {
                    extreme_value(rng)
                } else {
                    wrong_type(rng)
                };
                if let J::Obj(o) = at_mut(doc, &p) {
                    let at = rng.below(o.len() + 1);
                    o.insert(at, (k, v));
                }
            }
        }
    }
}

/// Row-level mutations of a rows file `{"dimension": d, "rows": [..]}`.
fn rows_op(rng: &mut Rng, doc: &mut J) {
    let J::Obj(o) = doc else { return };
    let d = o
        .iter()
        .find(|(k, _)| k == "dimension")
        .and_then(|(_, v)| {
            if let J::Num(s) = v {
                s.parse::<usize>().ok()
            } else {
                None
            }
        })
        .unwrap_or(3)
        .min(300);
    let choice = rng.below(8);
    if choice == 0 {
        let nd = [
            0,
            1,
            d.saturating_sub(1),
            d + 1,
            20,
            200,
            256,
            257,
            1_000_000_000,
        ][rng.below(9)];
        for (k, v) in o.iter_mut() {
            if k == "dimension" {
                *v = J::Num(nd.to_string());
            }
        }
        return;
    }
    let Some((_, J::Arr(rows))) = o.iter_mut().find(|(k, _)| k == "rows") else {
        return;
    };
    match choice {
        1 if !rows.is_empty() => {
            let i = rng.below(rows.len());
            let size = rows[i].to_text(false).len() + 1;
            let times = (*rng.pick(&[1, 2, 10, 100, 1000]))
                .min((4 << 20) / size)
                .max(1);
            for _ in 0..times {
                rows.insert(i, rows[i].clone());
            }
        }
        2 if !rows.is_empty() => {
            let i = rng.below(rows.len());
            rows.remove(i);
        }
        3 => rows.push(J::Arr(vec![J::Num("0".into()); d])),
        4 => {
            let len = [0, 1, d.saturating_sub(1), d + 1, 2 * d][rng.below(5)];
            rows.push(J::Arr(
                (0..len).map(|_| J::Num(rng.below(5).to_string())).collect(),
            ));
        }
        5 => {
            // entries with exponents near the cap
            let row = (0..d)
                .map(|_| {
                    J::Str(format!(
                        "{}e{}",
                        rng.range(1, 9),
                        rng.range(0, 8000) as i64 - 4000
                    ))
                })
                .collect();
            rows.push(J::Arr(row));
        }
        6 => {
            // identity rows of a larger dimension (many faces)
            let nd = *rng.pick(&[8, 12, 16, 20, 30]);
            for (k, v) in o.iter_mut() {
                if k == "dimension" {
                    *v = J::Num(nd.to_string());
                }
            }
            let Some((_, J::Arr(rows))) = o.iter_mut().find(|(k, _)| k == "rows") else {
                return;
            };
            rows.clear();
            for i in 0..nd {
                rows.push(J::Arr(
                    (0..nd)
                        .map(|j| J::Num(u8::from(i == j).to_string()))
                        .collect(),
                ));
            }
        }
        _ if rows.len() > 1 => {
            let (i, j) = (rng.below(rows.len()), rng.below(rows.len()));
            rows.swap(i, j);
        }
        _ => {}
    }
}
