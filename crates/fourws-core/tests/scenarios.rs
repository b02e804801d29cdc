//! Guards the steering scenarios against their definitions in MODEL.md §6 (the §8 properties
//! are only meaningful on the right inputs): ramp, saw and half-saw shapes and timing, the
//! other shapes, the kink lists the adaptive integrator relies on, and names.

use fourws_core::scenario::{Drive, SteerTable};
use fourws_core::{Inputs, Scenario, ScenarioKind};

const A: f64 = 2.0;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

#[test]
fn ramp_saw_and_halfsaw_follow_section_6() {
    let ramp = Scenario::new(ScenarioKind::Ramp);
    assert_eq!((ramp.amplitude_deg, ramp.t0_s, ramp.ramp_s, ramp.period_s), (2.0, 0.5, 1.0, 2.0));
    for (t, want) in [(0.0, 0.0), (0.5, 0.0), (0.75, 0.5), (1.0, 1.0), (1.5, 2.0), (9.0, 2.0)] {
        assert!(close(ramp.steer_deg(t), want), "ramp({t}) = {}", ramp.steer_deg(t));
    }
    // saw: 0 → +A at t0 + P/4 → −A at t0 + 3P/4 → 0 at t0 + P, piecewise linear.
    let saw = Scenario::new(ScenarioKind::Saw);
    for (t, want) in [(0.4, 0.0), (0.5, 0.0), (0.75, 1.0), (1.0, A), (1.25, 1.0), (1.5, 0.0), (2.0, -A), (2.25, -1.0), (2.5, 0.0), (4.0, 0.0)] {
        assert!(close(saw.steer_deg(t), want), "saw({t}) = {}", saw.steer_deg(t));
    }
    // halfsaw: the first half of the saw, then 0.
    let half = Scenario::new(ScenarioKind::HalfSaw);
    for (t, want) in [(0.5, 0.0), (0.75, 1.0), (1.0, A), (1.25, 1.0), (1.5, 0.0), (1.75, 0.0), (2.0, 0.0)] {
        assert!(close(half.steer_deg(t), want), "halfsaw({t}) = {}", half.steer_deg(t));
    }
    // Symmetric triangle: the saw's integral over its period is 0.
    let n = 20_000;
    let integral: f64 = (0..n).map(|i| saw.steer_deg(0.5 + 2.0 * (i as f64 + 0.5) / n as f64)).sum::<f64>() * 2.0 / n as f64;
    assert!(integral.abs() < 1e-9);
    assert!(close(saw.steer_rad(1.0), A.to_radians()));
}

#[test]
fn other_shapes() {
    let step = Scenario::new(ScenarioKind::Step);
    assert_eq!((step.steer_deg(0.49), step.steer_deg(0.5), step.steer_deg(3.0)), (0.0, A, A));
    let mut sine = Scenario::new(ScenarioKind::Sine);
    sine.frequency_hz = 0.5;
    assert!(close(sine.steer_deg(0.5), 0.0) && close(sine.steer_deg(1.0), A) && close(sine.steer_deg(2.0), -A));
    assert_eq!(Scenario::new(ScenarioKind::Constant).steer_deg(0.0), A);
    assert_eq!(Scenario::new(ScenarioKind::None).steer_deg(1.0), 0.0);
    let table = Scenario::from_table(SteerTable::new(&[(1.0, 0.0), (2.0, 4.0), (3.0, -2.0)]).unwrap());
    for (t, want) in [(0.0, 0.0), (1.5, 2.0), (2.5, 1.0), (3.0, -2.0), (9.0, -2.0)] {
        assert!(close(table.steer_deg(t), want), "table({t})");
    }
    assert_eq!(table.settles_at(), Some(3.0));
    // A negative amplitude mirrors every shape.
    for kind in ScenarioKind::ALL {
        if kind == ScenarioKind::Table {
            continue;
        }
        let (pos, neg) = (Scenario::new(kind), Scenario::new(kind).with_amplitude_deg(-A));
        for i in 0..400 {
            let t = i as f64 * 0.01;
            assert_eq!(pos.steer_deg(t), -neg.steer_deg(t), "{kind:?} at {t}");
        }
    }
}

