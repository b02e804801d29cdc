//! What `fourws simulate` and `fourws steady` check beyond each option's range: an RK4 step past
//! its stability limit, a sine the step cannot follow, settings without effect, rules between
//! parameters (whatever the order they are set in), runs that leave a car's range; and how
//! their results are recorded (exit statuses, the JSON of a failed run, the `--set` overrides).

use std::path::PathBuf;
use std::process::{Command, Output};

fn fourws(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fourws")).args(args).output().expect("the binary runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8(bytes.to_vec()).expect("UTF-8")
}

/// Runs a command that must fail with `status`, one line on stderr naming every needle.
fn fails(args: &[&str], status: i32, needles: &[&str]) -> Output {
    let o = fourws(args);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(status), "fourws {args:?}: {err}");
    assert!(err.starts_with("error: ") && err.matches('\n').count() == 1, "fourws {args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "fourws {args:?}: {err:?} does not say {n:?}");
    }
    o
}

/// Runs a command that must succeed without a word on stderr; returns stdout.
fn ok(args: &[&str]) -> String {
    let o = fourws(args);
    assert!(o.status.success() && o.stderr.is_empty(), "fourws {args:?}: {}", text(&o.stderr));
    text(&o.stdout)
}

/// The last value of a CSV column.
fn last(csv: &str, name: &str) -> f64 {
    let mut lines = csv.lines();
    let col = lines.next().unwrap().split(',').position(|c| c == name).expect("column");
    let row = lines.last().expect("a row");
    row.split(',').nth(col).unwrap().parse().unwrap()
}

fn scratch(name: &str, contents: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fourws-run-checks");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, contents).unwrap();
    path
}

#[test]
fn rk4_step_past_its_stability_limit_is_refused_with_a_step_that_works() {
    // At 2 m/s the tyres' sway and yaw damping is the fastest: 50 ms RK4 steps there turned a
    // right steer into a left turn (r = −0.080 rad/s for +0.026), with exit status 0.
    let base = ["simulate", "--speed", "2", "--input", "step"];
    let o = fails(&[&base[..], &["--dt", "0.05"]].concat(), 2, &["--dt 0.05 is too long a step for RK4", "at 2 m/s", "use --dt 0.03 or less"]);
    assert!(o.stdout.is_empty());
    let fine = last(&ok(&[&base[..], &["--dt", "0.001"]].concat()), "r");
    let offered = last(&ok(&[&base[..], &["--dt", "0.03"]].concat()), "r");
    assert!(fine > 0.0 && (offered - fine).abs() < 1e-3 * fine, "r at the offered step {offered}, at 1 ms {fine}");

    // Stiff tyres at 20 m/s: the car spun (r = −29 rad/s) at 50 ms.
    let stiff = ["simulate", "--set", "c1_front_n_per_rad=1000000", "--set", "c1_rear_n_per_rad=1000000"];
    fails(&[&stiff[..], &["--dt", "0.05"]].concat(), 2, &["at 20 m/s", "grow without bound", "use --dt 0.015 or less"]);
    let fine = last(&ok(&[&stiff[..], &["--dt", "0.001"]].concat()), "r");
    let offered = last(&ok(&[&stiff[..], &["--dt", "0.015"]].concat()), "r");
    assert!((offered - fine).abs() < 1e-3 * fine.abs(), "r at the offered step {offered}, at 1 ms {fine}");

    // The adaptive method picks its own steps: not checked.
    ok(&[&base[..], &["--dt", "0.05", "--method", "dopri5"]].concat());
}

#[test]
fn stable_steps_pass_the_step_check() {
    for (speed, dt) in [("3", "0.05"), ("20", "0.05"), ("40", "0.05"), ("2", "0.02"), ("0", "0.05"), ("60", "0.001")] {
        // Held at rest a steer would do nothing, and is refused: the step check at rest without one.
        let input = if speed == "0" { "none" } else { "step" };
        ok(&["simulate", "--speed", speed, "--dt", dt, "--input", input]);
    }
    // Speeding up through the blend at a step stable everywhere.
    ok(&["simulate", "--speed", "0", "--mode", "track", "--target-speed", "20", "--dt", "0.02", "--duration", "20"]);
}

