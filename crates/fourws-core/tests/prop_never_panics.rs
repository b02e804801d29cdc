//! Property and fuzz tests of the core's public entry points: `run`, `step`, `evaluate` and
//! `steady_state` never panic and never hang, whatever they are given.
//!
//! * Arbitrary parameter sets: every field anywhere in f64 (NaN, ±∞, huge, subnormal), or
//!   uniformly inside its `PARAM_SPECS` range, or its paper value; the three model options.
//! * Arbitrary inputs: steer, Kl (constant, zero-sideslip schedule, tables of 1–16 points),
//!   every longitudinal mode with its setting in and out of range and NaN; every steering
//!   scenario with arbitrary settings and tables; arbitrary initial states; arbitrary step sizes,
//!   durations (bounded so that a case stays below 2 000 steps), methods and tolerances.
//! * Outcomes: a run either completes with every emitted sample finite (the turning radius may
//!   be ±∞ when r = 0) or returns an `Err` whose `Display` names the offending field or input,
//!   or the simulated time at which it stopped. `step` leaves the state unchanged on error and
//!   returns a finite state on success; `evaluate` fails only with a time-naming error.
//! * Within the model's range (paper or damped preset with any option, |δf| ≤ 10°, u0 ≤ 40 m/s,
//!   dt ≤ 2 ms, Kl within ±1, throttle/brake/track settings in range) a 2 s run completes.
//!
//! Each case runs on a worker thread under a deadline and `catch_unwind`, so that a panic or a
//! hang is reported with the case that caused it. Case counts are fixed (no persistence file,
//! bounded shrinking): the file runs in a few seconds with `cargo test --release`.

use fourws_core::error::{Error, MessageNum};
use fourws_core::run::{DT_MAX_S, DT_MIN_S};
use fourws_core::scenario::{Drive, ScenarioDrive, SteerTable, AMPLITUDE_MAX_DEG};
use fourws_core::steady::steady_state;
use fourws_core::{
    evaluate, run, run_dense, step, AeroModel, EngineModel, Inputs, KlTable, Longitudinal, Method, Params, Preset, RearSteer,
    RunConfig, Scenario, ScenarioKind, State, TyreModel, PARAM_SPECS,
};
use proptest::prelude::*;
use proptest::test_runner::{Config as ProptestConfig, RngSeed};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::mpsc;
use std::time::Duration;

/// Index of the `radius_m` channel, the one channel that may be ±∞ (straight running).
const RADIUS: usize = 38;
/// Largest number of fixed steps (or output intervals) one generated run may take.
const MAX_STEPS: u64 = 2000;
/// How long one case may take before it counts as a hang.
const DEADLINE: Duration = Duration::from_secs(20);

/// A fixed seed, so that the suite is deterministic; `PROPTEST_RNG_SEED=<u64>` explores others.
fn config(cases: u32) -> ProptestConfig {
    let default = ProptestConfig::default();
    let rng_seed = match default.rng_seed {
        RngSeed::Random => RngSeed::Fixed(0x0046_4f55_5257_5321),
        fixed => fixed,
    };
    ProptestConfig { cases, failure_persistence: None, max_shrink_iters: 256, max_shrink_time: 30_000, rng_seed, ..default }
}

macro_rules! unchecked_setter {
    ($($name:ident),* $(,)?) => {
        /// The numeric fields this file can set to any value (checked against `PARAM_SPECS` below).
        const KNOWN_FIELDS: &[&str] = &[$(stringify!($name)),*];
        /// Sets the field `name` to `value` without any check; false for a name not listed here.
        fn set_unchecked(p: &mut Params, name: &str, value: f64) -> bool {
            match name {
                $( stringify!($name) => { p.$name = value; true } )*
                _ => false,
            }
        }
    };
}

unchecked_setter!(
    c_m, h_m, mass_unsprung_kg, mass_sprung_kg, iz_kgm2, ixz_sprung_kgm2, ix_sprung_kgm2, iy_sprung_kgm2, a_m, b_m,
    track_m, c1_front_n_per_rad, c1_rear_n_per_rad, c3_front_n_per_rad3, c3_rear_n_per_rad3, air_density_kg_m3, cx, cy,
    area_x_m2, area_y_m2, hsg_m, hcg_m, k_roll_nm_per_rad, k_pitch_nm_per_rad, c_roll_nms_per_rad, c_pitch_nms_per_rad,
    i_wheel_front_kgm2, i_driveline_kgm2, wheel_radius_m, rr_offset_m, brake_front_share, krsf, engine_torque_nm,
    gear_ratio, final_drive_ratio, driveline_efficiency, gravity_m_s2, engine_pmax_kw, engine_np_rpm, engine_c1,
    engine_c2, u_floor_m_s, standstill_blend_m_s, standstill_friction_m_s, kinematic_relax_s,
    track_tau_s, track_accel_max_m_s2, track_decel_max_m_s2, track_stop_decel_m_s2, track_retard_torque_nm,
);

