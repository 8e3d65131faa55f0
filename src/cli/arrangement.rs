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

use crate::cli::{Error, KernelChoice, Outcome, read_input};
use crate::io::answers::arrangement::{arrangement_error, build, report_json, report_text};
use crate::io::rows::{MAX_DIMENSION, MAX_ROW_BITS, parse_rows_bounded};
use std::path::PathBuf;

/// Default of `--max-faces`: about a million faces enumerate in seconds and a few hundred
/// megabytes (3^12 = 531,441 faces of the coordinate hyperplanes of R^12: 2.4 s, 90 MB).
pub const CLI_MAX_FACES: usize = 1_000_000;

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

/// Runs the subcommand.
pub fn run(args: &ArrangementArgs) -> Result<Outcome, Error> {
    let text = read_input(&args.rows)?;
    let rows = parse_rows_bounded(&args.rows, &text, args.max_dimension, args.max_row_bits)
        .map_err(|e| Error::new(e.to_string()))?;
    let arrangement = build(args.kernel, &rows, args.faces, args.max_faces)
        .map_err(|e| Error::file(&args.rows, arrangement_error(&e)))?;
    super::print_answer(
        args.json,
        || report_json(&arrangement, args.faces),
        || report_text(&args.rows, &arrangement, args.faces),
    )?;
    Ok(Outcome::Yes)
}
