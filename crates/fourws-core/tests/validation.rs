//! Guards input validation: every parameter in `PARAM_SPECS` rejects NaN, ±∞ and values
//! outside its range with `Error::ParamOutOfRange` naming that field (through `Params::set`
//! and through `Params::validate`), the error text names the field, the value and the range,
//! the cross-field constraints hold, driver inputs, scenarios, tables and run settings reject
//! bad values naming the offending setting, and a run whose state turns non-finite stops with
//! `Error::NonFinite` at a time without ever emitting a non-finite sample.

mod common;

use common::ch;
use fourws_core::error::Error;
use fourws_core::scenario::SteerTable;
use fourws_core::{
    run, step, Inputs, KlTable, Longitudinal, Method, Params, RearSteer, RunConfig, Sample, Scenario, ScenarioKind, State,
    PARAM_SPECS,
};

macro_rules! numeric_fields {
    ($($name:ident),* $(,)?) => {
        /// Every numeric field of `Params`, in declaration order (MODEL.md §5 and §9).
        const FIELDS: &[&str] = &[$(stringify!($name)),*];
        fn field_mut<'a>(p: &'a mut Params, name: &str) -> &'a mut f64 {
            match name {
                $(stringify!($name) => &mut p.$name,)*
                _ => panic!("no field {name}"),
            }
        }
    };
}

numeric_fields!(
    c_m, h_m, mass_unsprung_kg, mass_sprung_kg, iz_kgm2, ixz_sprung_kgm2, ix_sprung_kgm2, iy_sprung_kgm2, a_m, b_m,
    track_m, c1_front_n_per_rad, c1_rear_n_per_rad, c3_front_n_per_rad3, c3_rear_n_per_rad3, air_density_kg_m3, cx, cy,
    area_x_m2, area_y_m2, hsg_m, hcg_m, k_roll_nm_per_rad, k_pitch_nm_per_rad, c_roll_nms_per_rad, c_pitch_nms_per_rad,
    i_wheel_front_kgm2, i_driveline_kgm2, wheel_radius_m, rr_offset_m, brake_front_share, krsf, engine_torque_nm,
    gear_ratio, final_drive_ratio, driveline_efficiency, gravity_m_s2, engine_pmax_kw, engine_np_rpm, engine_c1,
    engine_c2, u_floor_m_s, standstill_blend_m_s, standstill_friction_m_s, kinematic_relax_s, track_tau_s,
    track_accel_max_m_s2, track_decel_max_m_s2, track_stop_decel_m_s2, track_retard_torque_nm,
);

#[test]
fn the_schema_covers_every_numeric_field_with_its_paper_default() {
    let names: Vec<&str> = PARAM_SPECS.iter().map(|s| s.name).collect();
    assert_eq!(names, FIELDS, "PARAM_SPECS and the Params fields differ");
    let p = Params::paper();
    let values = p.values();
    for (i, spec) in PARAM_SPECS.iter().enumerate() {
        let mut q = p;
        assert_eq!(values[i], *field_mut(&mut q, spec.name), "{}: values() order", spec.name);
        assert_eq!(p.get(spec.name), Some(values[i]));
        assert_eq!(spec.default, values[i], "{}: schema default differs from the paper preset", spec.name);
        assert!(spec.min < spec.max && spec.min <= spec.default && spec.default <= spec.max, "{}: range", spec.name);
        assert!(!spec.unit.is_empty() && !spec.doc.is_empty() && !spec.symbol.is_empty(), "{}: schema text", spec.name);
    }
    assert_eq!(p.get("no_such_field"), None);
    assert_eq!(Params::paper().validate(), Ok(()));
    assert_eq!(fourws_core::Preset::Damped.params().validate(), Ok(()));
}

fn bad_values(min: f64, max: f64) -> [f64; 7] {
    [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, min.next_down(), min - 1.0 - min.abs(), max.next_up(), max + 1.0 + max.abs()]
}

