//! Two-column CSV tables: `--table` (t_s, steer_deg) and `--kl-schedule` (speed_m_s, kl).
//!
//! One point per line, `a,b`; blank lines and `#` comments (whole-line or trailing) are
//! skipped; a first line that is not numbers is taken as the header. Every problem names
//! the option, the file and the line.

use crate::failure::{usage, Failure};
use fourws_core::inputs::{KL_MAX, KL_TABLE_CAPACITY, SPEED_MAX_M_S};
use fourws_core::scenario::AMPLITUDE_MAX_DEG;
use fourws_core::{KlTable, SteerTable};

/// Most points a `--table` may hold: 1000 s of a trace logged at 1 kHz. The core has no limit
/// (it borrows the points); this one bounds what a wrong file can make the run hold.
pub const STEER_TABLE_POINTS_MAX: usize = 1_000_000;

/// The text of an input file, without the byte-order mark some editors write; `-` reads
/// standard input, for a table or parameters made by another program (once a run: a second `-`
/// is refused, as there is only one stream).
pub fn read_input(path: &str) -> Result<String, String> {
    use std::io::Read as _;
    use std::sync::atomic::{AtomicBool, Ordering};
    static STDIN_TAKEN: AtomicBool = AtomicBool::new(false);
    let mut text = if path != "-" {
        std::fs::read_to_string(path).map_err(|e| io_reason(&e))?
    } else if STDIN_TAKEN.swap(true, Ordering::Relaxed) {
        return Err("standard input is already read by another option: only one input can be -".into());
    } else {
        let mut text = String::new();
        std::io::stdin().read_to_string(&mut text).map_err(|e| io_reason(&e))?;
        text
    };
    if text.starts_with('\u{feff}') {
        text.drain(..'\u{feff}'.len_utf8());
    }
    Ok(text)
}

/// An I/O error in words, without the "(os error N)" tail.
pub fn io_reason(e: &std::io::Error) -> String {
    use std::io::ErrorKind::*;
    match e.kind() {
        NotFound => "no such file".to_string(),
        PermissionDenied => "permission denied".to_string(),
        InvalidData => "not UTF-8 text".to_string(),
        IsADirectory => "is a directory".to_string(),
        AlreadyExists | NotADirectory => "a file stands where the path needs a directory".to_string(),
        _ => {
            let s = e.to_string();
            match s.find(" (os error") {
                Some(i) => s[..i].to_string(),
                None => s,
            }
        }
    }
}

/// One column of a table: its name and allowed range.
struct Column {
    name: &'static str,
    min: f64,
    max: f64,
}

/// Reads `(line, a, b)` rows, checking each value against its column's range.
fn read_rows(
    flag: &str,
    path: &str,
    cols: [Column; 2],
    capacity: usize,
) -> Result<Vec<(f64, f64)>, Failure> {
    let err = |m: String| usage(format!("{flag} {path}: {m}"));
    let text = read_input(path).map_err(err)?;
    let mut rows: Vec<(f64, f64)> = Vec::new();
    let mut seen_line = false;
    for (i, raw) in text.lines().enumerate() {
        let n = i + 1;
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let first = !seen_line;
        seen_line = true;
        if fields.len() != 2 {
            return Err(err(format!(
                "line {n}: expected 2 columns {},{}, found {}",
                cols[0].name,
                cols[1].name,
                fields.len()
            )));
        }
        let parsed: Vec<Option<f64>> = fields.iter().map(|f| crate::numfmt::parse(f).ok()).collect();
        if first && parsed.iter().all(Option::is_none) {
            continue; // header
        }
        let mut point = [0.0; 2];
        for (k, col) in cols.iter().enumerate() {
            let x = match parsed[k] {
                Some(x) if x.is_finite() => x,
                _ => {
                    return Err(err(format!(
                        "line {n}: {} \"{}\" is not a finite number",
                        col.name, fields[k]
                    )))
                }
            };
            if !(col.min..=col.max).contains(&x) {
                return Err(err(format!(
                    "line {n}: {} {} is outside the allowed range {}",
                    col.name,
                    fields[k],
                    crate::numfmt::range(col.min, col.max)
                )));
            }
            point[k] = x;
        }
        if let Some(&(prev, _)) = rows.last() {
            if point[0] <= prev {
                return Err(err(format!(
                    "line {n}: {} must increase strictly from row to row",
                    cols[0].name
                )));
            }
        }
        rows.push((point[0], point[1]));
        if rows.len() > capacity {
            return Err(err(format!("line {n}: more than {capacity} points")));
        }
    }
    if rows.is_empty() {
        return Err(err(format!(
            "no data: expected lines {},{}",
            cols[0].name, cols[1].name
        )));
    }
    Ok(rows)
}

/// `--table FILE.csv`: the steering table of the `table` scenario. Its points live until the
/// process ends (a run reads one table and uses it to the last step), so the table is `'static`.
pub fn steer_table(path: &str) -> Result<SteerTable<'static>, Failure> {
    let cols = [
        Column {
            name: "t_s",
            min: 0.0,
            max: 1.0e6,
        },
        Column {
            name: "steer_deg",
            min: -AMPLITUDE_MAX_DEG,
            max: AMPLITUDE_MAX_DEG,
        },
    ];
    let rows: &'static [(f64, f64)] = read_rows("--table", path, cols, STEER_TABLE_POINTS_MAX)?.leak();
    SteerTable::new(rows).map_err(|e| usage(format!("--table {path}: {e}")))
}

/// `--kl-schedule FILE.csv`: a Kl(u) table.
pub fn kl_table(path: &str) -> Result<KlTable, Failure> {
    let cols = [
        Column {
            name: "speed_m_s",
            min: 0.0,
            max: SPEED_MAX_M_S,
        },
        Column {
            name: "kl",
            min: -KL_MAX,
            max: KL_MAX,
        },
    ];
    // "zero-sideslip", "ZeroSideslip": a misspelt law, not a file that is missing.
    let letters: String = path.chars().filter(char::is_ascii_alphabetic).collect();
    if letters.eq_ignore_ascii_case("zerosideslip") && !std::path::Path::new(path).exists() {
        return Err(usage(format!(
            "--kl-schedule {path}: no such file; did you mean zero_sideslip (the law, spelt with an underscore)?"
        )));
    }
    let rows = read_rows("--kl-schedule", path, cols, KL_TABLE_CAPACITY)?;
    KlTable::new(&rows).map_err(|e| usage(format!("--kl-schedule {path}: {e}")))
}
