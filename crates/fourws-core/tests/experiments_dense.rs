//! The page's experiments (Dormand–Prince 5(4) with dense output, `experiment_run_dense`) must
//! draw the same curves as the checked RK4 runs of `fourws figures` (`experiment_run`): same
//! sample times, yaw rate within 1e-6 of its peak at every sample, every plotted channel well
//! within plotting accuracy, for every input and Kl at 10, 20 and 30 m/s — and far cheaper.

mod common;

use common::ch;
use fourws_core::experiments::{experiment_run, experiment_run_dense, FIGURES, INPUTS, KL_CASES, PLOT_EVERY};
use fourws_core::{Params, Sample};

#[test]
fn the_pages_dense_runs_agree_with_rk4() {
    let p = Params::paper();
    let r = ch("r");
    // Every channel a figure plots.
    let mut plotted: Vec<usize> = FIGURES.iter().flat_map(|f| [f.x.index(), f.y.index()]).flatten().collect();
    plotted.sort_unstable();
    plotted.dedup();
    let (mut rk4_evals, mut dense_evals) = (0u64, 0u64);
    for speed in [10.0, 20.0, 30.0] {
        for input in &INPUTS {
            for k in &KL_CASES {
                let mut a: Vec<Sample> = Vec::new();
                rk4_evals += experiment_run(input, k.kl, speed, &p, PLOT_EVERY, |s| a.push(*s)).unwrap().evaluations;
                let mut b: Vec<Sample> = Vec::new();
                dense_evals += experiment_run_dense(input, k.kl, speed, &p, PLOT_EVERY, |s| b.push(*s)).unwrap().evaluations;
                let what = format!("{} Kl = {} at {speed} m/s", input.id, k.kl);
                assert_eq!(a.len(), b.len(), "{what}: samples");
                assert!(a.iter().zip(&b).all(|(x, y)| x[0] == y[0]), "{what}: sample times");
                let peak = |c: usize| a.iter().map(|s| s[c].abs()).fold(0.0, f64::max);
                let diff = |c: usize| a.iter().zip(&b).map(|(x, y)| (x[c] - y[c]).abs()).fold(0.0, f64::max);
                let rel_r = diff(r) / peak(r);
                assert!(rel_r < 1e-6, "{what}: r differs by {rel_r:e} of its peak");
                for &c in &plotted {
                    // Plotting accuracy: a thousandth of the channel's range on the figure (pitch
                    // and its rate are tiny; their floor keeps the bound meaningful).
                    let bound = 1e-3 * peak(c).max(1e-4);
                    assert!(diff(c) < bound, "{what}: channel {} differs by {:e} (bound {bound:e})", fourws_core::CHANNELS[c].name, diff(c));
                }
            }
        }
    }
    eprintln!("evaluations: RK4 {rk4_evals}, dense Dormand–Prince {dense_evals} ({:.1}× fewer)", rk4_evals as f64 / dense_evals as f64);
    assert!(dense_evals * 10 < rk4_evals, "the dense runs must be much cheaper ({dense_evals} vs {rk4_evals})");
}
