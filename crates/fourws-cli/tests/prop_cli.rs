//! Fuzz tests of the `fourws` binary as users run it: argument vectors built from the real
//! options of each command, plausible and absurd values and plain garbage (including arguments
//! that are not UTF-8), and arbitrary contents for the files that `--params`, `--table` and
//! `--kl-schedule` read (JSON-like soups, CSV-like lines, byte-order marks, CRLF, invalid
//! UTF-8, empty files, directories, missing files).
//!
//! Whatever it is given, the binary must never panic (no "panicked" or "internal error" on
//! stderr, no death by signal), must end within its deadline, must exit 0, 1 or 2, must print
//! exactly one line (`error: …`) on stderr when it fails, nothing on stderr when it succeeds,
//! and a successful `simulate` must print only finite numbers (the turning radius may be ∞).
//!
//! Every simulation is kept tiny (`--duration` ≤ 0.02 s, at most 2·10⁴ steps), and the number
//! of processes is fixed, so the file runs in a few seconds in release mode.

use proptest::prelude::*;
use proptest::test_runner::{Config as ProptestConfig, RngSeed};
use std::ffi::OsString;
use std::io::Read;
use std::os::unix::ffi::OsStringExt;
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

fn config(cases: u32) -> ProptestConfig {
    let default = ProptestConfig::default();
    let rng_seed = match default.rng_seed {
        RngSeed::Random => RngSeed::Fixed(0x636c_6920_6675_7a7a),
        fixed => fixed,
    };
    ProptestConfig { cases, failure_persistence: None, max_shrink_iters: 64, max_shrink_time: 30_000, rng_seed, ..default }
}

/// How long one process may run.
const DEADLINE: Duration = Duration::from_secs(20);

// ----------------------------------------------------------------------------- vocabulary

/// Numbers as people type them, and things that are not numbers.
const NUMBERS: &[&str] = &[
    "0", "-0", "1", "-1", "0.3", "0.5", "2", "5", "10", "20", "40", "60", "61", "100", "1000", "20000", "1e-7", "1e-3", "1e9",
    "1e309", "-1e309", "nan", "NaN", "inf", "-inf", "infinity", "0x10", " 3", "3 ", "1,5", "1_000", "½", "٣", "+2", ".5", "5.",
    "1e", "-", "abc", "", "18446744073709551616",
];

const INPUTS: &[&str] = &["ramp", "saw", "halfsaw", "step", "sine", "constant", "none", "table", "Ramp", "circle"];
const MODES: &[&str] = &["hold", "throttle", "brake", "track", "coast", "HOLD"];
const PRESETS: &[&str] = &["paper", "damped", "sport"];
const TYRES: &[&str] = &["paper", "saturate", "magic"];
const AEROS: &[&str] = &["quadratic", "paper_linear", "linear"];
const ENGINES: &[&str] = &["constant", "curve", "v8"];
const METHODS: &[&str] = &["rk4", "dopri5", "euler"];
const FORMATS: &[&str] = &["csv", "json", "text", "xml"];
const SET_NAMES: &[&str] = &[
    "mass_sprung_kg", "h_m", "k_roll_nm_per_rad", "iz_kgm2", "kinematic_relax_s", "standstill_blend_m_s", "standstill_friction_m_s",
    "u_floor_m_s", "track_tau_s", "engine_torque_nm", "tyre_model", "aero_model", "engine_model", "mass_sprung", "", "=",
];
const GARBAGE: &[&str] = &["stray", "-x", "--", "---", "--=", "=", "--nope", "--speed=", "-h", "--help", "é", "--kl=--1", "--set", "-"];

/// Which files a case may refer to.
#[derive(Debug, Clone, Copy)]
enum FileRef {
    Params,
    Table,
    Kl,
    Missing,
    Directory,
    Out,
}

/// One command-line element.
#[derive(Debug, Clone)]
enum Arg {
    Text(String),
    File(FileRef),
    NotUtf8(Vec<u8>),
}

fn text(s: &str) -> Arg {
    Arg::Text(s.to_string())
}

fn pick(list: &'static [&'static str]) -> BoxedStrategy<String> {
    prop::sample::select(list).prop_map(str::to_string).boxed()
}

fn number() -> BoxedStrategy<String> {
    prop_oneof![
        2 => pick(NUMBERS),
        1 => any::<f64>().prop_map(|x| x.to_string()),
        1 => (-100.0..100.0f64).prop_map(|x| format!("{x}")),
        4 => plausible(),
    ]
    .boxed()
}

