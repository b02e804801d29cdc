//! Classical fourth-order Runge–Kutta, fixed step (MODEL.md §7: dt = 1 ms, inputs at stage times).

use super::{axpy, System};
use crate::error::Error;

/// Classical RK4. Holds its four stage buffers so a step allocates nothing.
#[derive(Debug, Clone, Copy)]
pub struct Rk4<const N: usize> {
    k: [[f64; N]; 4],
}

impl<const N: usize> Default for Rk4<N> {
    fn default() -> Self {
        Rk4 { k: [[0.0; N]; 4] }
    }
}

impl<const N: usize> Rk4<N> {
    /// Advances `y` from `t` to `t + h`.
    pub fn step<S: System<N>>(&mut self, sys: &mut S, t: f64, y: &mut [f64; N], h: f64) -> Result<(), Error> {
        let mut k1 = [0.0; N];
        sys.derivative(t, y, &mut k1)?;
        self.step_from(sys, t, y, h, &k1)
    }

    /// Advances `y` from `t` to `t + h` given the first stage `k1 = f(t, y)` already evaluated.
    pub fn step_from<S: System<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &mut [f64; N],
        h: f64,
        k1: &[f64; N],
    ) -> Result<(), Error> {
        let [_, k2, k3, k4] = &mut self.k;
        sys.derivative(t + 0.5 * h, &axpy(y, 0.5 * h, k1), k2)?;
        sys.derivative(t + 0.5 * h, &axpy(y, 0.5 * h, k2), k3)?;
        sys.derivative(t + h, &axpy(y, h, k3), k4)?;
        let h6 = h / 6.0;
        for i in 0..N {
            y[i] += h6 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        Ok(())
    }
}
