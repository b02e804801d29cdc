//! Lateral tyre force, MODEL.md §3.3 (22): the paper's cubic and the saturating option.

use crate::math::sqrt;
use crate::params::{Params, TyreModel};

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

/// The first wheel (fR, fL, rR, rL) whose slip angle lies past its axle's peak, if any: where
/// the cubic tyre loses force (or the saturating one gives no more).
pub fn wheel_past_peak(p: &Params, slip_rad: &[f64; 4]) -> Option<usize> {
    let front = peak_slip_rad(p.c1_front_n_per_rad, p.c3_front_n_per_rad3);
    let rear = peak_slip_rad(p.c1_rear_n_per_rad, p.c3_rear_n_per_rad3);
    slip_rad.iter().enumerate().position(|(i, a)| a.abs() > if i < 2 { front } else { rear })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_wheel_past_its_axles_peak_is_named() {
        let mut p = Params::default();
        p.c3_rear_n_per_rad3 *= 4.0; // the rear peak at half the front's slip
        let (front, rear) = (peak_slip_rad(p.c1_front_n_per_rad, p.c3_front_n_per_rad3), peak_slip_rad(p.c1_rear_n_per_rad, p.c3_rear_n_per_rad3));
        assert_eq!(wheel_past_peak(&p, &[0.0; 4]), None);
        assert_eq!(wheel_past_peak(&p, &[0.99 * front, -0.99 * front, 0.99 * rear, 0.0]), None);
        assert_eq!(wheel_past_peak(&p, &[0.0, -1.01 * front, 0.0, 0.0]), Some(1));
        assert_eq!(wheel_past_peak(&p, &[0.9 * front, 0.0, 0.0, -1.01 * rear]), Some(3)); // past the rear peak only
    }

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