#[test]
fn every_parameter_rejects_non_finite_and_out_of_range_values_by_name() {
    for spec in PARAM_SPECS {
        for bad in bad_values(spec.min, spec.max) {
            // Through the setter: rejected, value unchanged.
            let mut p = Params::paper();
            let before = p;
            match p.set(spec.name, bad) {
                Err(Error::ParamOutOfRange { name, value, min, max }) => {
                    assert_eq!(name, spec.name);
                    assert!(value.to_bits() == bad.to_bits());
                    assert_eq!((min, max), (spec.min, spec.max));
                }
                other => panic!("{} = {bad}: set gave {other:?}", spec.name),
            }
            assert_eq!(p.values().map(f64::to_bits), before.values().map(f64::to_bits), "{}: a rejected set changed Params", spec.name);
            // Written directly into the struct: validate() names the field.
            let mut q = Params::paper();
            *field_mut(&mut q, spec.name) = bad;
            let err = q.validate().expect_err(spec.name);
            assert!(matches!(err, Error::ParamOutOfRange { name, .. } if name == spec.name), "{} = {bad}: validate gave {err:?}", spec.name);
            // And a run refuses to start.
            let r = run(&q, &State::straight(20.0), &Inputs::default(), &RunConfig { duration_s: 0.01, ..RunConfig::default() }, |_| {});
            assert_eq!(format!("{:?}", r.unwrap_err()), format!("{err:?}"));
        }
        // The bounds themselves are accepted by the setter.
        let mut p = Params::paper();
        assert_eq!(p.set(spec.name, spec.min), Ok(()), "{} = min", spec.name);
        assert_eq!(p.get(spec.name), Some(spec.min));
        assert_eq!(p.set(spec.name, spec.max), Ok(()), "{} = max", spec.name);
    }
    assert_eq!(Params::paper().set("no_such_field", 1.0), Err(Error::UnknownParameter));
}

#[test]
fn the_error_text_names_the_field_the_value_and_the_range() {
    for spec in PARAM_SPECS {
        let bad = spec.max + 1.0 + spec.max.abs();
        let err = Params::paper().set(spec.name, bad).unwrap_err();
        let text = err.to_string();
        for part in [spec.name.to_string(), format!("{bad}"), format!("{}", spec.min), format!("{}", spec.max)] {
            assert!(text.contains(&part), "'{text}' does not mention {part}");
        }
    }
    let text = Params::paper().set("h_m", f64::NAN).unwrap_err().to_string();
    assert!(text.contains("h_m") && text.contains("NaN"), "{text}");
    // A huge value in exponent form: `{}` would spell out its 309 digits.
    let text = Params::paper().set("h_m", -1e308).unwrap_err().to_string();
    assert_eq!(text, "parameter h_m = -1e308 is outside its allowed range [0, 1]");
}

