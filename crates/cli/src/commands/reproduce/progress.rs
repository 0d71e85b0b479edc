//! Progress of `reproduce` on stderr: an indicatif bar when stderr is a terminal, plain lines
//! otherwise (logs, CI, tests).

use core::sync::atomic::{AtomicUsize, Ordering};
use std::io::IsTerminal as _;
use std::time::Instant;

use crate::stdio::errln;
use indicatif::{ProgressBar, ProgressStyle};

/// Reports the steps of the run and, within training, each trained map.
#[derive(Debug)]
pub(super) struct Progress {
    bar: Option<ProgressBar>,
    start: Instant,
    maps_total: AtomicUsize,
    maps_done: AtomicUsize,
}

impl Progress {
    /// A reporter for `steps` steps.
    pub(super) fn new(steps: u64) -> Self {
        let bar = std::io::stderr().is_terminal().then(|| {
            let b = ProgressBar::new(steps);
            if let Ok(style) =
                ProgressStyle::with_template("{elapsed:>4} [{bar:30}] {pos}/{len} {msg}")
            {
                b.set_style(style.progress_chars("=> "));
            }
            b
        });
        Progress {
            bar,
            start: Instant::now(),
            maps_total: AtomicUsize::new(0),
            maps_done: AtomicUsize::new(0),
        }
    }

    /// Starts a step.
    pub(super) fn step(&self, msg: &str) {
        match &self.bar {
            Some(b) => {
                b.set_message(msg.to_owned());
            }
            None => errln!("[{:6.2} s] {msg}", self.start.elapsed().as_secs_f64()),
        }
    }

    /// Ends a step.
    pub(super) fn done(&self) {
        if let Some(b) = &self.bar {
            b.inc(1);
        }
    }

    /// Ends the run.
    pub(super) fn finish(&self) {
        match &self.bar {
            Some(b) => b.finish_and_clear(),
            None => errln!("[{:6.2} s] done", self.start.elapsed().as_secs_f64()),
        }
    }
}

impl fuzzymap_mapping::Progress for Progress {
    fn on_start(&self, maps: usize) {
        self.maps_total.store(maps, Ordering::Relaxed);
        self.maps_done.store(0, Ordering::Relaxed);
    }

    fn on_map_trained(&self, setup: &str, element: fuzzymap_mapping::ElementId) {
        let done = self.maps_done.fetch_add(1, Ordering::Relaxed) + 1;
        let total = self.maps_total.load(Ordering::Relaxed);
        if let Some(b) = &self.bar {
            b.set_message(format!(
                "training the fuzzy maps ({done}/{total}: {setup}/{element})"
            ));
        }
    }
}