#[test]
fn rk4_step_unstable_at_a_speed_the_run_reaches_stops_the_run_there() {
    // Braking from 20 m/s, where 50 ms is stable, down through 2 m/s, where it is not.
    let run = ["simulate", "--speed", "20", "--mode", "brake", "--brake-torque", "2000", "--input", "constant", "--format", "json"];
    let o = fails(&[&run[..], &["--dt", "0.05"]].concat(), 1, &["RK4's step --dt 0.05 is unstable at u = ", "reached at t = ", "the run was stopped there", "use --dt 0.03 or less"]);
    // The samples up to there are kept, in JSON that still parses, with the error in it.
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).expect("the JSON of a stopped run parses");
    let samples = doc["samples"].as_array().unwrap();
    assert!(samples.len() > 10 && doc["error"].as_str().unwrap().contains("unstable at u = "));
    assert!(doc.get("summary").is_none());
    assert_eq!(doc["warnings"], serde_json::json!([]), "nothing to warn before the stop");
    let u_last = samples.last().unwrap()[4].as_f64().unwrap();
    assert!(u_last > 1.0 && u_last < 3.0, "stopped at u = {u_last}");
    // At the step offered the car brakes to rest.
    let doc: serde_json::Value = serde_json::from_str(&ok(&[&run[..], &["--dt", "0.03"]].concat())).unwrap();
    let u: Vec<f64> = doc["samples"].as_array().unwrap().iter().map(|s| s[4].as_f64().unwrap()).collect();
    assert!(u.windows(2).all(|w| w[1] <= w[0] + 1e-12) && *u.last().unwrap() < 0.01, "u ends at {:?}", u.last());
}

#[test]
fn a_sine_the_step_cannot_follow_is_refused() {
    // 20 Hz at 50 ms: every stage sat on a zero crossing and the car drove straight.
    fails(&["simulate", "--input", "sine", "--frequency", "20", "--dt", "0.05", "--t0", "0"], 2, &["--frequency 20 with --dt 0.05 is 1 RK4 steps per period", "use --dt 0.0125 or less"]);
    ok(&["simulate", "--input", "sine", "--frequency", "20", "--dt", "0.0125", "--t0", "0", "--duration", "1"]);
    ok(&["simulate", "--input", "sine", "--frequency", "20", "--dt", "0.05", "--t0", "0", "--duration", "1", "--method", "dopri5"]);
}

#[test]
fn settings_without_effect_are_errors() {
    fails(&["simulate", "--engine", "curve"], 2, &["--engine applies only to --mode throttle or track"]);
    fails(&["simulate", "--mode", "brake", "--brake-torque", "10", "--engine", "curve"], 2, &["--engine applies only to"]);
    fails(&["steady", "--engine", "curve"], 2, &["--engine applies only to fourws simulate"]);
    let dir = std::env::temp_dir().join("fourws-run-checks-figures");
    fails(&["figures", "--engine", "curve", "--out", dir.to_str().unwrap()], 2, &["--engine applies only to"]);
    assert!(!dir.exists(), "nothing was written");
    fails(&["simulate", "--input", "none", "--kl", "0.5"], 2, &["--kl applies only to a run that steers"]);
    fails(&["simulate", "--input", "none", "--kl-schedule", "zero_sideslip"], 2, &["--kl-schedule applies only to"]);
    ok(&["simulate", "--throttle", "0.5", "--engine", "curve", "--duration", "1"]);
    ok(&["simulate", "--target-speed", "25", "--engine", "curve", "--duration", "1"]);
}

