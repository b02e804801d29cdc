//! Property and fuzz tests of everything in the core that reads outside data (feature `serde`):
//!
//! * `Params` from JSON text (what the page and the CLI exchange): token soups of JSON-like
//!   text and arbitrary key/value lists never panic; a list is accepted exactly when every key
//!   is a field, given once, with a value of the right type; an unknown key is rejected with an
//!   error that names it; accepted values arrive unchanged; `validate` then rejects an
//!   out-of-range value naming a field that was given.
//! * `Params::set`, `set_option`, `get` and the option/preset/scenario name parsers with
//!   arbitrary names and values.
//! * `SteerTable::new` and `KlTable::new` with arbitrary point lists: never panic, accept
//!   exactly the valid lists (1 to capacity points, first column strictly increasing, every
//!   value finite and in range) and reject the others with an error naming the table.
//!
//! Fixed case counts and seed, no persistence file: the file runs in about a second.

use fourws_core::error::Error;
use fourws_core::inputs::{KL_MAX, KL_TABLE_CAPACITY, SPEED_MAX_M_S};
use fourws_core::params::{spec_of, OPTION_SPECS};
use fourws_core::scenario::{SteerTable, AMPLITUDE_MAX_DEG};
use fourws_core::{AeroModel, EngineModel, KlTable, Params, Preset, ScenarioKind, TyreModel, PARAM_SPECS};
use proptest::prelude::*;
use proptest::test_runner::{Config as ProptestConfig, RngSeed};

fn config(cases: u32) -> ProptestConfig {
    let default = ProptestConfig::default();
    let rng_seed = match default.rng_seed {
        RngSeed::Random => RngSeed::Fixed(0x7061_7273_6572_7321),
        fixed => fixed,
    };
    ProptestConfig { cases, failure_persistence: None, max_shrink_iters: 512, max_shrink_time: 20_000, rng_seed, ..default }
}

fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => any::<f64>(),
        2 => prop::sample::select(vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.0, -0.0, f64::MAX, f64::MIN, 5e-324, 1e300]),
        3 => -1.0e6..1.0e6f64,
    ]
}

fn numeric_names() -> Vec<&'static str> {
    PARAM_SPECS.iter().map(|s| s.name).collect()
}

fn option_names() -> Vec<&'static str> {
    OPTION_SPECS.iter().map(|(n, _)| *n).collect()
}

/// Keys: real fields, options, near misses (case, a letter off, a prefix) and arbitrary text.
fn key() -> impl Strategy<Value = String> {
    let names = numeric_names();
    prop_oneof![
        5 => prop::sample::select(names.clone()).prop_map(str::to_string),
        2 => prop::sample::select(option_names()).prop_map(str::to_string),
        1 => prop::sample::select(names.clone()).prop_map(|n| n.to_uppercase()),
        1 => prop::sample::select(names.clone()).prop_map(|n| n[..n.len() - 1].to_string()),
        1 => prop::sample::select(names).prop_map(|n| format!("{n}_")),
        1 => "[a-z_]{0,12}",
        1 => "\\PC{0,8}",
    ]
}

/// A JSON value as text, and what type it is.
#[derive(Debug, Clone)]
enum Json {
    /// A number that is a finite f64 (the text and its value).
    Number(String, f64),
    /// A number too large for f64.
    Huge(String),
    Text(String),
    Other(String),
}

impl Json {
    fn text(&self) -> String {
        match self {
            Json::Number(t, _) | Json::Huge(t) | Json::Other(t) => t.clone(),
            Json::Text(s) => serde_json::to_string(s).expect("a string serialises"),
        }
    }
}

fn json_value() -> impl Strategy<Value = Json> {
    let option_values: Vec<&'static str> = OPTION_SPECS.iter().flat_map(|(_, v)| v.iter().copied()).collect();
    prop_oneof![
        4 => any_f64().prop_filter("finite", |x| x.is_finite()).prop_map(|x| Json::Number(format!("{x:?}"), x)),
        2 => any::<i64>().prop_map(|i| Json::Number(i.to_string(), i as f64)),
        1 => prop::sample::select(vec!["1e400", "-1e999", "123456789e310"]).prop_map(|t| Json::Huge(t.to_string())),
        3 => prop::sample::select(option_values).prop_map(|s| Json::Text(s.to_string())),
        1 => "\\PC{0,10}".prop_map(Json::Text),
        1 => prop::sample::select(vec!["null", "true", "false", "[]", "[1, 2]", "{}", "{\"h_m\": 0.3}", "\"0.3\""])
            .prop_map(|t| Json::Other(t.to_string())),
    ]
}

/// Why a key/value entry makes the whole object unacceptable, if it does.
fn entry_problem(key: &str, value: &Json, seen: &[&str]) -> Option<&'static str> {
    let numeric = spec_of(key).is_some();
    let option = OPTION_SPECS.iter().find(|(n, _)| *n == key);
    if !numeric && option.is_none() {
        return Some("unknown");
    }
    if seen.contains(&key) {
        return Some("duplicate");
    }
    match (numeric, option, value) {
        (true, _, Json::Number(..)) => None,
        (_, Some((_, allowed)), Json::Text(s)) if allowed.contains(&s.as_str()) => None,
        _ => Some("type"),
    }
}