#[test]
fn cross_field_constraints() {
    let msgh = |p: &Params| p.mass_sprung_kg * p.gravity_m_s2 * p.h_m;
    type Breaker = fn(&mut Params);
    let cases: [(&str, Breaker); 6] = [
        ("k_roll_nm_per_rad", |p| p.k_roll_nm_per_rad = 2000.0),
        ("k_pitch_nm_per_rad", |p| p.k_pitch_nm_per_rad = p.mass_sprung_kg * p.gravity_m_s2 * p.h_m),
        ("standstill_friction_m_s", |p| p.standstill_friction_m_s = p.standstill_blend_m_s),
        ("standstill_friction_m_s", |p| {
            p.standstill_blend_m_s = 0.5;
            p.standstill_friction_m_s = 0.8
        }),
        ("h_m", |p| p.h_m = 0.6),
        // Regression: a whole-car CG above the body's (hcg 2 m over hsg 0.3 m) was accepted.
        ("hcg_m", |p| p.hcg_m = p.hsg_m + 0.01),
    ];
    for (field, break_it) in cases {
        let mut p = Params::paper();
        break_it(&mut p);
        let err = p.validate().unwrap_err();
        match err {
            Error::ParamConstraint { name, value, limit, .. } => {
                assert_eq!(name, field);
                assert_eq!(value, p.get(field).unwrap());
                let text = err.to_string();
                assert!(text.contains(field) && text.contains(&format!("{value}")) && text.contains(&format!("{limit}")), "{text}");
                if field.starts_with("k_") {
                    assert!((limit - msgh(&p)).abs() < 1e-9, "{field}: limit {limit}");
                }
            }
            other => panic!("{field}: expected a constraint error, got {other:?}"),
        }
        let r = run(&p, &State::straight(10.0), &Inputs::default(), &RunConfig { duration_s: 0.01, ..RunConfig::default() }, |_| {});
        assert_eq!(r.unwrap_err(), err, "run must refuse inconsistent parameters");
    }
    // The bound next to its name, the reason after it (it read "… (the pivot would be below
    // ground) (= 0.1)").
    let mut p = Params::paper();
    p.h_m = 0.6;
    assert_eq!(
        p.validate().unwrap_err().to_string(),
        "parameter h_m = 0.6 must not exceed hsg_m = 0.556 (else the pivot is below ground)"
    );
    // Just inside each constraint is fine.
    let mut p = Params::paper();
    p.h_m = p.hsg_m;
    p.hcg_m = p.hsg_m;
    p.k_roll_nm_per_rad = msgh(&p) * 1.001;
    p.k_pitch_nm_per_rad = msgh(&p) * 1.001;
    p.standstill_friction_m_s = p.standstill_blend_m_s * 0.999;
    assert_eq!(p.validate(), Ok(()));
}

#[test]
fn options_are_set_by_name() {
    let mut p = Params::paper();
    p.set_option("tyre_model", "saturate").unwrap();
    p.set_option("aero_model", "paper_linear").unwrap();
    p.set_option("engine_model", "curve").unwrap();
    assert_eq!((p.option("tyre_model"), p.option("aero_model"), p.option("engine_model")), (Some("saturate"), Some("paper_linear"), Some("curve")));
    let err = p.set_option("tyre_model", "magic").unwrap_err();
    assert!(matches!(err, Error::BadOption { name: "tyre_model", .. }));
    assert!(err.to_string().contains("tyre_model") && err.to_string().contains("paper, saturate"));
    assert_eq!(p.set_option("colour", "red"), Err(Error::UnknownParameter));
    assert_eq!(p.option("tyre_model"), Some("saturate"), "a rejected option must not change the value");
}

fn input_error_name(r: Result<(), Error>) -> &'static str {
    match r {
        Err(Error::InputOutOfRange { name, .. }) => name,
        other => panic!("expected InputOutOfRange, got {other:?}"),
    }
}

#[test]
fn inputs_reject_bad_values_by_name() {
    let ok = Inputs::default();
    assert_eq!(ok.validate(), Ok(()));
    let with = |f: fn(&mut Inputs)| {
        let mut i = ok;
        f(&mut i);
        i.validate()
    };
    for (want, f) in [
        ("steer_front_rad", (|i: &mut Inputs| i.steer_front_rad = f64::NAN) as fn(&mut Inputs)),
        ("steer_front_rad", |i| i.steer_front_rad = 1.3),
        ("steer_front_rad", |i| i.steer_front_rad = -f64::INFINITY),
        ("kl", |i| i.rear_steer = RearSteer::Ratio(1.5)),
        ("kl", |i| i.rear_steer = RearSteer::Ratio(f64::NAN)),
        ("throttle", |i| i.longitudinal = Longitudinal::Throttle { throttle: -0.1 }),
        ("throttle", |i| i.longitudinal = Longitudinal::Throttle { throttle: 1.01 }),
        ("brake_torque_nm", |i| i.longitudinal = Longitudinal::Brake { torque_nm: -1.0 }),
        ("brake_torque_nm", |i| i.longitudinal = Longitudinal::Brake { torque_nm: f64::INFINITY }),
        ("speed_target_m_s", |i| i.longitudinal = Longitudinal::Track { target_m_s: 61.0 }),
        ("speed_target_m_s", |i| i.longitudinal = Longitudinal::Track { target_m_s: -1.0 }),
    ] {
        let r = with(f);
        let err = r.unwrap_err();
        assert_eq!(input_error_name(r), want);
        assert!(err.to_string().contains(want), "{err}");
    }
    // A run refuses bad inputs at t = 0.
    let bad = Inputs { steer_front_rad: 2.0, ..ok };
    let r = run(&Params::paper(), &State::straight(10.0), &bad, &RunConfig::default(), |_| {});
    assert!(matches!(r, Err(Error::InputOutOfRange { name: "steer_front_rad", .. })));
}

