//! Findings: every defect is written (the input, a one-line description, the seed, how to
//! reproduce it) under `target/fuzz/findings/<target>/`, deduplicated by
//! (target, class, normalised first line of the message); of two inputs with one key the
//! smaller is kept.

use std::io::Write;
use std::path::{Path, PathBuf};

/// One defect.
pub struct Finding<'a> {
    /// The target name.
    pub target: &'a str,
    /// The class: `panic`, `oom`, `hang`, `stack-overflow`, `abort`, `multi-line-error`, …
    pub class: &'a str,
    /// A one-line description.
    pub message: &'a str,
    /// The input.
    pub input: &'a [u8],
    /// Its file extension.
    pub ext: &'a str,
    /// The run's seed.
    pub seed: u64,
    /// For the planner driver: the `apart` arguments, `{}` standing for the input file.
    pub args: Option<&'a [String]>,
    /// A note: the model next to an oracle table, a dead worker's last stderr lines.
    pub extra: &'a str,
}

/// A message on one line: line breaks shown as `⏎`, at most 1 MiB (for [`normalize`] to
/// see the template around a broken or huge quote).
pub fn flat(msg: &str) -> String {
    let mut end = msg.len().min(1 << 20);
    while !msg.is_char_boundary(end) {
        end -= 1;
    }
    msg[..end].replace("\r\n", "⏎").replace(['\n', '\r'], "⏎")
}

/// The first `n` characters of a message, on one line (what a finding shows of it).
pub fn head(msg: &str, n: usize) -> String {
    let end = msg.char_indices().nth(n).map_or(msg.len(), |(i, _)| i);
    let h = flat(&msg[..end]);
    if end < msg.len() {
        format!("{h}…")
    } else {
        h
    }
}

/// Pieces of an input that an error message may quote: the text between double quotes,
/// the JSON strings and keys decoded, whitespace-separated tokens and whole lines.
fn user_text(input: &[u8]) -> Vec<String> {
    let text = String::from_utf8_lossy(input);
    let mut out: Vec<String> = Vec::new();
    for (i, piece) in text.split('"').enumerate() {
        if i % 2 == 1 {
            out.push(piece.to_string());
        }
    }
    out.extend(text.split_whitespace().map(str::to_string));
    out.extend(text.lines().map(|l| l.trim().to_string()));
    // a line's argument (an OBJ `o NAME`, a DIMACS header's numbers)
    out.extend(
        text.lines()
            .filter_map(|l| l.trim().split_once(char::is_whitespace))
            .map(|(_, a)| a.trim().to_string()),
    );
    if let Ok(v) = serde_json::from_slice::<serde_json::Value>(input) {
        fn walk(v: &serde_json::Value, out: &mut Vec<String>) {
            match v {
                serde_json::Value::String(s) => out.push(s.clone()),
                serde_json::Value::Array(a) => a.iter().for_each(|x| walk(x, out)),
                serde_json::Value::Object(o) => o.iter().for_each(|(k, x)| {
                    out.push(k.clone());
                    walk(x, out)
                }),
                serde_json::Value::Number(n) => out.push(n.to_string()),
                _ => {}
            }
        }
        walk(&v, &mut out);
    }
    out.retain(|s| !s.is_empty());
    out.sort_by_key(|s| std::cmp::Reverse(s.len()));
    out.dedup();
    out.truncate(3000);
    out
}

/// The template of an error message about `input`: every quoted piece of the input's own
/// text (raw, escaped or with its line breaks flattened) replaced by `…`, then
/// [`normalize`]d. User text quoted raw may itself contain quotes, so abstracting by the
/// input rather than by quote characters keeps one defect one key. A message over 8 KiB is
/// cut to its first and last 4 KiB (joined by `⋯`); a quote that runs into the cut is
/// recognised by the input's text it starts or ends.
pub fn template(msg: &str, input: &[u8]) -> String {
    let cands = user_text(input);
    let forms = |c: &String| [c.clone(), c.escape_debug().to_string(), flat(c)];
    let long: Vec<String> = cands
        .iter()
        .filter(|c| c.len() >= 16)
        .take(200)
        .flat_map(forms)
        .collect();
    let replace_all = |m: &mut String| {
        for c in &cands {
            if c.len() > m.len() {
                continue;
            }
            for f in forms(c) {
                if f.is_empty() || !m.contains(&f) {
                    continue;
                }
                for q in ['"', '\''] {
                    let pat = format!("{q}{f}{q}");
                    if m.contains(&pat) {
                        *m = m.replace(&pat, &format!("{q}…{q}"));
                    }
                }
            }
        }
    };
    let cut = |mut i: usize, up: bool| {
        while !msg.is_char_boundary(i) {
            if up { i += 1 } else { i -= 1 }
        }
        i
    };
    let quotes = |s: &str| -> Vec<usize> {
        s.char_indices()
            .filter(|(_, c)| *c == '"' || *c == '\'')
            .map(|(i, _)| i)
            .collect()
    };
    let m = if msg.len() <= 8 << 10 {
        let mut m = flat(msg);
        replace_all(&mut m);
        m
    } else {
        let mut h = flat(&msg[..cut(4 << 10, false)]);
        replace_all(&mut h);
        // a quote open at the cut: what follows it starts some input text
        if let Some(q) = quotes(&h).into_iter().find(|&q| {
            let rest = &h[q + 1..];
            rest.len() >= 16 && long.iter().any(|f| f.starts_with(rest))
        }) {
            h.truncate(q + 1);
            h.push('…');
        }
        let mut t = flat(&msg[cut(msg.len() - (4 << 10), true)..]);
        replace_all(&mut t);
        if let Some(q) = quotes(&t).into_iter().rev().find(|&q| {
            let before = &t[..q];
            before.len() >= 16 && long.iter().any(|f| f.ends_with(before))
        }) {
            t = format!("…{}", &t[q..]);
        }
        format!("{h}⋯{t}")
    };
    normalize(&m, &[])
}

