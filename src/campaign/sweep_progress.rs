//! How a sweep reports its runs as they finish: a progress bar on a terminal (runs
//! done, failed, rate, ETA), one line per run on stderr otherwise (a log file, a Slurm
//! job's output), or nothing with `--quiet`.

use std::io::IsTerminal;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};

/// The reporter of one sweep.
pub struct SweepProgress {
    mode: Mode,
    total: usize,
    finished: usize,
    failed: usize,
    start: Instant,
}

enum Mode {
    Bar(ProgressBar),
    Lines,
    Silent,
}

impl SweepProgress {
    /// A reporter for `total` pending runs: a bar when `show` and stderr is a terminal,
    /// lines when `show` and it is not, else silent.
    pub fn new(show: bool, total: usize) -> Self {
        let mode = match (show, std::io::stderr().is_terminal()) {
            (false, _) => Mode::Silent,
            (true, true) => {
                let bar = ProgressBar::new(total as u64);
                bar.set_style(
                    ProgressStyle::with_template(
                        "{bar:40} {pos}/{len} runs  {msg}  {per_sec}  {elapsed} eta {eta}",
                    )
                    .expect("valid template"),
                );
                bar.set_message("0 failed");
                Mode::Bar(bar)
            }
            (true, false) => Mode::Lines,
        };
        Self {
            mode,
            total,
            finished: 0,
            failed: 0,
            start: Instant::now(),
        }
    }

    /// One run finished: `Ok` with its simulation time, or its error.
    pub fn finished(&mut self, run: &str, result: &Result<f64, String>) {
        self.finished += 1;
        if result.is_err() {
            self.failed += 1;
        }
        match &self.mode {
            Mode::Silent => {}
            Mode::Bar(bar) => {
                bar.set_message(format!("{} failed", self.failed));
                bar.inc(1);
            }
            Mode::Lines => eprintln!("{}", self.line(run, result)),
        }
    }

    /// `[ 3/24] r00002 completed (1.20 s simulating); 1 failed, 0.85 runs/s, eta 25 s`.
    fn line(&self, run: &str, result: &Result<f64, String>) -> String {
        let width = self.total.to_string().len();
        let what = match result {
            Ok(seconds) => format!("completed ({seconds:.2} s simulating)"),
            Err(message) => format!("FAILED: {message}"),
        };
        let elapsed = self.start.elapsed().as_secs_f64();
        let rate = self.finished as f64 / elapsed.max(1e-9);
        let eta = (self.total - self.finished) as f64 / rate;
        format!(
            "[{:>width$}/{}] {run} {what}; {} failed, {rate:.2} runs/s, eta {:.0} s",
            self.finished, self.total, self.failed, eta
        )
    }

    /// Clears the bar.
    pub fn finish(self) {
        if let Mode::Bar(bar) = self.mode {
            bar.finish_and_clear();
        }
    }
}
