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

/// Replaces what varies between instances of one defect: the paths given, digit runs, the
/// content of quotes; keeps the first line, at most 160 characters.
pub fn normalize(msg: &str, paths: &[&str]) -> String {
    let mut line = msg.lines().next().unwrap_or("").to_string();
    for p in paths {
        if !p.is_empty() {
            line = line.replace(p, "FILE");
        }
    }
    let mut out = String::new();
    let mut quote: Option<char> = None;
    let mut escaped = false;
    let mut last_digit = false;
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
            last_digit = false;
            continue;
        }
        if c.is_ascii_digit() {
            if !last_digit {
                out.push('N');
            }
            last_digit = true;
            continue;
        }
        last_digit = false;
        out.push(c);
        if out.chars().count() >= 160 {
            break;
        }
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
    format!("{target}\t{class}\t{}", normalize(m, &[]))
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