/// `base` with its numeric fields set to `values` (in `PARAM_SPECS` order, by name), unchecked.
fn params_from_values(base: Params, values: &[f64]) -> Params {
    let mut p = base;
    for (spec, &x) in PARAM_SPECS.iter().zip(values) {
        // In range: through the checked setter; anything else: straight into the field.
        if p.set(spec.name, x).is_err() {
            set_unchecked(&mut p, spec.name, x);
        }
    }
    p
}

#[test]
fn every_schema_field_can_be_set_to_anything() {
    let missing: Vec<&str> = PARAM_SPECS.iter().map(|s| s.name).filter(|n| !KNOWN_FIELDS.contains(n)).collect();
    assert!(missing.is_empty(), "add {missing:?} to unchecked_setter! so that the fuzzer reaches them");
    let values: Vec<f64> = (0..PARAM_SPECS.len()).map(|i| -1.0e9 - i as f64).collect();
    assert_eq!(params_from_values(Params::paper(), &values).values().to_vec(), values);
}

// ------------------------------------------------------------------------------ strategies

/// Any f64: every class (NaN, ±∞, subnormal, ±0, normal), the extremes, and ordinary values.
fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => any::<f64>(),
        3 => prop::sample::select(vec![
            f64::NAN,
            -f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.0,
            -0.0,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            5e-324,
            1e300,
            -1e300,
            1e-300,
            1.0,
            -1.0,
        ]),
        3 => -1.0e6..1.0e6f64,
    ]
}

/// One field: its paper value, a value inside its range (including the ends), or anything.
fn field_value(min: f64, max: f64, default: f64, wild: u32) -> BoxedStrategy<f64> {
    prop_oneof![
        6 => Just(default),
        3 => min..=max,
        1 => prop::sample::select(vec![min, max]),
        wild => any_f64(),
    ]
    .boxed()
}

fn options() -> impl Strategy<Value = (TyreModel, AeroModel, EngineModel)> {
    (
        prop::sample::select(vec![TyreModel::Paper, TyreModel::Saturate]),
        prop::sample::select(vec![AeroModel::Quadratic, AeroModel::PaperLinear]),
        prop::sample::select(vec![EngineModel::Constant, EngineModel::Curve]),
    )
}

/// Parameter sets; `wild` weighs arbitrary f64 values against in-range ones (0: in range only).
fn params(wild: u32) -> impl Strategy<Value = Params> {
    let fields: Vec<BoxedStrategy<f64>> = PARAM_SPECS.iter().map(|s| field_value(s.min, s.max, s.default, wild)).collect();
    (prop::sample::select(vec![Preset::Paper, Preset::Damped]), fields, options()).prop_map(|(preset, values, (t, a, e))| {
        let mut p = params_from_values(preset.params(), &values);
        p.tyre_model = t;
        p.aero_model = a;
        p.engine_model = e;
        p
    })
}

/// Parameter sets of which every field is anywhere in f64 (mostly invalid).
fn params_anything() -> impl Strategy<Value = Params> {
    let fields: Vec<BoxedStrategy<f64>> = PARAM_SPECS.iter().map(|_| any_f64().boxed()).collect();
    (fields, options()).prop_map(|(values, (t, a, e))| Params {
        tyre_model: t,
        aero_model: a,
        engine_model: e,
        ..params_from_values(Params::paper(), &values)
    })
}

/// Strictly increasing x, deduplicated: what the table constructors accept (if x and y are in range).
fn increasing(mut pts: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    pts.dedup_by(|b, a| b.0 <= a.0);
    pts
}

/// A steer table's points for the life of the test: a strategy's values must own their data, and
/// a `SteerTable` borrows its points (a few KB per case, freed when the test process ends).
fn leak(pts: Vec<(f64, f64)>) -> &'static [(f64, f64)] {
    pts.leak()
}

