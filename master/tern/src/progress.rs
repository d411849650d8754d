//! A progress bar on a terminal, as an observer of rows.

use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;

use tern_master::observer::{Column, Observer, ObserverError};
use tern_master::time::Ticks;

/// Shows simulated time against the stop time (when stderr is a terminal and not quiet).
/// Ctrl-C and SIGTERM are handled by the run itself (`Simulation::with_interrupt`).
#[derive(Debug)]
pub struct Progress {
    bar: Option<ProgressBar>,
    start: f64,
    stop: f64,
}

impl Progress {
    /// A bar for a run from `start` to `stop` seconds.
    pub fn new(start: f64, stop: f64, quiet: bool) -> Self {
        let bar = (!quiet && std::io::stderr().is_terminal()).then(|| {
            let b = ProgressBar::new(1000);
            b.set_style(
                ProgressStyle::with_template("{spinner} [{elapsed_precise}] {wide_bar} {msg} (eta {eta})")
                    .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            b
        });
        Progress { bar, start, stop }
    }
}

impl Observer for Progress {
    fn start(&mut self, _columns: &[Column]) -> Result<(), ObserverError> {
        Ok(())
    }
    fn row(&mut self, time: Ticks, _values: &[f64]) -> Result<(), ObserverError> {
        if let Some(b) = &self.bar {
            let t = time.as_secs_f64();
            let frac = if self.stop > self.start {
                (t - self.start) / (self.stop - self.start)
            } else {
                1.0
            };
            b.set_position((frac.clamp(0.0, 1.0) * 1000.0) as u64);
            b.set_message(format!("t = {t:.3} s of {} s", self.stop));
        }
        Ok(())
    }
    fn finish(&mut self, _error: Option<&str>) -> Result<(), ObserverError> {
        if let Some(b) = self.bar.take() {
            b.finish_and_clear();
        }
        Ok(())
    }
}