#[test]
fn parameter_rules_are_checked_on_the_final_set_whatever_the_order() {
    // h_m may not exceed hsg_m: raising both used to fail when h_m came first.
    for sets in [["h_m=0.7", "hsg_m=0.8"], ["hsg_m=0.8", "h_m=0.7"]] {
        let json = ok(&["params", "--format", "json", "--set", sets[0], "--set", sets[1]]);
        let p: serde_json::Value = serde_json::from_str(&json).unwrap();
        assert_eq!((p["h_m"].as_f64(), p["hsg_m"].as_f64()), (Some(0.7), Some(0.8)), "{sets:?}");
    }
    let file = scratch("h.json", r#"{"h_m": 0.7}"#);
    ok(&["params", "--params", file.to_str().unwrap(), "--set", "hsg_m=0.8"]);
    // Alone, the file's value still breaks the rule, and the message says where it came from.
    fails(&["params", "--params", file.to_str().unwrap()], 2, &["--params", "h_m", "hsg_m"]);
    fails(&["params", "--set", "h_m=0.7"], 2, &["hsg_m", "(with --set h_m=0.7)"]);
    fails(&["params", "--tyre", "saturate", "--set", "tyre_model=paper"], 2, &["--tyre and --set tyre_model=paper cannot be combined"]);
}

#[test]
fn run_records_name_the_set_overrides() {
    let o = fourws(&["simulate", "--input", "none", "--duration", "0.01", "--set", "mass_sprung_kg=1300", "--format", "json"]);
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(doc["summary"]["vehicle"]["set"], serde_json::json!(["mass_sprung_kg=1300"]));
    assert_eq!(doc["summary"]["warnings"], serde_json::json!([]));
    let report = ok(&["steady", "--set", "mass_sprung_kg=1300"]);
    let words = report.split_whitespace().collect::<Vec<_>>().join(" "); // the report is wrapped
    assert!(words.contains("preset paper + --set mass_sprung_kg=1300,"), "{report}");
    let doc: serde_json::Value = serde_json::from_str(&ok(&["steady", "--set", "mass_sprung_kg=1300", "--format", "json"])).unwrap();
    assert_eq!(doc["inputs"]["set"], serde_json::json!(["mass_sprung_kg=1300"])); // the vehicle is flattened into the inputs
}

#[test]
fn steady_exit_statuses_and_the_comparison_at_kl_1() {
    // No turn found is a failed computation (1), as the README and the help say; it was 2.
    fails(&["steady", "--amplitude-deg", "68", "--speed", "60", "--kl", "-1"], 1, &["no steady turn found"]);
    // At Kl = 1 the linear car does not yaw: no percentage against a rounding error.
    let report = ok(&["steady", "--kl", "1"]);
    assert!(!report.contains('%') && report.contains("it does not turn"), "{report}");
    let doc: serde_json::Value = serde_json::from_str(&ok(&["steady", "--kl", "1", "--format", "json"])).unwrap();
    assert!(doc["linear_bicycle"]["relative_difference"].is_null());
    let doc: serde_json::Value = serde_json::from_str(&ok(&["steady", "--kl", "0.3", "--format", "json"])).unwrap();
    assert!(doc["linear_bicycle"]["relative_difference"].as_f64().unwrap().abs() < 0.05);
}

#[test]
fn a_failed_json_run_still_parses_with_its_error() {
    let o = fourws(&["simulate", "--input", "step", "--amplitude-deg", "40", "--speed", "30", "--kl", "-1", "--tyre", "saturate", "--format", "json"]);
    assert_eq!(o.status.code(), Some(1));
    // What the run did before it failed explains the failure: the warnings come first (they
    // used to be dropped with the run), then the error.
    let err = text(&o.stderr);
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 5, "{err}");
    assert!(lines[..4].iter().all(|l| l.starts_with("warning: ")) && lines[1].starts_with("warning: the car spun"), "{err}");
    assert!(lines[2].starts_with("warning: after the spin the car's speed ran away"), "{err}");
    assert!(lines[4].starts_with("error: the state became non-finite"), "{err}");
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).expect("parses");
    assert!(!doc["samples"].as_array().unwrap().is_empty());
    assert!(doc["error"].as_str().unwrap().contains("non-finite"));
    // The JSON says the same warnings, for a script that reads only stdout.
    let warned: Vec<&str> = doc["warnings"].as_array().unwrap().iter().map(|w| w.as_str().unwrap()).collect();
    assert_eq!(warned, lines[..4].iter().map(|l| l.strip_prefix("warning: ").unwrap()).collect::<Vec<_>>());
}