fn kl_table() -> impl Strategy<Value = KlTable> {
    prop_oneof![
        // One point is the corner case of the interpolation (no interval to search).
        3 => (0.0..=60.0f64, -1.0..=1.0f64).prop_map(|p| vec![p]),
        2 => prop::collection::vec((0.0..=60.0f64, -1.0..=1.0f64), 1..=16).prop_map(increasing),
    ]
    .prop_map(|pts| KlTable::new(&pts).expect("a valid Kl table"))
}

fn steer_table() -> impl Strategy<Value = SteerTable<'static>> {
    let a = AMPLITUDE_MAX_DEG;
    prop_oneof![
        2 => (0.0..=10.0f64, -a..=a).prop_map(|p| vec![p]),
        3 => prop::collection::vec((0.0..=10.0f64, -a..=a), 1..=300).prop_map(increasing),
    ]
    .prop_map(|pts| SteerTable::new(leak(pts)).expect("a valid steer table"))
}

fn rear_steer() -> impl Strategy<Value = RearSteer> {
    prop_oneof![
        2 => any_f64().prop_map(RearSteer::Ratio),
        3 => (-1.0..=1.0f64).prop_map(RearSteer::Ratio),
        1 => Just(RearSteer::ZeroSideslip),
        2 => kl_table().prop_map(RearSteer::Table),
    ]
}

fn longitudinal() -> impl Strategy<Value = Longitudinal> {
    let setting = |lo: f64, hi: f64| prop_oneof![2 => any_f64(), 3 => lo..=hi];
    prop_oneof![
        Just(Longitudinal::Hold),
        setting(0.0, 1.0).prop_map(|throttle| Longitudinal::Throttle { throttle }),
        setting(0.0, 20_000.0).prop_map(|torque_nm| Longitudinal::Brake { torque_nm }),
        setting(0.0, 60.0).prop_map(|target_m_s| Longitudinal::Track { target_m_s }),
    ]
}

fn inputs() -> impl Strategy<Value = Inputs> {
    (prop_oneof![2 => any_f64(), 2 => -1.3..1.3f64, 1 => -0.18..0.18f64], rear_steer(), longitudinal())
        .prop_map(|(steer_front_rad, rear_steer, longitudinal)| Inputs { steer_front_rad, rear_steer, longitudinal })
}

fn scenario() -> impl Strategy<Value = Scenario<'static>> {
    let setting = |lo: f64, hi: f64| prop_oneof![1 => any_f64(), 3 => lo..=hi];
    (
        prop::sample::select(ScenarioKind::ALL.to_vec()),
        setting(-AMPLITUDE_MAX_DEG, AMPLITUDE_MAX_DEG),
        setting(0.0, 2.0),
        setting(1e-3, 2.0),
        setting(1e-3, 2.0),
        setting(1e-3, 100.0),
        prop::option::weighted(0.9, steer_table()),
    )
        .prop_map(|(kind, amplitude_deg, t0_s, ramp_s, period_s, frequency_hz, table)| Scenario {
            kind,
            amplitude_deg,
            t0_s,
            ramp_s,
            period_s,
            frequency_hz,
            table,
        })
}

fn initial_state() -> impl Strategy<Value = State> {
    prop_oneof![
        3 => prop_oneof![Just(0.0), 0.0..=60.0f64, -5.0..0.0f64, any_f64()].prop_map(State::straight),
        1 => (prop_oneof![Just(0.0), any_f64()], prop::array::uniform10(prop_oneof![3 => -2.0..2.0f64, 1 => any_f64()]))
            .prop_map(|(t, s)| State::from_vector(t, &s)),
    ]
}

