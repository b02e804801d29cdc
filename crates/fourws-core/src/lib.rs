//! # fourws-core
//!
//! The non-linear multi-degree-of-freedom four-wheel-steering vehicle model of
//! Q. Han and L. Dai, "A non-linear dynamic approach to the motion of four-wheel-steering
//! vehicles under various operation conditions", Proc. IMechE Part D 222 (2008) 535–549,
//! as specified (equations, signs, resolved typos) by the project's `MODEL.md`.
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
pub use scenario::{Scenario, ScenarioKind, SteerTable};
pub use state::State;
