//! The vehicle a command runs: `--preset` as the base, then `--params FILE.json`, then each
//! `--set NAME=VALUE`, then `--tyre`, `--aero`, `--engine`. Each value is range-checked where it
//! is read; the rules between parameters (`Params::validate`) are checked once, on the result,
//! so the order of the settings never matters.
//!
//! A parameter file is a JSON object of `Params` fields, exactly what `fourws params` prints;
//! keys it leaves out keep the preset's values, unknown keys are rejected with their line.

use crate::args::{Flag, Parsed};
use crate::failure::{usage, Failure};
use fourws_core::params::{spec_of, OPTION_SPECS};
use fourws_core::{AeroModel, EngineModel, Params, Preset, TyreModel};
use serde_json::Value;

/// Help section of these options.
pub const GROUP: &str = "Vehicle";

/// The parameters and where they came from.
#[derive(Debug, Clone)]
pub struct Vehicle {
    /// The checked parameter set.
    pub params: Params,
    /// The base preset.
    pub preset: Preset,
    /// The `--params` file, if any.
    pub params_file: Option<String>,
    /// The `--set NAME=VALUE` assignments, as given.
    pub sets: Vec<String>,
    /// The laws chosen by flag, as given (`--tyre saturate`).
    pub laws: Vec<String>,
}

/// Where a run's vehicle came from, as the JSON outputs (`simulate`'s summary, `steady`'s report)
/// name it.
#[derive(serde::Serialize)]
pub struct VehicleSummary<'a> {
    preset: &'static str,
    params_file: Option<&'a str>,
    /// The `--set` assignments, in order (empty: none).
    set: &'a [String],
    tyre_model: &'static str,
    aero_model: &'static str,
    engine_model: &'static str,
}

impl Vehicle {
    /// Where the vehicle came from, for a one-line report: `paper`, `paper + car.json`,
    /// `damped + --set h_m=0.3`, `paper + --tyre saturate`.
    pub fn origin(&self) -> String {
        let mut o = self.preset.name().to_string();
        if let Some(f) = &self.params_file {
            o += " + ";
            o += if f == "-" { "standard input" } else { f };
        }
        for s in &self.sets {
            o += &format!(" + --set {s}");
        }
        for l in &self.laws {
            o += &format!(" + {l}");
        }
        o
    }

    /// Whether the parameters are exactly the preset's.
    pub fn is_preset(&self) -> bool {
        self.params == self.preset.params()
    }

    /// Refuses the engine law where no engine torque acts (`context` says where it does),
    /// whether it came from `--engine` or `--set engine_model=…`; a `--params` file is a whole
    /// car and may name one.
    pub fn engine_law_only_with(&self, args: &Parsed, applies: bool, context: &str) -> Result<(), Failure> {
        args.only_with("--engine", applies, context)?;
        match self.sets.iter().find(|s| set_name(s) == Some("engine_model")) {
            Some(s) if !applies => Err(usage(format!("--set {s} applies only to {context}"))),
            _ => Ok(()),
        }
    }

    /// The vehicle as the JSON summaries name it.
    pub fn summary(&self) -> VehicleSummary<'_> {
        let p = &self.params;
        VehicleSummary {
            preset: self.preset.name(),
            params_file: self.params_file.as_deref(),
            set: &self.sets,
            tyre_model: p.tyre_model.name(),
            aero_model: p.aero_model.name(),
            engine_model: p.engine_model.name(),
        }
    }
}

/// Names of every preset, comma-separated.
fn preset_names() -> String {
    Preset::ALL.map(Preset::name).join(", ")
}

/// [`flags`] for a command in which no engine torque acts (`steady`, `figures`): `--engine` is
/// still parsed, to say where it applies, but not listed.
pub fn flags_without_engine() -> Vec<Flag> {
    flags()
        .into_iter()
        .map(|f| if f.name == "--engine" { f.hidden() } else { f })
        .collect()
}

