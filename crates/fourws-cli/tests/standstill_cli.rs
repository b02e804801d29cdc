//! The standstill regime of MODEL.md §9 from the command line, as CommonRoad's
//! zero-initial-velocity tests do for their models: `fourws simulate --speed 0 ...`
//!
//! * no input at all (every mode that applies no drive): every state and both accelerations
//!   stay 0 (or below 1e-12), with both integrators;
//! * throttle from rest: the car moves off forwards, u never decreases and never goes negative;
//! * brake at rest: the car stays where it is and never moves backwards;
//! * full lock (±40°, Kl ±1) at rest with the throttle closed: no NaN anywhere, no creep, no spin;
//! * speed tracking from rest to 5 m/s: the car drives off and reaches the target
//!   (u = 5·(1 − e^(−t/2)) for τ_u = 2 s, a_drive = 3 m/s²: 4.9998 m/s at 20 s).
//!
//! (tests/cli.rs has the first drive-off check; these cover the rest of the regime.)

use std::process::Command;

/// A CSV table from `fourws simulate`: header names and rows.
struct Table {
    names: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Table {
    fn col(&self, name: &str) -> Vec<f64> {
        let i = self.names.iter().position(|n| n == name).unwrap_or_else(|| panic!("no column {name}"));
        self.rows.iter().map(|r| r[i]).collect()
    }
    fn last(&self, name: &str) -> f64 {
        *self.col(name).last().expect("rows")
    }
}

/// Runs `fourws simulate ARGS`, which must succeed silently, and parses its CSV.
fn simulate(args: &[&str]) -> Table {
    let o = Command::new(env!("CARGO_BIN_EXE_fourws")).arg("simulate").args(args).output().expect("the binary runs");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "fourws simulate {args:?} failed ({:?}): {err}", o.status);
    assert!(o.stderr.is_empty(), "fourws simulate {args:?} wrote to stderr: {err}");
    let text = String::from_utf8(o.stdout).expect("UTF-8 output");
    let mut lines = text.lines();
    let names: Vec<String> = lines.next().expect("a header").split(',').map(str::to_string).collect();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse::<f64>().unwrap_or_else(|_| panic!("not a number: {x:?} in {l}"))).collect())
        .collect();
    assert!(rows.len() > 1, "fourws simulate {args:?}: no rows");
    for r in &rows {
        assert_eq!(r.len(), names.len());
        // Every value a finite number; only the turning radius may be infinite (r = 0).
        for (n, x) in names.iter().zip(r) {
            assert!(x.is_finite() || (n == "radius_m" && x.is_infinite()), "fourws simulate {args:?}: {n} = {x}");
        }
    }
    Table { names, rows }
}

const STATES: [&str; 10] = ["x", "y", "psi", "u", "v", "r", "phi", "theta", "p_rad_s", "q_rad_s"];