#[test]
fn kinks_are_listed_in_order_and_the_input_is_linear_between_them() {
    for kind in [ScenarioKind::Ramp, ScenarioKind::Saw, ScenarioKind::HalfSaw] {
        let sc = Scenario::new(kind);
        let mut kinks = vec![];
        let mut t = 0.0;
        while let Some(k) = sc.next_kink_after(t) {
            assert!(k > t);
            kinks.push(k);
            t = k;
        }
        let want: &[f64] = match kind {
            ScenarioKind::Ramp => &[0.5, 1.5],
            ScenarioKind::Saw => &[0.5, 1.0, 2.0, 2.5],
            _ => &[0.5, 1.0, 1.5],
        };
        assert_eq!(kinks, want, "{kind:?}");
        assert_eq!(sc.settles_at(), kinks.last().copied());
        // Between kinks, the midpoint value is the mean of the ends (linear pieces).
        let mut bounds = vec![0.0];
        bounds.extend(&kinks);
        bounds.push(5.0);
        for w in bounds.windows(2) {
            let (a, b) = (w[0] + 1e-9, w[1] - 1e-9);
            let mid = sc.steer_deg(0.5 * (a + b));
            assert!((mid - 0.5 * (sc.steer_deg(a) + sc.steer_deg(b))).abs() < 1e-6, "{kind:?} between {a} and {b}");
        }
        // The driver built from it reports the same kinks and injects the steer.
        let d = sc.drive(Inputs::default());
        assert_eq!(d.next_kink_after(0.0), Some(0.5));
        assert_eq!(d.inputs_at(1.0).steer_front_rad, sc.steer_rad(1.0));
    }
}

#[test]
fn names_round_trip() {
    for kind in ScenarioKind::ALL {
        assert_eq!(ScenarioKind::from_name(kind.name()), Some(kind));
        assert!(!kind.describe().is_empty());
    }
    assert_eq!(ScenarioKind::from_name("zigzag"), None);
}

#[test]
fn two_sided_kinds_are_the_ones_that_steer_both_ways() {
    // The page writes "±A" for these and "0 → A" for the others.
    for kind in fourws_core::ScenarioKind::ALL {
        if kind == fourws_core::ScenarioKind::Table {
            continue;
        }
        let sc = fourws_core::Scenario::new(kind).with_amplitude_deg(2.0);
        let steer: Vec<f64> = (0..=10_000).map(|i| sc.steer_rad(i as f64 * 1e-3)).collect();
        let below = steer.iter().any(|&d| d < -1e-9);
        assert_eq!(below, kind.two_sided(), "{}", kind.name());
    }
}

#[test]
fn a_long_steer_table_interpolates_and_lists_its_kinks_like_a_short_one() {
    // A logged trace: 20 000 points (20 s at 1 kHz), far past what an inline table could hold.
    let pts: Vec<(f64, f64)> = (0..20_000).map(|i| (i as f64 * 1e-3, 3.0 * (i as f64 * 7e-4).sin())).collect();
    let table = Scenario::from_table(SteerTable::new(&pts).unwrap());
    // At the points, between them, and clamped at both ends.
    for i in (0..pts.len() - 1).step_by(997) {
        let ((t0, d0), (t1, d1)) = (pts[i], pts[i + 1]);
        assert_eq!(table.steer_deg(t0), d0, "at point {i}");
        let mid = table.steer_deg(0.5 * (t0 + t1));
        assert!(close(mid, 0.5 * (d0 + d1)), "between points {i} and {}: {mid}", i + 1);
        // The next kink after a point is the following point, and after a midpoint too.
        assert_eq!(table.next_kink_after(t0), Some(t1));
        assert_eq!(table.next_kink_after(0.5 * (t0 + t1)), Some(t1));
    }
    assert_eq!(table.steer_deg(-1.0), pts[0].1);
    assert_eq!(table.steer_deg(1e3), pts[pts.len() - 1].1);
    assert_eq!(table.next_kink_after(pts[pts.len() - 1].0), None);
    assert_eq!(table.next_kink_after(f64::NAN), None);
    assert_eq!(table.settles_at(), Some(pts[pts.len() - 1].0));
}

#[test]
fn the_manoeuvre_starts_at_t0_for_the_shapes_that_wait_for_it() {
    for kind in ScenarioKind::ALL {
        let sc = Scenario::new(kind);
        let waits = !matches!(kind, ScenarioKind::Constant | ScenarioKind::None | ScenarioKind::Table);
        assert_eq!(sc.start_s(), waits.then_some(sc.t0_s), "{kind:?}");
        // It is the first kink where there is one, and nothing steers before it.
        if let Some(t0) = sc.start_s() {
            assert_eq!(sc.next_kink_after(-1.0), Some(t0), "{kind:?}");
            assert_eq!(sc.steer_deg(0.999 * t0), 0.0, "{kind:?}");
        }
    }
}
