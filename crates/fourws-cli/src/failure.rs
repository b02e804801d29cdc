//! How a command fails: every failure is one line on stderr and an exit status.
//!
//! * 2 — bad command line or input file ([`Failure::Usage`]),
//! * 1 — the run itself failed: the state became non-finite, no steady state was found, the
//!   output could not be written ([`Failure::Run`]),
//! * 0 — the reader of our output went away (`fourws simulate | head -1`): not an error, so
//!   we stop quietly ([`Failure::Quiet`]).

use std::io::{self, Write};

/// A failed command.
#[derive(Debug)]
pub enum Failure {
    /// Bad input: exit status 2.
    Usage(String),
    /// The computation or the output failed: exit status 1.
    Run(String),
    /// The output pipe was closed by its reader: exit status 0, nothing printed.
    Quiet,
}

/// Shorthand for a [`Failure::Usage`].
pub fn usage(message: impl Into<String>) -> Failure {
    Failure::Usage(message.into())
}

impl Failure {
    /// The exit status.
    pub fn status(&self) -> u8 {
        match self {
            Failure::Usage(_) => 2,
            Failure::Run(_) => 1,
            Failure::Quiet => 0,
        }
    }

    /// Prints the one-line message (if any) on stderr and returns the exit status.
    pub fn report(&self) -> u8 {
        let message = match self {
            Failure::Usage(m) | Failure::Run(m) => m,
            Failure::Quiet => return 0,
        };
        // A closed stderr must not turn into a panic: ignore the write's result.
        let _ = writeln!(io::stderr().lock(), "error: {}", one_line(message));
        self.status()
    }
}

impl From<io::Error> for Failure {
    fn from(e: io::Error) -> Self {
        if e.kind() == io::ErrorKind::BrokenPipe {
            Failure::Quiet
        } else {
            Failure::Run(format!("cannot write the output: {}", crate::tables::io_reason(&e)))
        }
    }
}

/// Ends the process at once after an output write failed inside a running simulation (whose
/// per-sample callback cannot return an error): quietly with 0 on a closed pipe, else with 1.
pub fn exit_on_write_error(e: io::Error) -> ! {
    std::process::exit(Failure::from(e).report() as i32)
}

/// Longest word of a message shown whole: a longer one is a value echoed from the input (a
/// table cell, an option's value) and is cut, so that a bad 100 kB line is not printed back.
const WORD_MAX: usize = 240;

/// Messages are promised to be one line: fold any newline a library put in; cut echoed words
/// longer than [`WORD_MAX`] characters.
fn one_line(m: &str) -> String {
    m.split(['\n', '\r'])
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
        .split(' ')
        .map(|w| match w.char_indices().nth(WORD_MAX) {
            Some((cut, _)) => format!("{}… ({} characters)", &w[..cut], w.chars().count()),
            None => w.to_string(),
        })
        .collect::<Vec<_>>()
        .join(" ")
}
