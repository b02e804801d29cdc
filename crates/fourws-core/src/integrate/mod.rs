//! Integrators (MODEL.md §7): fixed-step classical RK4 and adaptive Dormand–Prince 5(4).
//!
//! Both work on any [`System`] of `N` states with preallocated stage buffers (plain arrays,
//! no allocation) and advance one step per call, so a caller can run them in real time.

mod dopri5;
mod rk4;

pub use dopri5::{Dopri5, Dopri5Stats};
pub use rk4::Rk4;

use crate::error::Error;

/// A first-order ODE system `dy/dt = f(t, y)`.
pub trait System<const N: usize> {
    /// Writes `f(t, y)` into `dy`, every element of it: `dy` may hold an earlier stage's values
    /// (the integrators reuse their stage buffers without clearing them).
    fn derivative(&mut self, t: f64, y: &[f64; N], dy: &mut [f64; N]) -> Result<(), Error>;

    /// The first time after `t` at which the right-hand side has a kink (a corner of a
    /// piecewise-linear input), so that adaptive steps can land on it. `None`: no more kinks.
    fn next_kink_after(&self, _t: f64) -> Option<f64> {
        None
    }
}

/// Which integrator a run uses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    /// Classical fourth-order Runge–Kutta at the run's fixed step.
    Rk4,
    /// Dormand–Prince 5(4) with error control, landing on every output time and kink.
    Dopri5 {
        /// Relative tolerance, e.g. 1e-6 (1e-9 for reference runs).
        rtol: f64,
        /// Absolute tolerance, e.g. 1e-6 (1e-9 for reference runs).
        atol: f64,
    },
}

impl Method {
    /// Lower-case name used by the CLI.
    pub fn name(&self) -> &'static str {
        match self {
            Method::Rk4 => "rk4",
            Method::Dopri5 { .. } => "dopri5",
        }
    }
}

#[inline]
pub(crate) fn axpy<const N: usize>(y: &[f64; N], h: f64, k: &[f64; N]) -> [f64; N] {
    let mut out = [0.0; N];
    for i in 0..N {
        out[i] = y[i] + h * k[i];
    }
    out
}