/// Values that most options accept.
fn plausible() -> BoxedStrategy<String> {
    prop_oneof![pick(&["0", "0.2", "0.5", "1", "2", "5", "10", "20"]), (0.0..1.0f64).prop_map(|x| format!("{x:.3}"))].boxed()
}

fn file_ref() -> BoxedStrategy<Arg> {
    prop::sample::select(vec![FileRef::Params, FileRef::Table, FileRef::Kl, FileRef::Missing, FileRef::Directory]).prop_map(Arg::File).boxed()
}

/// The value a flag takes: mostly of its own kind, sometimes anything.
fn value_for(flag: &'static str) -> BoxedStrategy<Vec<Arg>> {
    let own: BoxedStrategy<Arg> = match flag {
        "--input" => pick(INPUTS).prop_map(Arg::Text).boxed(),
        "--mode" => pick(MODES).prop_map(Arg::Text).boxed(),
        "--preset" => pick(PRESETS).prop_map(Arg::Text).boxed(),
        "--tyre" => pick(TYRES).prop_map(Arg::Text).boxed(),
        "--aero" => pick(AEROS).prop_map(Arg::Text).boxed(),
        "--engine" => pick(ENGINES).prop_map(Arg::Text).boxed(),
        "--method" => pick(METHODS).prop_map(Arg::Text).boxed(),
        "--format" => pick(FORMATS).prop_map(Arg::Text).boxed(),
        "--every" => prop_oneof![pick(&["1", "2", "7", "1000", "0", "-1", "1.5", "x", "99999999999999999999"]), number()].prop_map(Arg::Text).boxed(),
        "--set" => (pick(SET_NAMES), prop_oneof![Just("=".to_string()), Just(":".to_string())], number())
            .prop_map(|(n, eq, v)| Arg::Text(format!("{n}{eq}{v}")))
            .boxed(),
        "--params" | "--table" => file_ref(),
        "--kl-schedule" => prop_oneof![1 => Just(text("zero_sideslip")), 3 => file_ref()].boxed(),
        "--out" => prop_oneof![
            3 => Just(Arg::File(FileRef::Out)),
            1 => Just(Arg::File(FileRef::Directory)),
            1 => Just(text("-")),
            1 => Just(text("/nonexistent-dir/x.csv")),
        ]
        .boxed(),
        _ => number().prop_map(Arg::Text).boxed(),
    };
    prop_oneof![
        12 => own.prop_map(|a| vec![a]),
        1 => number().prop_map(|v| vec![Arg::Text(v)]),
        1 => Just(Vec::new()),
    ]
    .boxed()
}

const SIMULATE_FLAGS: &[&str] = &[
    "--input", "--amplitude-deg", "--t0", "--ramp-time", "--period", "--frequency", "--table", "--kl", "--kl-schedule", "--speed",
    "--mode", "--throttle", "--brake-torque", "--target-speed", "--preset", "--params", "--set", "--tyre", "--aero", "--engine",
    "--method", "--rtol", "--atol", "--every", "--format", "--out",
];
const STEADY_FLAGS: &[&str] =
    &["--speed", "--amplitude-deg", "--kl", "--kl-schedule", "--preset", "--params", "--set", "--tyre", "--aero", "--engine", "--format"];
const PARAMS_FLAGS: &[&str] = &["--preset", "--params", "--set", "--tyre", "--aero", "--engine", "--format"];

/// `--flag VALUE` or `--flag=VALUE` (or a bare flag).
fn option(flags: &'static [&'static str]) -> BoxedStrategy<Vec<Arg>> {
    prop::sample::select(flags)
        .prop_flat_map(|flag| (Just(flag), value_for(flag), any::<bool>()))
        .prop_map(|(flag, value, inline)| match (inline, value.as_slice()) {
            (true, [Arg::Text(v)]) => vec![Arg::Text(format!("{flag}={v}"))],
            _ => std::iter::once(text(flag)).chain(value).collect(),
        })
        .boxed()
}

/// Safe run length: ≤ 0.02 s at ≥ 1e-6 s steps, i.e. at most 2·10⁴ steps.
fn run_length() -> BoxedStrategy<Vec<Arg>> {
    let duration = prop_oneof![6 => pick(&["0", "0.01", "0.005", "0.02"]), 1 => pick(&["-1", "x", "1e6"])];
    let dt = prop_oneof![6 => pick(&["0.001", "0.0005", "0.01", "0.05", "1e-5", "1e-6"]), 1 => pick(&["0", "0.06", "1e-7", "nan"])];
    (duration, dt).prop_map(|(d, t)| vec![text("--duration"), Arg::Text(d), Arg::Text(format!("--dt={t}"))]).boxed()
}