/// Run settings; a valid configuration never has more than [`MAX_STEPS`] steps.
fn run_config() -> impl Strategy<Value = RunConfig> {
    let dt = prop_oneof![3 => DT_MIN_S..=DT_MAX_S, 3 => 1e-4..=2e-3, 1 => any_f64()];
    let method = prop_oneof![
        4 => Just(Method::Rk4),
        1 => (prop_oneof![1e-8..1e-3, any_f64()], prop_oneof![1e-8..1e-3, any_f64()])
            .prop_map(|(rtol, atol)| Method::Dopri5 { rtol, atol }),
    ];
    (dt, prop_oneof![3 => (0u64..=MAX_STEPS).prop_map(Some), 1 => any_f64().prop_map(|_| None)], any_f64(), method, prop_oneof![5 => 1usize..4, 1 => Just(0usize), 1 => any::<usize>()])
        .prop_map(|(dt_s, steps, wild_duration, method, every)| {
            let duration_s = match steps {
                Some(n) => n as f64 * dt_s,
                None => wild_duration,
            };
            let mut cfg = RunConfig { duration_s, dt_s, method, every };
            if cfg.validate().is_ok() && cfg.steps() > MAX_STEPS {
                cfg.duration_s = MAX_STEPS as f64 * cfg.dt_s;
            }
            // Adaptive runs: each output interval may take many internal steps; keep them short.
            if matches!(cfg.method, Method::Dopri5 { .. }) && cfg.validate().is_ok() {
                cfg.duration_s = cfg.duration_s.min(0.2);
            }
            cfg
        })
}

// ------------------------------------------------------------------------------- checking

/// Runs `f` on a worker thread under [`DEADLINE`]; a panic or a hang fails with `label`.
fn guarded<T: Send + 'static>(label: String, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let r = catch_unwind(AssertUnwindSafe(f)).map_err(|payload| {
            payload
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "(non-string panic payload)".to_string())
        });
        let _ = tx.send(r);
    });
    match rx.recv_timeout(DEADLINE) {
        Ok(Ok(v)) => v,
        Ok(Err(msg)) => panic!("PANIC: {msg}\n  case: {label}"),
        Err(_) => panic!("HANG: still running after {DEADLINE:?}\n  case: {label}"),
    }
}

/// Whether the error's text names its cause: the field or input, or the simulated time.
fn names_its_cause(e: &Error) -> Result<(), String> {
    let msg = e.to_string();
    let ok = match *e {
        Error::ParamOutOfRange { name, .. }
        | Error::ParamConstraint { name, .. }
        | Error::BadOption { name, .. }
        | Error::InputOutOfRange { name, .. }
        | Error::BadTable { name, .. } => !name.is_empty() && msg.contains(name),
        // Numbers as messages write them (huge ones in exponent form).
        Error::NonFinite { t_s, state } => msg.contains(&format!("t = {} s", MessageNum(t_s))) && msg.contains(state),
        Error::Singular { t_s } | Error::StepTooSmall { t_s } => msg.contains(&format!("t = {} s", MessageNum(t_s))),
        Error::NoSteadyState { reason } => !reason.is_empty() && msg.contains(reason),
        Error::UnknownParameter => false,
    };
    if ok {
        Ok(())
    } else {
        Err(format!("error {e:?} does not name its cause: \"{msg}\""))
    }
}

fn is_time_error(e: &Error) -> bool {
    matches!(e, Error::NonFinite { .. } | Error::Singular { .. } | Error::StepTooSmall { .. })
}

/// Every channel finite except the radius, which may be ±∞ (never NaN).
fn sample_ok(s: &[f64]) -> Result<(), String> {
    for (i, x) in s.iter().enumerate() {
        let fine = x.is_finite() || (i == RADIUS && x.is_infinite());
        if !fine {
            return Err(format!("channel {} ({}) = {x} at t = {}", i, fourws_core::CHANNELS[i].name, s[0]));
        }
    }
    Ok(())
}

/// Runs one case with `run` and checks its outcome; `Err` describes what is wrong.
fn check_run(p: Params, init: State, drive: ScenarioDrive, cfg: RunConfig) -> Result<Result<(), Error>, String> {
    check_run_with(p, init, drive, cfg, None)
}

