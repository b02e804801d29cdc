//! # fourws-core
//!
//! The non-linear multi-degree-of-freedom four-wheel-steering vehicle model of
//! Q. Han and L. Dai, "A non-linear dynamic approach to the motion of four-wheel-steering
//! vehicles under various operation conditions", Proc. IMechE Part D 222 (2008) 535–549,
//! as specified (equations, signs, resolved typos) by `MODEL.md` in the project's repository
//! (its equation numbers are the ones the module headers cite).
//!
//! Ten states `(X, Y, ψ, u, v, r, φ, p, θ, q)`: planar position and yaw of the unsprung
//! body, its surge/sway velocities and yaw rate, and the roll and pitch of the sprung mass.
//! Wheel spins are algebraic (pure rolling), so every derivative evaluation solves one 5×5
//! linear system for `(u̇ or T, v̇, ṙ, ṗ, q̇)` (MODEL.md §3.9).
//!
//! Parameters and state are kept apart: [`step`] takes `&Params`, `&mut State`, the driver's
//! [`Inputs`] and a step in seconds. Scenarios ([`scenario`]) are defined once and feed the
//! tests, the CLI, the benchmarks and the page's presets. The crate is `no_std` unless its
//! `std` feature is on, and never allocates.
//!
//! ## Example
//!
//! The paper's ramp steer (2°, 20 m/s) for three rear/front steer ratios, then the steady turn
//! the 2WS car settles to:
//!
//! ```
//! use fourws_core::channels::index_of;
//! use fourws_core::{run, Inputs, Params, RearSteer, RunConfig, Scenario, ScenarioKind, State};
//!
//! let p = Params::paper();
//! let ramp = Scenario::new(ScenarioKind::Ramp).with_amplitude_deg(2.0);
//! let r = index_of("r").unwrap(); // the yaw rate's column in a sample
//! let mut yaw_rate_at_10_s = Vec::new();
//! for kl in [-0.3, 0.0, 0.3] {
//!     let drive = ramp.drive(Inputs { rear_steer: RearSteer::Ratio(kl), ..Inputs::default() });
//!     let mut last = 0.0;
//!     // RK4 at 1 ms for 10 s; `run` checks every setting first and names a bad one.
//!     run(&p, &State::straight(20.0), &drive, &RunConfig::default(), |sample| last = sample[r])?;
//!     yaw_rate_at_10_s.push(last);
//! }
//! // Negative phase turns tighter, positive phase calms the yaw.
//! assert!(yaw_rate_at_10_s[0] > yaw_rate_at_10_s[1] && yaw_rate_at_10_s[1] > yaw_rate_at_10_s[2]);
//!
//! let turn = fourws_core::steady_state(&p, 20.0, 2f64.to_radians(), 0.0)?;
//! assert!((turn.r_rad_s - yaw_rate_at_10_s[1]).abs() < 2e-3 * turn.r_rad_s);
//! # Ok::<(), fourws_core::Error>(())
//! ```
#![cfg_attr(not(feature = "std"), no_std)]
#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub mod affine;
pub mod aero;
pub mod bicycle;
pub mod channels;
pub mod csv;
pub mod digest;
pub mod dynamics;
pub mod engine;
pub mod error;
pub mod experiments;
pub mod inputs;
pub mod integrate;
pub mod linsolve;
mod math;
pub mod params;
pub mod run;
pub mod scenario;
pub mod stability;
pub mod standstill;
pub mod state;
pub mod steady;
pub mod tyre;
pub mod workloads;

pub use channels::{Channel, Sample, CHANNELS, N_CHANNELS};
pub use dynamics::{evaluate, Evaluation, Outputs};
pub use error::Error;
pub use inputs::{Inputs, KlTable, Longitudinal, RearSteer};
pub use integrate::{Dopri5, Method, Rk4};
pub use params::{AeroModel, EngineModel, ParamSpec, Params, Preset, TyreModel, PARAM_SPECS};
pub use run::{run, run_dense, run_scenario, step, step_with, RunConfig, RunSummary};
pub use scenario::{Drive, Scenario, ScenarioDrive, ScenarioKind, SteerTable};
pub use steady::{steady_state, SteadyState};
pub use state::State;
