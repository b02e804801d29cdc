//! Affine forms over the five unknown accelerations (MODEL.md §3.9).
//!
//! Every quantity of §3.8 (Ai, Aj, Ak, Fz_i, ω̇_i, Ft_i and the balances themselves) is affine
//! in `z = (z0, v̇, ṙ, ṗ, q̇)`, where z0 is u̇ (throttle and brake modes) or the rear drive
//! torque T (hold and track modes). Writing the equations with [`Aff`] values yields the
//! coefficient rows and constant parts in one pass, with no hand-expanded matrix to get wrong.

use core::ops::{Add, Mul, Neg, Sub};

/// `c·z + k`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aff {
    /// Coefficients of `(z0, v̇, ṙ, ṗ, q̇)`.
    pub c: [f64; 5],
    /// Constant part (value at z = 0).
    pub k: f64,
}

impl Aff {
    /// The constant `k`.
    #[inline]
    pub const fn constant(k: f64) -> Aff {
        Aff { c: [0.0; 5], k }
    }

    /// The unknown `z[i]`.
    #[inline]
    pub const fn unknown(i: usize) -> Aff {
        let mut c = [0.0; 5];
        c[i] = 1.0;
        Aff { c, k: 0.0 }
    }

    /// `Σ c_j z_j + k` for a given z.
    #[inline]
    pub fn eval(&self, z: &[f64; 5]) -> f64 {
        self.c[0] * z[0] + self.c[1] * z[1] + self.c[2] * z[2] + self.c[3] * z[3] + self.c[4] * z[4] + self.k
    }
}

impl Add for Aff {
    type Output = Aff;
    #[inline]
    fn add(self, o: Aff) -> Aff {
        let mut c = self.c;
        for (a, b) in c.iter_mut().zip(o.c) {
            *a += b;
        }
        Aff { c, k: self.k + o.k }
    }
}

impl Sub for Aff {
    type Output = Aff;
    #[inline]
    fn sub(self, o: Aff) -> Aff {
        let mut c = self.c;
        for (a, b) in c.iter_mut().zip(o.c) {
            *a -= b;
        }
        Aff { c, k: self.k - o.k }
    }
}

impl Mul<Aff> for f64 {
    type Output = Aff;
    #[inline]
    fn mul(self, o: Aff) -> Aff {
        let mut c = o.c;
        for a in c.iter_mut() {
            *a *= self;
        }
        Aff { c, k: self * o.k }
    }
}

impl Neg for Aff {
    type Output = Aff;
    #[inline]
    fn neg(self) -> Aff {
        -1.0 * self
    }
}

impl Add<f64> for Aff {
    type Output = Aff;
    #[inline]
    fn add(self, k: f64) -> Aff {
        Aff { c: self.c, k: self.k + k }
    }
}

impl Sub<f64> for Aff {
    type Output = Aff;
    #[inline]
    fn sub(self, k: f64) -> Aff {
        Aff { c: self.c, k: self.k - k }
    }
}
