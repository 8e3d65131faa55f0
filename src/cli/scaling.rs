//! `apart scaling [--dim 2|3] [--motion translation|infinitesimal] [--family F] [--json]`: how
//! the NDBG grows with the assembly ([`crate::experiments::scaling`], printed by
//! [`crate::io::experiments::scaling`]).

use super::{Error, Outcome};
use crate::experiments::scaling::{ScalingSettings, run as measure};
use crate::io::experiments::scaling::{report_json, report_text, scaling_error, space};

/// Arguments of `apart scaling`.
#[derive(clap::Args, Debug)]
pub struct ScalingArgs {
    /// Dimension: 2 (planar, S¹) or 3 (polyhedral, S²).
    #[arg(long, default_value_t = 2)]
    pub dim: u8,
    /// Family: 2D `wall` or a random family (rectangles, polyominoes, triangles, mixed); 3D
    /// `stack`, `slab`, `wall` (brick wall) or `boxes` (random box grids).
    #[arg(long, default_value = "wall")]
    pub family: String,
    /// Largest number of parts (2D).
    #[arg(long, default_value_t = 1000)]
    pub max_parts: usize,
    /// Repetitions per size (the median is reported).
    #[arg(long, default_value_t = 3)]
    pub repeat: usize,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// `translation` (default: `--dim` picks S¹ or S²) or `infinitesimal` (the arrangement of
    /// point-plane constraints on S⁵ against their number c; families `points`, `faces`,
    /// `random`).
    #[arg(long, default_value = "translation")]
    pub motion: String,
    /// Largest number of point-plane constraints (`--motion infinitesimal`).
    #[arg(long, default_value_t = 24)]
    pub max_rows: usize,
    /// Enumerate the faces (f-vector, cells) only up to this many (`--motion infinitesimal`).
    #[arg(long, default_value_t = 3_000_000)]
    pub max_faces: usize,
}

impl ScalingArgs {
    fn settings(&self) -> Result<ScalingSettings, Error> {
        Ok(ScalingSettings {
            space: space(&self.motion, self.dim).map_err(|e| Error::new(e.to_string()))?,
            family: self.family.clone(),
            max_parts: self.max_parts,
            repeat: self.repeat,
            max_rows: self.max_rows,
            max_faces: self.max_faces,
        })
    }
}

/// Runs `apart scaling`.
pub fn run(args: &ScalingArgs) -> Result<Outcome, Error> {
    let report = measure(&args.settings()?).map_err(|e| Error::new(scaling_error(&e)))?;
    super::print_answer(args.json, || report_json(&report), || report_text(&report))?;
    Ok(Outcome::Yes)
}