/// The vehicle options shared by `simulate`, `steady`, `figures` and `params`.
pub fn flags() -> Vec<Flag> {
    vec![
        Flag::new(GROUP, "--preset", "NAME", "base parameter set: paper = Table 1 of the paper, no suspension damping; damped = the same car with roll and pitch damping at ζ ≈ 0.3 (MODEL.md §9)")
            .allowed(format!("one of {}", preset_names()))
            .default("paper"),
        Flag::new(GROUP, "--params", "FILE.json", "parameters from a JSON object as `fourws params` prints it (- reads standard input); keys left out keep the preset's value, unknown keys are an error")
            .allowed("a JSON file"),
        Flag::new(GROUP, "--set", "NAME=VALUE", "set one parameter (any field `fourws params` prints, e.g. --set mass_sprung_kg=1300); repeatable (each parameter once), applied after --params")
            .allowed("NAME=VALUE with NAME a parameter field")
            .repeatable(),
        Flag::new(GROUP, "--tyre", "LAW", "lateral tyre law: paper = cubic −(C1·α − C3·α³), which loses force past its 33° peak; saturate = the cubic held at its peak")
            .allowed(choices(&TYRES))
            .default("the preset's (paper)"),
        Flag::new(GROUP, "--aero", "LAW", "drag law: quadratic = ½ρ·Cx·Ax·u|u|; paper_linear = ½ρ·Cx·Ax·u as eq. (23) prints it")
            .allowed(choices(&AEROS))
            .default("the preset's (quadratic)"),
        Flag::new(GROUP, "--engine", "LAW", "engine torque law of simulate's --mode throttle and track: constant = throttle × engine_torque_nm; curve = the power curve of eqs. (30)–(31)")
            .allowed(choices(&ENGINES))
            .default("the preset's (constant)"),
    ]
}

const TYRES: [(&str, TyreModel); 2] = [
    ("paper", TyreModel::Paper),
    ("saturate", TyreModel::Saturate),
];
const AEROS: [(&str, AeroModel); 2] = [
    ("quadratic", AeroModel::Quadratic),
    ("paper_linear", AeroModel::PaperLinear),
];
const ENGINES: [(&str, EngineModel); 2] = [
    ("constant", EngineModel::Constant),
    ("curve", EngineModel::Curve),
];

fn choices<T>(options: &[(&str, T)]) -> String {
    format!(
        "one of {}",
        options
            .iter()
            .map(|(n, _)| *n)
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// Builds the vehicle from the parsed options.
pub fn build(args: &Parsed) -> Result<Vehicle, Failure> {
    let presets: Vec<(&str, Preset)> = Preset::ALL.iter().map(|p| (p.name(), *p)).collect();
    let preset = args.choice("--preset", &presets)?.unwrap_or(Preset::Paper);
    let mut params = preset.params();
    let params_file = args.text("--params").map(str::to_string);
    if let Some(path) = &params_file {
        params = read_params_file(path, params)?;
    }
    let sets: Vec<String> = args.all("--set").map(str::to_string).collect();
    for (i, assignment) in sets.iter().enumerate() {
        apply_set(&mut params, assignment)?;
        // As a key given twice in a --params file: one of the two values would be dropped unseen.
        if let Some(earlier) = sets[..i].iter().find(|s| set_name(s) == set_name(assignment)) {
            return Err(usage(format!("--set {earlier} and --set {assignment} set the same parameter; give it once")));
        }
    }
    let law_flags = [("--tyre", "tyre_model"), ("--aero", "aero_model"), ("--engine", "engine_model")];
    for (flag, field) in law_flags {
        if let Some(s) = sets.iter().find(|s| set_name(s) == Some(field)) {
            if args.has(flag) {
                return Err(usage(format!(
                    "{flag} and --set {s} cannot be combined: both choose the {}",
                    field.replace('_', " ")
                )));
            }
        }
    }
    let laws: Vec<String> = law_flags
        .iter()
        .filter_map(|(flag, _)| args.text(flag).map(|v| format!("{flag} {v}")))
        .collect();
    if let Some(t) = args.choice("--tyre", &TYRES)? {
        params.tyre_model = t;
    }
    if let Some(a) = args.choice("--aero", &AEROS)? {
        params.aero_model = a;
    }
    if let Some(e) = args.choice("--engine", &ENGINES)? {
        params.engine_model = e;
    }
    params.validate().map_err(|e| {
        // Say where the values came from when more than the file could have set them.
        match (&params_file, sets.is_empty()) {
            (Some(path), true) => usage(format!("--params {path}: {e}")),
            (None, true) => usage(e.to_string()),
            _ => {
                let mut from: Vec<String> = params_file.iter().map(|f| format!("--params {f}")).collect();
                from.extend(sets.iter().map(|s| format!("--set {s}")));
                usage(format!("{e} (with {})", from.join(", ")))
            }
        }
    })?;
    Ok(Vehicle {
        params,
        preset,
        params_file,
        sets,
        laws,
    })
}

/// The parameter a `--set NAME=VALUE` names (`None` without an `=`; `apply_set` refuses those).
fn set_name(assignment: &str) -> Option<&str> {
    assignment.split_once('=').map(|(n, _)| n.trim())
}

/// `--set NAME=VALUE`.
fn apply_set(params: &mut Params, assignment: &str) -> Result<(), Failure> {
    let err = |m: String| usage(format!("--set {assignment}: {m}"));
    let Some((name, value)) = assignment.split_once('=') else {
        return Err(err(
            "expected NAME=VALUE, e.g. --set mass_sprung_kg=1300".into()
        ));
    };
    let (name, value) = (name.trim(), value.trim());
    if let Some(spec) = spec_of(name) {
        if value.is_empty() {
            return Err(err(format!(
                "{name} needs a value after the = (allowed: {} {})",
                crate::numfmt::range(spec.min, spec.max),
                spec.unit
            )));
        }
        let x = match crate::numfmt::parse(value) {
            Ok(x) if x.is_finite() => x,
            _ => {
                return Err(err(format!(
                    "{value} is not a finite number (allowed: {} {})",
                    crate::numfmt::range(spec.min, spec.max),
                    spec.unit
                )))
            }
        };
        params.set(name, x).map_err(|e| err(e.to_string()))?;
    } else if OPTION_SPECS.iter().any(|(n, _)| *n == name) {
        params
            .set_option(name, value)
            .map_err(|e| err(e.to_string()))?;
    } else {
        return Err(err(format!(
            "unknown parameter \"{name}\"{} (fourws params --format text lists them)",
            suggest(name)
        )));
    }
    Ok(())
}

/// `; did you mean "x"?` for a near miss of a parameter name.
fn suggest(name: &str) -> String {
    let names: Vec<&str> = fourws_core::PARAM_SPECS
        .iter()
        .map(|s| s.name)
        .chain(OPTION_SPECS.iter().map(|(n, _)| *n))
        .collect();
    let prefixed = names
        .iter()
        .copied()
        .find(|n| name.len() >= 3 && n.starts_with(name));
    let limit = (name.chars().count() / 4).clamp(1, 3);
    let close = names
        .iter()
        .map(|n| (crate::args::edit_distance(name, n), *n))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, n)| n);
    prefixed
        .or(close)
        .map(|n| format!("; did you mean \"{n}\"?"))
        .unwrap_or_default()
}