/// The same with `run_dense` at `(rtol, atol)` when `dense` is given.
fn check_run_with(
    p: Params,
    init: State,
    drive: ScenarioDrive,
    cfg: RunConfig,
    dense: Option<(f64, f64)>,
) -> Result<Result<(), Error>, String> {
    let mut bad_sample: Option<String> = None;
    let mut rows = 0u64;
    let emit = |s: &fourws_core::Sample| {
        rows += 1;
        if bad_sample.is_none() {
            bad_sample = sample_ok(s).err();
        }
    };
    let result = match dense {
        None => run(&p, &init, &drive, &cfg, emit),
        Some((rtol, atol)) => run_dense(&p, &init, &drive, &cfg, rtol, atol, emit),
    };
    // What the settings are validated as: `run_dense` runs Dormand–Prince whatever cfg.method says.
    let cfg = match dense {
        None => cfg,
        Some((rtol, atol)) => RunConfig { method: Method::Dopri5 { rtol, atol }, ..cfg },
    };
    if let Some(m) = bad_sample {
        return Err(format!("emitted a non-finite sample: {m} (run result {result:?})"));
    }
    match result {
        Ok(summary) => {
            if let Some(name) = summary.final_state.first_non_finite() {
                return Err(format!("completed with a non-finite final state ({name})"));
            }
            // Samples at i = 0, every, 2·every, … ≤ steps, whatever the method.
            let want = summary.steps / cfg.every as u64 + 1;
            if rows != want {
                return Err(format!("emitted {rows} samples, expected {want}"));
            }
            Ok(Ok(()))
        }
        Err(e) => {
            names_its_cause(&e)?;
            // Validation comes first, and names exactly what validation names.
            // (Compared as text: an error holding a NaN value is not == to itself.)
            let same = |a: &Error, b: &Error| format!("{a:?}") == format!("{b:?}");
            if let Err(v) = p.validate() {
                if !same(&e, &v) {
                    return Err(format!("params are invalid ({v}) but run returned {e}"));
                }
            } else if let Err(v) = cfg.validate() {
                if !same(&e, &v) {
                    return Err(format!("settings are invalid ({v}) but run returned {e}"));
                }
            } else if let Err(v) = drive.validate() {
                if !same(&e, &v) {
                    return Err(format!("the scenario is invalid ({v}) but run returned {e}"));
                }
            } else if !is_time_error(&e) && !matches!(e, Error::InputOutOfRange { .. } | Error::NonFinite { .. }) {
                return Err(format!("valid params and settings, but run returned {e:?}"));
            }
            Ok(Err(e))
        }
    }
}

// ------------------------------------------------------------------------------ properties

proptest! {
    #![proptest_config(config(400))]

    /// `run` with anything: it returns, never panics, and its outcome is one of the two allowed.
    #[test]
    fn run_with_arbitrary_everything_completes_finite_or_names_the_cause(
        p in prop_oneof![1 => params_anything(), 2 => params(2), 3 => params(0)],
        init in initial_state(),
        sc in scenario(),
        base in inputs(),
        cfg in run_config(),
    ) {
        let label = format!("run(params {p:?}, initial {init:?}, scenario {sc:?}, inputs {base:?}, cfg {cfg:?})");
        let outcome = guarded(label.clone(), move || check_run(p, init, sc.drive(base), cfg));
        if let Err(m) = outcome {
            prop_assert!(false, "{m}\n  case: {label}");
        }
    }
}

proptest! {
    #![proptest_config(config(200))]

    /// `run_dense` (Dormand–Prince with dense output) with anything, tolerances included.
    #[test]
    fn run_dense_with_arbitrary_everything_completes_finite_or_names_the_cause(
        p in prop_oneof![1 => params_anything(), 2 => params(2), 3 => params(0)],
        init in initial_state(),
        sc in scenario(),
        base in inputs(),
        cfg in run_config(),
        rtol in prop_oneof![3 => 1e-8..1e-2f64, 1 => any_f64()],
        atol in prop_oneof![3 => 1e-8..1e-2f64, 1 => any_f64()],
    ) {
        // Adaptive steps per output are unbounded: keep the span short.
        let cfg = RunConfig { duration_s: cfg.duration_s.min(0.2), ..cfg };
        let label = format!("run_dense(params {p:?}, initial {init:?}, scenario {sc:?}, inputs {base:?}, cfg {cfg:?}, rtol {rtol}, atol {atol})");
        let outcome = guarded(label.clone(), move || check_run_with(p, init, sc.drive(base), cfg, Some((rtol, atol))));
        if let Err(m) = outcome {
            prop_assert!(false, "{m}\n  case: {label}");
        }
    }
}

