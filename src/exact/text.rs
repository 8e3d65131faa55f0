//! User text in messages: quoted, escaped and truncated, so that an error stays one short
//! line whatever the input holds; and the UTF-8 byte-order mark of text files.
//!
//! Every error that echoes text taken from an input file (a part name, a contact type, a
//! key, a number, an OBJ statement, a relation name, …) passes it through [`quote`] (or
//! [`quote_with`] where the message style uses single quotes): control characters, line and
//! paragraph separators, bidirectional overrides and zero-width characters are written as
//! escapes (`\n`, `\t`, `\u{1b}`), the quote character and the backslash are escaped, and
//! text longer than [`QUOTE_MAX_CHARS`] characters is cut with an ellipsis and followed by
//! its length. The command line's last line of defence, [`one_line`], does the same to a
//! whole message (without quoting it).
//!
//! These helpers live at the bottom of the crate (in `exact`, which everything may use) so
//! that the geometry, contact and relational modules can quote names in their own errors.
//!
//! [`check_parts`] is the check of a model's parts and their names that the planar and the
//! polyhedral assemblies share (at least two parts, names non-empty and distinct).

use std::collections::HashSet;
use std::fmt::Write as _;

/// Longest user text echoed in a message, in characters (longer text is cut, with an
/// ellipsis and its length in characters).
pub const QUOTE_MAX_CHARS: usize = 60;

/// Longest message the command line prints, in characters ([`one_line`]).
pub const LINE_MAX_CHARS: usize = 2000;

/// Whether a character must be escaped to keep a message on one visible line: control
/// characters (C0 and C1), line and paragraph separators, zero-width characters,
/// bidirectional embeddings, overrides and isolates, and the byte-order mark.
fn needs_escape(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{2028}'
                | '\u{2029}'
                | '\u{200b}'..='\u{200f}'
                | '\u{202a}'..='\u{202e}'
                | '\u{2066}'..='\u{2069}'
                | '\u{feff}'
        )
}

fn push_escaped(out: &mut String, c: char, quote: Option<char>) {
    match c {
        '\n' => out.push_str("\\n"),
        '\r' => out.push_str("\\r"),
        '\t' => out.push_str("\\t"),
        '\\' if quote.is_some() => out.push_str("\\\\"),
        c if Some(c) == quote => {
            out.push('\\');
            out.push(c);
        }
        c if needs_escape(c) => {
            let _ = write!(out, "\\u{{{:x}}}", c as u32);
        }
        c => out.push(c),
    }
}

/// `text` between double quotes, escaped and truncated (see the module docs).
///
/// ```
/// use apart::exact::text::quote;
/// assert_eq!(quote("lid"), "\"lid\"");
/// assert_eq!(quote("a\nb \"c\""), r#""a\nb \"c\"""#);
/// let long = "x".repeat(1000);
/// let q = quote(&long);
/// assert!(q.starts_with("\"xxxx") && q.ends_with("…\" (1000 characters)"));
/// assert!(q.chars().count() < 90);
/// ```
pub fn quote(text: &str) -> String {
    quote_with(text, '"')
}

/// An exact number computed from the input (a witness point, a coordinate) for a message:
/// as [`format_rational`](super::format_rational) writes it when that is at most
/// [`QUOTE_MAX_CHARS`] characters, otherwise its first 24 and last 8 characters around an
/// ellipsis, and its length (a 700-digit witness made a 5 KB error line).
///
/// ```
/// use apart::exact::text::number;
/// use num_bigint::BigInt;
/// use num_rational::BigRational;
/// assert_eq!(number(&BigRational::new(BigInt::from(-7), BigInt::from(2))), "-7/2");
/// let big = BigRational::from_integer(BigInt::from(10).pow(700u32));
/// let n = number(&big);
/// assert!(n.starts_with("1000") && n.ends_with("000 (701 characters)"), "{n}");
/// assert!(n.len() < 60);
/// ```
pub fn number(x: &num_rational::BigRational) -> String {
    let s = super::format_rational(x);
    let n = s.chars().count();
    if n <= QUOTE_MAX_CHARS {
        return s;
    }
    let head: String = s.chars().take(24).collect();
    let tail: String = s.chars().skip(n - 8).collect();
    format!("{head}…{tail} ({n} characters)")
}

