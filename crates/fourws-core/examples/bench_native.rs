//! Native timings for `npm run bench` (scripts/bench.sh): the workloads of
//! `fourws_core::workloads`, which the wasm adapter's `bench*` exports run too, so that
//! bench/wasm-bench.mjs can report a wasm/native ratio of the same code.
//!
//! ```text
//! cargo run --release --example bench_native -p fourws-core -- [--json] [--runs N]
//! cargo run --release --example bench_native -p fourws-core -- --serve
//! ```
//!
//! Rows: one derivative evaluation; one library RK4 step of 1 ms; the 10 s ramp with RK4 at
//! 1 ms, with Dormand–Prince at rtol = atol = 1e-6 (landing on 10 ms outputs) and with the
//! page's dense Dormand–Prince; the page's experiment (ramp, three cars) dense and with RK4.
//! Each row: median and fastest wall-clock time over `--runs` repetitions after a warm-up, and
//! the median CPU time of the thread (Linux), which leaves out time lost to other load.
//!
//! `--serve` reads row names from stdin, one per line, and answers each with one timed call of
//! that row's workload as a JSON line (`{"row":…,"s":…,"cpu_s":…}`; the first call of a row is
//! preceded by an untimed warm-up): bench/wasm-bench.mjs `--paired` alternates these with the same
//! call on the wasm, so that each wasm/native ratio compares two calls made moments apart.

use std::hint::black_box;
use std::io::{BufRead, Write};
use std::time::Instant;

use fourws_core::experiments::{Input, INPUTS, KL_CASES};
use fourws_core::workloads::{self, Checksum, RampMethod};
use fourws_core::Params;

const N_EVAL: u32 = 20_000;
const N_STEP: u32 = 5_000;

#[path = "common/timing.rs"]
mod timing;
use timing::{median, thread_cpu_s};

struct Row {
    name: &'static str,
    /// Units of work per call (evaluations, steps or runs) for the per-unit figures.
    per: f64,
    wall: Vec<f64>,
    cpu: Vec<f64>,
    extra: String,
}

impl Row {
    fn json(&self) -> String {
        let list = |v: &[f64]| v.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>().join(",");
        let min = self.wall.iter().copied().fold(f64::INFINITY, f64::min);
        let cpu = if self.cpu.is_empty() { "null".into() } else { format!("{:e}", median(self.cpu.clone())) };
        format!(
            "\"{}\":{{\"per_call\":{},\"s_median\":{:e},\"s_min\":{:e},\"cpu_s_median\":{},\"s_all\":[{}]{}}}",
            self.name,
            self.per,
            median(self.wall.clone()),
            min,
            cpu,
            list(&self.wall),
            self.extra
        )
    }
}

fn time<T>(name: &'static str, per: f64, runs: usize, mut body: impl FnMut() -> T) -> (Row, T) {
    let mut last = black_box(body());
    let mut row = Row { name, per, wall: Vec::with_capacity(runs), cpu: Vec::with_capacity(runs), extra: String::new() };
    for _ in 0..runs {
        let c0 = thread_cpu_s();
        let t0 = Instant::now();
        last = black_box(body());
        row.wall.push(t0.elapsed().as_secs_f64());
        if let (Some(a), Some(b)) = (c0, thread_cpu_s()) {
            row.cpu.push(b - a);
        }
    }
    (row, last)
}

/// One call of row `name`'s workload, the same as its row in the table; `None` for an unknown
/// name or a failed run.
fn call(p: &Params, name: &str) -> Option<f64> {
    let kls = KL_CASES.map(|k| k.kl);
    let mut sum = Checksum::yaw_rate();
    Some(match name {
        "evaluate" => workloads::evaluations(p, black_box(N_EVAL)),
        "rk4_step" => workloads::rk4_steps(p, black_box(N_STEP)),
        "ramp_rk4" | "ramp_dopri5" | "ramp_dense" => {
            let method = RampMethod::from_name(&name["ramp_".len()..])?;
            workloads::ramp(p, black_box(method), &mut |s| sum.add(s)).ok()?.final_state.r_rad_s
        }
        "experiment3_dense" | "experiment3_rk4" => {
            let dense = black_box(name == "experiment3_dense");
            workloads::experiment(p, &INPUTS[0], &kls, dense, &mut |s| sum.add(s)).ok()? as f64
        }
        _ => return None,
    })
}