/// The start of a template that names the message's site: up to its third abstracted
/// piece (`…`) or 60 characters. What follows depends on the user text (lists of names,
/// JSON values echoed whole) more than on the site.
pub fn short(template: &str) -> String {
    let mut out = String::new();
    let mut pieces = 0;
    for (n, c) in template.chars().enumerate() {
        if n >= 60 {
            out.push('…');
            break;
        }
        out.push(c);
        if c == '…' {
            pieces += 1;
            if pieces == 3 {
                break;
            }
        }
    }
    out
}

/// Replaces what varies between instances of one defect: the paths given, the content of
/// quotes (`"…"`), numbers in any form (`12`, `-3/4`, `1.5e-3` become `N`); keeps the first
/// line, at most 160 characters.
pub fn normalize(msg: &str, paths: &[&str]) -> String {
    let mut line = msg.lines().next().unwrap_or("").to_string();
    for p in paths {
        if !p.is_empty() {
            line = line.replace(p, "FILE");
        }
    }
    // quotes and digit runs
    let mut out: Vec<char> = Vec::new();
    let mut quote: Option<char> = None;
    let mut escaped = false;
    for c in line.chars() {
        if let Some(q) = quote {
            // inside a quote: skip to its end (a backslash escapes the next character)
            if escaped {
                escaped = false;
            } else if c == '\\' {
                escaped = true;
            } else if c == q {
                quote = None;
                out.push(c);
            }
            continue;
        }
        if c == '"' || c == '\'' || c == '`' {
            quote = Some(c);
            out.push(c);
            out.push('…');
            continue;
        }
        if c.is_ascii_digit() {
            if out.last() != Some(&'N') {
                out.push('N');
            }
            continue;
        }
        out.push(c);
    }
    // numbers: a sign, N, and what continues a number (`/`, `.`, an exponent, `⋯`) become N
    let mut res = String::new();
    let mut i = 0;
    while i < out.len() {
        let c = out[i];
        let signed = (c == '-' || c == '+') && out.get(i + 1) == Some(&'N');
        if c == 'N' || signed {
            let mut j = if signed { i + 2 } else { i + 1 };
            let mut end = j;
            while j < out.len() {
                let d = out[j];
                let exp_sign = (d == 'e' || d == 'E')
                    && (out.get(j + 1) == Some(&'N')
                        || (matches!(out.get(j + 1), Some('-' | '+'))
                            && out.get(j + 2) == Some(&'N')));
                if d == 'N' {
                    end = j + 1;
                } else if !(matches!(d, '/' | '.' | '-' | '+' | '⋯') || exp_sign) {
                    break;
                }
                j += 1;
            }
            res.push('N');
            i = end;
        } else {
            res.push(c);
            i += 1;
        }
    }
    // a list of numbers is one number (a point cut in two by ⋯ stays the same point)
    while res.contains("N, N") {
        res = res.replace("N, N", "N");
    }
    collapse_json(&res).chars().take(160).collect()
}

/// A JSON value echoed in a message (`found {"…":[N,true]}`), abstracted already to
/// punctuation, `"…"` and `N`, becomes one `…`.
fn collapse_json(s: &str) -> String {
    let c: Vec<char> = s.chars().collect();
    let mut out = String::new();
    let mut i = 0;
    let punct = |x: char| {
        matches!(
            x,
            '[' | ']' | '{' | '}' | ',' | ':' | '"' | '…' | 'N' | ' ' | '-' | '.' | '⋯'
        )
    };
    while i < c.len() {
        if c[i] == '[' || c[i] == '{' {
            let mut j = i;
            loop {
                if j < c.len() && punct(c[j]) {
                    j += 1;
                    continue;
                }
                // the literals of JSON inside the value
                let rest: String = c[j..c.len().min(j + 5)].iter().collect();
                if let Some(w) = ["true", "false", "null"]
                    .iter()
                    .find(|w| rest.starts_with(*w))
                {
                    j += w.len();
                    continue;
                }
                break;
            }
            if j - i >= 4 {
                out.push('…');
                i = j;
                continue;
            }
        }
        out.push(c[i]);
        i += 1;
    }
    out
}