/// `text` between two `q` characters, escaped (`q` and `\` included) and truncated to
/// [`QUOTE_MAX_CHARS`] characters, with its length in characters when cut.
///
/// ```
/// use apart::exact::text::quote_with;
/// assert_eq!(quote_with("C1", '\''), "'C1'");
/// assert_eq!(quote_with("it's", '\''), r"'it\'s'");
/// ```
pub fn quote_with(text: &str, q: char) -> String {
    let mut out = String::with_capacity(text.len().min(4 * QUOTE_MAX_CHARS) + 2);
    out.push(q);
    let mut cut = false;
    for (k, c) in text.chars().enumerate() {
        if k == QUOTE_MAX_CHARS {
            cut = true;
            break;
        }
        push_escaped(&mut out, c, Some(q));
    }
    if cut {
        out.push('…');
        out.push(q);
        let _ = write!(out, " ({} characters)", text.chars().count());
    } else {
        out.push(q);
    }
    out
}

/// [`quote_with`] without the enclosing quotes, for messages whose format already puts
/// them around the text (the quote character `q` is still escaped inside).
///
/// ```
/// use apart::exact::text::quote_inner;
/// assert_eq!(quote_inner("a\"b\n", '"'), r#"a\"b\n"#);
/// ```
pub fn quote_inner(text: &str, q: char) -> String {
    let quoted = quote_with(text, q);
    let (head, tail) = match quoted.rfind(q) {
        Some(end) => (&quoted[q.len_utf8()..end], &quoted[end + q.len_utf8()..]),
        None => (&quoted[..], ""),
    };
    format!("{head}{tail}")
}

/// Longest list of user texts echoed in a message ([`quote_list`]).
pub const LIST_MAX_ITEMS: usize = 8;

/// Items quoted with [`quote_with`] and joined by `", "`; beyond [`LIST_MAX_ITEMS`] items
/// the list is cut and ends with `… (N in all)`.
///
/// ```
/// use apart::exact::text::quote_list;
/// assert_eq!(quote_list(["a", "b"], '\''), "'a', 'b'");
/// let many: Vec<String> = (0..100).map(|i| i.to_string()).collect();
/// assert!(quote_list(many.iter().map(|s| s.as_str()), '"').ends_with("… (100 in all)"));
/// ```
pub fn quote_list<'a>(items: impl IntoIterator<Item = &'a str>, q: char) -> String {
    list_with(items, |item| quote_with(item, q))
}

/// [`quote_list`] without the quotes around each item (escaped as by [`quote_inner`]): for
/// messages that list names bare, `(R1, R2)`.
///
/// ```
/// use apart::exact::text::bare_list;
/// assert_eq!(bare_list(["R1", "R\n2"]), r"R1, R\n2");
/// ```
pub fn bare_list<'a>(items: impl IntoIterator<Item = &'a str>) -> String {
    list_with(items, |item| quote_inner(item, '\''))
}

fn list_with<'a>(items: impl IntoIterator<Item = &'a str>, f: impl Fn(&str) -> String) -> String {
    let mut out = String::new();
    let mut n = 0usize;
    for item in items {
        if n < LIST_MAX_ITEMS {
            if n > 0 {
                out.push_str(", ");
            }
            out.push_str(&f(item));
        }
        n += 1;
    }
    if n > LIST_MAX_ITEMS {
        let _ = write!(out, ", … ({n} in all)");
    }
    out
}

/// A whole message made safe to print as one line: characters that would break the line
/// are escaped, and beyond [`LINE_MAX_CHARS`] characters the message is cut with the
/// number of characters left out. The command line prints every error through it.
///
/// ```
/// use apart::exact::text::one_line;
/// assert_eq!(one_line("f.json: part \"a\nb\""), "f.json: part \"a\\nb\"");
/// let long = "y".repeat(5000);
/// assert!(one_line(&long).ends_with("… (3000 more characters)"));
/// ```
pub fn one_line(message: &str) -> String {
    let mut out = String::with_capacity(message.len().min(4 * LINE_MAX_CHARS));
    for (k, c) in message.chars().enumerate() {
        if k == LINE_MAX_CHARS {
            let rest = message.chars().count() - LINE_MAX_CHARS;
            let _ = write!(out, "… ({rest} more characters)");
            return out;
        }
        push_escaped(&mut out, c, None);
    }
    out
}

