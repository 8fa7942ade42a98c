//! A progress line on stderr, drawn only when stderr is a terminal.

use std::io::{IsTerminal, Write};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// Counts finished items, or takes the library's reports ([`ambler::progress::Progress`]), and
/// redraws at most ten times a second.
pub struct Progress {
    label: &'static str,
    total: usize,
    done: AtomicUsize,
    started: Instant,
    last_draw: Mutex<Instant>,
    enabled: bool,
}

impl Progress {
    /// `already` items were finished before (a resumed run).
    pub fn new(label: &'static str, total: usize, already: usize) -> Self {
        Progress {
            label,
            total,
            done: AtomicUsize::new(already),
            started: Instant::now(),
            last_draw: Mutex::new(Instant::now() - Duration::from_secs(1)),
            enabled: std::io::stderr().is_terminal(),
        }
    }

    /// A line for a computation that reports its own progress.
    pub fn reported(label: &'static str) -> Self {
        Progress::new(label, 0, 0)
    }

    pub fn tick(&self) {
        let done = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        self.draw(done as f64, self.total as f64, &format!("{done}/{}", self.total));
    }

    fn draw(&self, done: f64, total: f64, count: &str) {
        if !self.enabled {
            return;
        }
        let Ok(mut last) = self.last_draw.try_lock() else {
            return;
        };
        if last.elapsed() < Duration::from_millis(100) && done < total {
            return;
        }
        *last = Instant::now();
        let frac = (done / total.max(1e-300)).clamp(0.0, 1.0);
        let width = 30;
        let filled = (frac * width as f64) as usize;
        let secs = self.started.elapsed().as_secs_f64();
        let count = if count.is_empty() { String::new() } else { format!("{count} ") };
        eprint!(
            "\r{} [{}{}] {count}({:.0}%) {secs:.1} s",
            self.label,
            "#".repeat(filled),
            " ".repeat(width - filled.min(width)),
            100.0 * frac
        );
        let _ = std::io::stderr().flush();
    }

    /// Clear the line.
    pub fn finish(&self) {
        if self.enabled {
            eprint!("\r{}\r", " ".repeat(70));
            let _ = std::io::stderr().flush();
        }
    }
}

impl ambler::progress::Progress for Progress {
    fn report(&self, done: f64, total: f64) {
        let count = if total == 1.0 { String::new() } else { format!("{done:.0}/{total:.0}") };
        self.draw(done, total, &count);
    }
}
