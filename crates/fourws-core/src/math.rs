//! Thin wrappers over `libm`, so the physics reads like the equations and behaves the same
//! with and without `std` (bit-identical on native and wasm).

#[inline]
pub(crate) fn sin(x: f64) -> f64 {
    libm::sin(x)
}
/// `(sin x, cos x)` with one argument reduction: libm's `sincos`, bit for bit the same as its
/// `sin` and `cos` (the same kernels after the same reduction).
#[inline]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}
#[inline]
pub(crate) fn tan(x: f64) -> f64 {
    libm::tan(x)
}
#[inline]
pub(crate) fn atan(x: f64) -> f64 {
    libm::atan(x)
}
#[inline]
pub(crate) fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}
/// Correctly rounded square root: the hardware instruction where `std` provides it (x86-64
/// `sqrtsd`, wasm `f64.sqrt`), else libm's. IEEE 754 fixes the result bit for bit, so every
/// path gives the same value (libm itself uses `sqrtsd` on x86-64 but a software routine on
/// wasm32, several times slower).
#[inline]
pub(crate) fn sqrt(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.sqrt()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::sqrt(x)
    }
}

/// `√(x² + y²)` without undue overflow or underflow: libm's `hypot` (musl's algorithm, the
/// same operations in the same order, so the same bits) with its square root taken by
/// [`sqrt`], i.e. the hardware instruction on wasm too.
#[inline]
pub(crate) fn hypot(x: f64, y: f64) -> f64 {
    const SPLIT: f64 = 134217728. + 1.; // 2^27 + 1
    #[inline]
    fn sq(x: f64) -> (f64, f64) {
        let xc = x * SPLIT;
        let xh = x - xc + xc;
        let xl = x - xh;
        let hi = x * x;
        let lo = xh * xh - hi + 2. * xh * xl + xl * xl;
        (hi, lo)
    }
    let x1p700 = f64::from_bits(0x6bb0000000000000); // 2^700
    let x1p_700 = f64::from_bits(0x1430000000000000); // 2^-700
    let mut uxi = x.to_bits() & (u64::MAX >> 1);
    let mut uyi = y.to_bits() & (u64::MAX >> 1);
    // |x| >= |y|
    if uxi < uyi {
        core::mem::swap(&mut uxi, &mut uyi);
    }
    let ex = (uxi >> 52) as i64;
    let ey = (uyi >> 52) as i64;
    let mut x = f64::from_bits(uxi);
    let mut y = f64::from_bits(uyi);
    // hypot(inf, nan) == inf
    if ey == 0x7ff {
        return y;
    }
    if ex == 0x7ff || uyi == 0 {
        return x;
    }
    if ex - ey > 64 {
        return x + y;
    }
    let mut z = 1.;
    if ex > 0x3ff + 510 {
        z = x1p700;
        x *= x1p_700;
        y *= x1p_700;
    } else if ey < 0x3ff - 450 {
        z = x1p_700;
        x *= x1p700;
        y *= x1p700;
    }
    let (hx, lx) = sq(x);
    let (hy, ly) = sq(y);
    z * sqrt(ly + lx + hy + hx)
}
pub(crate) fn ln(x: f64) -> f64 {
    libm::log(x)
}

pub(crate) fn exp(x: f64) -> f64 {
    libm::exp(x)
}

#[inline]
pub(crate) fn pow(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

/// π.
pub(crate) const PI: f64 = core::f64::consts::PI;

/// Smooth step from 0 (x ≤ 0) to 1 (x ≥ 1), C¹: `3x² − 2x³`.
#[inline]
pub(crate) fn smoothstep(x: f64) -> f64 {
    if x <= 0.0 {
        0.0
    } else if x >= 1.0 {
        1.0
    } else {
        x * x * (3.0 - 2.0 * x)
    }
}

/// `x` limited to `[lo, hi]`; unlike `f64::clamp` it never panics (NaN bounds or lo > hi
/// from unvalidated parameters give a NaN or the upper bound, which the caller's checks catch).
#[inline]
pub(crate) fn limit(x: f64, lo: f64, hi: f64) -> f64 {
    x.max(lo).min(hi)
}

#[cfg(test)]
mod tests {
    /// The copies above must give libm's bits exactly (the golden digest depends on it).
    #[test]
    fn hypot_and_sin_cos_are_libms_bit_for_bit() {
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        let special = [0.0, -0.0, 1.0, -1.0, f64::MIN_POSITIVE, 5e-324, 1e300, -1e300, 1e-300, f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 20.0, 0.034];
        for &a in &special {
            for &b in &special {
                assert_eq!(super::hypot(a, b).to_bits(), libm::hypot(a, b).to_bits(), "hypot({a:e}, {b:e})");
            }
            let (s, c) = super::sin_cos(a);
            assert_eq!((s.to_bits(), c.to_bits()), (libm::sin(a).to_bits(), libm::cos(a).to_bits()), "sin_cos({a:e})");
        }
        for i in 0..200_000 {
            // Random bit patterns (every magnitude) and values in the model's ranges.
            let (a, b) = if i % 2 == 0 {
                (f64::from_bits(next()), f64::from_bits(next()))
            } else {
                let u = |r: u64| (r >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
                (u(next()) * 60.0, u(next()) * 5.0)
            };
            assert_eq!(super::hypot(a, b).to_bits(), libm::hypot(a, b).to_bits(), "hypot({a:e}, {b:e})");
            assert_eq!(super::sqrt(a.abs()).to_bits(), libm::sqrt(a.abs()).to_bits(), "sqrt({a:e})");
            // b: roll, pitch and steer angles; 1000·a: a heading after many turns (±60 000 rad).
            for x in [b, 1000.0 * a] {
                let (s, c) = super::sin_cos(x);
                assert_eq!((s.to_bits(), c.to_bits()), (libm::sin(x).to_bits(), libm::cos(x).to_bits()), "sin_cos({x:e})");
            }
        }
    }
}