fn catch<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).map_err(|p| {
        p.downcast_ref::<String>().cloned().or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string())).unwrap_or_default()
    })
}

proptest! {
    #![proptest_config(config(2000))]

    /// Token soups: anything between valid objects and garbage.
    #[test]
    fn params_from_json_like_text_never_panics(tokens in prop::collection::vec(prop_oneof![
        3 => prop::sample::select(vec!["{", "}", "[", "]", ":", ",", " ", "\n", "\"", "null", "true", "-", "e", ".", "0", "1e999", "NaN", "\\u0000", "\u{feff}"]).prop_map(str::to_string),
        3 => key().prop_map(|k| serde_json::to_string(&k).unwrap()),
        2 => json_value().prop_map(|v| v.text()),
        1 => "\\PC{0,6}",
    ], 0..40)) {
        let text: String = tokens.concat();
        let parsed = catch(|| serde_json::from_str::<Params>(&text).map(|p| (p, p.validate())));
        prop_assert!(parsed.is_ok(), "serde_json::from_str::<Params> panicked on {text:?}: {}", parsed.unwrap_err());
        if let Ok(Ok((p, _))) = parsed {
            // Whatever was accepted serialises and reads back to the same set.
            let back: Params = serde_json::from_str(&serde_json::to_string(&p).unwrap()).unwrap();
            prop_assert_eq!(back.values().map(f64::to_bits), p.values().map(f64::to_bits));
        }
    }

    /// Objects of arbitrary entries (in text order, duplicates allowed).
    #[test]
    fn params_from_key_value_lists_accept_exactly_the_valid_ones(entries in prop::collection::vec((key(), json_value()), 0..12)) {
        let text = format!(
            "{{{}}}",
            entries.iter().map(|(k, v)| format!("{}: {}", serde_json::to_string(k).unwrap(), v.text())).collect::<Vec<_>>().join(", ")
        );
        let mut seen: Vec<&str> = Vec::new();
        let mut first_problem = None;
        for (k, v) in &entries {
            if let Some(why) = entry_problem(k, v, &seen) {
                first_problem.get_or_insert((k.as_str(), why));
            }
            seen.push(k);
        }
        let parsed = catch(|| serde_json::from_str::<Params>(&text));
        prop_assert!(parsed.is_ok(), "from_str panicked on {text}");
        match (parsed.unwrap(), first_problem) {
            (Ok(p), None) => {
                for (k, v) in &entries {
                    if let (Some(got), Json::Number(_, want)) = (p.get(k), v) {
                        let tol = 4.0 * f64::EPSILON * want.abs();
                        prop_assert!((got - want).abs() <= tol, "{k}: {want} arrived as {got} from {text}");
                    }
                    if let (Some(got), Json::Text(want)) = (p.option(k), v) {
                        prop_assert_eq!(got, want.as_str());
                    }
                }
                let given: Vec<&str> = entries.iter().map(|(k, _)| k.as_str()).collect();
                match p.validate() {
                    Ok(()) => {}
                    Err(Error::ParamOutOfRange { name, .. }) => {
                        prop_assert!(given.contains(&name), "validate names {name}, which {text} did not set");
                    }
                    Err(Error::ParamConstraint { name, .. }) => prop_assert!(spec_of(name).is_some(), "{name}"),
                    Err(e) => prop_assert!(false, "validate returned {e:?}"),
                }
            }
            (Ok(_), Some((k, why))) => prop_assert!(false, "accepted {text} although {k:?} is {why}"),
            (Err(e), None) => prop_assert!(false, "rejected the valid {text}: {e}"),
            (Err(e), Some((k, why))) => {
                let msg = e.to_string();
                if why == "unknown" {
                    prop_assert!(
                        msg.contains("unknown field") && msg.contains(k),
                        "the unknown key {k:?} of {text} is not named: {msg}"
                    );
                }
                if why == "duplicate" {
                    prop_assert!(msg.contains("duplicate field") && msg.contains(k), "duplicate {k:?} not named: {msg}");
                }
            }
        }
    }

    #[test]
    fn params_set_get_and_names_never_panic(name in key(), value in any_f64(), text in "\\PC{0,12}") {
        let mut p = Params::paper();
        let before = p;
        let spec = spec_of(&name);
        match p.set(&name, value) {
            Ok(()) => {
                let s = spec.expect("set accepted an unknown name");
                prop_assert!(value.is_finite() && value >= s.min && value <= s.max, "{name} accepted {value}");
                prop_assert_eq!(p.get(&name).map(f64::to_bits), Some(value.to_bits()));
            }
            Err(Error::UnknownParameter) => prop_assert!(spec.is_none()),
            Err(e @ Error::ParamOutOfRange { .. }) => {
                prop_assert!(e.to_string().contains(name.as_str()), "{e}");
                prop_assert_eq!(p, before, "a rejected set changed the parameters");
            }
            Err(e) => prop_assert!(false, "set returned {e:?}"),
        }
        prop_assert_eq!(p.get(&name).is_some(), spec.is_some());
        let mut q = Params::paper();
        match q.set_option(&name, &text) {
            Ok(()) => prop_assert_eq!(q.option(&name), Some(text.as_str())),
            Err(Error::BadOption { name: n, allowed }) => {
                prop_assert_eq!(n, name.as_str());
                prop_assert!(!allowed.split(", ").any(|a| a == text));
            }
            Err(Error::UnknownParameter) => prop_assert!(q.option(&name).is_none()),
            Err(e) => prop_assert!(false, "set_option returned {e:?}"),
        }
        for s in [name.as_str(), text.as_str()] {
            if let Some(t) = TyreModel::from_name(s) { prop_assert_eq!(t.name(), s); }
            if let Some(a) = AeroModel::from_name(s) { prop_assert_eq!(a.name(), s); }
            if let Some(e) = EngineModel::from_name(s) { prop_assert_eq!(e.name(), s); }
            if let Some(pr) = Preset::from_name(s) { prop_assert_eq!(pr.name(), s); }
            if let Some(k) = ScenarioKind::from_name(s) { prop_assert_eq!(k.name(), s); }
        }
    }
}