#[test]
fn tables_reject_malformed_points() {
    assert!(KlTable::new(&[(0.0, 0.0), (10.0, 0.2)]).is_ok());
    assert!(matches!(KlTable::new(&[]), Err(Error::BadTable { name: "kl_table", .. })));
    assert!(matches!(KlTable::new(&[(10.0, 0.0), (10.0, 0.2)]), Err(Error::BadTable { name: "kl_table", .. })));
    assert!(matches!(KlTable::new(&[(0.0, 1.2)]), Err(Error::InputOutOfRange { name: "kl_table Kl", .. })));
    assert!(matches!(KlTable::new(&[(70.0, 0.0)]), Err(Error::InputOutOfRange { name: "kl_table speed", .. })));
    assert!(matches!(KlTable::new(&[(f64::NAN, 0.0)]), Err(Error::InputOutOfRange { .. })));
    assert!(matches!(KlTable::new(&[(0.0, 0.0); 17]), Err(Error::BadTable { .. })));
    let t = KlTable::new(&[(10.0, -0.4), (30.0, 0.4)]).unwrap();
    assert_eq!((t.at(0.0), t.at(20.0), t.at(50.0)), (-0.4, 0.0, 0.4));

    assert!(SteerTable::new(&[(0.0, 0.0), (1.0, 5.0)]).is_ok());
    assert!(matches!(SteerTable::new(&[]), Err(Error::BadTable { .. })));
    assert!(matches!(SteerTable::new(&[(1.0, 0.0), (0.5, 1.0)]), Err(Error::BadTable { .. })));
    assert!(matches!(SteerTable::new(&[(0.0, 90.0)]), Err(Error::InputOutOfRange { name: "steer table steer_deg", .. })));
    assert!(matches!(SteerTable::new(&[(-1.0, 0.0)]), Err(Error::InputOutOfRange { name: "steer table t_s", .. })));
}

#[test]
fn scenarios_reject_bad_settings_by_name() {
    let ok = Scenario::new(ScenarioKind::Saw);
    assert_eq!(ok.validate(), Ok(()));
    for (want, f) in [
        ("amplitude_deg", (|s: &mut Scenario| s.amplitude_deg = 80.0) as fn(&mut Scenario)),
        ("amplitude_deg", |s| s.amplitude_deg = f64::NAN),
        ("t0_s", |s| s.t0_s = -1.0),
        ("ramp_s", |s| s.ramp_s = 0.0),
        ("period_s", |s| s.period_s = f64::INFINITY),
        ("frequency_hz", |s| s.frequency_hz = 0.0),
    ] {
        let mut s = ok;
        f(&mut s);
        assert_eq!(input_error_name(s.validate()), want);
    }
    let table_without_points = Scenario { kind: ScenarioKind::Table, table: None, ..ok };
    assert!(matches!(table_without_points.validate(), Err(Error::BadTable { .. })));
}

