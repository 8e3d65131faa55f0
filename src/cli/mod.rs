//! The command line: one file per subcommand.
//!
//! Raw flags (clap) are turned into validated settings, the library is called,
//! and the answer is printed. Exit codes: 0 answered yes, 1 answered no,
//! 2 error (bad input, I/O) — see [`Outcome`] and [`Error`].

pub mod andor;
pub mod arrangement;
mod compare;
pub mod cone;
pub mod gadget;
mod generate;
mod partition;
pub mod partition_infinitesimal;
mod render;
pub mod reproduce;
mod scaling;
mod sequence;

use crate::io::load::{DEFAULT_MAX_INPUT_BYTES, Limits, LoadError, Loader};
use clap::{Parser, Subcommand};
use std::fmt;
use std::path::Path;

/// What a subcommand answered.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// The question was answered yes (partition found, sequence found, file written): exit 0.
    Yes,
    /// The question was answered no (not partitionable, no sequence): exit 1.
    No,
}

impl Outcome {
    /// The process exit code.
    pub fn code(self) -> u8 {
        match self {
            Outcome::Yes => 0,
            Outcome::No => 1,
        }
    }
    /// `Yes` when `b`.
    pub fn from_bool(b: bool) -> Outcome {
        if b { Outcome::Yes } else { Outcome::No }
    }
}

/// An error reported to the user on one line, exit code 2.
///
/// Its `Display` is always one line of at most [`crate::exact::text::LINE_MAX_CHARS`]
/// characters ([`crate::exact::text::one_line`]: characters that would break the line are
/// escaped), whatever the message holds; the messages themselves quote and truncate the
/// user text they echo ([`crate::exact::text::quote`]).
#[derive(Debug)]
pub struct Error {
    /// The whole message (names the file, the part and the problem).
    pub message: String,
}

impl Error {
    /// An error with a message.
    pub fn new(message: impl Into<String>) -> Error {
        Error {
            message: message.into(),
        }
    }
    /// An error about a file.
    pub fn file(path: &Path, message: impl fmt::Display) -> Error {
        Error {
            message: format!("{}: {}", path.display(), message),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&crate::exact::text::one_line(&self.message))
    }
}

impl std::error::Error for Error {}

/// The kernel flag (its values and their help are the library's).
pub use crate::exact::KernelChoice;

#[derive(Parser, Debug)]
#[command(name = "apart", version, about = "Exact assembly partitioning and sequencing", long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    #[command(flatten)]
    limits: InputLimits,
}

/// The limits of the flags, installed once per [`run`] ([`InputLimits::install`]).
static LIMITS: std::sync::Mutex<Limits> = std::sync::Mutex::new(Limits {
    max_input_bytes: DEFAULT_MAX_INPUT_BYTES,
    max_piece_pairs: None,
});

/// Bounds on what the readers accept, for every subcommand (given before or after it).
/// Each refusal is an error naming the file, the limit and the flag.
#[derive(clap::Args, Debug)]
struct InputLimits {
    /// Refuse input files larger than this many bytes (read no further).
    #[arg(long, global = true, value_name = "BYTES", default_value_t = DEFAULT_MAX_INPUT_BYTES)]
    max_input_bytes: u64,
    /// Refuse exact numbers with more decimal digits than this (in a numerator, a
    /// denominator or a decimal's digits).
    #[arg(long, global = true, value_name = "DIGITS", default_value_t = crate::exact::DEFAULT_MAX_DIGITS, value_parser = crate::io::flags::positive_usize)]
    max_digits: usize,
    /// Refuse models whose common grid (the lcm of the coordinates' denominators, and each
    /// coordinate times it) needs more bits than this.
    #[arg(long, global = true, value_name = "BITS", default_value_t = crate::exact::DEFAULT_MAX_GRID_BITS)]
    max_grid_bits: u64,
    /// Refuse assemblies with more pairs of convex pieces of different parts than this (the
    /// planners compute one blocked set per pair; default 2000000 planar, 10000 polyhedral).
    #[arg(long, global = true, value_name = "PAIRS")]
    max_piece_pairs: Option<u64>,
    /// Stop after this many seconds of wall-clock time without an answer: one line naming
    /// the input file and this flag on stderr, exit 2 (default: no limit). Bounds every
    /// subcommand, whatever it is computing.
    #[arg(long, global = true, value_name = "SECONDS", value_parser = crate::io::flags::positive_seconds)]
    time_limit: Option<std::time::Duration>,
}

impl InputLimits {
    /// Makes the limits the process's (the readers consult them).
    fn install(&self) {
        crate::exact::set_max_digits(self.max_digits);
        crate::exact::set_max_grid_bits(self.max_grid_bits.max(1));
        let limits = Limits {
            max_input_bytes: self.max_input_bytes,
            max_piece_pairs: self.max_piece_pairs.map(|n| n.max(1)),
        };
        match LIMITS.lock() {
            Ok(mut l) => *l = limits,
            Err(poisoned) => *poisoned.into_inner() = limits,
        }
    }
}