proptest! {
    #![proptest_config(config(3000))]

    /// `step` and `evaluate` check nothing up front: they must still not panic on any input.
    #[test]
    fn step_and_evaluate_never_panic(
        p in prop_oneof![1 => params_anything(), 1 => params(3), 1 => params(0)],
        s in initial_state(),
        inp in inputs(),
        dt in prop_oneof![2 => any_f64(), 3 => 1e-6..0.05f64],
    ) {
        let label = format!("step/evaluate(params {p:?}, state {s:?}, inputs {inp:?}, dt {dt})");
        let outcome = guarded(label.clone(), move || -> Result<(), String> {
            match evaluate(&p, s.t_s, &s.vector(), &inp) {
                Ok(_) => {}
                Err(e) => {
                    names_its_cause(&e)?;
                    if !matches!(e, Error::NonFinite { .. } | Error::Singular { .. }) {
                        return Err(format!("evaluate returned {e:?}"));
                    }
                }
            }
            let mut st = s;
            match step(&p, &mut st, &inp, dt) {
                Ok(_) => {
                    if let Some(name) = st.first_non_finite() {
                        return Err(format!("step returned Ok with a non-finite state ({name})"));
                    }
                }
                Err(e) => {
                    names_its_cause(&e)?;
                    let same = st.vector().map(f64::to_bits) == s.vector().map(f64::to_bits) && st.t_s.to_bits() == s.t_s.to_bits();
                    if !same {
                        return Err(format!("step failed ({e}) but changed the state to {st:?}"));
                    }
                }
            }
            Ok(())
        });
        if let Err(m) = outcome {
            prop_assert!(false, "{m}\n  case: {label}");
        }
    }

    /// `steady_state` with anything: a converged, finite, physical turn or a named error.
    #[test]
    fn steady_state_never_panics(
        p in prop_oneof![1 => params_anything(), 1 => params(2), 2 => params(0)],
        u in prop_oneof![1 => any_f64(), 3 => 0.0..=60.0f64],
        steer in prop_oneof![1 => any_f64(), 3 => -1.2..=1.2f64, 2 => -0.1..=0.1f64],
        kl in prop_oneof![1 => any_f64(), 3 => -1.0..=1.0f64],
    ) {
        let label = format!("steady_state(params {p:?}, u {u}, steer {steer}, kl {kl})");
        let outcome = guarded(label.clone(), move || -> Result<(), String> {
            match steady_state(&p, u, steer, kl) {
                Ok(st) => {
                    let values = [st.v_m_s, st.r_rad_s, st.phi_rad, st.theta_rad, st.ay_m_s2, st.sideslip_rad, st.drive_torque_nm, st.residual, st.linear_r_rad_s];
                    if values.iter().any(|x| !x.is_finite()) || st.radius_m.is_nan() {
                        return Err(format!("non-finite steady state {st:?}"));
                    }
                    if st.residual > 1e-9 {
                        return Err(format!("accepted a residual of {}", st.residual));
                    }
                    Ok(())
                }
                Err(e) => names_its_cause(&e),
            }
        });
        if let Err(m) = outcome {
            prop_assert!(false, "{m}\n  case: {label}");
        }
    }
}

/// Inputs within the model's range: |δf| ≤ 10° in any scenario shape, Kl within ±1 (or a
/// schedule), every longitudinal mode with its setting in range.
fn in_range_case() -> impl Strategy<Value = (Params, State, ScenarioDrive<'static>, RunConfig)> {
    let kind = prop::sample::select(ScenarioKind::ALL.to_vec());
    let table = prop::collection::vec((0.0..=2.0f64, -10.0..=10.0f64), 1..=16)
        .prop_map(|pts| SteerTable::new(leak(increasing(pts))).expect("valid"));
    let sc = (kind, -10.0..=10.0f64, 0.0..=1.0f64, 0.05..=2.0f64, 0.2..=4.0f64, 0.05..=2.0f64, table).prop_map(
        |(kind, amplitude_deg, t0_s, ramp_s, period_s, frequency_hz, table)| Scenario {
            kind,
            amplitude_deg,
            t0_s,
            ramp_s,
            period_s,
            frequency_hz,
            table: Some(table),
        },
    );
    let rear = prop_oneof![
        4 => (-1.0..=1.0f64).prop_map(RearSteer::Ratio),
        1 => Just(RearSteer::ZeroSideslip),
        1 => kl_table().prop_map(RearSteer::Table),
    ];
    let lon = prop_oneof![
        Just(Longitudinal::Hold),
        (0.0..=1.0f64).prop_map(|throttle| Longitudinal::Throttle { throttle }),
        (0.0..=5000.0f64).prop_map(|torque_nm| Longitudinal::Brake { torque_nm }),
        (0.0..=40.0f64).prop_map(|target_m_s| Longitudinal::Track { target_m_s }),
    ];
    let p = (prop::sample::select(vec![Preset::Paper, Preset::Damped]), options()).prop_map(|(preset, (t, a, e))| Params {
        tyre_model: t,
        aero_model: a,
        engine_model: e,
        ..preset.params()
    });
    let dt = prop_oneof![Just(1e-3), Just(2e-3), 1e-4..=2e-3f64];
    (p, prop_oneof![Just(0.0), 0.0..=40.0f64, Just(40.0)], sc, rear, lon, dt).prop_map(|(p, u0, sc, rear, lon, dt_s)| {
        let base = Inputs { steer_front_rad: 0.0, rear_steer: rear, longitudinal: lon };
        let cfg = RunConfig { duration_s: 2.0, dt_s, ..RunConfig::default() };
        (p, State::straight(u0), sc.drive(base), cfg)
    })
}

