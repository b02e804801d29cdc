//! CSV text of samples, shared by the CLI and the page's export so both print the same bytes.
//!
//! Header: the channel names, comma-separated. Values: Rust's shortest round-trip form
//! (`{:?}`), so every f64 reads back bit-exactly; an infinite radius prints `inf`.

use crate::channels::{Sample, CHANNELS};
use core::fmt::{self, Write};

/// Writes the header line (with `\n`).
pub fn write_header<W: Write>(w: &mut W) -> fmt::Result {
    for (i, c) in CHANNELS.iter().enumerate() {
        if i > 0 {
            w.write_char(',')?;
        }
        w.write_str(c.name)?;
    }
    w.write_char('\n')
}

/// Writes one sample as a line (with `\n`).
pub fn write_row<W: Write>(w: &mut W, s: &Sample) -> fmt::Result {
    write_row_with(w, s, Shortest)
}

/// [`write_row`] with every value written as `num(x)` displays it: for a caller that formats
/// numbers its own way (the wasm adapter, through JS) and must print the same bytes.
pub fn write_row_with<W: Write, N: fmt::Display>(w: &mut W, s: &Sample, num: impl Fn(f64) -> N) -> fmt::Result {
    for (i, x) in s.iter().enumerate() {
        if i > 0 {
            w.write_char(',')?;
        }
        write!(w, "{}", num(*x))?;
    }
    w.write_char('\n')
}

/// Displays an f64 as the CSV does: Rust's shortest round-trip form, `{:?}`.
#[derive(Debug, Clone, Copy)]
pub struct Shortest(pub f64);

impl fmt::Display for Shortest {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:?}", self.0)
    }
}
