//! Where samples go: CSV or JSON, to stdout or `--out FILE`, streamed row by row through a
//! `BufWriter` (a run never holds its samples in memory).
//!
//! CSV is `fourws_core::csv` — the same header and row text as the page's export, byte for
//! byte. JSON is one object, a sample per line:
//! `{"channels":[{"name","unit","doc"},...],"samples":[[...],...],"summary":{...}}`, each value
//! printed exactly as in the CSV (shortest round-trip form) except that non-finite values
//! (the radius `inf` of straight running) are `null`, which JSON can hold. A failed run's object
//! ends with its `"warnings"` (the summary's, up to the failure) and `"error"` instead of
//! `"summary"`.

use crate::failure::Failure;
use fourws_core::{csv, Sample, CHANNELS};
use std::fmt::Write as _;
use std::io::{self, BufWriter, Write};

/// Output format of `simulate`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Comma-separated, header line first.
    Csv,
    /// One JSON object.
    Json,
}

/// Opens stdout (`None`) or creates `path`, buffered.
pub fn open(path: Option<&str>) -> Result<BufWriter<Box<dyn Write>>, Failure> {
    let inner: Box<dyn Write> = match path {
        None | Some("-") => Box::new(io::stdout().lock()),
        // Exit status 1, as for any output that cannot be written (the README's list).
        Some(p) => Box::new(std::fs::File::create(p).map_err(|e| {
            Failure::Run(format!(
                "--out {p}: cannot create the file: {}",
                crate::tables::io_reason(&e)
            ))
        })?),
    };
    Ok(BufWriter::with_capacity(1 << 16, inner))
}

/// Whether `out` (the `--out` path) names the same existing file as `input`: writing would
/// destroy an input of the run.
pub fn same_file(out: &str, input: &str) -> bool {
    match (std::fs::canonicalize(out), std::fs::canonicalize(input)) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

/// Writes `text` to stdout (help, listings, reports); a closed pipe ends quietly.
pub fn print(text: &str) -> Result<(), Failure> {
    let mut out = io::stdout().lock();
    out.write_all(text.as_bytes())?;
    out.flush()?;
    Ok(())
}

/// A stream of samples in one format.
pub struct Sink {
    out: BufWriter<Box<dyn Write>>,
    format: Format,
    line: String,
    rows: u64,
}

fn fmt_err(_: std::fmt::Error) -> io::Error {
    io::Error::other("formatting failed")
}

impl Sink {
    /// Starts the stream: the CSV header, or the JSON object up to its sample array.
    pub fn start(out: BufWriter<Box<dyn Write>>, format: Format) -> io::Result<Sink> {
        let mut sink = Sink {
            out,
            format,
            line: String::with_capacity(1024),
            rows: 0,
        };
        match format {
            Format::Csv => csv::write_header(&mut sink.line).map_err(fmt_err)?,
            Format::Json => {
                let channels = serde_json::to_string(&CHANNELS[..]).map_err(io::Error::other)?;
                write!(sink.line, "{{\"channels\":{channels},\n\"samples\":[").map_err(fmt_err)?;
            }
        }
        sink.out.write_all(sink.line.as_bytes())?;
        Ok(sink)
    }

    /// Writes one sample.
    pub fn sample(&mut self, s: &Sample) -> io::Result<()> {
        self.line.clear();
        match self.format {
            Format::Csv => csv::write_row(&mut self.line, s).map_err(fmt_err)?,
            Format::Json => {
                self.line
                    .push_str(if self.rows == 0 { "\n[" } else { ",\n[" });
                for (i, x) in s.iter().enumerate() {
                    if i > 0 {
                        self.line.push(',');
                    }
                    if x.is_finite() {
                        write!(self.line, "{x:?}").map_err(fmt_err)?;
                    } else {
                        self.line.push_str("null");
                    }
                }
                self.line.push(']');
            }
        }
        self.rows += 1;
        self.out.write_all(self.line.as_bytes())
    }

    /// Samples written so far.
    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// Ends the stream (the JSON object with its `summary`) and flushes it.
    pub fn finish<S: serde::Serialize>(mut self, summary: &S) -> io::Result<()> {
        if self.format == Format::Json {
            let summary = serde_json::to_string(summary).map_err(io::Error::other)?;
            write!(self.out, "\n],\n\"summary\":{summary}}}\n")?;
        }
        self.out.flush()
    }

    /// Ends the stream of a failed run: the CSV rows up to the failure stay as they are; the
    /// JSON object is closed with the run's `warnings` and an `"error"` in place of the
    /// `summary`, so that it still parses and says what the run did before it failed.
    pub fn abandon(&mut self, error: &str, warnings: &[String]) -> io::Result<()> {
        if self.format == Format::Json {
            let error = serde_json::to_string(error).map_err(io::Error::other)?;
            let warnings = serde_json::to_string(warnings).map_err(io::Error::other)?;
            write!(self.out, "\n],\n\"warnings\":{warnings},\n\"error\":{error}}}\n")?;
        }
        self.out.flush()
    }
}
