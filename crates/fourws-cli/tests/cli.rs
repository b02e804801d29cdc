//! The `fourws` binary as users run it: output formats, row counts, every kind of bad input
//! (exit status 2, one line on stderr naming the option), failed runs (status 1), closed
//! pipes, parameter round trips, and MODEL.md §8 properties reproduced from the command line.

use fourws_core::{
    csv, run, Inputs, Longitudinal, RearSteer, RunConfig, Scenario, ScenarioKind, State, CHANNELS,
};
use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

fn fourws(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fourws"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).expect("stdout is UTF-8")
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).expect("stderr is UTF-8")
}

/// Runs a command that must succeed and returns its stdout.
fn ok(args: &[&str]) -> String {
    let o = fourws(args);
    assert!(o.status.success(), "fourws {args:?} failed: {}", stderr(&o));
    assert!(
        o.stderr.is_empty(),
        "fourws {args:?} wrote to stderr: {}",
        stderr(&o)
    );
    stdout(&o)
}

/// A file in this test binary's scratch directory.
fn scratch(name: &str, contents: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fourws-cli-tests");
    std::fs::create_dir_all(&dir).expect("scratch dir");
    let path = dir.join(name);
    std::fs::write(&path, contents).expect("scratch file");
    path
}

fn path_str(p: &std::path::Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// A CSV table: header names and rows of numbers.
struct Table {
    names: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Table {
    fn parse(text: &str) -> Table {
        let mut lines = text.lines();
        let names = lines
            .next()
            .expect("header")
            .split(',')
            .map(str::to_string)
            .collect::<Vec<_>>();
        let rows = lines
            .map(|l| {
                l.split(',')
                    .map(|x| x.parse::<f64>().unwrap_or_else(|_| panic!("number: {x}")))
                    .collect::<Vec<_>>()
            })
            .collect::<Vec<_>>();
        for r in &rows {
            assert_eq!(r.len(), names.len());
        }
        Table { names, rows }
    }

    fn col(&self, name: &str) -> Vec<f64> {
        let i = self
            .names
            .iter()
            .position(|n| n == name)
            .unwrap_or_else(|| panic!("column {name}"));
        self.rows.iter().map(|r| r[i]).collect()
    }

    fn last(&self, name: &str) -> f64 {
        *self.col(name).last().expect("a row")
    }
}

fn simulate(args: &[&str]) -> Table {
    let mut all = vec!["simulate"];
    all.extend_from_slice(args);
    Table::parse(&ok(&all))
}

fn steady_json(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["steady", "--format", "json"];
    all.extend_from_slice(args);
    serde_json::from_str(&ok(&all)).expect("steady JSON parses")
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

// ---------------------------------------------------------------- output format

#[test]
fn csv_header_is_the_core_channel_list() {
    let out = ok(&["simulate", "--input", "none", "--duration", "0"]);
    let header = out.lines().next().unwrap();
    assert!(
        header.starts_with("t,x,y,psi,u,v,r,phi,theta,ay,"),
        "{header}"
    );
    let names: Vec<&str> = CHANNELS.iter().map(|c| c.name).collect();
    assert_eq!(header, names.join(","));
    assert_eq!(
        out.lines().count(),
        2,
        "duration 0 gives the t = 0 sample only"
    );
}

#[test]
fn csv_bytes_equal_a_direct_core_run() {
    // The CLI must be a thin layer: same bytes as fourws_core::run + fourws_core::csv.
    let out = ok(&[
        "simulate",
        "--input",
        "saw",
        "--kl",
        "-0.3",
        "--speed",
        "10",
        "--duration",
        "3",
        "--every",
        "50",
    ]);
    let scenario = Scenario::new(ScenarioKind::Saw);
    let base = Inputs {
        steer_front_rad: 0.0,
        rear_steer: RearSteer::Ratio(-0.3),
        longitudinal: Longitudinal::Hold,
    };
    let cfg = RunConfig {
        duration_s: 3.0,
        every: 50,
        ..RunConfig::default()
    };
    let mut expected = String::new();
    csv::write_header(&mut expected).unwrap();
    run(
        &fourws_core::Params::paper(),
        &State::straight(10.0),
        &scenario.drive(base),
        &cfg,
        |s| csv::write_row(&mut expected, s).unwrap(),
    )
    .unwrap();
    assert_eq!(out, expected);
}

#[test]
fn row_count_follows_duration_dt_and_every() {
    // 100 steps, every 7th sample from t = 0: ⌊100/7⌋ + 1 = 15 rows.
    let t = simulate(&["--duration", "1", "--dt", "0.01", "--every", "7"]);
    assert_eq!(t.rows.len(), 15);
    let ts = t.col("t");
    assert_eq!(ts[0], 0.0);
    assert!(
        (ts[1] - 0.07).abs() < 1e-12 && (ts[14] - 0.98).abs() < 1e-12,
        "{ts:?}"
    );
    // every divides the steps: the end sample is included.
    let t = simulate(&["--input", "none", "--duration", "0.5", "--dt", "0.01", "--every", "10"]);
    assert_eq!(
        t.col("t"),
        [0.0, 0.1, 0.2, 0.3, 0.4, 0.5].map(|x: f64| (x * 100.0).round() / 100.0)
    );
    assert_eq!(
        simulate(&["--input", "none", "--duration", "0.25", "--dt", "0.001"])
            .rows
            .len(),
        251
    );
    // dopri5 samples on the same grid.
    assert_eq!(
        simulate(&[
            "--method",
            "dopri5",
            "--duration",
            "1",
            "--dt",
            "0.05",
            "--every",
            "2"
        ])
        .rows
        .len(),
        11
    );
}

#[test]
fn out_file_holds_the_same_bytes_and_json_is_inferred_from_its_name() {
    let args = [
        "simulate",
        "--input",
        "step",
        "--t0",
        "0.2",
        "--duration",
        "0.5",
        "--every",
        "25",
    ];
    let direct = ok(&args);
    let csv_path = scratch("out.csv", "");
    let mut with_out = args.to_vec();
    with_out.extend_from_slice(&["--out", path_str(&csv_path)]);
    assert_eq!(ok(&with_out), "", "nothing on stdout with --out");
    assert_eq!(std::fs::read_to_string(&csv_path).unwrap(), direct);

    let json_path = scratch("out.json", "");
    let mut with_json = args.to_vec();
    with_json.extend_from_slice(&["--out", path_str(&json_path)]);
    ok(&with_json);
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json_path).unwrap()).expect("JSON");
    assert_eq!(v["samples"].as_array().unwrap().len(), 21);
}

#[test]
fn json_output_parses_with_null_for_infinite_radius() {
    let out = ok(&[
        "simulate",
        "--input",
        "none",
        "--duration",
        "0.1",
        "--every",
        "10",
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON object");
    let channels = v["channels"].as_array().unwrap();
    assert_eq!(channels.len(), CHANNELS.len());
    for (c, expected) in channels.iter().zip(CHANNELS.iter()) {
        assert_eq!(c["name"], expected.name);
        assert_eq!(c["unit"], expected.unit);
        assert_eq!(c["doc"], expected.doc);
    }
    let samples = v["samples"].as_array().unwrap();
    assert_eq!(samples.len(), 11);
    let radius = CHANNELS.iter().position(|c| c.name == "radius_m").unwrap();
    let u = CHANNELS.iter().position(|c| c.name == "u").unwrap();
    for s in samples {
        assert_eq!(s.as_array().unwrap().len(), CHANNELS.len());
        assert!(s[radius].is_null(), "straight running: radius inf → null");
        assert_eq!(s[u], 20.0);
    }
    let summary = &v["summary"];
    assert_eq!(summary["samples"], 11);
    assert_eq!(summary["scenario"]["input"], "none");
    assert_eq!(summary["integration"]["method"], "rk4");
    assert_eq!(summary["longitudinal"]["mode"], "hold");
    assert!((summary["final_state"]["t_s"].as_f64().unwrap() - 0.1).abs() < 1e-12);
}

#[test]
fn json_values_are_the_csv_values() {
    let args = [
        "simulate",
        "--input",
        "sine",
        "--duration",
        "2",
        "--every",
        "100",
    ];
    let csv_table = simulate(&args[1..]);
    let mut json_args = args.to_vec();
    json_args.extend_from_slice(&["--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&ok(&json_args)).unwrap();
    let samples = v["samples"].as_array().unwrap();
    assert_eq!(samples.len(), csv_table.rows.len());
    for (js, row) in samples.iter().zip(&csv_table.rows) {
        for (j, x) in js.as_array().unwrap().iter().zip(row) {
            match j.as_f64() {
                Some(y) => assert_eq!(y.to_bits(), x.to_bits()),
                None => assert!(!x.is_finite()),
            }
        }
    }
}

// ---------------------------------------------------------------- bad input

/// Status 2, nothing on stdout, exactly one line on stderr that names `needle`.
fn assert_usage_error(args: &[&str], needle: &str) {
    let o = fourws(args);
    let err = stderr(&o);
    assert_eq!(
        o.status.code(),
        Some(2),
        "fourws {args:?}: status {:?}, stderr {err}",
        o.status
    );
    assert!(o.stdout.is_empty(), "fourws {args:?} wrote to stdout");
    assert!(err.starts_with("error: "), "fourws {args:?}: {err}");
    assert_eq!(
        err.matches('\n').count(),
        1,
        "fourws {args:?}: not one line: {err}"
    );
    assert!(err.ends_with('\n'));
    assert!(
        err.contains(needle),
        "fourws {args:?}: {err:?} does not name {needle:?}"
    );
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn bad_command_lines_are_one_line_naming_the_option() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["simulate", "--kl", "3"],
            "--kl 3 is outside the allowed range [-1, 1]",
        ),
        (
            &["simulate", "--progress", "sometimes"],
            "--progress sometimes is not one of: auto, always, never",
        ),
        (&["simulate", "--kl"], "--kl needs a value"),
        (&["simulate", "--kl", "--speed", "20"], "--kl needs a value"),
        (&["simulate", "--kl", "abc"], "--kl abc is not a number"),
        (
            &["simulate", "--speed", "NaN"],
            "--speed NaN is not a finite number",
        ),
        (&["simulate", "--speed", "inf"], "--speed inf"),
        (
            &["simulate", "--speed", "-1"],
            "--speed -1 is outside the allowed range [0, 60]",
        ),
        (
            &["simulate", "--dt", "0"],
            "--dt 0 is outside the allowed range",
        ),
        (&["simulate", "--dt", "0.1"], "--dt 0.1"),
        (&["simulate", "--duration", "-1"], "--duration -1"),
        (&["simulate", "--duration", "1e9"], "--duration 1e9"),
        (&["simulate", "--amplitude-deg", "90"], "--amplitude-deg 90"),
        (&["simulate", "--t0", "-0.5"], "--t0 -0.5"),
        (
            &["simulate", "--input", "sine", "--frequency", "0"],
            "--frequency 0",
        ),
        (&["simulate", "--every", "0"], "--every 0"),
        (&["simulate", "--every", "2.5"], "--every 2.5"),
        (&["simulate", "--throttle", "1.5"], "--throttle 1.5"),
        (&["simulate", "--brake-torque", "-10"], "--brake-torque -10"),
        (&["simulate", "--target-speed", "100"], "--target-speed 100"),
        (&["simulate", "--rtol", "0"], "--rtol 0"),
        (
            &["simulate", "--input", "zigzag"],
            "--input zigzag is not one of: ramp, saw, halfsaw",
        ),
        (
            &["simulate", "--mode", "reverse"],
            "--mode reverse is not one of: hold, throttle, brake, track",
        ),
        (
            &["simulate", "--tyre", "magic"],
            "--tyre magic is not one of: paper, saturate",
        ),
        (&["simulate", "--aero", "cubic"], "--aero"),
        (&["simulate", "--engine", "jet"], "--engine"),
        (
            &["simulate", "--preset", "sporty"],
            "--preset sporty is not one of: paper, damped",
        ),
        (&["simulate", "--method", "euler"], "--method euler"),
        (&["simulate", "--format", "xml"], "--format xml"),
        (&["simulate", "--bogus", "1"], "unknown option --bogus"),
        (&["simulate", "--sped", "10"], "did you mean --speed?"),
        (&["simulate", "stray"], "\"stray\""),
        (
            &["simulate", "--kl", "0.1", "--kl", "0.2"],
            "--kl is given twice",
        ),
        (&["simulate", "--mode", "throttle"], "--throttle"),
        (&["simulate", "--mode", "brake"], "--brake-torque"),
        (&["simulate", "--mode", "track"], "--target-speed"),
        (
            &["simulate", "--mode", "hold", "--throttle", "0.5"],
            "--throttle applies only to --mode throttle",
        ),
        (
            &["simulate", "--throttle", "0.5", "--brake-torque", "100"],
            "cannot be combined",
        ),
        (
            &["simulate", "--period", "3"],
            "--period applies only to --input saw or halfsaw",
        ),
        (
            &["simulate", "--input", "none", "--amplitude-deg", "1"],
            "--amplitude-deg applies only to",
        ),
        (
            &["simulate", "--input", "table"],
            "--input table needs --table",
        ),
        (
            &["simulate", "--method", "rk4", "--atol", "1e-6"],
            "--atol applies only to --method dopri5",
        ),
        (
            &["simulate", "--kl", "0.2", "--kl-schedule", "zero_sideslip"],
            "--kl and --kl-schedule",
        ),
        (
            &["simulate", "--set", "mass_sprung_kg=-5"],
            "mass_sprung_kg",
        ),
        (
            &["simulate", "--set", "wheel_mass=5"],
            "unknown parameter \"wheel_mass\"",
        ),
        (&["simulate", "--set", "h_m"], "--set h_m"),
        (&["simulate", "--set", "h_m=0.6"], "hsg_m"),
        (
            &["simulate", "--params", "/nonexistent/car.json"],
            "--params /nonexistent/car.json: no such file",
        ),
        (
            &["simulate", "--table", "/nonexistent/steer.csv"],
            "--table /nonexistent/steer.csv: no such file",
        ),
        (
            &["simulate", "--kl-schedule", "/nonexistent/kl.csv"],
            "--kl-schedule /nonexistent/kl.csv",
        ),
        (
            &["steady", "--speed", "0"],
            "--speed 0 is outside the allowed range [2, 60]",
        ),
        (&["steady", "--kl", "3"], "--kl 3"),
        (&["steady", "--amplitude-deg", "x"], "--amplitude-deg x"),
        (&["steady", "--format", "csv"], "--format csv"),
        (&["params", "--preset", "sporty"], "--preset sporty"),
        (&["params", "--format", "yaml"], "--format yaml"),
        (&["scenarios", "--all", "1"], "unknown option --all"),
        (&["frobnicate"], "unknown command \"frobnicate\""),
        (&["simulat"], "did you mean simulate?"),
        (&["help", "frobnicate"], "frobnicate"),
        (&[], "no command given"),
    ];
    for (args, needle) in cases {
        assert_usage_error(args, needle);
    }
}

#[test]
fn bad_files_are_one_line_naming_the_file_and_line() {
    let unknown = scratch("unknown.json", "{\n  \"h_m\": 0.2,\n  \"foo\": 1\n}\n");
    assert_usage_error(
        &["simulate", "--params", path_str(&unknown)],
        "unknown field \"foo\" at line 3",
    );
    let near = scratch("near.json", "{\"mass_sprung\": 1200}");
    assert_usage_error(
        &["params", "--params", path_str(&near)],
        "did you mean \"mass_sprung_kg\"?",
    );
    let malformed = scratch("malformed.json", "{\n  \"h_m\": 0.2,\n  \"a_m\" 0.9\n}\n");
    assert_usage_error(&["simulate", "--params", path_str(&malformed)], "at line 3");
    let range = scratch("range.json", "{\n  \"h_m\": 5\n}\n");
    assert_usage_error(
        &["steady", "--params", path_str(&range)],
        "h_m = 5 is outside its allowed range [0, 1] at line 2",
    );
    let kind = scratch("kind.json", "{\"tyre_model\": \"magic\"}");
    assert_usage_error(
        &["simulate", "--params", path_str(&kind)],
        "\"tyre_model\" is \"magic\", not one of: paper, saturate",
    );
    let text = scratch("text.json", "{\"iz_kgm2\": \"big\"}");
    assert_usage_error(
        &["simulate", "--params", path_str(&text)],
        "\"iz_kgm2\" must be a number",
    );
    let twice = scratch("twice.json", "{\"a_m\": 1.0,\n\"a_m\": 1.1}");
    assert_usage_error(
        &["simulate", "--params", path_str(&twice)],
        "\"a_m\" is given twice",
    );
    // The same on the command line (it was last-wins: 1000 dropped without a word).
    assert_usage_error(
        &["simulate", "--set", "mass_sprung_kg=1000", "--set", "mass_sprung_kg=1200"],
        "--set mass_sprung_kg=1000 and --set mass_sprung_kg=1200 set the same parameter; give it once",
    );
    let array = scratch("array.json", "[1, 2]");
    assert_usage_error(
        &["simulate", "--params", path_str(&array)],
        "expected a JSON object",
    );
    let weak = scratch("weak.json", "{\"k_roll_nm_per_rad\": 2000}");
    assert_usage_error(
        &["simulate", "--params", path_str(&weak)],
        "k_roll_nm_per_rad",
    );

    let steer = scratch("bad-steer.csv", "t_s,steer_deg\n0,0\n1,abc\n");
    assert_usage_error(
        &["simulate", "--table", path_str(&steer)],
        "line 3: steer_deg \"abc\" is not a finite number",
    );
    let order = scratch("order.csv", "0,0\n2,1\n1,1\n");
    assert_usage_error(
        &["simulate", "--table", path_str(&order)],
        "line 3: t_s must increase strictly",
    );
    let cols = scratch("cols.csv", "0,0,0\n");
    assert_usage_error(
        &["simulate", "--input", "table", "--table", path_str(&cols)],
        "line 1: expected 2 columns",
    );
    let empty = scratch("empty.csv", "# nothing\n\n");
    assert_usage_error(&["simulate", "--table", path_str(&empty)], "no data");
    let kl = scratch("bad-kl.csv", "speed_m_s,kl\n10,-0.4\n20,1.5\n");
    assert_usage_error(
        &["simulate", "--kl-schedule", path_str(&kl)],
        "line 3: kl 1.5 is outside the allowed range [-1, 1]",
    );
    assert_usage_error(
        &["simulate", "--input", "ramp", "--table", path_str(&kl)],
        "--table applies only to --input table",
    );
}

#[test]
fn a_diverging_run_fails_with_status_1_naming_the_time() {
    // Full opposite-phase rear steer at 40° and 30 m/s: the car spins up until the state
    // overflows (a stable step: the linearised check passes, the non-linear run diverges).
    let o = fourws(&[
        "simulate", "--input", "step", "--amplitude-deg", "40", "--speed", "30", "--kl", "-1", "--tyre", "saturate",
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    // The warnings of what led there, then the one error line.
    let last = err.lines().last().unwrap_or_default();
    assert!(last.starts_with("error: ") && err.lines().filter(|l| !l.starts_with("warning: ")).count() == 1, "{err}");
    assert!(last.contains("non-finite (u_m_s) at t = 0.687 s"), "{err}");
    assert!(err.contains("--dt"), "{err}");
    // The samples before the failure were written.
    let rows = stdout(&o).lines().count();
    assert!(rows > 2, "{rows}");
}

#[test]
fn closed_pipe_ends_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_fourws"))
        .args(["simulate", "--duration", "1000"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    assert!(first.starts_with("t,x,y,psi"));
    // The reader is dropped here: the pipe closes while the run is still writing.
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(o.stderr.is_empty(), "{}", stderr(&o));
}

#[test]
fn help_and_listings() {
    let top = ok(&["--help"]);
    for c in [
        "simulate",
        "steady",
        "params",
        "scenarios",
        "channels",
        "Exit status",
    ] {
        assert!(top.contains(c), "{c}");
    }
    assert_eq!(ok(&["help"]), top);
    assert_eq!(ok(&["-h"]), top);
    let sim = ok(&["help", "simulate"]);
    assert_eq!(ok(&["simulate", "--help"]), sim);
    for flag in [
        "--input",
        "--kl ",
        "--speed",
        "--duration",
        "--dt",
        "--amplitude-deg",
        "--mode",
        "--throttle",
        "--brake-torque",
        "--target-speed",
        "--tyre",
        "--aero",
        "--engine",
        "--preset",
        "--method",
        "--rtol",
        "--atol",
        "--params",
        "--t0",
        "--ramp-time",
        "--period",
        "--frequency",
        "--table",
        "--kl-schedule",
        "--every",
        "--format",
        "--out",
        "--set",
    ] {
        assert!(sim.contains(flag), "simulate help lacks {flag}");
    }
    assert!(
        sim.contains("[-1, 1]") && sim.contains("[1e-6, 0.05]"),
        "ranges from the core"
    );
    for c in ["steady", "params", "scenarios", "channels"] {
        let h = ok(&["help", c]);
        assert!(h.starts_with(&format!("fourws {c} — ")), "{h}");
        assert_eq!(ok(&[c, "--help"]), h);
    }
    assert_eq!(
        ok(&["--version"]),
        format!("fourws {}\n", env!("CARGO_PKG_VERSION"))
    );
    assert_eq!(ok(&["-V"]), ok(&["--version"]));

    let scenarios = ok(&["scenarios"]);
    for k in ScenarioKind::ALL {
        assert!(
            scenarios.contains(k.name()) && scenarios.contains(k.describe()),
            "{}",
            k.name()
        );
    }
    for m in [
        "hold",
        "throttle",
        "brake",
        "track",
        "--ramp-time 1",
        "--period 2",
        "--t0 0.5",
        "--frequency 0.5",
    ] {
        assert!(scenarios.contains(m), "{m}");
    }
    let channels = ok(&["channels"]);
    for c in CHANNELS {
        assert!(
            channels
                .lines()
                .any(|l| l.starts_with(c.name) && l.contains(c.doc)),
            "{}",
            c.name
        );
    }
}

// ---------------------------------------------------------------- parameters

#[test]
fn params_round_trip_is_exact() {
    for preset in ["paper", "damped"] {
        let json = ok(&["params", "--preset", preset]);
        let file = scratch(&format!("{preset}.json"), &json);
        // Read back over either base, the file sets every field: the same JSON again.
        assert_eq!(ok(&["params", "--params", path_str(&file)]), json);
        assert_eq!(
            ok(&["params", "--preset", "paper", "--params", path_str(&file)]),
            json
        );
        let run_args = [
            "simulate",
            "--input",
            "saw",
            "--duration",
            "3",
            "--every",
            "20",
        ];
        let mut from_file = run_args.to_vec();
        from_file.extend_from_slice(&["--params", path_str(&file)]);
        let mut from_preset = run_args.to_vec();
        from_preset.extend_from_slice(&["--preset", preset]);
        assert_eq!(
            ok(&from_file),
            ok(&from_preset),
            "{preset}: CSV differs after the round trip"
        );
    }
    let paper: serde_json::Value = serde_json::from_str(&ok(&["params"])).unwrap();
    let fields = paper.as_object().unwrap();
    assert_eq!(fields.len(), fourws_core::PARAM_SPECS.len() + 3);
    assert_eq!(fields["c1_front_n_per_rad"], 44400.0);
    assert_eq!(fields["tyre_model"], "paper");
}

#[test]
fn params_partial_files_presets_and_overrides() {
    // Missing keys keep the preset's values; --set and --tyre override the file.
    let partial = scratch(
        "partial.json",
        "{\n  \"mass_sprung_kg\": 1300,\n  \"tyre_model\": \"saturate\"\n}\n",
    );
    let v: serde_json::Value = serde_json::from_str(&ok(&[
        "params",
        "--preset",
        "damped",
        "--params",
        path_str(&partial),
    ]))
    .unwrap();
    let damped: serde_json::Value =
        serde_json::from_str(&ok(&["params", "--preset", "damped"])).unwrap();
    assert_eq!(v["mass_sprung_kg"], 1300.0);
    assert_eq!(v["tyre_model"], "saturate");
    assert_eq!(v["c_roll_nms_per_rad"], damped["c_roll_nms_per_rad"]);
    let v: serde_json::Value = serde_json::from_str(&ok(&[
        "params",
        "--params",
        path_str(&partial),
        "--set",
        "mass_sprung_kg=1400",
        "--tyre",
        "paper",
    ]))
    .unwrap();
    assert_eq!(v["mass_sprung_kg"], 1400.0);
    assert_eq!(v["tyre_model"], "paper");
    assert_eq!(v["c_roll_nms_per_rad"], 0.0);
    let text = ok(&["params", "--format", "text"]);
    for spec in fourws_core::PARAM_SPECS {
        assert!(
            text.lines().any(|l| l.starts_with(spec.name)),
            "{}",
            spec.name
        );
    }
    // Regression: the damped preset's computed dampings printed all 16 digits in the table.
    let text = ok(&["params", "--preset", "damped", "--format", "text"]);
    let damping = text.lines().find(|l| l.starts_with("c_roll_nms_per_rad")).unwrap();
    assert_eq!(damping.split_whitespace().nth(1), Some("4870.044"), "{damping}");
    let full: serde_json::Value = serde_json::from_str(&ok(&["params", "--preset", "damped"])).unwrap();
    assert!((full["c_roll_nms_per_rad"].as_f64().unwrap() - 4870.043596552294).abs() < 1e-9, "the JSON keeps every digit");
}

// ---------------------------------------------------------------- steady state

#[test]
fn steady_agrees_with_simulate_after_the_ramp() {
    let st = steady_json(&[]);
    let sim = simulate(&["--every", "1000"]);
    assert_eq!(sim.last("t"), 10.0);
    let pairs = [
        ("yaw_rate_rad_s", "r"),
        ("ay_m_s2", "ay"),
        ("radius_m", "radius_m"),
        ("sideslip_rad", "beta_rad"),
        ("drive_torque_nm", "drive_torque_nm"),
    ];
    for (key, column) in pairs {
        let s = st[key].as_f64().unwrap();
        let d = sim.last(column);
        assert!(rel(d, s) < 0.005, "{key}: steady {s}, simulate {d}");
    }
    let r = st["yaw_rate_rad_s"].as_f64().unwrap();
    assert!((st["yaw_rate_deg_s"].as_f64().unwrap() - r.to_degrees()).abs() < 1e-12);
    assert!((st["ay_g"].as_f64().unwrap() * 9.81 - st["ay_m_s2"].as_f64().unwrap()).abs() < 1e-12);
    assert!(
        st["roll_rad"].as_f64().unwrap() < 0.0,
        "the body rolls outwards"
    );
    assert!(st["solver"]["residual"].as_f64().unwrap() < 1e-10);
    assert!(st["solver"]["iterations"].as_u64().unwrap() >= 1);
    let linear = st["linear_bicycle"]["yaw_rate_rad_s"].as_f64().unwrap();
    assert!(
        r < linear && rel(r, linear) < 0.05,
        "{r} vs linear {linear}"
    );

    let text = ok(&["steady"]);
    for word in [
        "rad/s",
        "deg/s",
        "turning radius",
        "m/s²",
        " g ",
        "sideslip",
        "roll",
        "pitch",
        "drive torque",
        "Newton",
        "iterations",
        "residual",
        "Linear bicycle",
    ] {
        assert!(text.contains(word), "steady text lacks {word}: {text}");
    }
}

#[test]
fn steady_reports_slip_angles_and_warns_past_the_tyre_peak() {
    let calm = ok(&["steady"]);
    assert!(calm.contains("slip angles α front") && calm.contains("slip angles α rear"), "{calm}");
    assert!(!calm.contains("past the tyre's peak"), "{calm}");
    let st = steady_json(&[]);
    assert_eq!(st["past_tyre_peak"], false);
    assert!(st["slip_rad"]["front_right"].as_f64().unwrap() < 0.0);
    let hard_args = ["steady", "--speed", "40", "--kl", "-1", "--amplitude-deg", "10"];
    let hard = ok(&hard_args);
    assert!(hard.contains("Warning: past the tyre's peak"), "{hard}");
    assert!(hard.contains("loses force"), "{hard}");
    let st = steady_json(&hard_args[1..]);
    assert_eq!(st["past_tyre_peak"], true);
    let front = st["slip_rad"]["front_right"].as_f64().unwrap().abs();
    assert!(front > st["peak_slip_rad"]["front"].as_f64().unwrap(), "{st}");
}

#[test]
fn steady_straight_has_null_radius_and_the_hold_torque() {
    let st = steady_json(&["--amplitude-deg", "0"]);
    assert!(st["radius_m"].is_null());
    // MODEL.md §8 (a): T = (R·½ρCxAx·u² + e·M·g)/2 = 150.38 N·m at 20 m/s.
    assert!((st["drive_torque_nm"].as_f64().unwrap() - 150.38).abs() < 0.01);
    assert!(ok(&["steady", "--amplitude-deg", "0"]).contains("∞"));
}

// ---------------------------------------------------------------- MODEL.md §8 from the command line

#[test]
fn c1_linear_bicycle_limit() {
    // r/δf = u(1 − Kl)/(L(1 + K u²)), K = 2.3885e-3: the model lies 0.9–3.4 % below it.
    for (kl, kl_text) in [(-0.3, "-0.3"), (0.0, "0"), (0.3, "0.3")] {
        let t = simulate(&[
            "--speed",
            "20",
            "--kl",
            kl_text,
            "--amplitude-deg",
            "0.5",
            "--duration",
            "4",
            "--every",
            "4000",
        ]);
        assert_eq!(t.last("t"), 4.0);
        let r = t.last("r");
        let linear = 20.0 * (1.0 - kl) / (2.6 * (1.0 + 2.3885e-3 * 400.0)) * 0.5f64.to_radians();
        let err = (r - linear) / linear;
        assert!(
            err < 0.0 && err > -0.05,
            "Kl {kl}: r {r}, linear {linear}, error {err}"
        );
    }
}

#[test]
fn d_zero_sideslip_ratio() {
    let zs = steady_json(&["--kl", "-0.433", "--speed", "10"])["sideslip_rad"]
        .as_f64()
        .unwrap();
    let ws2 = steady_json(&["--kl", "0", "--speed", "10"])["sideslip_rad"]
        .as_f64()
        .unwrap();
    assert!(zs.abs() < 0.1 * ws2.abs(), "Kl0: β {zs} vs 2WS β {ws2}");
    // The schedule gives the same steady state, in steady and in a run.
    let sched = steady_json(&["--kl-schedule", "zero_sideslip", "--speed", "10"]);
    assert!((sched["inputs"]["kl"].as_f64().unwrap() + 0.433).abs() < 1e-3);
    let t = simulate(&[
        "--kl-schedule",
        "zero_sideslip",
        "--speed",
        "10",
        "--duration",
        "6",
        "--every",
        "6000",
    ]);
    assert!(t.last("beta_rad").abs() < 0.1 * ws2.abs());
    assert!((t.last("kl") + 0.433).abs() < 1e-3);
}

#[test]
fn f_coast_down() {
    let t = simulate(&[
        "--mode",
        "throttle",
        "--throttle",
        "0",
        "--input",
        "none",
        "--every",
        "10000",
    ]);
    let (rho, cx, ax, e, m, g, r, i_f): (f64, f64, f64, f64, f64, f64, f64, f64) =
        (1.2258, 0.32, 2.1, 0.014, 1830.0, 9.81, 0.3, 2.1);
    let d = 0.5 * rho * cx * ax;
    let b = e * m * g / r;
    let m_eff = m + 4.0 * i_f / (r * r);
    let u10 =
        (b / d).sqrt() * ((20.0 * (d / b).sqrt()).atan() - 10.0 * (d * b).sqrt() / m_eff).tan();
    let u = t.last("u");
    assert!((u - u10).abs() < 0.01, "u(10 s) = {u}, ODE {u10}");
    assert!((u - 14.99).abs() < 0.01, "u(10 s) = {u}");
}

#[test]
fn g_braking_is_monotonic_and_follows_the_ode() {
    // From 20 m/s the car stops after about 5.1 s; this covers the braking itself.
    let t = simulate(&[
        "--mode",
        "brake",
        "--brake-torque",
        "1000",
        "--input",
        "none",
        "--duration",
        "5",
        "--every",
        "50",
    ]);
    let u = t.col("u");
    assert!(u.windows(2).all(|w| w[1] < w[0]), "u not decreasing: {u:?}");
    assert!(t.last("u") > 0.0 && t.last("u") < 1.0, "{}", t.last("u"));
    let (rho, cx, ax, e, m, g, r, i_f): (f64, f64, f64, f64, f64, f64, f64, f64) =
        (1.2258, 0.32, 2.1, 0.014, 1830.0, 9.81, 0.3, 2.1);
    let d = 0.5 * rho * cx * ax;
    let b = (2.0 * 1000.0 + e * m * g) / r;
    let m_eff = m + 4.0 * i_f / (r * r);
    let ode = |time: f64| {
        (b / d).sqrt() * ((20.0 * (d / b).sqrt()).atan() - time * (d * b).sqrt() / m_eff).tan()
    };
    let ts = t.col("t");
    let i3 = ts.iter().position(|&x| (x - 3.0).abs() < 1e-9).unwrap();
    assert!(
        (u[i3] - ode(3.0)).abs() < 0.02,
        "u(3 s) = {}, ODE {}",
        u[i3],
        ode(3.0)
    );
}

#[test]
fn standstill_start_drives_off_forwards() {
    let t = simulate(&[
        "--speed",
        "0",
        "--mode",
        "throttle",
        "--throttle",
        "0.3",
        "--input",
        "none",
        "--duration",
        "3",
        "--every",
        "100",
    ]);
    let u = t.col("u");
    assert_eq!(u[0], 0.0);
    assert!(u.windows(2).all(|w| w[1] >= w[0]), "{u:?}");
    assert!(
        t.last("u") > 1.0 && t.last("x") > 1.0,
        "u {}, x {}",
        t.last("u"),
        t.last("x")
    );
    assert!(t.col("y").iter().all(|y| *y == 0.0));
    // At rest without drive the car stays put, steered or not (hold mode refuses a steer at rest).
    let still = simulate(&[
        "--speed",
        "0",
        "--mode",
        "throttle",
        "--throttle",
        "0",
        "--input",
        "constant",
        "--amplitude-deg",
        "10",
        "--duration",
        "1",
        "--every",
        "100",
    ]);
    assert!(still
        .col("u")
        .iter()
        .chain(still.col("x").iter())
        .all(|x| x.abs() < 1e-9));
}

#[test]
fn a_steering_trace_logged_at_1_khz_replays_the_manoeuvre_it_records() {
    // 6 s of the sine input written out point by point, as a logger would: 6001 points.
    let mut trace = String::from("t_s,steer_deg\n");
    for i in 0..=6000 {
        let t = i as f64 * 1e-3;
        let d = if t <= 0.5 { 0.0 } else { 2.0 * (std::f64::consts::PI * (t - 0.5)).sin() };
        trace.push_str(&format!("{t:?},{d:?}\n"));
    }
    let file = scratch("trace-1khz.csv", &trace);
    let common = ["--duration", "6", "--every", "100", "--speed", "20", "--kl", "-0.3"];
    let mut replayed = vec!["--table", path_str(&file)];
    replayed.extend(common);
    let mut shape = vec!["--input", "sine", "--frequency", "0.5"];
    shape.extend(common);
    let (a, b) = (simulate(&replayed), simulate(&shape));
    let peak = b.col("r").iter().fold(0.0f64, |m, r| m.max(r.abs()));
    assert!(peak > 0.05, "the sine turns the car: peak r {peak}");
    for col in ["r", "ay", "v"] {
        let worst = a.col(col).iter().zip(b.col(col)).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
        let scale = b.col(col).iter().fold(0.0f64, |m, y| m.max(y.abs()));
        // Linear interpolation at 1 ms misses a 0.5 Hz sine by A·(ω·dt)²/8, about 1e-6 of A.
        assert!(worst < 1e-5 * scale, "{col}: replay differs by {worst} (scale {scale})");
    }
    // The bound is on points, named with the option and line.
    let mut huge = String::with_capacity(20_000_000);
    for i in 0..=1_000_000u32 {
        huge.push_str(&format!("{i},0\n"));
    }
    let file = scratch("trace-too-long.csv", &huge);
    assert_usage_error(
        &["simulate", "--table", path_str(&file)],
        "line 1000001: more than 1000000 points",
    );
    std::fs::remove_file(file).expect("scratch file removed");
}

#[test]
fn tables_track_mode_and_dopri5() {
    let steer = scratch(
        "steer.csv",
        "# lane change\nt_s,steer_deg\n0,0\n0.5,0   # straight\n1,2\n2,-2\n2.5,0\n",
    );
    let kl = scratch("kl.csv", "speed_m_s,kl\n5,-0.5\n30,0.4\n");
    let t = simulate(&[
        "--table",
        path_str(&steer),
        "--kl-schedule",
        path_str(&kl),
        "--duration",
        "3",
        "--every",
        "250",
    ]);
    let df = t.col("delta_f_rad");
    let ts = t.col("t");
    let at = |time: f64| df[ts.iter().position(|&x| (x - time).abs() < 1e-9).unwrap()];
    assert_eq!(at(0.5), 0.0);
    assert!((at(1.0) - 2f64.to_radians()).abs() < 1e-15);
    assert!((at(1.5)).abs() < 1e-15);
    assert!((at(2.0) + 2f64.to_radians()).abs() < 1e-15);
    // Kl(20 m/s) = −0.5 + 0.9·15/25 = 0.04.
    assert!(t.col("kl").iter().all(|k| (k - 0.04).abs() < 1e-12));

    let track = simulate(&[
        "--mode",
        "track",
        "--target-speed",
        "25",
        "--input",
        "none",
        "--duration",
        "8",
        "--every",
        "1000",
    ]);
    let u = track.col("u");
    assert!(
        u.windows(2).all(|w| w[1] >= w[0])
            && track.last("u") > 24.0
            && track.last("u") <= 25.0 + 1e-9,
        "{u:?}"
    );

    // Dormand–Prince at tight tolerances and RK4 at 1 ms agree on the saw.
    let rk = simulate(&["--input", "saw", "--duration", "3", "--every", "100"]);
    let dp = simulate(&[
        "--input",
        "saw",
        "--duration",
        "3",
        "--method",
        "dopri5",
        "--dt",
        "0.05",
        "--every",
        "2",
    ]);
    assert_eq!(rk.col("t").len(), dp.col("t").len());
    for (a, b) in rk.col("r").iter().zip(dp.col("r")) {
        assert!((a - b).abs() < 1e-8, "{a} vs {b}");
    }
}

#[test]
fn stdin_is_not_read_and_options_accept_equals() {
    let o = with_stdin(&["simulate", "--duration=0.01", "--t0=0", "--kl=-0.3"], "ignored");
    assert!(o.status.success());
    let t = Table::parse(&stdout(&o));
    assert_eq!(t.rows.len(), 11);
}

#[test]
fn a_long_run_reports_its_progress_on_stderr_when_asked() {
    // 2000 s at 1 ms: 2 million steps, seconds of wall time, past the first report's second.
    let o = fourws(&["simulate", "--duration", "2000", "--every", "100000", "--progress", "always"]);
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    let rows = stdout(&o).lines().count();
    assert_eq!(rows, 1 + 21, "the CSV is untouched by the reports");
    let lines: Vec<&str> = err.lines().collect();
    assert!(!lines.is_empty(), "no progress line on a run of seconds");
    let mut last = -1.0;
    for l in &lines {
        // "progress: t = 512.3 s of 2000 s (25.6 %), 2 s so far, about 6 s left"
        assert!(l.starts_with("progress: t = ") && l.contains(" s of 2000 s ("), "{l}");
        assert!(l.contains(" left") || l.ends_with("not known yet"), "{l}");
        let pct: f64 = l.split('(').nth(1).and_then(|r| r.split(' ').next()).and_then(|p| p.parse().ok()).expect(l);
        assert!(pct > last && pct <= 100.0, "{l}");
        last = pct;
    }
    // Not asked for, and stderr not a terminal: nothing.
    let o = fourws(&["simulate", "--duration", "2000", "--every", "100000"]);
    assert!(o.status.success() && o.stderr.is_empty(), "{}", stderr(&o));
    let o = fourws(&["simulate", "--duration", "2000", "--every", "100000", "--progress", "never"]);
    assert!(o.status.success() && o.stderr.is_empty(), "{}", stderr(&o));
}

#[test]
fn on_a_terminal_the_progress_line_is_rewritten_and_cleared_and_kept_off_rows_on_screen() {
    // `script` gives the run a terminal (util-linux; every Debian has it).
    let script = std::path::Path::new("/usr/bin/script");
    if !script.exists() {
        eprintln!("skipped: no /usr/bin/script to give the run a terminal");
        return;
    }
    let bin = env!("CARGO_BIN_EXE_fourws");
    let csv = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fourws-cli-tests").join("progress-tty.csv");
    std::fs::create_dir_all(csv.parent().expect("dir")).expect("scratch dir");
    let on_tty = |cmd: String| {
        let o = Command::new(script).args(["-qec", &cmd, "/dev/null"]).output().expect("script runs");
        assert!(o.status.success(), "{cmd}: {}", stderr(&o));
        stdout(&o)
    };
    let screen = on_tty(format!("{bin} simulate --duration 2000 --every 100000 --out {}", path_str(&csv)));
    assert!(screen.starts_with("\rprogress: t = "), "{screen:?}");
    assert!(screen.ends_with("\r\x1b[K"), "the line is cleared at the end: {screen:?}");
    assert!(!screen.contains('\n'), "one line, rewritten in place: {screen:?}");
    assert_eq!(std::fs::read_to_string(&csv).expect("the CSV").lines().count(), 1 + 21);
    // The rows on the same screen: no line to tear them.
    let screen = on_tty(format!("{bin} simulate --duration 2000 --every 100000"));
    assert!(!screen.contains("progress"), "{screen:?}");
    assert_eq!(screen.lines().count(), 1 + 21);
}

/// Runs `fourws ARGS` with `input` on its standard input.
fn with_stdin(args: &[&str], input: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_fourws"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    // A run that does not read its stdin may end first and close the pipe: that is no failure.
    child.stdin.take().expect("stdin").write_all(input.as_bytes()).ok();
    child.wait_with_output().expect("the binary ends")
}

#[test]
fn dash_reads_a_table_or_parameters_from_standard_input_once() {
    // For a table or a car made by another program: `gen | fourws simulate --table -`.
    let table = "t_s,steer_deg\n0,0\n1,2\n";
    let file = scratch("stdin-table.csv", table);
    let args = ["simulate", "--input", "table", "--duration", "2", "--every", "100"];
    let mut from_file = args.to_vec();
    from_file.extend(["--table", path_str(&file)]);
    let mut from_stdin = args.to_vec();
    from_stdin.extend(["--table", "-"]);
    let o = with_stdin(&from_stdin, table);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), ok(&from_file));
    // `fourws params` piped back in: the same car.
    let params = ok(&["params", "--set", "mass_sprung_kg=1300"]);
    let o = with_stdin(&["simulate", "--params", "-", "--duration", "1"], &params);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), ok(&["simulate", "--set", "mass_sprung_kg=1300", "--duration", "1"]));
    // Two inputs cannot share the one stream.
    let o = with_stdin(&["simulate", "--input", "table", "--table", "-", "--params", "-"], "{}");
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("standard input is already read by another option: only one input can be -"), "{}", stderr(&o));
}
