//! Benchmarks of the full model (issue: performance). Run with `cargo bench -p fourws-core`.
//!
//! * one derivative evaluation (the 5×5 solve included), mid-manoeuvre state;
//! * one RK4 step at 1 ms (four evaluations);
//! * the paper's 10 s ramp at 1 ms with RK4, and with Dormand–Prince at rtol = atol = 1e-6;
//! * the linear bicycle model's derivative, the floor for any vehicle model.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use fourws_core::{
    bicycle, evaluate, run, step, Inputs, Longitudinal, Method, Params, RearSteer, RunConfig, Scenario, ScenarioKind,
    State,
};

fn turning_state() -> ([f64; 10], Inputs) {
    let s = [12.0, 0.4, 0.05, 20.0, -0.04, 0.034, -0.0024, 0.001, 0.0002, 0.0001];
    let inp = Inputs { steer_front_rad: 2f64.to_radians(), rear_steer: RearSteer::Ratio(0.3), longitudinal: Longitudinal::Hold };
    (s, inp)
}

fn benches(c: &mut Criterion) {
    let p = Params::paper();
    let (s, inp) = turning_state();
    c.bench_function("derivative (full model)", |b| b.iter(|| evaluate(black_box(&p), 0.0, black_box(&s), black_box(&inp))));
    c.bench_function("derivative (linear bicycle)", |b| {
        b.iter(|| bicycle::linear_bicycle_derivative(black_box(&p), 20.0, black_box(-0.04), black_box(0.034), 0.035, 0.3))
    });
    c.bench_function("rk4 step 1 ms (full model)", |b| {
        let mut st = State::from_vector(0.0, &s);
        b.iter(|| {
            let out = step(black_box(&p), &mut st, black_box(&inp), 1.0e-3);
            if st.x_m > 1.0e6 {
                st = State::from_vector(0.0, &s);
            }
            out
        })
    });
    let ramp = Scenario::new(ScenarioKind::Ramp).drive(Inputs::default());
    let mut group = c.benchmark_group("10 s ramp");
    group.sample_size(10);
    group.bench_function("rk4 1 ms", |b| {
        b.iter(|| run(&p, &State::straight(20.0), &ramp, &RunConfig::default(), |x| { black_box(x); }).unwrap())
    });
    group.bench_function("dopri5 rtol 1e-6 (output every 10 ms)", |b| {
        let cfg = RunConfig { dt_s: 0.01, method: Method::Dopri5 { rtol: 1e-6, atol: 1e-6 }, ..RunConfig::default() };
        b.iter(|| run(&p, &State::straight(20.0), &ramp, &cfg, |x| { black_box(x); }).unwrap())
    });
    group.finish();
}

criterion_group!(model, benches);
criterion_main!(model);
