//! Wall-clock timings of the paper's 10 s ramp, for `bench/commonroad_compare.py` (issue
//! "Performance", part 2: side by side with CommonRoad's multi-body model).
//!
//! ```text
//! cargo run --release --example bench_ramp -p fourws-core -- --json [--runs N]
//! ```
//!
//! Measures, on the ramp of MODEL.md §6 (0 until 0.5 s, linear to 2° over 1 s, held) at
//! 20 m/s, hold mode, Kl = 0, 10 s at dt = 1 ms (10 000 RK4 steps):
//!
//! * `full_harness`: the full model stepped by the same generic RK4 loop as the bicycle floor
//!   below (and as the Python harness): `evaluate` at the four stage times, nothing recorded;
//! * `full_library`: the library's own [`fourws_core::run`] with RK4, a sample emitted per step
//!   (what a user of the crate calls);
//! * `bicycle_harness`: the linear bicycle model (v, r), same loop, same parameters;
//! * per-derivative costs of both models and the library's single [`fourws_core::step`].
//!
//! Each figure is the median over repetitions (`Instant`, wall clock). Output is one JSON
//! object on stdout with `--json`, a short table otherwise.

use std::hint::black_box;
use std::time::Instant;

use fourws_core::{
    bicycle, evaluate, run, step, Inputs, Params, RunConfig, Scenario, ScenarioKind, State,
};

const DT_S: f64 = 1.0e-3;
const STEPS: usize = 10_000;
const SPEED_M_S: f64 = 20.0;