#[derive(Subcommand, Debug)]
enum Command {
    /// One split (or all splits) of an assembly by a single translation.
    Partition(partition::PartitionArgs),
    /// A full disassembly sequence, and the number of assembly trees.
    Sequence(sequence::SequenceArgs),
    /// An SVG picture: the assembly, and the circle of directions with its cells and free arcs.
    Render(render::RenderArgs),
    /// The AND/OR graph of all assembly sequences of a relational model (Homem de Mello & Sanderson).
    Andor(andor::AndorArgs),
    /// The cone of local translations left by planar contacts (SOLVE, Appendix I).
    Cone(cone::ConeArgs),
    /// Our numbers beside the paper's: Tables 2 and 3, Figure 22.
    Reproduce(reproduce::ReproduceArgs),
    /// How often float kernels give wrong answers on degenerate contacts (exact is the oracle).
    Compare(compare::CompareArgs),
    /// Generated assemblies: planar (walls, random degenerate families) as JSON, voxel puzzles
    /// (polycubes, six-piece burrs) as OBJ.
    Generate(generate::GenerateArgs),
    /// How the NDBG grows with the assembly: sizes, times and fitted exponents beside the papers' bounds.
    Scaling(scaling::ScalingArgs),
    /// The central hyperplane arrangement of a set of rows: lineality space, rays, faces and
    /// their sign vectors, f-vector.
    Arrangement(arrangement::ArrangementArgs),
    /// The 3-SAT → planar partitioning reduction: generate, verify, measure.
    Gadget(gadget::GadgetArgs),
}

/// Runs the command line on `args` (including the program name).
pub fn run<I, T>(args: I) -> Result<Outcome, Error>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                print_out(&e.to_string())?;
                return Ok(Outcome::Yes);
            }
            return Err(Error::new(clap_one_line(&e.to_string())));
        }
    };
    cli.limits.install();
    if let Some(limit) = cli.limits.time_limit {
        start_watchdog(limit);
    }
    match cli.command {
        Command::Partition(a) => partition::run(&a),
        Command::Sequence(a) => sequence::run(&a),
        Command::Render(a) => render::run(&a),
        Command::Andor(a) => andor::run(a),
        Command::Cone(a) => cone::run(a),
        Command::Reproduce(a) => reproduce::run(a),
        Command::Compare(a) => compare::run(&a),
        Command::Generate(a) => generate::run(&a),
        Command::Scaling(a) => scaling::run(&a),
        Command::Arrangement(args) => arrangement::run(&args),
        Command::Gadget(a) => gadget::run(&a),
    }
}

/// Prints to stdout; a closed pipe (`apart … | head`) ends the output quietly.
pub fn print_out(text: &str) -> Result<(), Error> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(Error::new(format!("cannot write to stdout: {e}"))),
    }
}

/// Prints an answer as pretty JSON when `json`, as text otherwise
/// ([`crate::io::answers::json_or_text`]).
pub fn print_answer(
    json: bool,
    value: impl FnOnce() -> serde_json::Value,
    text: impl FnOnce() -> String,
) -> Result<(), Error> {
    print_out(&crate::io::answers::json_or_text(json, value, text))
}

/// Writes `text` to `path`, or to stdout when `path` is `-`.
pub fn write_output(path: &Path, text: &str) -> Result<(), Error> {
    if path == Path::new("-") {
        print_out(text)
    } else {
        std::fs::write(path, text).map_err(|e| Error::file(path, format!("cannot write: {e}")))
    }
}

/// A clap error (several lines: the problem, the usage, a hint) as one line.
fn clap_one_line(text: &str) -> String {
    let lines: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    lines.join("; ")
}

/// The input files read so far (the time limit's message names the first).
static INPUTS: std::sync::Mutex<Vec<std::path::PathBuf>> = std::sync::Mutex::new(Vec::new());

/// The `--time-limit` watchdog: a thread that sleeps until the limit and then ends the
/// process with exit code 2 and one line on stderr naming the input file and the flag.
///
/// A thread rather than checks in the planners' loops, so that the bound holds in every
/// computation (arrangements, searches, SAT, enumerations) without each having to poll a
/// clock. Output already written stays written (the planners write their answer when it
/// is complete; tables such as `scaling`'s are written row by row), and the exit code
/// says the run did not finish. Only the binary should pass the flag to [`run`] (the
/// watchdog ends the whole process).
fn start_watchdog(limit: std::time::Duration) {
    let _ = std::thread::Builder::new()
        .name("time-limit".into())
        .spawn(move || {
            std::thread::sleep(limit);
            let first = INPUTS
                .lock()
                .ok()
                .and_then(|v| v.first().map(|p| format!("{}: ", p.display())))
                .unwrap_or_default();
            let line = crate::exact::text::one_line(&format!(
                "{first}no answer within the time limit of {} s (stopped; raise --time-limit)",
                crate::io::flags::seconds_text(limit)
            ));
            eprintln!("apart: {line}");
            std::process::exit(2);
        });
}

/// Loads `path` with `read` ([`Loader::text`], [`Loader::model`], …) within the limits of
/// the flags, noting the file for the time limit's message.
pub fn load<T>(
    path: &Path,
    read: impl FnOnce(&Loader, &Path) -> Result<T, LoadError>,
) -> Result<T, Error> {
    if let Ok(mut v) = INPUTS.lock() {
        v.push(path.to_path_buf());
    }
    let limits = LIMITS.lock().map_or_else(|p| *p.into_inner(), |l| *l);
    read(&Loader::new(limits), path).map_err(|e| Error::new(e.to_string()))
}

/// Reads a whole input file as text within `--max-input-bytes` ([`Loader::text`]).
pub fn read_input(path: &Path) -> Result<String, Error> {
    load(path, Loader::text)
}
