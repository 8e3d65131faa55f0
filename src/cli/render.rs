//! `apart render FILE -o out.svg [--kernel K]`: the assembly, and the circle of directions with
//! its cells and free arcs.

use super::{Error, KernelChoice, Outcome, write_output};
use crate::exact::{Kernel, Kernel3};
use crate::geom2::Assembly2;
use crate::geom3::Assembly3;
use crate::io::load::{Loader, Model};
use crate::io::svg;
use crate::plan::{TranslationNdbg2, TranslationNdbg3};
use std::path::PathBuf;

/// Arguments of `apart render`.
#[derive(clap::Args, Debug)]
pub struct RenderArgs {
    /// The assembly: planar JSON, polyhedral JSON or OBJ.
    pub file: PathBuf,
    /// The SVG file to write (`-` for stdout).
    #[arg(short, long)]
    pub output: PathBuf,
    /// The kernel whose arrangement is drawn.
    #[arg(long, value_enum, default_value_t = KernelChoice::Exact)]
    pub kernel: KernelChoice,
    /// Draw at most this many splits as rings inside the circle.
    #[arg(long, default_value_t = 8)]
    pub max_splits: usize,
}

fn draw2<K: Kernel>(asm: &Assembly2, args: &RenderArgs) -> Result<String, Error> {
    let ndbg = TranslationNdbg2::<K>::new(asm).map_err(|e| Error::file(&args.file, e))?;
    svg::planar::planar(asm, &ndbg, &args.file, args.max_splits)
        .map_err(|e| Error::file(&args.file, e))
}

fn draw3<K: Kernel3>(asm: &Assembly3, args: &RenderArgs) -> Result<String, Error> {
    let ndbg = TranslationNdbg3::<K>::new(asm).map_err(|e| Error::file(&args.file, e))?;
    Ok(svg::spatial::spatial(
        asm,
        &ndbg,
        &args.file,
        args.max_splits,
    ))
}

/// Runs `apart render`.
pub fn run(args: &RenderArgs) -> Result<Outcome, Error> {
    let svg = match super::load(&args.file, Loader::model)? {
        Model::Planar(asm) => {
            crate::with_kernel!(args.kernel, asm.fits_exact_i64(), draw2, &asm, args)?
        }
        Model::Polyhedral(asm) => {
            crate::with_kernel!(args.kernel, asm.fits_exact_i64(), draw3, &asm, args)?
        }
    };
    write_output(&args.output, &svg)?;
    Ok(Outcome::Yes)
}
