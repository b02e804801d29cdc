//! Thin wrappers over `libm`, so the physics reads like the equations and behaves the same
//! with and without `std` (bit-identical on native and wasm).

#[inline]
pub(crate) fn sin(x: f64) -> f64 {
    libm::sin(x)
}
#[inline]
pub(crate) fn cos(x: f64) -> f64 {
    libm::cos(x)
}
#[inline]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    (libm::sin(x), libm::cos(x))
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
#[inline]
pub(crate) fn sqrt(x: f64) -> f64 {
    libm::sqrt(x)
}
#[inline]
pub(crate) fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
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
