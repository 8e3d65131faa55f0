//! `apart render FILE -o out.svg [--kernel K]`: the assembly, and the circle of directions with
//! its cells and free arcs.

use super::{Error, KernelChoice, Outcome, write_output};
use crate::exact::{Kernel, Kernel3};
use crate::geom2::Assembly2;
use crate::geom3::Assembly3;
use crate::io::answers::Kernel as Printed;
use crate::io::answers::translation::{Build, Question, ask};
use crate::io::load::Loader;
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

impl Question for RenderArgs {
    type Answer = Result<String, Error>;
    fn planar<K: Kernel>(
        &self,
        asm: &Assembly2,
        ndbg: &TranslationNdbg2<K>,
        _: Printed,
    ) -> Result<String, Error> {
        svg::planar::planar(asm, ndbg, &self.file, self.max_splits)
            .map_err(|e| Error::file(&self.file, e))
    }
    fn spatial<K: Kernel3>(
        &self,
        asm: &Assembly3,
        ndbg: &TranslationNdbg3<K>,
        _: Printed,
    ) -> Result<String, Error> {
        Ok(svg::spatial::spatial(
            asm,
            ndbg,
            &self.file,
            self.max_splits,
        ))
    }
}

/// Runs `apart render`.
pub fn run(args: &RenderArgs) -> Result<Outcome, Error> {
    let model = super::load(&args.file, Loader::model)?;
    let build = Build {
        kernel: args.kernel,
        quiet: true,
        phase: None,
    };
    let svg = ask(&model, build, args).map_err(|e| Error::file(&args.file, e))??;
    write_output(&args.output, &svg)?;
    Ok(Outcome::Yes)
}