/// Point lists: in range, out of range, non-finite, sorted or not, empty to `capacity` + 8 long.
fn points(x_max: f64, y_max: f64, capacity: usize) -> impl Strategy<Value = Vec<(f64, f64)>> {
    let x = prop_oneof![4 => 0.0..=x_max, 1 => any_f64()];
    let y = prop_oneof![4 => -y_max..=y_max, 1 => any_f64()];
    (prop::collection::vec((x, y), 0..=capacity + 8), any::<bool>()).prop_map(|(mut pts, sort)| {
        if sort {
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        pts
    })
}

/// What the constructors must accept.
fn valid(pts: &[(f64, f64)], x_max: f64, y_max: f64, capacity: usize) -> bool {
    let in_range = |v: f64, lo: f64, hi: f64| v.is_finite() && v >= lo && v <= hi;
    (1..=capacity).contains(&pts.len())
        && pts.iter().all(|&(x, y)| in_range(x, 0.0, x_max) && in_range(y, -y_max, y_max))
        && pts.windows(2).all(|w| w[1].0 > w[0].0)
}

fn table_error_named(e: &Error) -> bool {
    let msg = e.to_string();
    match *e {
        Error::BadTable { name, reason } => msg.contains(name) && msg.contains(reason),
        Error::InputOutOfRange { name, .. } => name.contains("table") && msg.contains(name),
        _ => false,
    }
}

proptest! {
    #![proptest_config(config(3000))]

    #[test]
    fn steer_tables_accept_exactly_the_valid_point_lists(pts in points(1.0e6, AMPLITUDE_MAX_DEG, 200)) {
        // A steer table borrows its points and has no capacity of its own.
        let want = valid(&pts, 1.0e6, AMPLITUDE_MAX_DEG, usize::MAX);
        match catch(|| SteerTable::new(&pts)) {
            Err(m) => prop_assert!(false, "SteerTable::new panicked on {pts:?}: {m}"),
            Ok(Ok(t)) => {
                prop_assert!(want, "accepted {pts:?}");
                prop_assert_eq!(t.points(), &pts[..]);
            }
            Ok(Err(e)) => {
                prop_assert!(!want, "rejected the valid {pts:?}: {e}");
                prop_assert!(table_error_named(&e), "error does not name the table: {e:?}");
            }
        }
    }

    #[test]
    fn kl_tables_accept_exactly_the_valid_point_lists(pts in points(SPEED_MAX_M_S, KL_MAX, KL_TABLE_CAPACITY), u in any_f64()) {
        let want = valid(&pts, SPEED_MAX_M_S, KL_MAX, KL_TABLE_CAPACITY);
        match catch(|| KlTable::new(&pts)) {
            Err(m) => prop_assert!(false, "KlTable::new panicked on {pts:?}: {m}"),
            Ok(Ok(t)) => {
                prop_assert!(want, "accepted {pts:?}");
                prop_assert_eq!(t.points().collect::<Vec<_>>(), pts.clone());
                // Interpolation at any speed (NaN included) stays within the table's values.
                let k = catch(|| t.at(u));
                prop_assert!(k.is_ok(), "KlTable::at({u}) panicked on {pts:?}");
                let k = k.unwrap();
                let (lo, hi) = pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| (lo.min(p.1), hi.max(p.1)));
                prop_assert!(k >= lo && k <= hi, "Kl({u}) = {k} outside [{lo}, {hi}] for {pts:?}");
            }
            Ok(Err(e)) => {
                prop_assert!(!want, "rejected the valid {pts:?}: {e}");
                prop_assert!(table_error_named(&e), "error does not name the table: {e:?}");
            }
        }
    }
}