/// The text without a leading UTF-8 byte-order mark (`U+FEFF`), which some editors write at
/// the start of text files; every reader of the crate strips it.
///
/// ```
/// use apart::exact::text::strip_bom;
/// assert_eq!(strip_bom("\u{feff}o A"), "o A");
/// assert_eq!(strip_bom("o A"), "o A");
/// ```
pub fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// The first problem of a model's list of parts ([`check_parts`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PartsProblem<'a> {
    /// Fewer than two parts (their number).
    TooFew(usize),
    /// A part whose name is empty (its index).
    EmptyName(usize),
    /// A name an earlier part already has.
    DuplicateName(&'a str),
    /// A part without geometry (its name).
    NoGeometry(&'a str),
}

/// The check every assembly starts with, before any geometry: at least two parts, then part
/// by part, in order, a name that is not empty, a name no earlier part has, and some
/// geometry (`empty` is whether the part has none). The planar and the polyhedral
/// assemblies share it ([`Assembly2::new`](crate::geom2::Assembly2::new),
/// [`Assembly3::new`](crate::geom3::Assembly3::new)).
///
/// ```
/// use apart::exact::text::{PartsProblem, check_parts};
/// fn check<'a>(parts: &'a [(&'static str, usize)]) -> Result<(), PartsProblem<'a>> {
///     check_parts(parts, |p| p.0, |p| p.1 == 0) // (name, pieces)
/// }
/// assert_eq!(check(&[("A", 1)]), Err(PartsProblem::TooFew(1)));
/// assert_eq!(check(&[("A", 1), ("", 1), ("A", 0)]), Err(PartsProblem::EmptyName(1)));
/// assert_eq!(check(&[("A", 1), ("A", 0)]), Err(PartsProblem::DuplicateName("A")));
/// assert_eq!(check(&[("A", 0), ("", 1)]), Err(PartsProblem::NoGeometry("A")));
/// assert_eq!(check(&[("A", 1), ("B", 2)]), Ok(()));
/// ```
pub fn check_parts<'a, T>(
    parts: &'a [T],
    name: impl Fn(&'a T) -> &'a str,
    empty: impl Fn(&T) -> bool,
) -> Result<(), PartsProblem<'a>> {
    if parts.len() < 2 {
        return Err(PartsProblem::TooFew(parts.len()));
    }
    let mut seen = HashSet::new();
    for (i, p) in parts.iter().enumerate() {
        let n = name(p);
        fresh_name(&mut seen, i, n)?;
        if empty(p) {
            return Err(PartsProblem::NoGeometry(n));
        }
    }
    Ok(())
}

/// A problem of a model's part names ([`check_names`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NameProblem<'a> {
    /// A part whose name is empty (its index).
    EmptyName(usize),
    /// A name an earlier part already has.
    DuplicateName(&'a str),
}

impl<'a> From<NameProblem<'a>> for PartsProblem<'a> {
    fn from(p: NameProblem<'a>) -> PartsProblem<'a> {
        match p {
            NameProblem::EmptyName(i) => PartsProblem::EmptyName(i),
            NameProblem::DuplicateName(n) => PartsProblem::DuplicateName(n),
        }
    }
}

/// The name half of [`check_parts`] (no count, no geometry), for a model whose parts are
/// only names, or a reader that checks the names before anything else: none empty, none
/// twice, in order.
///
/// ```
/// use apart::exact::text::{NameProblem, check_names};
/// let names = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
/// assert_eq!(check_names(&names(&["A"])), Ok(()));
/// assert_eq!(check_names(&names(&["A", "B", "A"])), Err(NameProblem::DuplicateName("A")));
/// assert_eq!(check_names(&names(&["A", ""])), Err(NameProblem::EmptyName(1)));
/// ```
pub fn check_names(names: &[String]) -> Result<(), NameProblem<'_>> {
    let mut seen = HashSet::new();
    names
        .iter()
        .enumerate()
        .try_for_each(|(i, n)| fresh_name(&mut seen, i, n))
}

/// Part `i`'s name `n`, not empty and not in `seen` (then added to it).
fn fresh_name<'a>(
    seen: &mut HashSet<&'a str>,
    i: usize,
    n: &'a str,
) -> Result<(), NameProblem<'a>> {
    if n.is_empty() {
        Err(NameProblem::EmptyName(i))
    } else if !seen.insert(n) {
        Err(NameProblem::DuplicateName(n))
    } else {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_and_truncation() {
        assert_eq!(quote(""), "\"\"");
        assert_eq!(quote("a\\b"), r#""a\\b""#);
        assert_eq!(quote("\u{1b}[31m"), r#""\u{1b}[31m""#);
        assert_eq!(quote("\u{2028}\u{202e}"), r#""\u{2028}\u{202e}""#);
        assert_eq!(quote("é✓"), "\"é✓\"");
        let s: String = "é".repeat(QUOTE_MAX_CHARS);
        assert_eq!(quote(&s), format!("\"{s}\""));
        let t = format!("{s}z");
        assert_eq!(
            quote(&t),
            format!("\"{s}…\" ({} characters)", QUOTE_MAX_CHARS + 1)
        );
        assert!(!one_line("a\r\nb\u{85}c").contains(['\n', '\r', '\u{85}']));
        assert_eq!(one_line("\"x\""), "\"x\"");
    }
}