proptest! {
    #![proptest_config(config(64))]

    #[test]
    fn within_the_models_range_a_2_s_run_completes(case in in_range_case()) {
        let (p, init, drive, cfg) = case;
        let label = format!("run(params {p:?}, initial {init:?}, drive {drive:?}, cfg {cfg:?})");
        let outcome = guarded(label.clone(), move || check_run(p, init, drive, cfg));
        match outcome {
            Ok(Ok(())) => {}
            Ok(Err(e)) => prop_assert!(false, "failed inside the model's range: {e}\n  case: {label}"),
            Err(m) => prop_assert!(false, "{m}\n  case: {label}"),
        }
    }
}

/// The corners of the range the random property samples: every longitudinal mode at its
/// extreme setting, from rest and from 40 m/s, Kl = −1, 0, +1, δf = ±10° held from t = 0, both
/// presets and both tyre laws, RK4 at 2 ms for 2 s.
#[test]
fn the_corners_of_the_models_range_complete() {
    let mut failures = Vec::new();
    let mut runs = 0;
    for preset in [Preset::Paper, Preset::Damped] {
        for tyre in [TyreModel::Paper, TyreModel::Saturate] {
            let p = Params { tyre_model: tyre, ..preset.params() };
            for lon in [
                Longitudinal::Hold,
                Longitudinal::Throttle { throttle: 0.0 },
                Longitudinal::Throttle { throttle: 1.0 },
                Longitudinal::Brake { torque_nm: 20_000.0 },
                Longitudinal::Track { target_m_s: 0.0 },
                Longitudinal::Track { target_m_s: 40.0 },
            ] {
                for u0 in [0.0, 40.0] {
                    for kl in [-1.0, 0.0, 1.0] {
                        for steer_deg in [-10.0, 10.0] {
                            let sc = Scenario::new(ScenarioKind::Constant).with_amplitude_deg(steer_deg);
                            let base = Inputs { steer_front_rad: 0.0, rear_steer: RearSteer::Ratio(kl), longitudinal: lon };
                            let cfg = RunConfig { duration_s: 2.0, dt_s: 2e-3, ..RunConfig::default() };
                            runs += 1;
                            // Hold mode is the paper's u̇ ≡ 0 with no torque limit: where the turn
                            // asks for more than the tyres give (here 40 m/s, Kl = −1, 10°: a steady
                            // ay of 2.5 g by the bicycle model) the car spins, holding u needs an
                            // unbounded torque and the run must END with an error naming the time.
                            // Everywhere else in the grid the run must complete.
                            let demand_g = steer_deg.to_radians().abs()
                                * fourws_core::bicycle::yaw_rate_gain_per_s(&p, u0, kl)
                                * u0
                                / 9.81;
                            let may_blow_up = matches!(lon, Longitudinal::Hold) && demand_g > 1.5;
                            match check_run(p, State::straight(u0), sc.drive(base), cfg) {
                                Ok(Ok(())) => {}
                                Ok(Err(fourws_core::Error::NonFinite { t_s, .. })) if may_blow_up && t_s > 0.0 => {}
                                Ok(Err(e)) => failures.push(format!("{preset:?} {tyre:?} {lon:?} u0 {u0} Kl {kl} δf {steer_deg}°: {e}")),
                                Err(m) => failures.push(format!("{preset:?} {tyre:?} {lon:?} u0 {u0} Kl {kl} δf {steer_deg}°: {m}")),
                            }
                        }
                    }
                }
            }
        }
    }
    assert_eq!(runs, 2 * 2 * 6 * 2 * 3 * 2);
    assert!(failures.is_empty(), "{} of {runs} corner runs failed:\n  {}", failures.len(), failures.join("\n  "));
}