/// FNV-1a, 64 bits (stable across runs and machines: the findings' file names).
pub fn fnv(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The findings directory (`target/fuzz/findings`).
pub fn findings_dir(out: &Path) -> PathBuf {
    out.join("findings")
}

/// Whether a finding was new.
#[derive(Debug, PartialEq, Eq)]
pub enum Recorded {
    /// First of its key.
    New,
    /// Known key; this input is smaller and replaced the stored one.
    Smaller,
    /// Known key, stored input kept.
    Known,
}

/// The dedup key of a finding.
pub fn key(target: &str, class: &str, message: &str) -> String {
    // a description "template | start of the message": the template alone
    let m = message.split(" | ").next().unwrap_or(message);
    // a panic's location is kept exactly (two lines of one file are two bugs)
    let at = m
        .find("panicked at ")
        .map(|i| {
            let rest = &m[i + "panicked at ".len()..];
            rest.split(|c: char| c.is_whitespace() || c == ',')
                .next()
                .unwrap_or("")
                .trim_end_matches(':')
                .to_string()
        })
        .unwrap_or_default();
    format!("{target}\t{class}\t{at}{}", normalize(m, &[]))
}

/// The distinct findings of `target` in a run log, and how many of them are new.
pub fn in_log(log: &Path, target: &str) -> (usize, usize) {
    let text = std::fs::read_to_string(log).unwrap_or_default();
    let mut all = std::collections::BTreeSet::new();
    let mut new = std::collections::BTreeSet::new();
    for l in text.lines() {
        let f: Vec<&str> = l.splitn(5, '\t').collect();
        if f.len() == 5 && f[0] == target {
            all.insert(f[2].to_string());
            if f[3] == "new" {
                new.insert(f[2].to_string());
            }
        }
    }
    (all.len(), new.len())
}

/// Writes a finding (input, description) unless a no larger input of its key is stored;
/// appends it to the run log `log` in every case.
pub fn record(out: &Path, log: &Path, f: &Finding) -> std::io::Result<(Recorded, PathBuf)> {
    let k = key(f.target, f.class, f.message);
    let id = format!("{}-{:016x}", f.class, fnv(k.as_bytes()));
    let dir = findings_dir(out).join(f.target);
    std::fs::create_dir_all(&dir)?;
    let input_path = dir.join(format!("{id}.{}", f.ext));
    let status = match std::fs::metadata(&input_path) {
        Err(_) => Recorded::New,
        Ok(m) if (f.input.len() as u64) < m.len() => Recorded::Smaller,
        Ok(_) => Recorded::Known,
    };
    if status != Recorded::Known {
        std::fs::write(&input_path, f.input)?;
        let shown = input_path.display().to_string();
        let reproduce = match f.args {
            Some(args) => {
                let a: Vec<String> = args
                    .iter()
                    .map(|a| shell_quote(&a.replace("{}", &shown)))
                    .collect();
                format!("target/release/apart {}", a.join(" "))
            }
            None => format!(
                "APART_FUZZ_TARGETS={} APART_FUZZ_REPRO={shown} cargo test --release --test fuzz   (or: {})",
                f.target,
                f.target_hint(&shown)
            ),
        };
        let mut d = std::fs::File::create(dir.join(format!("{id}.txt")))?;
        writeln!(d, "target: {}", f.target)?;
        writeln!(d, "class: {}", f.class)?;
        writeln!(d, "message: {}", f.message)?;
        writeln!(d, "key: {}", k.splitn(3, '\t').nth(2).unwrap_or(""))?;
        writeln!(d, "seed: {}", f.seed)?;
        writeln!(d, "input: {} ({} bytes)", shown, f.input.len())?;
        if !f.extra.is_empty() {
            writeln!(d, "note: {}", f.extra)?;
        }
        writeln!(d, "reproduce: {reproduce}")?;
        if let Some(args) = f.args {
            let args_path = dir.join(format!("{id}.args"));
            std::fs::write(args_path, args.join("\n") + "\n")?;
        }
    }
    let mut l = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(log)?;
    let line = format!(
        "{}\t{}\t{}\t{}\t{}\n",
        f.target,
        f.class,
        id,
        match status {
            Recorded::New => "new",
            Recorded::Smaller => "smaller",
            Recorded::Known => "known",
        },
        f.message
            .chars()
            .take(300)
            .collect::<String>()
            .replace(['\t', '\n', '\r'], " ")
    );
    l.write_all(line.as_bytes())?;
    Ok((status, input_path))
}

impl Finding<'_> {
    fn target_hint(&self, file: &str) -> String {
        crate::targets::Target::from_name(self.target)
            .map(|t| t.cli_hint().replace("FILE", file))
            .unwrap_or_default()
    }
}

/// Quotes an argument for a POSIX shell when it needs it.
pub fn shell_quote(s: &str) -> String {
    if !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_./=:,+".contains(c))
    {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', "'\\''"))
    }
}