fn garbage() -> BoxedStrategy<Vec<Arg>> {
    prop_oneof![
        3 => pick(GARBAGE).prop_map(|g| vec![Arg::Text(g)]),
        1 => Just(vec![Arg::NotUtf8(vec![b'-', b'-', 0xff, 0xfe])]),
        1 => Just(vec![Arg::NotUtf8(vec![0xc3, 0x28])]),
        1 => "\\PC{1,6}".prop_map(|s| vec![Arg::Text(s)]),
    ]
    .boxed()
}

fn options(flags: &'static [&'static str], n: usize) -> BoxedStrategy<Vec<Arg>> {
    prop::collection::vec(prop_oneof![15 => option(flags), 1 => garbage()], 0..=n).prop_map(|v| v.concat()).boxed()
}

/// A whole command line.
fn command_line() -> impl Strategy<Value = Vec<Arg>> {
    prop_oneof![
        12 => (options(SIMULATE_FLAGS, 5), run_length()).prop_map(|(opts, len)| [vec![text("simulate")], opts, len].concat()),
        3 => options(STEADY_FLAGS, 5).prop_map(|opts| [vec![text("steady")], opts].concat()),
        2 => options(PARAMS_FLAGS, 4).prop_map(|opts| [vec![text("params")], opts].concat()),
        1 => (pick(&["scenarios", "channels", "help", "--help", "-h", "--version", "version", "figures", "simulat", "", "--speed"]),
              prop::collection::vec(garbage(), 0..2))
            .prop_map(|(c, g)| {
                // `figures` renders files for seconds: only its help and its mistakes here.
                let rest: Vec<Arg> = if c == "figures" { vec![text("--help")] } else { g.concat() };
                [vec![Arg::Text(c)], rest].concat()
            }),
    ]
}

// ------------------------------------------------------------------------------ file contents

fn json_soup() -> BoxedStrategy<Vec<u8>> {
    let token = prop_oneof![
        3 => pick(&["{", "}", "[", "]", ":", ",", "\n", " ", "\"", "null", "true", "1e999", "-", "NaN", "\\u00e9"]),
        3 => pick(&["\"h_m\"", "\"mass_sprung_kg\"", "\"tyre_model\"", "\"saturate\"", "\"k_roll_nm_per_rad\"", "\"mass_sprung\"", "\"\""]),
        2 => number(),
    ];
    prop::collection::vec(token, 0..30).prop_map(|t| t.concat().into_bytes()).boxed()
}

/// A JSON object of parameter entries, mostly well-formed.
fn json_object() -> BoxedStrategy<Vec<u8>> {
    let names: Vec<&'static str> = fourws_core::PARAM_SPECS.iter().map(|s| s.name).chain(["tyre_model", "aero_model", "engine_model", "h"]).collect();
    let value = prop_oneof![
        4 => number().prop_map(|n| if n.parse::<f64>().is_ok_and(f64::is_finite) && !n.contains(|c: char| c.is_whitespace()) { n } else { format!("\"{n}\"") }),
        2 => pick(&["\"paper\"", "\"saturate\"", "\"curve\"", "\"paper_linear\"", "null", "true", "[]", "{}"]),
    ];
    prop::collection::vec((prop::sample::select(names), value), 0..8)
        .prop_map(|entries| {
            let body: Vec<String> = entries.iter().map(|(k, v)| format!("  \"{k}\": {v}")).collect();
            format!("{{\n{}\n}}\n", body.join(",\n")).into_bytes()
        })
        .boxed()
}

/// CSV-like table text: headers, comments, blank lines, bad column counts, CRLF.
fn csv_like() -> BoxedStrategy<Vec<u8>> {
    let line = prop_oneof![
        6 => (number(), number()).prop_map(|(a, b)| format!("{a},{b}")),
        4 => (0.0..=60.0f64, -1.0..=1.0f64).prop_map(|(a, b)| format!("{a},{b}")),
        1 => pick(&["t_s,steer_deg", "speed_m_s,kl", "# comment", "", "   ", "1,2,3", "1", ",", "1,2 # note", "a,b"]),
        1 => number(),
    ];
    (prop::collection::vec(line, 0..80), any::<bool>(), any::<bool>())
        .prop_map(|(lines, crlf, bom)| {
            let sep = if crlf { "\r\n" } else { "\n" };
            let mut s = if bom { "\u{feff}".to_string() } else { String::new() };
            s.push_str(&lines.join(sep));
            s.into_bytes()
        })
        .boxed()
}