/// Reads a parameter file over `base`. Every problem names the file, the field and its line.
/// The rules between parameters are left to the caller, which checks them once everything
/// else on the command line is applied.
pub fn read_params_file(path: &str, base: Params) -> Result<Params, Failure> {
    let err = |m: String| usage(format!("--params {path}: {m}"));
    let text = &crate::tables::read_input(path).map_err(err)?;
    if text.trim().is_empty() {
        return Err(err("the file is empty: expected a JSON object of parameters (as `fourws params` prints)".into()));
    }
    let value: Value = serde_json::from_str(text).map_err(|e| err(json_reason(&e) + &non_finite_hint(text, &e)))?;
    let Value::Object(file) = value else {
        return Err(err(format!(
            "expected a JSON object of parameters (as `fourws params` prints), found {}",
            describe(&value)
        )));
    };
    let Ok(Value::Object(mut merged)) = serde_json::to_value(base) else {
        return Err(Failure::Run(
            "internal error: the parameters do not serialise to a JSON object".into(),
        ));
    };
    // Where each key stands (its byte offset, its line), so that problems are told in file order.
    let mut places: std::collections::HashMap<String, Vec<(usize, usize)>> = std::collections::HashMap::new();
    for (key, offset, line) in top_level_keys(text) {
        places.entry(key).or_default().push((offset, line));
    }
    let mut entries: Vec<(usize, Vec<usize>, &String, &Value)> = file
        .iter()
        .map(|(k, v)| {
            let at = places.get(k).map(Vec::as_slice).unwrap_or_default();
            (at.first().map_or(usize::MAX, |p| p.0), at.iter().map(|p| p.1).collect(), k, v)
        })
        .collect();
    entries.sort_by_key(|e| e.0);
    for (_, lines, key, value) in entries {
        let at = lines
            .first()
            .map(|l| format!(" at line {l}"))
            .unwrap_or_default();
        if lines.len() > 1 {
            let mut list: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
            list.dedup();
            let where_ = if list.len() == 1 { format!("on line {}", list[0]) } else { format!("lines {}", list.join(", ")) };
            return Err(err(format!("field \"{key}\" is given twice ({where_})")));
        }
        if !merged.contains_key(key.as_str()) {
            return Err(err(format!(
                "unknown field \"{key}\"{at}{} (`fourws params` prints every field)",
                suggest(key)
            )));
        }
        check_field(key, value).map_err(|m| err(format!("{m}{at}")))?;
        merged.insert(key.clone(), value.clone());
    }
    serde_json::from_value(Value::Object(merged)).map_err(|e| err(json_reason(&e)))
}