#[test]
fn output_files_that_cannot_be_written_or_would_overwrite_an_input() {
    fails(&["simulate", "--out", "/nonexistent/dir/out.csv"], 1, &["--out /nonexistent/dir/out.csv: cannot create the file"]);
    let contents = r#"{"mass_sprung_kg": 1200}"#;
    let file = scratch("car.json", contents);
    let path = file.to_str().unwrap();
    fails(&["simulate", "--params", path, "--out", path], 2, &["is the --params file"]);
    assert_eq!(std::fs::read_to_string(&file).unwrap(), contents, "the input is intact");
}

#[test]
fn runs_beyond_a_car_warn_on_stderr_and_in_the_summary() {
    // Full same-phase rear steer at the wide range's limits: the body flips, exit status 0.
    let o = fourws(&["simulate", "--input", "step", "--amplitude-deg", "68.7549", "--speed", "60", "--kl", "1", "--format", "json"]);
    assert!(o.status.success());
    let err = text(&o.stderr);
    for n in ["warning: a tyre's slip passed its peak slip angle", "warning: the car spun", "warning: after the spin the car's speed ran away", "warning: the body rolled to"] {
        assert!(err.contains(n), "{err}");
    }
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(doc["summary"]["warnings"].as_array().unwrap().len(), 4);
    // The paper's ramp stays in range: nothing to say.
    ok(&["simulate"]);
}

#[test]
fn odd_values_get_plain_answers() {
    // A count past any run's length keeps the first sample, as any count past the last would.
    let csv = ok(&["simulate", "--duration", "1", "--every", "99999999999999999999999"]);
    assert_eq!(csv.lines().count(), 2);
    // A 10 000-character value is not printed back whole.
    let long = "9".repeat(10_000) + "x";
    let o = fails(&["simulate", "--kl", &long], 2, &["--kl", "(10001 characters)"]);
    assert!(o.stderr.len() < 600, "{} bytes", o.stderr.len());
}

#[test]
fn every_step_is_checked_whatever_the_output_thinning() {
    // Regression: the step check and the warnings looked only at the rows --every kept, so a
    // braked car stepped at 50 ms rolled backwards (u < 0) with exit status 0 at --every 100.
    let base = ["simulate", "--speed", "20", "--dt", "0.05", "--mode", "brake", "--brake-torque", "2000", "--input", "constant", "--duration", "30"];
    for every in ["1", "100"] {
        let o = fourws(&[&base[..], &["--every", every]].concat());
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "--every {every}: {err}");
        assert!(err.contains("RK4's step --dt 0.05 is unstable at u = 2.19 m/s, reached at t = 2.4 s"), "--every {every}: {err}");
    }
    // The warnings, and the time they name, do not depend on it either.
    let spin = ["simulate", "--speed", "0", "--mode", "track", "--target-speed", "60", "--input", "constant", "--amplitude-deg", "68"];
    let warned = |every: &str| text(&fourws(&[&spin[..], &["--every", every]].concat()).stderr);
    let all = warned("1");
    assert!(all.contains("warning: the car spun (sideslip past 30° at t = 0.295 s)"), "{all}");
    assert_eq!(warned("100000"), all);
    // The rows are still every N-th: t = 0, 0.1, …, 10.
    let csv = ok(&["simulate", "--every", "100"]);
    assert_eq!(csv.lines().count(), 1 + 101);
    assert_eq!(last(&csv, "t"), 10.0);
}