fn file_contents() -> BoxedStrategy<Vec<u8>> {
    prop_oneof![
        3 => json_object(),
        2 => json_soup(),
        3 => csv_like(),
        1 => prop::collection::vec(any::<u8>(), 0..64),
        1 => Just(Vec::new()),
        1 => Just(b"\xef\xbb\xbf{\"h_m\": 0.25}".to_vec()),
    ]
    .boxed()
}

// ---------------------------------------------------------------------------------- running

struct Outcome {
    code: Option<i32>,
    stdout: Vec<u8>,
    stderr: String,
}

/// Runs the binary with `argv`, reading both pipes, killing it (by its own handle) after the deadline.
fn fourws(argv: &[OsString]) -> Result<Outcome, String> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_fourws"))
        .args(argv)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start the binary: {e}"))?;
    let mut out = child.stdout.take().expect("piped stdout");
    let mut err = child.stderr.take().expect("piped stderr");
    let out_reader = std::thread::spawn(move || {
        let mut v = Vec::new();
        let _ = out.read_to_end(&mut v);
        v
    });
    let err_reader = std::thread::spawn(move || {
        let mut v = Vec::new();
        let _ = err.read_to_end(&mut v);
        v
    });
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().map_err(|e| e.to_string())? {
            break s;
        }
        if start.elapsed() > DEADLINE {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("still running after {DEADLINE:?}: killed"));
        }
        std::thread::sleep(Duration::from_millis(2));
    };
    let stdout = out_reader.join().unwrap_or_default();
    let stderr = String::from_utf8_lossy(&err_reader.join().unwrap_or_default()).into_owned();
    Ok(Outcome { code: status.code(), stdout, stderr })
}

/// The finiteness check of a successful `simulate`: CSV (header `t,x,…`) or JSON.
fn output_is_finite(stdout: &[u8]) -> Result<(), String> {
    let Ok(text) = std::str::from_utf8(stdout) else {
        return Err("stdout is not UTF-8".into());
    };
    let radius = fourws_core::channels::index_of("radius_m").expect("radius channel");
    if text.starts_with("t,x,y,") {
        for (n, line) in text.lines().enumerate().skip(1) {
            for (i, field) in line.split(',').enumerate() {
                let x: f64 = field.parse().map_err(|_| format!("line {}: {field:?} is not a number", n + 1))?;
                if !(x.is_finite() || (i == radius && x.is_infinite())) {
                    return Err(format!("line {}: column {} ({}) is {field}", n + 1, i, fourws_core::CHANNELS[i].name));
                }
            }
        }
    } else if text.starts_with("{\"channels\"") {
        let v: serde_json::Value = serde_json::from_str(text).map_err(|e| format!("the JSON does not parse: {e}"))?;
        for (n, s) in v["samples"].as_array().ok_or("no samples array")?.iter().enumerate() {
            for (i, x) in s.as_array().ok_or("a sample is not an array")?.iter().enumerate() {
                if x.is_null() && i != radius {
                    return Err(format!("sample {n}: {} is null (non-finite)", fourws_core::CHANNELS[i].name));
                }
            }
        }
    }
    Ok(())
}

static CASE: AtomicUsize = AtomicUsize::new(0);

fn scratch_dir() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fourws-prop-cli");
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

/// Writes the case's files and turns its arguments into an argument vector.
fn materialise(args: &[Arg], files: &(Vec<u8>, Vec<u8>, Vec<u8>)) -> Vec<OsString> {
    let dir = scratch_dir();
    let n = CASE.fetch_add(1, Ordering::Relaxed);
    let path = |name: &str| dir.join(format!("case{n}-{name}"));
    let (params, table, kl) = (path("params.json"), path("table.csv"), path("kl.csv"));
    std::fs::write(&params, &files.0).expect("params file");
    std::fs::write(&table, &files.1).expect("table file");
    std::fs::write(&kl, &files.2).expect("kl file");
    args.iter()
        .map(|a| match a {
            Arg::Text(s) => OsString::from(s),
            Arg::NotUtf8(b) => OsString::from_vec(b.clone()),
            Arg::File(FileRef::Params) => params.clone().into_os_string(),
            Arg::File(FileRef::Table) => table.clone().into_os_string(),
            Arg::File(FileRef::Kl) => kl.clone().into_os_string(),
            Arg::File(FileRef::Missing) => path("missing.csv").into_os_string(),
            Arg::File(FileRef::Directory) => dir.clone().into_os_string(),
            Arg::File(FileRef::Out) => path("out.csv").into_os_string(),
        })
        .collect()
}

