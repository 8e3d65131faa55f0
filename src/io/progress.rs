//! Progress bars on stderr for long computations (indicatif): the one part of `io` that
//! writes to a terminal, and only when stderr is one and the caller did not ask for quiet.
//! [`Bars`] shows the progress of an experiment or a planner
//! ([`crate::experiments::Progress`]) as one bar per stage.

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