fn max_abs(t: &Table, name: &str) -> f64 {
    t.col(name).iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

#[test]
fn at_rest_without_input_everything_stays_zero() {
    let modes: [&[&str]; 5] = [
        &[],
        &["--mode", "throttle", "--throttle", "0"],
        &["--mode", "brake", "--brake-torque", "0"],
        &["--mode", "track", "--target-speed", "0"],
        &["--mode", "hold"],
    ];
    for mode in modes {
        for method in [&["--method", "rk4"][..], &["--method", "dopri5", "--rtol", "1e-8", "--atol", "1e-8"][..]] {
            let mut args = vec!["--speed", "0", "--input", "none", "--duration", "5", "--every", "10"];
            args.extend_from_slice(mode);
            args.extend_from_slice(method);
            let t = simulate(&args);
            assert_eq!(t.col("u")[0], 0.0);
            for name in STATES.iter().chain(&["ax_m_s2", "ay"]) {
                let m = max_abs(&t, name);
                assert!(m < 1e-12, "{args:?}: {name} reaches {m:e} at rest");
            }
            assert!(t.col("radius_m").iter().all(|r| r.is_infinite()), "{args:?}: a radius without yaw");
        }
    }
}

#[test]
fn held_at_rest_a_steering_input_is_refused_as_without_effect() {
    // Regression: `--speed 0` in hold mode with the default ramp ran 10 s of zeros, exit 0, where
    // `figures --speed 0` is refused: the car never moves, so its steering does nothing.
    let o = Command::new(env!("CARGO_BIN_EXE_fourws")).args(["simulate", "--speed", "0"]).output().expect("the binary runs");
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8(o.stderr).unwrap();
    assert!(err.starts_with("error: --speed 0 in hold mode holds the car at rest, so the ramp input steers wheels that never roll"), "{err}");
    // At rest with no input (the check above), or driving off: accepted.
    simulate(&["--speed", "0", "--mode", "hold", "--input", "none", "--duration", "1"]);
    simulate(&["--speed", "0", "--mode", "track", "--target-speed", "5", "--duration", "1"]);
}

#[test]
fn from_rest_with_throttle_it_moves_off_forwards() {
    // The default input is the paper's 2° ramp from t = 0.5 s: the car also turns right.
    let t = simulate(&["--speed", "0", "--mode", "throttle", "--throttle", "0.3", "--duration", "10", "--every", "10"]);
    let u = t.col("u");
    assert_eq!(u[0], 0.0);
    assert!(u[1] > 0.0, "does not move off at once: u = {}", u[1]);
    assert!(u.windows(2).all(|w| w[1] >= w[0]), "u decreases while the throttle is open");
    assert!(u.iter().all(|&x| x >= 0.0), "u goes negative");
    let x = t.col("x");
    assert!(x.windows(2).all(|w| w[1] >= w[0]), "the car moves backwards along X");
    assert!(t.last("u") > 3.0 && t.last("x") > 10.0, "only u = {}, x = {} after 10 s", t.last("u"), t.last("x"));
    assert!(t.last("psi") > 0.0 && t.last("y") > 0.0, "a right ramp turns right: ψ = {}, y = {}", t.last("psi"), t.last("y"));
}

#[test]
fn at_rest_with_the_brake_on_it_stays_and_never_moves_backwards() {
    for extra in [&[][..], &["--input", "constant", "--amplitude-deg", "40", "--kl", "-1"][..]] {
        let mut args = vec!["--speed", "0", "--mode", "brake", "--brake-torque", "1000", "--duration", "10", "--every", "10"];
        args.extend_from_slice(extra);
        let t = simulate(&args);
        let min_u = t.col("u").iter().fold(f64::INFINITY, |m, &x| m.min(x));
        assert!(min_u >= -1e-9, "{args:?}: u reaches {min_u:e}");
        for name in STATES {
            let m = max_abs(&t, name);
            assert!(m < 1e-12, "{args:?}: {name} reaches {m:e} with the brake on at rest");
        }
    }
}

#[test]
fn at_rest_at_full_lock_with_the_throttle_closed_nothing_creeps_or_spins() {
    for amplitude in ["40", "-40"] {
        for kl in ["-1", "0", "1"] {
            let args = [
                "--speed", "0", "--input", "constant", "--amplitude-deg", amplitude, "--kl", kl, "--mode", "throttle", "--throttle",
                "0", "--duration", "10", "--every", "10",
            ];
            // `simulate` has checked that every value is a finite number (no NaN).
            let t = simulate(&args);
            for name in ["u", "v", "r", "psi"] {
                let m = max_abs(&t, name);
                assert!(m < 1e-9, "{args:?}: {name} reaches {m:e}");
            }
            let (x, y) = (max_abs(&t, "x"), max_abs(&t, "y"));
            assert!(x < 1e-6 && y < 1e-6, "{args:?}: creeps to |X| {x:e}, |Y| {y:e}");
            assert!(t.col("delta_f_rad").iter().all(|d| (d.abs() - 40f64.to_radians()).abs() < 1e-12), "{args:?}: not at full lock");
        }
    }
}

#[test]
fn tracking_5_m_s_from_rest_drives_off_and_reaches_it() {
    let t = simulate(&["--speed", "0", "--mode", "track", "--target-speed", "5", "--input", "none", "--duration", "20", "--every", "100"]);
    let (time, u) = (t.col("t"), t.col("u"));
    assert!(u.windows(2).all(|w| w[1] >= w[0]), "u decreases on the way to the target");
    assert!(u.iter().all(|&x| x >= 0.0));
    // u̇ = clamp((5 − u)/2, −6, 3) never reaches the clamp here: u = 5(1 − e^{−t/2}).
    for (tt, uu) in time.iter().zip(&u) {
        let want = 5.0 * (1.0 - (-tt / 2.0).exp());
        assert!((uu - want).abs() < 1e-3, "t = {tt}: u = {uu}, tracker's ODE {want}");
    }
    assert!((t.last("u") - 5.0).abs() < 1e-3, "u(20 s) = {}", t.last("u"));
    assert!(t.last("x") > 70.0, "x(20 s) = {}", t.last("x"));
    // The same from JSON: the summary's final state.
    let o = Command::new(env!("CARGO_BIN_EXE_fourws"))
        .args(["simulate", "--speed", "0", "--mode", "track", "--target-speed", "5", "--input", "none", "--duration", "20", "--every", "1000", "--format", "json"])
        .output()
        .expect("the binary runs");
    assert!(o.status.success());
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let u_end = v["summary"]["final_state"]["u_m_s"].as_f64().expect("final u");
    assert!((u_end - 5.0).abs() < 1e-3, "final u {u_end}");
}