#[test]
fn params_files_are_read_in_one_pass_with_plain_messages() {
    // Regression: each key was looked for from the start of the file; 80 000 keys took 52 s.
    let many: String = (0..80_000).map(|i| format!("\"k{i}\": 1")).collect::<Vec<_>>().join(",\n");
    let big = scratch("many.json", &format!("{{\n{many}\n}}"));
    let start = std::time::Instant::now();
    fails(&["params", "--params", big.to_str().unwrap()], 2, &["unknown field \"k0\" at line 2"]);
    // Generous on a loaded machine: it takes tens of milliseconds.
    assert!(start.elapsed().as_secs_f64() < 10.0, "{:?}", start.elapsed());
    let cases = [
        ("empty.json", "\n", "the file is empty: expected a JSON object of parameters"),
        ("nan.json", r#"{"h_m": NaN}"#, "NaN and Infinity are not JSON"),
        ("inf.json", r#"{"h_m": -Infinity}"#, "NaN and Infinity are not JSON"),
        ("huge.json", r#"{"h_m": 1e999}"#, "number out of range at line 1, column 13 (JSON numbers are finite"),
        ("big.json", r#"{"h_m": 1e308}"#, "parameter h_m = 1e308 is outside its allowed range [0, 1] at line 1"),
        // A key inside a nested object is not a second top-level key.
        ("nested.json", r#"{"x": {"mass_sprung_kg": 1}, "mass_sprung_kg": 1200}"#, "unknown field \"x\" at line 1"),
        // An escaped key is the same key.
        ("escaped.json", r#"{"h\u005fm": 0.2, "h_m": 0.3}"#, "field \"h_m\" is given twice (on line 1)"),
        ("twice.json", "{\n\"h_m\": 0.2,\n\"h_m\": 0.3\n}", "field \"h_m\" is given twice (lines 2, 3)"),
        ("quote.json", r#"{"a_m": "x\"y"}"#, "found \"x\\\"y\" at line 1"),
    ];
    for (name, contents, needle) in cases {
        let f = scratch(name, contents);
        fails(&["params", "--params", f.to_str().unwrap()], 2, &[needle]);
    }
}

#[test]
fn settings_without_effect_and_numbers_as_people_write_them() {
    // Regressions: a --t0 past the end ran a run that never steered, exit 0; --set
    // engine_model=… passed where --engine is refused; "−0.3", as the help prints it, was not a
    // number; the JSON's duration echoed the request, not the run; 1000.001 s at 1 µs read
    // "1e9 steps, more than the 1e9 allowed".
    fails(&["simulate", "--t0", "20"], 2, &["--t0 20 is not before the end of the run (--duration 10 s): the ramp input would never start"]);
    ok(&["simulate", "--t0", "9.5"]);
    fails(&["steady", "--set", "engine_model=curve"], 2, &["--set engine_model=curve applies only to fourws simulate --mode throttle or track"]);
    fails(&["figures", "--out", "x", "--set", "engine_model=curve"], 2, &["--set engine_model=curve applies only to"]);
    fails(&["simulate", "--set", "engine_model=curve"], 2, &["--set engine_model=curve applies only to --mode throttle or track"]);
    ok(&["simulate", "--set", "engine_model=curve", "--mode", "throttle", "--throttle", "0.2", "--input", "none", "--duration", "1"]);
    let typed = ok(&["simulate", "--kl", "\u{2212}0.3", "--duration", "1"]);
    assert_eq!(last(&typed, "kl"), -0.3);
    assert_eq!(typed, ok(&["simulate", "--kl", "-0.3", "--duration", "1"]));
    let table = scratch("minus.csv", "t_s,steer_deg\n0,0\n1,\u{2212}2\n");
    assert_eq!(last(&ok(&["simulate", "--input", "table", "--table", table.to_str().unwrap(), "--duration", "1"]), "delta_f_rad"), -2f64.to_radians());
    // Likewise the default t0 (0.5 s) of a run shorter than it: the ramp never started, exit 0.
    fails(&["simulate", "--duration", "0.3"], 2, &["--t0 0.5 (the default) is not before the end of the run (--duration 0.3 s): the ramp input would never start"]);
    fails(&["simulate", "--input", "sine", "--duration", "0.4"], 2, &["--t0 0.5 (the default)", "the sine input would never start"]);
    ok(&["simulate", "--input", "constant", "--duration", "0.3"]);
    let doc: serde_json::Value = serde_json::from_str(&ok(&["simulate", "--input", "none", "--format", "json", "--duration", "0.0015"])).unwrap();
    assert_eq!(doc["summary"]["integration"]["duration_s"], 0.002);
    fails(&["simulate", "--dt", "1e-6", "--duration", "1000.001"], 2, &["is 1.000001e9 steps, more than the 1e9 allowed"]);
}

#[test]
fn help_lists_engine_only_where_an_engine_acts_and_says_brake_torque_is_per_axle_pair() {
    // Regression: steady's and figures' help listed --engine, which they always refuse.
    for command in ["steady", "figures"] {
        let help = ok(&[command, "--help"]);
        assert!(!help.contains("--engine"), "{command} --help lists --engine");
    }
    for command in ["simulate", "params"] {
        assert!(ok(&[command, "--help"]).contains("--engine LAW"), "{command} --help");
    }
    // Still parsed, so that the message says where it applies.
    fails(&["steady", "--engine", "curve"], 2, &["--engine applies only to fourws simulate --mode throttle or track"]);
    // Regression: "total brake torque", though (28) gives the four wheels 2·Tbrk in all.
    let help = ok(&["simulate", "--help"]);
    assert!(!help.contains("total brake torque"));
    assert!(help.contains("2·Tbrk in all"), "{help}");
    assert!(!ok(&["scenarios"]).contains("total brake torque"));
}

#[test]
fn messages_say_what_is_wrong_in_plain_words() {
    // Regressions, each once garbled or missing: "--set mass_sprung_kg=:  is not a finite
    // number"; figures into a file's name: "File exists"; "zero-sideslip": "no such file";
    // `fourws help version`: "unknown command".
    fails(&["simulate", "--set", "mass_sprung_kg="], 2, &["mass_sprung_kg needs a value after the =", "[50, 20000] kg"]);
    let file = scratch("in-the-way.csv", "t\n");
    let f = file.to_str().unwrap();
    fails(&["figures", "--out", f, "--input", "ramp"], 1, &[f, "a file stands where the path needs a directory"]);
    fails(&["simulate", "--kl-schedule", "zero-sideslip"], 2, &["did you mean zero_sideslip"]);
    fails(&["steady", "--kl-schedule", "ZeroSideslip"], 2, &["did you mean zero_sideslip"]);
    let help = ok(&["help", "version"]);
    assert!(help.contains("fourws version") && help.contains("--version"), "{help}");
    assert!(ok(&["--help"]).contains("  version "));
    assert_eq!(ok(&["version"]), ok(&["--version"]));
}

#[test]
fn steady_flags_an_unstable_turn() {
    // Regression: a rear-weak car past its critical speed got an equilibrium (a left turn under
    // right steer) printed as its steady turn, though `simulate` spins instead.
    let weak = ["--preset", "damped", "--set", "c1_rear_n_per_rad=15000", "--set", "c3_rear_n_per_rad3=15000", "--amplitude-deg", "0.5"];
    let mut args = vec!["steady", "--speed", "20"];
    args.extend(weak);
    let text = ok(&args);
    assert!(text.contains("Warning: unstable."), "{text}");
    args.extend(["--format", "json"]);
    let doc: serde_json::Value = serde_json::from_str(&ok(&args)).unwrap();
    assert_eq!(doc["unstable"], true);
    assert!(doc["growth_rate_per_s"].as_f64().unwrap() > 0.1);
    // Below the critical speed, and the paper car anywhere: no warning.
    let mut args = vec!["steady", "--speed", "10"];
    args.extend(weak);
    assert!(!ok(&args).contains("unstable"));
    let doc: serde_json::Value = serde_json::from_str(&ok(&["steady", "--format", "json"])).unwrap();
    assert_eq!(doc["unstable"], false);
}

#[test]
fn a_zero_sideslip_schedule_held_at_its_limit_says_so() {
    // Regression: below about 6 m/s Kl0 lies past −1; the schedule was held at −1 without a word,
    // though the help said it zeroes the sideslip.
    let o = fourws(&["simulate", "--kl-schedule", "zero_sideslip", "--speed", "4", "--duration", "2"]);
    let err = text(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.starts_with("warning: the zero_sideslip schedule's Kl0 lay past -1 (Kl0 = -1.42 at u = 4 m/s, t = 0 s)"), "{err}");
    assert!(ok(&["steady", "--kl-schedule", "zero_sideslip", "--speed", "4"]).contains("Kl is held at -1"));
    // Where Kl0 lies inside: quiet.
    ok(&["simulate", "--kl-schedule", "zero_sideslip", "--speed", "10", "--duration", "2"]);
    assert!(!ok(&["steady", "--kl-schedule", "zero_sideslip", "--speed", "10"]).contains("held"));
}

#[test]
fn a_car_driven_past_the_top_of_the_speed_range_says_so() {
    // Regression: full throttle from rest with the constant engine law ran on to 105 m/s in 60 s
    // (its wheels at 350 rad/s) with exit 0 and not a word, though --speed accepts at most 60 m/s.
    let o = fourws(&["simulate", "--speed", "0", "--mode", "throttle", "--throttle", "1", "--input", "none", "--duration", "40", "--every", "1000"]);
    let err = text(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.starts_with("warning: the car passed 60 m/s forwards at t = 2"), "{err}");
    assert!(err.contains("the constant engine law keeps its torque at any speed"), "{err}");
    let o = fourws(&[
        "simulate", "--speed", "0", "--mode", "throttle", "--throttle", "1", "--input", "none", "--duration", "40", "--every", "1000", "--format", "json",
    ]);
    let doc: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    assert_eq!(doc["summary"]["warnings"].as_array().unwrap().len(), 1);
    // With the power curve the car tops out well below: quiet.
    ok(&["simulate", "--speed", "0", "--mode", "throttle", "--throttle", "1", "--engine", "curve", "--input", "none", "--duration", "40", "--every", "1000"]);
}

#[test]
fn a_spun_car_whose_speed_runs_away_says_so() {
    // Regression: at 68.75° and 60 m/s with Kl = 1 in hold mode, u stays 60 m/s while the spin's
    // sideways speed reaches 866 m/s in 3 s; only the spin and the roll were warned.
    let args = ["simulate", "--input", "constant", "--amplitude-deg", "68.75", "--speed", "60", "--kl", "1", "--duration", "3", "--every", "1000"];
    let o = fourws(&args);
    let err = text(&o.stderr);
    assert!(o.status.success(), "{err}");
    let line = err.lines().find(|l| l.contains("speed ran away")).unwrap_or_else(|| panic!("{err}"));
    assert!(line.starts_with("warning: after the spin the car's speed ran away, past 100 m/s (360 km/h) at t = 0."), "{line}");
    assert!(!err.contains("m/s forwards"), "u is held at 60: {err}");
    // A spin that slides and slows (30 m/s, Kl = −1, 20°, coasting): the spin alone.
    let o = fourws(&["simulate", "--input", "constant", "--amplitude-deg", "20", "--speed", "30", "--kl", "-1", "--throttle", "0", "--duration", "6", "--every", "1000"]);
    let err = text(&o.stderr);
    assert!(err.contains("the car spun"), "{err}");
    assert!(!err.contains("ran away"), "{err}");
}
