//! The command line: one file per subcommand.
//!
//! Raw flags (clap) are turned into validated settings, the library is called,
//! and the answer is printed. Exit codes: 0 answered yes, 1 answered no,
//! 2 error (bad input, I/O) — see [`Outcome`] and [`Error`].

/// `println!` through [`print_out`] (a closed pipe ends the output quietly instead of
/// panicking); for functions returning `Result<_, Error>`.
macro_rules! outln {
    ($($t:tt)*) => {
        $crate::cli::print_out(&format!("{}\n", format_args!($($t)*)))?
    };
}

/// `print!` through [`print_out`], as [`outln!`].
macro_rules! out {
    ($($t:tt)*) => {
        $crate::cli::print_out(&format!($($t)*))?
    };
}

pub mod andor;
pub mod arrangement;
pub mod common;
mod compare;
pub mod cone;
mod gadget;
mod generate;
mod partition;
pub mod partition_infinitesimal;
mod render;
mod render3;
pub mod reproduce;
mod scaling;
mod scaling3;
mod scaling_inf;
mod sequence;

use clap::{Parser, Subcommand, ValueEnum};
use std::fmt;
use std::path::{Path, PathBuf};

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
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

/// The kernel flag.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum, Default)]
pub enum KernelChoice {
    /// Exact integer arithmetic (machine integers, big integers beyond 2^60): the oracle.
    #[default]
    Exact,
    /// f64 coordinates with adaptive exact predicates (Shewchuk, `robust` crate).
    Robust,
    /// Plain f64 with a relative epsilon of 1e-9.
    Naive,
}

#[derive(Parser, Debug)]
#[command(name = "apart", version, about = "Exact assembly partitioning and sequencing", long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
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
    /// Generated planar assemblies (walls, random degenerate families) as JSON.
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
            return Err(Error::new(e.to_string().trim_end().to_string()));
        }
    };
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

/// Writes `text` to `path`, or to stdout when `path` is `-`.
pub fn write_output(path: &Path, text: &str) -> Result<(), Error> {
    if path == Path::new("-") {
        print_out(text)
    } else {
        std::fs::write(path, text).map_err(|e| Error::file(path, format!("cannot write: {e}")))
    }
}

/// Reads a whole input file.
pub fn read_input(path: &PathBuf) -> Result<String, Error> {
    std::fs::read_to_string(path).map_err(|e| Error::file(path, format!("cannot read: {e}")))
}