/// Type and range of one field, with a message naming it.
fn check_field(key: &str, value: &Value) -> Result<(), String> {
    if let Some(spec) = spec_of(key) {
        let Some(x) = value.as_f64() else {
            return Err(format!(
                "field \"{key}\" must be a number ({} {}), found {}",
                crate::numfmt::range(spec.min, spec.max),
                spec.unit,
                describe(value)
            ));
        };
        let mut probe = Params::default();
        return probe.set(key, x).map_err(|e| e.to_string());
    }
    if let Some((_, allowed)) = OPTION_SPECS.iter().find(|(n, _)| *n == key) {
        let ok = value.as_str().is_some_and(|s| allowed.contains(&s));
        if !ok {
            return Err(format!(
                "field \"{key}\" is {}, not one of: {}",
                describe(value),
                allowed.join(", ")
            ));
        }
    }
    Ok(())
}

/// The keys of the top-level object of the valid JSON `text`, in order, each with its byte offset
/// and 1-based line, escapes decoded. One pass: a file of many keys is read in linear time.
fn top_level_keys(text: &str) -> Vec<(String, usize, usize)> {
    let bytes = text.as_bytes();
    let (mut keys, mut depth, mut line, mut i) = (Vec::new(), 0usize, 1usize, 0usize);
    while i < bytes.len() {
        match bytes[i] {
            b'\n' => line += 1,
            b'{' | b'[' => depth += 1,
            b'}' | b']' => depth = depth.saturating_sub(1),
            b'"' => {
                let start = i;
                i += 1;
                // A JSON string holds no raw newline; a backslash escapes the byte after it.
                while i < bytes.len() && bytes[i] != b'"' {
                    i += if bytes[i] == b'\\' { 2 } else { 1 };
                }
                let end = (i + 1).min(bytes.len());
                if depth == 1 && text[end..].trim_start().starts_with(':') {
                    if let Ok(key) = serde_json::from_str::<String>(&text[start..end]) {
                        keys.push((key, start, line));
                    }
                }
            }
            _ => {}
        }
        i += 1;
    }
    keys
}

/// A short description of a JSON value for messages.
fn describe(v: &Value) -> String {
    match v {
        Value::Null => "null".into(),
        Value::Bool(b) => b.to_string(),
        Value::Number(n) => n.to_string(),
        Value::String(s) => serde_json::to_string(s).unwrap_or_else(|_| format!("\"{s}\"")),
        Value::Array(_) => "an array".into(),
        Value::Object(_) => "an object".into(),
    }
}

/// What JSON cannot hold, said where serde_json only says what it expected: `NaN`, `Infinity`
/// and numbers past f64's range.
fn non_finite_hint(text: &str, e: &serde_json::Error) -> String {
    const HINT: &str = " (JSON numbers are finite: NaN and Infinity are not JSON, and every parameter is a finite number in its range; `fourws params` lists them)";
    if e.to_string().starts_with("number out of range") {
        return HINT.into();
    }
    let at = text.lines().nth(e.line().saturating_sub(1)).and_then(|l| {
        let col = e.column().saturating_sub(1);
        l.char_indices().nth(col).map(|(i, _)| &l[i..])
    });
    let word = at.map(|a| a.trim_start_matches('-').to_ascii_lowercase()).unwrap_or_default();
    if ["nan", "inf"].iter().any(|w| word.starts_with(w)) {
        HINT.into()
    } else {
        String::new()
    }
}

/// serde_json's message, reworded: quotes instead of backticks, no long "expected one of" list,
/// then the position.
pub fn json_reason(e: &serde_json::Error) -> String {
    let full = e.to_string();
    let mut msg = match full.rfind(" at line ") {
        Some(i) if e.line() > 0 => full[..i].to_string(),
        _ => full,
    };
    if let Some(i) = msg.find(", expected one of") {
        msg.truncate(i);
    }
    let msg = msg.replace('`', "\"");
    if e.line() > 0 {
        format!("{msg} at line {}, column {}", e.line(), e.column())
    } else {
        msg
    }
}

/// Every parameter of `params` as pretty JSON, in declaration order (what `--params` reads).
pub fn to_json(params: &Params) -> Result<String, Failure> {
    serde_json::to_string_pretty(params)
        .map_err(|e| Failure::Run(format!("cannot serialise the parameters: {e}")))
}
