//! ODEs with closed-form solutions, for the integrator tests.

use fourws_core::error::Error;
use fourws_core::integrate::System;

/// Harmonic oscillator x'' = −ω² x: x = cos ωt, x' = −ω sin ωt.
pub struct Oscillator {
    /// Angular frequency ω, rad/s.
    pub omega: f64,
}

impl System<2> for Oscillator {
    fn derivative(&mut self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) -> Result<(), Error> {
        *dy = [y[1], -self.omega * self.omega * y[0]];
        Ok(())
    }
}

/// Non-autonomous y' = cos(t)·y: y = exp(sin t). Wrong stage times lose the order.
pub struct ExpSin;

impl System<1> for ExpSin {
    fn derivative(&mut self, t: f64, y: &[f64; 1], dy: &mut [f64; 1]) -> Result<(), Error> {
        dy[0] = t.cos() * y[0];
        Ok(())
    }
}
