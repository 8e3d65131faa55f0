//! Helpers shared by the subcommands: kernel labels, the translation NDBGs with progress
//! bars, progress bars; the flag values' readers are [`crate::io::flags`].

use super::{Error, KernelChoice};
use crate::exact::{Kernel, Kernel3};
use crate::geom2::Assembly2;
use crate::geom3::Assembly3;
use crate::plan::{TranslationNdbg2, TranslationNdbg3};
use std::path::Path;

/// The name of a kernel choice for a model, as printed.
pub fn kernel_label(choice: KernelChoice, fits_i64: bool) -> &'static str {
    crate::exact::KernelChoice::from(choice).label(fits_i64)
}

/// Kernel `K` as an answer prints it, with `label` its text form ([`kernel_label`]).
pub fn kernel<K: Kernel>(label: &str) -> crate::io::answers::Kernel<'_> {
    crate::io::answers::Kernel {
        label,
        name: K::NAME,
        exact: K::EXACT,
    }
}

/// The planar NDBG of `asm` on kernel `K`, with a progress bar over the pairs of pieces.
pub fn ndbg2<K: Kernel>(
    asm: &Assembly2,
    quiet: bool,
    file: &Path,
) -> Result<TranslationNdbg2<K>, Error> {
    let progress = Progress::new(quiet, "blocked arcs");
    let ndbg = TranslationNdbg2::<K>::with_progress(asm, &mut |d, t| progress.update(d, t))
        .map_err(|e| Error::file(file, e))?;
    progress.finish();
    Ok(ndbg)
}

/// The spatial NDBG of `asm` on kernel `K`, with a progress bar over the pairs of pieces
/// (and the stage `phase` once they are done, if given).
pub fn ndbg3<K: Kernel3>(
    asm: &Assembly3,
    quiet: bool,
    file: &Path,
    phase: Option<&'static str>,
) -> Result<TranslationNdbg3<K>, Error> {
    let progress = Progress::new(quiet, "blocked regions");
    let ndbg = TranslationNdbg3::<K>::with_progress(asm, &mut |d, t| {
        progress.update(d, t);
        if let Some(p) = phase.filter(|_| d == t) {
            progress.phase(p);
        }
    })
    .map_err(|e| Error::file(file, e))?;
    progress.finish();
    Ok(ndbg)
}

/// A progress bar on stderr (drawn only when stderr is a terminal and not quiet).
pub struct Progress {
    bar: Option<indicatif::ProgressBar>,
}

impl Progress {
    /// A bar with a message; hidden when `quiet`.
    pub fn new(quiet: bool, message: &'static str) -> Progress {
        use std::io::IsTerminal;
        if quiet || !std::io::stderr().is_terminal() {
            return Progress { bar: None };
        }
        let bar = indicatif::ProgressBar::new(0);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} ({elapsed})")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar.set_message(message);
        Progress { bar: Some(bar) }
    }

    /// Sets the position and length.
    pub fn update(&self, done: usize, total: usize) {
        if let Some(b) = &self.bar {
            b.set_length(total as u64);
            b.set_position(done as u64);
        }
    }

    /// A new stage whose length is unknown (e.g. the arrangement built once every pair is
    /// done): the message changes and the elapsed time keeps ticking.
    pub fn phase(&self, message: &'static str) {
        if let Some(b) = &self.bar {
            b.set_message(message);
            b.enable_steady_tick(std::time::Duration::from_millis(250));
        }
    }

    /// Removes the bar.
    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

/// The progress of an experiment ([`crate::experiments::Progress`]) as progress bars on
/// stderr: one [`Progress`] bar per stage, none when quiet or not on a terminal.
pub struct Bars {
    quiet: bool,
    bar: Option<(&'static str, Progress)>,
}

impl Bars {
    /// No bar yet (the first stage draws one).
    pub fn new(quiet: bool) -> Bars {
        Bars { quiet, bar: None }
    }
    /// A bar for the stage `name` from the start.
    pub fn with_stage(quiet: bool, name: &'static str) -> Bars {
        Bars {
            quiet,
            bar: Some((name, Progress::new(quiet, name))),
        }
    }
    /// The name of the current stage.
    pub fn current(&self) -> Option<&'static str> {
        self.bar.as_ref().map(|b| b.0)
    }
}

impl crate::experiments::Progress for Bars {
    fn stage(&mut self, name: &'static str) {
        if let Some((_, b)) = &self.bar {
            b.finish();
        }
        self.bar = Some((name, Progress::new(self.quiet, name)));
    }
    fn update(&mut self, done: usize, total: usize) {
        if let Some((_, b)) = &self.bar {
            b.update(done, total);
        }
    }
    fn finish(&mut self) {
        if let Some((_, b)) = &self.bar {
            b.finish();
        }
    }
}