/// `--serve`: one timed call per row name read from stdin, answered on stdout.
fn serve(p: &Params) {
    let mut warm = std::collections::HashSet::new();
    let stdout = std::io::stdout();
    for line in std::io::stdin().lock().lines() {
        let Ok(line) = line else { break };
        let name = line.trim();
        if name.is_empty() {
            continue;
        }
        if warm.insert(name.to_string()) {
            black_box(call(p, name));
        }
        let c0 = thread_cpu_s();
        let t0 = Instant::now();
        let out = black_box(call(p, name));
        let s = t0.elapsed().as_secs_f64();
        let cpu = match (c0, thread_cpu_s()) {
            (Some(a), Some(b)) => format!("{:e}", b - a),
            _ => "null".into(),
        };
        let mut o = stdout.lock();
        let answer = match out {
            Some(_) => writeln!(o, "{{\"row\":\"{name}\",\"s\":{s:e},\"cpu_s\":{cpu}}}"),
            None => writeln!(o, "{{\"row\":\"{name}\",\"error\":\"unknown row or failed run\"}}"),
        };
        if answer.and_then(|_| o.flush()).is_err() {
            break; // the harness has gone
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "--serve") {
        serve(&black_box(Params::paper()));
        return;
    }
    let json = args.iter().any(|a| a == "--json");
    let runs: usize =
        args.iter().position(|a| a == "--runs").and_then(|i| args.get(i + 1)).and_then(|s| s.parse().ok()).unwrap_or(15).max(1);

    let p = black_box(Params::paper());
    let ramp_input: &Input = &INPUTS[0];
    let kls = KL_CASES.map(|k| k.kl);
    let mut rows = Vec::new();

    let (row, _) = time("evaluate", N_EVAL as f64, runs, || workloads::evaluations(&p, black_box(N_EVAL)));
    rows.push(row);
    let (row, _) = time("rk4_step", N_STEP as f64, runs, || workloads::rk4_steps(&p, black_box(N_STEP)));
    rows.push(row);
    for (name, method) in [("ramp_rk4", RampMethod::Rk4), ("ramp_dopri5", RampMethod::Dopri5), ("ramp_dense", RampMethod::Dense)] {
        let mut sum = Checksum::yaw_rate();
        let (mut row, s) = time(name, 1.0, runs, || workloads::ramp(&p, black_box(method), &mut |s| sum.add(s)).expect("ramp"));
        row.extra = format!(
            ",\"evaluations\":{},\"accepted\":{},\"rejected\":{},\"output_steps\":{},\"r_final_rad_s\":{:e}",
            s.evaluations, s.accepted, s.rejected, s.steps, s.final_state.r_rad_s
        );
        rows.push(row);
    }
    for (name, dense) in [("experiment3_dense", true), ("experiment3_rk4", false)] {
        let mut sum = Checksum::yaw_rate();
        let (mut row, ev) = time(name, 1.0, runs.min(7), || {
            workloads::experiment(&p, ramp_input, &kls, black_box(dense), &mut |s| sum.add(s)).expect("experiment")
        });
        row.extra = format!(",\"evaluations\":{ev},\"cars\":{}", kls.len());
        rows.push(row);
    }

    if json {
        let body = rows.iter().map(Row::json).collect::<Vec<_>>().join(",");
        println!("{{\"runs\":{runs},\"rows\":{{{body}}}}}");
    } else {
        for r in &rows {
            let med = median(r.wall.clone());
            println!("{:<20} {:>12.3} ms per call  {:>10.1} ns per unit  {}", r.name, med * 1e3, med / r.per * 1e9, r.extra);
        }
    }
}