#[test]
fn run_settings_reject_bad_values_by_name() {
    let ok = RunConfig::default();
    assert_eq!(ok.validate(), Ok(()));
    for (want, cfg) in [
        ("duration_s", RunConfig { duration_s: -1.0, ..ok }),
        ("duration_s", RunConfig { duration_s: f64::NAN, ..ok }),
        ("duration_s", RunConfig { duration_s: 2.0e5, ..ok }),
        ("dt_s", RunConfig { dt_s: 0.0, ..ok }),
        ("dt_s", RunConfig { dt_s: 0.06, ..ok }),
        ("dt_s", RunConfig { dt_s: f64::NAN, ..ok }),
        ("every", RunConfig { every: 0, ..ok }),
        ("duration_s / dt_s", RunConfig { duration_s: 1.0e5, dt_s: 1.0e-6, ..ok }),
        ("rtol", RunConfig { method: Method::Dopri5 { rtol: 0.0, atol: 1e-6 }, ..ok }),
        ("atol", RunConfig { method: Method::Dopri5 { rtol: 1e-6, atol: 2.0 }, ..ok }),
    ] {
        assert_eq!(input_error_name(cfg.validate()), want, "{cfg:?}");
        let r = run(&Params::paper(), &State::straight(10.0), &Inputs::default(), &cfg, |_| {});
        assert!(matches!(r, Err(Error::InputOutOfRange { name, .. }) if name == want));
    }
}

#[test]
fn a_non_finite_initial_state_is_refused() {
    let mut s = State::straight(10.0);
    s.v_m_s = f64::NAN;
    let mut emitted = 0;
    let r = run(&Params::paper(), &s, &Inputs::default(), &RunConfig::default(), |_| emitted += 1);
    assert_eq!(r.unwrap_err(), Error::NonFinite { t_s: 0.0, state: "v_m_s" });
    assert_eq!(emitted, 0);
}

/// A vehicle far outside any real car but inside every range: a feather-light, stiff-tyred
/// body whose lateral mode (≈ (C_f + C_r)/(M u) ≈ 1e4 /s) RK4 at 50 ms cannot follow.
fn unstable_params() -> Params {
    let mut p = Params::paper();
    p.mass_unsprung_kg = 20.0;
    p.mass_sprung_kg = 50.0;
    p.iz_kgm2 = 50.0;
    p.c1_front_n_per_rad = 1.0e6;
    p.c1_rear_n_per_rad = 1.0e6;
    p.validate().unwrap();
    p
}

fn finite_except_radius(s: &Sample) -> bool {
    let radius = ch("radius_m");
    s.iter().enumerate().all(|(i, x)| x.is_finite() || (i == radius && x.is_infinite()))
}

#[test]
fn a_run_that_blows_up_stops_with_non_finite_and_never_emits_one() {
    let p = unstable_params();
    let drive = Scenario::new(ScenarioKind::Step).drive(Inputs { rear_steer: RearSteer::Ratio(0.3), ..Inputs::default() });
    let cfg = RunConfig { duration_s: 100.0, dt_s: 0.05, method: Method::Rk4, every: 1 };
    let mut samples: Vec<Sample> = Vec::new();
    let err = run(&p, &State::straight(30.0), &drive, &cfg, |s| samples.push(*s)).unwrap_err();
    let Error::NonFinite { t_s, state } = err else { panic!("expected NonFinite, got {err:?}") };
    eprintln!("blow-up stopped at t = {t_s} s ({state}) after {} samples", samples.len());
    assert!(t_s.is_finite() && t_s > 0.0 && t_s < 100.0, "t = {t_s}");
    assert!(!samples.is_empty());
    for s in &samples {
        assert!(finite_except_radius(s), "a non-finite sample was emitted at t = {}", s[0]);
    }
    // The error names a time within the step that failed. A sample is emitted once the step
    // from it has succeeded, so the last one lies one or two steps before that time.
    let last = samples.last().unwrap()[0];
    assert!(t_s > last && t_s <= last + 2.0 * cfg.dt_s + 1e-9, "error at {t_s}, last sample at {last}");
    assert!(err.to_string().contains(&format!("{t_s}")) && err.to_string().contains(state));

    // Dormand–Prince gives up too (non-finite trial steps, or a step too small), emitting only finite samples.
    let mut dp_samples: Vec<Sample> = Vec::new();
    let dp_cfg = RunConfig { duration_s: 100.0, dt_s: 0.05, method: Method::Dopri5 { rtol: 1e-3, atol: 1e-3 }, every: 1 };
    let r = run(&p, &State::straight(30.0), &drive, &dp_cfg, |s| dp_samples.push(*s));
    if let Err(e) = r {
        assert!(matches!(e, Error::NonFinite { .. } | Error::StepTooSmall { .. }), "{e:?}");
    }
    assert!(dp_samples.iter().all(finite_except_radius));
}

