//! `fourws params`: every parameter of a preset (after `--params`, `--set`, ...) as the pretty
//! JSON that `--params` reads back bit-exactly, or as a table with units, ranges and meaning.

use crate::args::{self, Flag};
use crate::failure::Failure;
use crate::numfmt::range;
use crate::{help, output, vehicle};
use fourws_core::params::OPTION_SPECS;
use fourws_core::PARAM_SPECS;

/// The options of `fourws params`.
pub fn flags() -> Vec<Flag> {
    let mut f = vehicle::flags();
    f.push(
        Flag::new("Output", "--format", "FMT", "json = a JSON object of every field, the input format of --params; text = a table of every field with value, unit, allowed range, paper symbol and meaning")
            .allowed("one of json, text")
            .default("json"),
    );
    f
}

/// Significant digits of the text table's values.
const TEXT_DIGITS: usize = 7;

/// `fourws params ARGS`.
pub fn command(argv: &[String]) -> Result<(), Failure> {
    let args = args::parse("params", argv, flags())?;
    if args.help {
        return output::print(&help::command_help("params", args.flags()));
    }
    let v = vehicle::build(&args)?;
    let text = args
        .choice("--format", &[("json", false), ("text", true)])?
        .unwrap_or(false);
    if !text {
        return output::print(&format!("{}\n", vehicle::to_json(&v.params)?));
    }
    let mut rows: Vec<[String; 6]> =
        vec![["name", "value", "unit", "allowed", "symbol", "meaning"].map(str::to_string)];
    for (spec, value) in PARAM_SPECS.iter().zip(v.params.values()) {
        rows.push([
            spec.name.to_string(),
            // A table for reading: the damped preset's computed dampings printed 16 digits
            // ("4870.043596552294"); the JSON keeps every digit for --params.
            crate::numfmt::sig(value, TEXT_DIGITS),
            spec.unit.to_string(),
            range(spec.min, spec.max),
            spec.symbol.to_string(),
            spec.doc.trim().to_string(),
        ]);
    }
    for (name, allowed) in OPTION_SPECS {
        rows.push([
            name.to_string(),
            v.params.option(name).unwrap_or("").to_string(),
            "-".to_string(),
            allowed.join(", "),
            String::new(),
            "model option (--tyre, --aero, --engine)".to_string(),
        ]);
    }
    let mut widths = [0usize; 5];
    for row in &rows {
        for (w, cell) in widths.iter_mut().zip(row.iter()) {
            *w = (*w).max(cell.chars().count());
        }
    }
    let mut out =
        format!(
        "Parameters of preset {} (units as in the table: SI but for kW and rpm; values to {TEXT_DIGITS} significant digits; `fourws params` prints them in full as JSON for --params)\n",
        v.origin()
    );
    for row in &rows {
        let mut line = String::new();
        for (k, cell) in row.iter().enumerate() {
            line.push_str(cell);
            if k < 5 {
                let pad = widths[k] + 2 - cell.chars().count();
                line.push_str(&" ".repeat(pad));
            }
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    output::print(&out)
}