/// One fixed RK4 step of `dy/dt = f(t, y)`, the loop shape shared by every model here.
#[inline(always)]
fn rk4_step<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &mut [f64; N],
    h: f64,
) {
    let stage = |y: &[f64; N], c: f64, k: &[f64; N]| {
        let mut out = [0.0; N];
        for i in 0..N {
            out[i] = y[i] + c * k[i];
        }
        out
    };
    let k1 = f(t, y);
    let k2 = f(t + 0.5 * h, &stage(y, 0.5 * h, &k1));
    let k3 = f(t + 0.5 * h, &stage(y, 0.5 * h, &k2));
    let k4 = f(t + h, &stage(y, h, &k3));
    for i in 0..N {
        y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

fn rk4_run<const N: usize>(
    mut f: impl FnMut(f64, &[f64; N]) -> [f64; N],
    y0: [f64; N],
    h: f64,
    n: usize,
) -> [f64; N] {
    let mut y = y0;
    for i in 0..n {
        rk4_step(&mut f, i as f64 * h, &mut y, h);
    }
    y
}

#[path = "common/timing.rs"]
mod timing;
use timing::{median, thread_cpu_s};

/// Wall-clock and thread-CPU times of repeated runs, s.
struct Timing {
    wall: Vec<f64>,
    cpu: Vec<f64>,
}

impl Timing {
    fn median(&self) -> f64 {
        median(self.wall.clone())
    }
    fn json(&self, steps: usize) -> String {
        let med = self.median();
        let min = self.wall.iter().copied().fold(f64::INFINITY, f64::min);
        let cpu = if self.cpu.is_empty() {
            "null".to_string()
        } else {
            format!("{:e}", median(self.cpu.clone()))
        };
        format!(
            "{{\"s_median\":{med:e},\"s_min\":{min:e},\"ns_per_step\":{:.3},\"cpu_s_median\":{cpu},\"s_all\":{},\"cpu_s_all\":{}}}",
            med / steps as f64 * 1e9,
            json_list(&self.wall),
            json_list(&self.cpu)
        )
    }
}

/// Times `body` `runs` times after one warm-up call.
fn time_runs<T>(runs: usize, mut body: impl FnMut() -> T) -> Timing {
    black_box(body());
    let mut t = Timing {
        wall: Vec::with_capacity(runs),
        cpu: Vec::with_capacity(runs),
    };
    for _ in 0..runs {
        let c0 = thread_cpu_s();
        let t0 = Instant::now();
        black_box(body());
        t.wall.push(t0.elapsed().as_secs_f64());
        if let (Some(a), Some(b)) = (c0, thread_cpu_s()) {
            t.cpu.push(b - a);
        }
    }
    t
}

fn full_harness(p: &Params, drive: &impl fourws_core::scenario::Drive) -> [f64; 10] {
    rk4_run(
        |t, y: &[f64; 10]| {
            evaluate(p, t, y, &drive.inputs_at(t))
                .expect("finite state")
                .derivative
        },
        State::straight(black_box(SPEED_M_S)).vector(),
        DT_S,
        STEPS,
    )
}

fn bicycle_harness(p: &Params, sc: &Scenario) -> [f64; 2] {
    let u = black_box(SPEED_M_S);
    rk4_run(
        |t, y: &[f64; 2]| {
            let (dv, dr) =
                bicycle::linear_bicycle_derivative(p, u, y[0], y[1], sc.steer_rad(t), 0.0);
            [dv, dr]
        },
        [0.0, 0.0],
        DT_S,
        STEPS,
    )
}

fn json_list(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|x| format!("{x:e}")).collect();
    format!("[{}]", items.join(","))
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let json = args.iter().any(|a| a == "--json");
    let runs: usize = args
        .iter()
        .position(|a| a == "--runs")
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok())
        .unwrap_or(21)
        .max(1);

    let p = black_box(Params::paper());
    let sc = Scenario::new(ScenarioKind::Ramp);
    let drive = sc.drive(Inputs::default());

    // Whole 10 s runs.
    let full_t = time_runs(runs, || full_harness(&p, &drive));
    let cfg = RunConfig {
        duration_s: 10.0,
        dt_s: DT_S,
        ..RunConfig::default()
    };
    let r_channel = fourws_core::channels::index_of("r_rad_s").unwrap_or(0);
    let lib_t = time_runs(runs, || {
        let mut last_r = 0.0;
        let s = run(&p, &State::straight(SPEED_M_S), &drive, &cfg, |x| {
            last_r = black_box(x)[r_channel];
        })
        .expect("run");
        (s, last_r)
    });
    let bike_runs = runs * 10;
    let bike_t = time_runs(bike_runs, || bicycle_harness(&p, &sc));

    // Single evaluations at a mid-manoeuvre state (as benches/step.rs).
    let s_mid = [
        12.0, 0.4, 0.05, 20.0, -0.04, 0.034, -0.0024, 0.001, 0.0002, 0.0001,
    ];
    let inp = Inputs {
        steer_front_rad: 2f64.to_radians(),
        ..Inputs::default()
    };
    const N_EVAL: usize = 20_000;
    let deriv_med = time_runs(15, || {
        let mut acc = 0.0;
        for _ in 0..N_EVAL {
            acc += evaluate(black_box(&p), 0.0, black_box(&s_mid), black_box(&inp))
                .expect("eval")
                .derivative[5];
        }
        acc
    })
    .median();
    const N_BIKE_EVAL: usize = 1_000_000;
    let bike_deriv_med = time_runs(15, || {
        let mut acc = 0.0;
        for _ in 0..N_BIKE_EVAL {
            let (dv, dr) = bicycle::linear_bicycle_derivative(
                black_box(&p),
                black_box(20.0),
                black_box(-0.04),
                black_box(0.034),
                black_box(0.0349),
                0.0,
            );
            acc += dv + dr;
        }
        acc
    })
    .median();
    let step_med = time_runs(15, || {
        let mut st = State::from_vector(0.0, &s_mid);
        for _ in 0..N_EVAL / 4 {
            black_box(step(black_box(&p), &mut st, black_box(&inp), DT_S).expect("step"));
        }
        st
    })
    .median();

    // Trajectory check: the state at t = 10 s from each loop.
    let y_full = full_harness(&p, &drive);
    let y_bike = bicycle_harness(&p, &sc);
    let lib = run(&p, &State::straight(SPEED_M_S), &drive, &cfg, |_| {}).expect("run");
    let steer = sc.steer_rad(10.0);
    let r_bicycle_ss = bicycle::yaw_rate_gain_per_s(&p, SPEED_M_S, 0.0) * steer;

    let per_step = |s: f64| s / STEPS as f64 * 1e9;
    let (full_med, lib_med, bike_med) = (full_t.median(), lib_t.median(), bike_t.median());
    if json {
        println!(
            "{{\"steps\":{STEPS},\"dt_s\":{DT_S},\"speed_m_s\":{SPEED_M_S},\"runs\":{runs},\"bicycle_runs\":{bike_runs},\
\"full_harness\":{},\"full_library\":{},\"bicycle_harness\":{},\
\"ns_per_derivative_full\":{:.3},\"ns_per_derivative_bicycle\":{:.4},\"ns_per_library_step\":{:.3},\
\"final\":{{\"full\":{{\"u_m_s\":{},\"v_m_s\":{},\"r_rad_s\":{},\"phi_rad\":{},\"psi_rad\":{},\"x_m\":{},\"y_m\":{}}},\
\"library\":{{\"r_rad_s\":{},\"u_m_s\":{}}},\"bicycle\":{{\"v_m_s\":{},\"r_rad_s\":{}}},\
\"steer_front_rad\":{steer},\"r_linear_bicycle_steady_rad_s\":{r_bicycle_ss}}}}}",
            full_t.json(STEPS),
            lib_t.json(STEPS),
            bike_t.json(STEPS),
            deriv_med / N_EVAL as f64 * 1e9,
            bike_deriv_med / N_BIKE_EVAL as f64 * 1e9,
            step_med / (N_EVAL / 4) as f64 * 1e9,
            y_full[3],
            y_full[4],
            y_full[5],
            y_full[6],
            y_full[2],
            y_full[0],
            y_full[1],
            lib.final_state.r_rad_s,
            lib.final_state.u_m_s,
            y_bike[0],
            y_bike[1],
        );
    } else {
        println!("10 s ramp at 1 ms RK4 ({STEPS} steps), median of {runs} runs:");
        println!(
            "  full model, harness loop : {:9.3} ms  ({:.1} ns/step)",
            full_med * 1e3,
            per_step(full_med)
        );
        println!(
            "  full model, library run(): {:9.3} ms  ({:.1} ns/step)",
            lib_med * 1e3,
            per_step(lib_med)
        );
        println!(
            "  linear bicycle, harness  : {:9.4} ms  ({:.2} ns/step)",
            bike_med * 1e3,
            per_step(bike_med)
        );
        println!(
            "  derivative: full {:.1} ns, bicycle {:.2} ns",
            deriv_med / N_EVAL as f64 * 1e9,
            bike_deriv_med / N_BIKE_EVAL as f64 * 1e9
        );
        println!(
            "  r(10 s): full {:.5} rad/s, bicycle {:.5} rad/s (steady {:.5})",
            y_full[5], y_bike[1], r_bicycle_ss
        );
    }
}
