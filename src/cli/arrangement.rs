//! `apart arrangement ROWS.json [--faces] [--json] [--kernel K] [--max-faces N]`: the central
//! hyperplane arrangement of a set of rows.
//!
//! ROWS is `{"dimension": d, "rows": [[a_11, …, a_1d], …]}` with exact numbers (JSON
//! numbers, read through their text, or strings such as `"3/4"`, `"1.5e-3"`); other fields
//! are ignored. The JSON answer has at least `dimension`, `f_vector`, `rays` (the number of
//! one-dimensional faces in R^d) and `cells` (full-dimensional faces); these names are a
//! contract.
//!
//! Limits, each refused with exit 2 and a message naming the file, the limit and the flag:
//! the dimension (`--max-dimension`), the bit size of the exact arithmetic the rows need
//! (`--max-row-bits`, Hadamard's bound as the flat search uses it), and the number of
//! faces (`--max-faces`, checked inside the flat search: the flats visited prove a lower
//! bound on the faces, so the refusal comes after `O(max_faces · m · d)` work).

use crate::arrangement::hyperplane::{Arrangement, Options, SignVector};
use crate::cli::{Error, KernelChoice, Outcome, read_input};
use crate::exact::{Exact, NaiveF64, RobustF64, RowKernel, RowSet, format_rational};
use crate::io::json::{json_kind, number_from_json, rational_json};
use serde_json::{Map, Value, json};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Default of `--max-dimension` (the f-vector and the lineality basis have `d + 1` and up to
/// `d²` entries, the flat search keeps `O(m·d)` numbers per level of a chain of `d` flats).
pub const MAX_DIMENSION: u64 = 64;

/// Default of `--max-faces`: about a million faces enumerate in seconds and a few hundred
/// megabytes (3^12 = 531,441 faces of the coordinate hyperplanes of R^12: 2.4 s, 90 MB).
pub const CLI_MAX_FACES: usize = 1_000_000;

/// Default of `--max-row-bits`: the flat search computes with numbers of up to this many
/// bits (gcds on 16,384-bit numbers cost tens of microseconds).
pub const MAX_ROW_BITS: u64 = 16_384;

/// Arguments of `apart arrangement`.
#[derive(clap::Args, Debug)]
pub struct ArrangementArgs {
    /// The rows: {"dimension": d, "rows": [[..], ..]} with exact numbers.
    pub rows: PathBuf,
    /// List every face with its sign vector (and a direction for each ray).
    #[arg(long)]
    pub faces: bool,
    /// Print the answer as JSON.
    #[arg(long)]
    pub json: bool,
    /// The kernel.
    #[arg(long, value_enum, default_value_t)]
    pub kernel: KernelChoice,
    /// Refuse arrangements with more faces than this (checked during the search: the
    /// refusal comes early).
    #[arg(long, default_value_t = CLI_MAX_FACES)]
    pub max_faces: usize,
    /// Refuse rows of a higher dimension.
    #[arg(long, default_value_t = MAX_DIMENSION)]
    pub max_dimension: u64,
    /// Refuse rows whose exact computation needs numbers of more bits than this (Hadamard's
    /// bound on the minors of the integer rows; checked before any computation).
    #[arg(long, default_value_t = MAX_ROW_BITS)]
    pub max_row_bits: u64,
}

/// Reads a ROWS file's text into exact rows with the default limits; errors name the file
/// and the row.
pub fn parse_rows(path: &Path, text: &str) -> Result<RowSet, Error> {
    parse_rows_bounded(path, text, MAX_DIMENSION, MAX_ROW_BITS)
}

/// Reads a ROWS file's text into exact rows (a leading byte-order mark skipped), refusing a
/// dimension beyond `max_dimension` and rows whose exact computation needs more than
/// `max_row_bits` bits ([`RowSet::new_bounded`], then [`RowSet::arithmetic_bits`]); errors
/// name the file, the row, the limit and its flag.
pub fn parse_rows_bounded(
    path: &Path,
    text: &str,
    max_dimension: u64,
    max_row_bits: u64,
) -> Result<RowSet, Error> {
    let text = crate::exact::text::strip_bom(text);
    let v: Value =
        serde_json::from_str(text).map_err(|e| Error::file(path, format!("not JSON: {e}")))?;
    let Value::Object(obj) = &v else {
        return Err(Error::file(
            path,
            format!(
                "expected an object {{\"dimension\": d, \"rows\": [..]}}, found {}",
                json_kind(&v)
            ),
        ));
    };
    let dim = obj
        .get("dimension")
        .ok_or_else(|| Error::file(path, "missing field \"dimension\""))?;
    let d = dim.as_u64().filter(|&d| d >= 1).ok_or_else(|| {
        let found = match dim {
            Value::Number(n) => crate::exact::text::quote(&n.to_string()),
            other => json_kind(other).to_string(),
        };
        Error::file(
            path,
            format!("\"dimension\" must be a positive integer, found {found}"),
        )
    })?;
    if d > max_dimension {
        return Err(Error::file(
            path,
            format!(
                "\"dimension\" {d} is beyond the supported maximum of {max_dimension} (raise it with --max-dimension)"
            ),
        ));
    }
    let d = d as usize;
    let rows = obj
        .get("rows")
        .ok_or_else(|| Error::file(path, "missing field \"rows\""))?;
    let Value::Array(rows) = rows else {
        return Err(Error::file(
            path,
            format!("\"rows\" must be an array, found {}", json_kind(rows)),
        ));
    };
    let mut exact = Vec::with_capacity(rows.len().min(1 << 16));
    for (i, row) in rows.iter().enumerate() {
        let Value::Array(entries) = row else {
            return Err(Error::file(
                path,
                format!("rows[{i}] must be an array, found {}", json_kind(row)),
            ));
        };
        let mut r = Vec::with_capacity(entries.len());
        for (j, x) in entries.iter().enumerate() {
            r.push(
                number_from_json(x)
                    .map_err(|e| Error::file(path, format!("rows[{i}][{j}]: {e}")))?,
            );
        }
        exact.push(r);
    }
    let rows = RowSet::new_bounded(d, exact, max_row_bits).map_err(|e| Error::file(path, e))?;
    let bits = rows.arithmetic_bits();
    if bits > max_row_bits {
        return Err(Error::file(
            path,
            format!(
                "the exact computation on these rows needs numbers of up to {bits} bits (Hadamard's bound on their minors), more than the limit of {max_row_bits} (raise it with --max-row-bits)"
            ),
        ));
    }
    Ok(rows)
}

/// Runs the subcommand.
pub fn run(args: &ArrangementArgs) -> Result<Outcome, Error> {
    let text = read_input(&args.rows)?;
    let rows = parse_rows_bounded(&args.rows, &text, args.max_dimension, args.max_row_bits)?;
    let arrangement = match args.kernel {
        KernelChoice::Exact => build::<Exact>(&args.rows, &rows, args),
        KernelChoice::Robust => build::<RobustF64>(&args.rows, &rows, args),
        KernelChoice::Naive => build::<NaiveF64>(&args.rows, &rows, args),
    }?;
    if args.json {
        let out = serde_json::to_string_pretty(&report_json(&arrangement, args.faces))
            .expect("a JSON value serialises");
        print_quietly(&format!("{out}\n"))?;
    } else {
        print_quietly(&report_text(&args.rows, &arrangement, args.faces))?;
    }
    Ok(Outcome::Yes)
}

/// Prints to stdout; a closed pipe (`apart arrangement … | head`) ends the output quietly.
fn print_quietly(text: &str) -> Result<(), Error> {
    super::print_out(text)
}

fn build<K: RowKernel>(
    path: &Path,
    rows: &RowSet,
    args: &ArrangementArgs,
) -> Result<Arrangement, Error> {
    let mut options = Options::faces();
    options.max_faces = args.max_faces;
    if args.faces {
        options = options.with_directions();
    }
    Arrangement::build::<K>(rows, &options).map_err(|e| match e {
        crate::arrangement::hyperplane::ArrangementError::TooManyFaces { limit } => Error::file(
            path,
            format!("the arrangement has more than {limit} faces (raise --max-faces)"),
        ),
        other => Error::file(path, other),
    })
}

fn directions(a: &Arrangement) -> HashMap<&SignVector, &Vec<num_rational::BigRational>> {
    a.rays()
        .iter()
        .filter_map(|r| r.direction.as_ref().map(|d| (&r.signs, d)))
        .collect()
}

/// The JSON answer (field names documented in `docs/hyperplane_readme_section.md`).
pub fn report_json(a: &Arrangement, with_faces: bool) -> Value {
    let f = a.f_vector().expect("the command enumerates faces");
    let euler = crate::arrangement::hyperplane::counts::euler_characteristic(&f);
    let mut o = Map::new();
    o.insert("dimension".into(), json!(a.dimension()));
    o.insert("f_vector".into(), json!(f));
    o.insert("rays".into(), json!(f.get(1).copied().unwrap_or(0)));
    o.insert("cells".into(), json!(f[a.dimension()]));
    o.insert("kernel".into(), json!(a.kernel()));
    o.insert("number_type".into(), json!(a.number_type()));
    o.insert("row_count".into(), json!(a.row_count()));
    o.insert("hyperplanes".into(), json!(a.hyperplanes().len()));
    o.insert("zero_rows".into(), json!(a.zero_rows()));
    o.insert("rank".into(), json!(a.rank()));
    o.insert("lineality_dimension".into(), json!(a.lineality_dimension()));
    o.insert(
        "lineality_basis".into(),
        Value::Array(
            a.lineality_basis()
                .iter()
                .map(|v| Value::Array(v.iter().map(rational_json).collect()))
                .collect(),
        ),
    );
    o.insert("rays_modulo_lineality".into(), json!(a.rays().len()));
    o.insert("flats".into(), json!(a.flat_counts()));
    o.insert("euler_characteristic".into(), json!(euler as i64));
    if with_faces {
        let dirs = directions(a);
        let faces: Vec<Value> = a
            .faces()
            .expect("the command enumerates faces")
            .iter()
            .map(|face| {
                let mut e = Map::new();
                e.insert("dimension".into(), json!(face.dimension));
                e.insert("signs".into(), json!(face.signs.to_string()));
                if let Some(d) = dirs.get(&face.signs) {
                    e.insert(
                        "direction".into(),
                        Value::Array(d.iter().map(rational_json).collect()),
                    );
                }
                Value::Object(e)
            })
            .collect();
        o.insert("faces".into(), Value::Array(faces));
    }
    Value::Object(o)
}

fn vector(v: &[num_rational::BigRational]) -> String {
    let parts: Vec<String> = v.iter().map(format_rational).collect();
    format!("({})", parts.join(", "))
}

/// The readable answer.
pub fn report_text(path: &Path, a: &Arrangement, with_faces: bool) -> String {
    let f = a.f_vector().expect("the command enumerates faces");
    let d = a.dimension();
    let euler = crate::arrangement::hyperplane::counts::euler_characteristic(&f);
    let mut s = String::new();
    s.push_str(&format!(
        "{}: {} rows, {} distinct hyperplanes in R^{d} (kernel {}, {})\n",
        path.display(),
        a.row_count(),
        a.hyperplanes().len(),
        a.kernel(),
        a.number_type()
    ));
    if !a.zero_rows().is_empty() {
        s.push_str(&format!("zero rows (no hyperplane): {:?}\n", a.zero_rows()));
    }
    s.push_str(&format!(
        "rank {}, lineality space of dimension {}",
        a.rank(),
        a.lineality_dimension()
    ));
    if !a.lineality_basis().is_empty() {
        let b: Vec<String> = a.lineality_basis().iter().map(|v| vector(v)).collect();
        s.push_str(&format!(" spanned by {}", b.join(", ")));
    }
    s.push('\n');
    let fs: Vec<String> = f.iter().map(u64::to_string).collect();
    s.push_str(&format!("f-vector (f_0 .. f_{d}): {}\n", fs.join(" ")));
    s.push_str(&format!(
        "rays {}, cells {}, rays modulo the lineality space {}\n",
        f.get(1).copied().unwrap_or(0),
        f[d],
        a.rays().len()
    ));
    s.push_str(&format!(
        "Euler: sum (-1)^k f_k = {euler} (expected (-1)^{d} = {})\n",
        crate::arrangement::hyperplane::counts::euler_expected(d)
    ));
    if with_faces {
        let dirs = directions(a);
        for face in a.faces().expect("the command enumerates faces") {
            s.push_str(&format!("dim {}  {}", face.dimension, face.signs));
            if let Some(v) = dirs.get(&face.signs) {
                s.push_str(&format!("  direction {}", vector(v)));
            }
            s.push('\n');
        }
    }
    s
}
