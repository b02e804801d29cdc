//! `--progress`: how far a long run has got, on stderr. A simulated hour at 1 ms takes minutes
//! and writes nothing to a terminal while its output goes to a file: without a word it looks hung.

use std::io::{IsTerminal as _, Write as _};
use std::time::{Duration, Instant};

/// When to report.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum When {
    /// When stderr is a terminal and the samples do not go to the same screen.
    Auto,
    /// Always, also into a pipe or a log file.
    Always,
    /// Never.
    Never,
}

/// The choices of `--progress`.
pub const WHENS: [(&str, When); 3] = [("auto", When::Auto), ("always", When::Always), ("never", When::Never)];

/// Wall time before the first report: a run shorter than this says nothing.
const FIRST_REPORT: Duration = Duration::from_secs(1);
/// Between reports on a terminal (one line, rewritten in place).
const TERMINAL_EVERY: Duration = Duration::from_millis(500);
/// Between reports into a pipe or a file (one line each).
const LOG_EVERY: Duration = Duration::from_secs(5);
/// Samples between looks at the clock (a step costs about 2 µs: a look every ~2 ms).
const CLOCK_EVERY: u64 = 1024;

/// The reporter of one run.
pub struct Progress {
    enabled: bool,
    terminal: bool,
    duration_s: f64,
    start: Instant,
    next_report: Instant,
    samples: u64,
    /// A terminal line is on screen and must be cleared before anything else is written.
    line_shown: bool,
}

impl Progress {
    /// A reporter for a run of `duration_s` simulated seconds whose samples go to a file
    /// (`to_file`) or to stdout.
    pub fn new(when: When, duration_s: f64, to_file: bool) -> Progress {
        let terminal = std::io::stderr().is_terminal();
        // Rows printed on the same screen would be torn by a line rewritten in place.
        let rows_on_screen = !to_file && std::io::stdout().is_terminal();
        let start = Instant::now();
        Progress {
            enabled: match when {
                When::Auto => terminal && !rows_on_screen,
                When::Always => true,
                When::Never => false,
            },
            terminal,
            duration_s,
            start,
            next_report: start + FIRST_REPORT,
            samples: 0,
            line_shown: false,
        }
    }

    /// Called with every sample's time, s.
    pub fn sample(&mut self, t_s: f64) {
        self.samples += 1;
        if !self.enabled || self.samples % CLOCK_EVERY != 0 {
            return;
        }
        let now = Instant::now();
        if now < self.next_report {
            return;
        }
        self.next_report = now + if self.terminal { TERMINAL_EVERY } else { LOG_EVERY };
        let line = report(t_s, self.duration_s, now - self.start);
        let mut err = std::io::stderr().lock();
        if self.terminal {
            // Rewrite the line in place; clear what a longer one left.
            let _ = write!(err, "\r{line}\x1b[K");
            self.line_shown = true;
        } else {
            let _ = writeln!(err, "{line}");
        }
    }

    /// Clears the terminal line, before the run's warnings or error or at its end.
    pub fn clear(&mut self) {
        if self.line_shown {
            let _ = write!(std::io::stderr().lock(), "\r\x1b[K");
            self.line_shown = false;
        }
    }
}

/// "progress: t = 120.0 s of 3600 s (3.3 %), 1 min 10 s so far, about 34 min left".
fn report(t_s: f64, duration_s: f64, elapsed: Duration) -> String {
    let fraction = if duration_s > 0.0 { (t_s / duration_s).clamp(0.0, 1.0) } else { 1.0 };
    let so_far = elapsed.as_secs_f64();
    let left = if fraction > 0.0 { so_far * (1.0 - fraction) / fraction } else { f64::NAN };
    let left = if left.is_finite() { format!("about {} left", span(left)) } else { String::from("time left not known yet") };
    format!(
        "progress: t = {t_s:.1} s of {} s ({:.1} %), {} so far, {left}",
        crate::numfmt::sig(duration_s, 6),
        100.0 * fraction,
        span(so_far),
    )
}

/// A wall-clock span as people say it: "8 s", "3 min 5 s", "2 h 14 min".
fn span(seconds: f64) -> String {
    let s = seconds.max(0.0).round() as u64;
    match s {
        0..=59 => format!("{s} s"),
        60..=3599 => format!("{} min {} s", s / 60, s % 60),
        _ => format!("{} h {} min", s / 3600, (s % 3600) / 60),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spans_read_as_people_say_them() {
        assert_eq!(span(0.4), "0 s");
        assert_eq!(span(59.4), "59 s");
        assert_eq!(span(185.0), "3 min 5 s");
        assert_eq!(span(8040.0), "2 h 14 min");
    }

    #[test]
    fn a_report_gives_the_fraction_and_the_time_left() {
        let r = report(900.0, 3600.0, Duration::from_secs(60));
        assert_eq!(r, "progress: t = 900.0 s of 3600 s (25.0 %), 1 min 0 s so far, about 3 min 0 s left");
        let r = report(0.0, 3600.0, Duration::from_secs(2));
        assert!(r.ends_with("time left not known yet"), "{r}");
    }
}
