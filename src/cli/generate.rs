//! `apart generate wall|random …`: the planar assemblies the benches and experiments use,
//! written in the planar JSON format (exact coordinates); `apart generate polycube|burr …`:
//! voxel puzzles, written as OBJ (one `o` per part, one `g` unit cube per voxel).

use super::{Error, Outcome, write_output};
use crate::families::{
    BoundsError, Generated, VoxelBoundsError, VoxelPuzzle, bounded_burr, bounded_polycube,
    bounded_random, bounded_wall,
};
use crate::io::{assembly2_text, obj_text};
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
    /// A random partition of the n×n×n cube into connected polycubes (OBJ, one cube a piece).
    Polycube {
        /// Cubes per side (2 to 10).
        #[arg(long)]
        n: usize,
        /// Number of pieces (2 to n³).
        #[arg(long, default_value_t = 3)]
        pieces: usize,
        /// Seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
    },
    /// A six-piece burr of 2×2×6 sticks (OBJ, one cube a piece): a named design, or random
    /// notches from --seed.
    Burr {
        /// key, core-z or hollow (without it: random notches from --seed).
        #[arg(long)]
        design: Option<String>,
        /// Seed of the random notches.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Percentage of contested cubes left empty in a random design.
        #[arg(long, default_value_t = 0)]
        holes: u32,
    },
}

/// Runs `apart generate`.
pub fn run(args: &GenerateArgs) -> Result<Outcome, Error> {
    let text = match &args.what {
        What::Wall { rows, cols } => planar(bounded_wall(*rows, *cols))?,
        What::Random {
            family,
            parts,
            seed,
            rotate,
            decimal,
        } => planar(bounded_random(family, *parts, *seed, *rotate, *decimal))?,
        What::Polycube { n, pieces, seed } => voxels(bounded_polycube(*n, *pieces, *seed))?,
        What::Burr {
            design,
            seed,
            holes,
        } => voxels(bounded_burr(design.as_deref(), *seed, *holes))?,
    };
    write_output(&args.output, &text)?;
    Ok(Outcome::Yes)
}

/// A planar generator's assembly as planar JSON.
fn planar(g: Result<Generated, BoundsError>) -> Result<String, Error> {
    let g = g.map_err(|e| Error::new(e.to_string()))?;
    let asm = g
        .assembly()
        .map_err(|e| Error::new(format!("generate: {e}")))?;
    Ok(assembly2_text(&asm))
}

/// A voxel puzzle as OBJ (its name as the first comment line).
fn voxels(v: Result<VoxelPuzzle, VoxelBoundsError>) -> Result<String, Error> {
    let v = v.map_err(|e| Error::new(e.to_string()))?;
    Ok(obj_text(&v.name, &v.parts_input()))
}