#[test]
fn a_failed_step_leaves_the_state_unchanged() {
    let p = unstable_params();
    let inputs = Inputs { steer_front_rad: 0.05, rear_steer: RearSteer::Ratio(0.3), longitudinal: Longitudinal::Hold };
    let mut s = State::straight(30.0);
    let mut failed = None;
    for _ in 0..10_000 {
        let before = s;
        match step(&p, &mut s, &inputs, 0.05) {
            Ok(_) => assert!(s.first_non_finite().is_none()),
            Err(e) => {
                assert_eq!(s, before, "the state changed on a failed step");
                failed = Some(e);
                break;
            }
        }
    }
    assert!(matches!(failed, Some(Error::NonFinite { .. })), "the unstable car never blew up: {failed:?}");
}

#[test]
fn run_refuses_a_bad_scenario_and_an_impossible_start_by_name() {
    // Regression: `run` checked only the inputs at the start, where a ramp still steers 0°, so
    // a 100° ramp ran (δf past the steering limit) and a NaN amplitude reported a "singular"
    // system at t = 0.5 s; and any finite start ran, 10 km/s or 1e9 rad/s included.
    let p = Params::paper();
    let cfg = RunConfig { duration_s: 1.0, ..RunConfig::default() };
    let ramp = |sc: Scenario| run(&p, &State::straight(20.0), &sc.drive(Inputs::default()), &cfg, |_| {});
    for (want, sc) in [
        ("amplitude_deg", Scenario::new(ScenarioKind::Ramp).with_amplitude_deg(100.0)),
        ("amplitude_deg", Scenario::new(ScenarioKind::Ramp).with_amplitude_deg(f64::NAN)),
        ("ramp_s", Scenario { ramp_s: 0.0, ..Scenario::new(ScenarioKind::Ramp) }),
        ("t0_s", Scenario { t0_s: -1.0, ..Scenario::new(ScenarioKind::Saw) }),
    ] {
        assert_eq!(input_error_name(ramp(sc).map(|_| ())), want, "{sc:?}");
    }
    let sc = Scenario::new(ScenarioKind::Ramp);
    let start = |s: State| run(&p, &s, &sc.drive(Inputs::default()), &cfg, |_| {}).map(|_| ());
    for (want, s) in [
        ("initial u_m_s", State::straight(1.0e4)),
        ("initial u_m_s", State::straight(-20.0)),
        ("initial v_m_s", State { v_m_s: 80.0, ..State::straight(20.0) }),
        ("initial r_rad_s", State { r_rad_s: -1.0e9, ..State::straight(20.0) }),
        ("initial phi_rad", State { phi_rad: 2.0, ..State::straight(20.0) }),
        ("initial theta_rad", State { theta_rad: -1.0e9, ..State::straight(20.0) }),
        ("initial q_rad_s", State { q_rad_s: 101.0, ..State::straight(20.0) }),
    ] {
        assert_eq!(input_error_name(start(s)), want, "{s:?}");
    }
    // A car mid-manoeuvre is a fine start.
    start(State { v_m_s: -0.5, r_rad_s: 0.4, phi_rad: -0.05, p_rad_s: 0.3, theta_rad: 0.01, ..State::straight(20.0) }).unwrap();
}
