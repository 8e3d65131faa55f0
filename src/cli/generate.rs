//! `apart generate wall|random …`: the planar assemblies the benches and experiments use,
//! written in the planar JSON format (exact coordinates); `apart generate sticks …`: the
//! SGAL stick maze with round pins of N segments; `apart generate polycube|burr …`: voxel
//! puzzles (one `o` per part, one `g` unit cube per voxel) — both written as OBJ.

use super::{Error, Outcome, write_output};
use crate::families::sticks::{Circle, StickMaze};
use crate::families::{
    BoundsError, Generated, VoxelBoundsError, VoxelPuzzle, bounded_burr, bounded_polycube,
    bounded_random, bounded_wall,
};
use crate::geom3::Assembly3;
use crate::io::{assembly2_text, write_obj};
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
    /// The SGAL stick maze (Fogel & Halperin's benchmark: 18 square sticks with round pins),
    /// its pins tessellated by N segments, as OBJ. N = 4, 8, 16, 32 are SGAL's
    /// stick_maze_N files, vertex for vertex.
    Sticks {
        /// Segments of each pin's circle (3 to 256).
        #[arg(long)]
        segments: usize,
        /// Keep every pin (no split); without it, PART_15 lacks one pin and slides out
        /// along +y.
        #[arg(long)]
        interlocked: bool,
        /// Pin vertices exactly on their circles (rational points of one denominator),
        /// instead of SGAL's doubles rounded to 15 significant digits.
        #[arg(long)]
        exact_circle: bool,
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
        What::Sticks {
            segments,
            interlocked,
            exact_circle,
        } => {
            let circle = if *exact_circle {
                Circle::Rational
            } else {
                Circle::Sgal
            };
            let maze = StickMaze::new(*segments, *interlocked, circle)
                .map_err(|e| Error::new(e.to_string()))?;
            sticks_obj(&maze)?
        }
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

/// A voxel puzzle as OBJ (its name as the first comment line).
fn voxels(v: Result<VoxelPuzzle, VoxelBoundsError>) -> Result<String, Error> {
    let v = v.map_err(|e| Error::new(e.to_string()))?;
    write_obj(&v.name, &v.parts_input()).map_err(|e| Error::new(format!("generate: {e}")))
}

/// The planar JSON of a generated planar assembly, after validating it.
fn planar(g: Result<Generated, BoundsError>) -> Result<String, Error> {
    let asm = g
        .map_err(|e| Error::new(e.to_string()))?
        .assembly()
        .map_err(|e| Error::new(format!("generate: {e}")))?;
    Ok(assembly2_text(&asm))
}

/// The OBJ text of a stick maze, after checking that it is a valid assembly.
fn sticks_obj(maze: &StickMaze) -> Result<String, Error> {
    let parts = maze.parts();
    Assembly3::new(None, parts.clone()).map_err(|e| Error::new(format!("generate sticks: {e}")))?;
    let numbers = match maze.circle {
        Circle::Sgal => "SGAL's doubles rounded to 15 significant digits",
        Circle::Rational => "exactly on their circles (rational points)",
    };
    let comment = format!(
        "{}\nthe SGAL stick maze (Fogel & Halperin; efifogel/sgal, LGPL-2.1), {}: \
         round pins of {} segments, {numbers}",
        maze.command(),
        if maze.interlocked {
            "interlocked"
        } else {
            "separable"
        },
        maze.segments
    );
    write_obj(&comment, &parts).map_err(|e| Error::new(format!("generate sticks: {e}")))
}
