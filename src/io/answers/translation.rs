//! The runs of `partition`, `sequence` and `render` on a loaded model (Wilson & Latombe
//! 1994, Sections 3–4): its translation NDBG — blocked arcs on S¹ for a planar assembly,
//! blocked regions and their arrangement on S² for a polyhedral one — on the kernel that the
//! kernel flag and the model's size pick ([`with_kernel!`](crate::with_kernel)), built once
//! with a progress bar over the pairs of pieces, and handed to a [`Question`].

use super::{Describe, Kernel as Printed};
use crate::exact::{Kernel, Kernel3, KernelChoice, KernelError};
use crate::geom2::Assembly2;
use crate::geom3::Assembly3;
use crate::io::load::Model;
use crate::io::progress::Progress;
use crate::plan::{TranslationNdbg2, TranslationNdbg3};

/// What is asked of the translation NDBG of a model.
pub trait Question {
    /// The answer (typically a `Result` of the question's own error).
    type Answer;
    /// The answer for a planar assembly and its NDBG on kernel `K`, printed as `kernel`.
    fn planar<K: Kernel>(
        &self,
        asm: &Assembly2,
        ndbg: &TranslationNdbg2<K>,
        kernel: Printed<'_>,
    ) -> Self::Answer;
    /// The answer for a polyhedral assembly and its NDBG on kernel `K`, printed as `kernel`.
    fn spatial<K: Kernel3>(
        &self,
        asm: &Assembly3,
        ndbg: &TranslationNdbg3<K>,
        kernel: Printed<'_>,
    ) -> Self::Answer;
}

/// A question that asks the same of a planar and a polyhedral NDBG: only what
/// [`Describe`] says of its splits and motions, with the part names (`partition` and
/// `sequence`); every such question is a [`Question`].
pub trait Describing {
    /// The answer.
    type Answer;
    /// The answer for an NDBG, its part names and its kernel as printed.
    fn describe<N: Describe>(
        &self,
        ndbg: &N,
        names: &[String],
        kernel: Printed<'_>,
    ) -> Self::Answer;
}

impl<D: Describing> Question for D {
    type Answer = D::Answer;
    fn planar<K: Kernel>(
        &self,
        a: &Assembly2,
        n: &TranslationNdbg2<K>,
        k: Printed<'_>,
    ) -> D::Answer {
        self.describe(n, &a.names(), k)
    }
    fn spatial<K: Kernel3>(
        &self,
        a: &Assembly3,
        n: &TranslationNdbg3<K>,
        k: Printed<'_>,
    ) -> D::Answer {
        self.describe(n, &a.names(), k)
    }
}

/// How the NDBG is built: the kernel asked for, and its progress bar on stderr.
#[derive(Clone, Copy, Debug)]
pub struct Build {
    /// The kernel flag (the table resolves it with the model's size).
    pub kernel: KernelChoice,
    /// No progress bar.
    pub quiet: bool,
    /// For a polyhedral model, the stage shown once every pair of pieces is done (the
    /// arrangement on S² is built then), if any.
    pub phase: Option<&'static str>,
}

/// Builds the translation NDBG of `model` as `build` says and asks `question` of it.
///
/// # Errors
/// [`KernelError`] when a coordinate does not fit the chosen float kernel.
pub fn ask<Q: Question>(
    model: &Model,
    build: Build,
    question: &Q,
) -> Result<Q::Answer, KernelError> {
    let on = On { build, question };
    match model {
        Model::Planar(a) => {
            crate::with_kernel!(build.kernel, a.fits_exact_i64(), On::planar, &on, a)
        }
        Model::Polyhedral(a) => {
            crate::with_kernel!(build.kernel, a.fits_exact_i64(), On::spatial, &on, a)
        }
    }
}

/// A question with how its NDBG is built (the functions the kernel table picks between).
struct On<'a, Q> {
    build: Build,
    question: &'a Q,
}

impl<Q: Question> On<'_, Q> {
    fn printed<K: Kernel>(&self, fits_i64: bool) -> Printed<'static> {
        Printed {
            label: self.build.kernel.label(fits_i64),
            name: K::NAME,
            exact: K::EXACT,
        }
    }

    fn planar<K: Kernel>(&self, asm: &Assembly2) -> Result<Q::Answer, KernelError> {
        let progress = Progress::new(self.build.quiet, "blocked arcs");
        let ndbg = TranslationNdbg2::<K>::with_progress(asm, &mut |d, t| progress.update(d, t))?;
        progress.finish();
        let kernel = self.printed::<K>(asm.fits_exact_i64());
        Ok(self.question.planar(asm, &ndbg, kernel))
    }

    fn spatial<K: Kernel3>(&self, asm: &Assembly3) -> Result<Q::Answer, KernelError> {
        let progress = Progress::new(self.build.quiet, "blocked regions");
        let ndbg = TranslationNdbg3::<K>::with_progress(asm, &mut |d, t| {
            progress.update(d, t);
            if let Some(p) = self.build.phase.filter(|_| d == t) {
                progress.phase(p);
            }
        })?;
        progress.finish();
        let kernel = self.printed::<K>(asm.fits_exact_i64());
        Ok(self.question.spatial(asm, &ndbg, kernel))
    }
}
