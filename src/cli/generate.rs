//! `apart generate wall|random …`: the planar assemblies the benches and experiments use,
//! written in the planar JSON format (exact coordinates).

use super::{Error, Outcome, write_output};
use crate::families::{bounded_random, bounded_wall};
use crate::io::assembly2_text;
use std::path::PathBuf;

/// Arguments of `apart generate`.
#[derive(clap::Args, Debug)]
pub struct GenerateArgs {
    #[command(subcommand)]
    what: What,
    /// Output file (`-` for stdout).
    #[arg(short, long, default_value = "-", global = true)]
    output: PathBuf,
}

#[derive(clap::Subcommand, Debug)]
enum What {
    /// A running-bond brick wall (every brick touching its neighbours).
    Wall {
        /// Courses of bricks.
        #[arg(long)]
        rows: usize,
        /// Bricks per course.
        #[arg(long)]
        cols: usize,
    },
    /// A random degenerate assembly on an integer grid (shared edges, tight slots).
    Random {
        /// rectangles, polyominoes, triangles or mixed.
        #[arg(long, default_value = "mixed")]
        family: String,
        /// Number of parts.
        #[arg(long, default_value_t = 8)]
        parts: usize,
        /// Seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Rotate by an exact Pythagorean rotation and translate by fractions.
        #[arg(long)]
        rotate: bool,
        /// Decimal coordinates (scale 1/10 or 1/100, decimal translation).
        #[arg(long)]
        decimal: bool,
    },
}

/// Runs `apart generate`.
pub fn run(args: &GenerateArgs) -> Result<Outcome, Error> {
    let g = match &args.what {
        What::Wall { rows, cols } => bounded_wall(*rows, *cols),
        What::Random {
            family,
            parts,
            seed,
            rotate,
            decimal,
        } => bounded_random(family, *parts, *seed, *rotate, *decimal),
    }
    .map_err(|e| Error::new(e.to_string()))?;
    let asm = g
        .assembly()
        .map_err(|e| Error::new(format!("generate: {e}")))?;
    write_output(&args.output, &assembly2_text(&asm))?;
    Ok(Outcome::Yes)
}
