//! Lateral tyre force, MODEL.md §3.3 (22): the paper's cubic and the saturating option.

use crate::math::sqrt;
use crate::params::TyreModel;

/// Lateral force (positive to the wheel's right) at slip angle `alpha_rad`.
///
/// `paper`: `F = −(C1·α − C3·α³)`. `saturate`: the same up to the peak
/// `α_pk = √(C1/(3C3))`, then `−sign(α)·(2/3)·C1·α_pk`.
#[inline]
pub fn lateral_force_n(model: TyreModel, c1_n_per_rad: f64, c3_n_per_rad3: f64, alpha_rad: f64) -> f64 {
    if model == TyreModel::Saturate && c3_n_per_rad3 > 0.0 {
        let alpha_pk = sqrt(c1_n_per_rad / (3.0 * c3_n_per_rad3));
        if alpha_rad.abs() > alpha_pk {
            return -alpha_rad.signum() * (2.0 / 3.0) * c1_n_per_rad * alpha_pk;
        }
    }
    -(c1_n_per_rad * alpha_rad - c3_n_per_rad3 * alpha_rad * alpha_rad * alpha_rad)
}

/// Slip angle at which the cubic peaks, `√(C1/(3C3))`, rad (infinite if C3 = 0).
pub fn peak_slip_rad(c1_n_per_rad: f64, c3_n_per_rad3: f64) -> f64 {
    if c3_n_per_rad3 > 0.0 {
        sqrt(c1_n_per_rad / (3.0 * c3_n_per_rad3))
    } else {
        f64::INFINITY
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn saturating_tyre_is_continuous_at_the_peak_and_flat_beyond() {
        let (c1, c3) = (44_400.0, 44_400.0);
        let pk = peak_slip_rad(c1, c3);
        let below = lateral_force_n(TyreModel::Saturate, c1, c3, pk * (1.0 - 1e-9));
        let above = lateral_force_n(TyreModel::Saturate, c1, c3, pk * (1.0 + 1e-9));
        assert!((below - above).abs() < 1e-3);
        assert_eq!(lateral_force_n(TyreModel::Saturate, c1, c3, 0.9), above);
        // The literal cubic reverses sign past 1 rad.
        assert!(lateral_force_n(TyreModel::Paper, c1, c3, 1.1) > 0.0);
        assert!(lateral_force_n(TyreModel::Saturate, c1, c3, 1.1) < 0.0);
    }
}