/// Everything the binary promises about one invocation.
fn check(argv: &[OsString]) -> Result<(), String> {
    let o = fourws(argv)?;
    let err = &o.stderr;
    for needle in ["panicked", "internal error", "RUST_BACKTRACE", "stack backtrace"] {
        if err.contains(needle) {
            return Err(format!("stderr contains {needle:?}: {err}"));
        }
    }
    let lines = err.matches('\n').count();
    match o.code {
        Some(0) => {
            if !err.is_empty() {
                return Err(format!("exit 0 but stderr: {err}"));
            }
            if argv.first().is_some_and(|c| c == "simulate") {
                output_is_finite(&o.stdout).map_err(|m| format!("exit 0 with non-finite output: {m}"))?;
                // `--out FILE` (the last one given wins nothing: the option is single).
                if let Some(out) = argv.windows(2).find(|w| w[0] == "--out").map(|w| PathBuf::from(&w[1])) {
                    if out.is_file() {
                        let bytes = std::fs::read(&out).map_err(|e| format!("cannot read {}: {e}", out.display()))?;
                        output_is_finite(&bytes).map_err(|m| format!("exit 0 with non-finite output in --out: {m}"))?;
                    }
                }
            }
        }
        Some(1) | Some(2) => {
            if lines != 1 || !err.starts_with("error: ") || !err.ends_with('\n') {
                return Err(format!("exit {:?}: stderr is not one \"error: …\" line: {err:?}", o.code));
            }
        }
        other => return Err(format!("exit status {other:?} (signal or unexpected code); stderr: {err}")),
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(112))]

    #[test]
    fn any_command_line_ends_in_0_1_or_2_with_at_most_one_error_line(
        args in command_line(),
        files in (file_contents(), csv_like(), csv_like()),
    ) {
        let argv = materialise(&args, &files);
        if let Err(m) = check(&argv) {
            let shown: Vec<String> = argv.iter().map(|a| format!("{:?}", a.to_string_lossy())).collect();
            let contents = |b: &[u8]| String::from_utf8_lossy(b).chars().take(400).collect::<String>();
            prop_assert!(
                false,
                "{m}\n  fourws {}\n  --params file: {:?}\n  --table file: {:?}\n  --kl-schedule file: {:?}",
                shown.join(" "), contents(&files.0), contents(&files.1), contents(&files.2)
            );
        }
    }
}

proptest! {
    #![proptest_config(config(48))]

    /// The three file readers alone, with a run that would otherwise succeed.
    #[test]
    fn any_file_contents_are_read_or_rejected_in_one_line(contents in file_contents(), which in 0usize..3) {
        let files = match which {
            0 => (contents, Vec::new(), Vec::new()),
            1 => (Vec::new(), contents, Vec::new()),
            _ => (Vec::new(), Vec::new(), contents),
        };
        let file = [FileRef::Params, FileRef::Table, FileRef::Kl][which];
        let flag = ["--params", "--table", "--kl-schedule"][which];
        let args = vec![text("simulate"), text(flag), Arg::File(file), text("--duration"), text("0.01"), text("--speed"), text("10")];
        let argv = materialise(&args, &files);
        if let Err(m) = check(&argv) {
            let body = [&files.0, &files.1, &files.2][which];
            prop_assert!(false, "{m}\n  {flag} file: {:?}", String::from_utf8_lossy(body));
        }
    }
}

/// Found by the core's fuzzer (see fourws-core/tests/regression_run_never_emits_non_finite_samples.rs):
/// a run whose state is still finite at its last step but whose last sample is not. The binary
/// printed NaN in eleven columns and exited 0; it must either print finite numbers or fail
/// with status 1 naming the time.
#[test]
fn a_run_that_blows_up_at_its_last_step_does_not_print_nan() {
    for format in ["csv", "json"] {
        let argv: Vec<OsString> = [
            "simulate", "--speed", "0.5", "--input", "constant", "--kl", "0.3", "--set", "kinematic_relax_s=0.005", "--dt", "0.02",
            "--duration", "0.34", "--format", format,
        ]
        .iter()
        .map(OsString::from)
        .collect();
        check(&argv).unwrap_or_else(|m| panic!("--format {format}: {m}"));
    }
}
