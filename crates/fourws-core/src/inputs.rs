//! Driver inputs (MODEL.md §2, §9): front steer, the rear-steer law `δr = Kl·δf` (19) with
//! Kl constant or scheduled on speed, and one longitudinal mode.

use crate::bicycle;
use crate::error::{check_input, Error};
use crate::params::Params;

/// Largest front road-wheel angle accepted, rad (69°: the kinematic relations use tan δ).
pub const STEER_MAX_RAD: f64 = 1.2;
/// Range of the rear/front steer ratio Kl.
pub const KL_MAX: f64 = 1.0;
/// Largest target speed in track mode, m/s.
pub const SPEED_MAX_M_S: f64 = 60.0;
/// Largest brake torque accepted, N·m.
pub const BRAKE_MAX_NM: f64 = 20000.0;
/// Capacity of a Kl schedule table.
pub const KL_TABLE_CAPACITY: usize = 16;

/// The longitudinal input, one per run (MODEL.md §2, §9).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Longitudinal {
    /// `u̇ ≡ 0`; the rear drive torque T is whatever holds the speed (default for §6).
    Hold,
    /// Engine torque from throttle τ ∈ [0, 1] (29)–(31); τ = 0 is coast-down.
    Throttle {
        /// Throttle position τ, 0–1.
        throttle: f64,
    },
    /// No drive; brake torque Tbrk split by (28).
    Brake {
        /// Brake torque Tbrk ≥ 0, N·m; (28) gives each front wheel Kbf·Tbrk and each rear wheel
        /// (1 − Kbf)·Tbrk, so the four wheels together brake with 2·Tbrk (MODEL.md note 14).
        torque_nm: f64,
    },
    /// Speed tracking: `u̇ = clamp((U_set − u)/τ_u, −a_brake, a_drive)`, T solved for.
    Track {
        /// Target speed U_set, m/s, 0–60.
        target_m_s: f64,
    },
}

/// A table of (speed m/s, Kl), linearly interpolated and clamped at its ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KlTable {
    len: usize,
    /// (speed m/s, Kl).
    points: [(f64, f64); KL_TABLE_CAPACITY],
}

impl KlTable {
    /// Builds a table from (speed, Kl) points: 1 to 16 of them, speeds strictly increasing
    /// and in [0, 60] m/s, Kl in [−1, 1].
    pub fn new(points: &[(f64, f64)]) -> Result<KlTable, Error> {
        if points.is_empty() || points.len() > KL_TABLE_CAPACITY {
            return Err(Error::BadTable { name: "kl_table", reason: "needs 1 to 16 (speed, Kl) points" });
        }
        let mut t = KlTable { len: points.len(), points: [(0.0, 0.0); KL_TABLE_CAPACITY] };
        for (i, &(u, k)) in points.iter().enumerate() {
            check_input("kl_table speed", u, 0.0, SPEED_MAX_M_S)?;
            check_input("kl_table Kl", k, -KL_MAX, KL_MAX)?;
            if i > 0 && u <= points[i - 1].0 {
                return Err(Error::BadTable { name: "kl_table", reason: "speeds must increase strictly" });
            }
            t.points[i] = (u, k);
        }
        Ok(t)
    }

    /// The points as (speed, Kl).
    pub fn points(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.points[..self.len].iter().copied()
    }

    /// Kl at speed `u_m_s`.
    pub fn at(&self, u_m_s: f64) -> f64 {
        interpolate(&self.points[..self.len], u_m_s)
    }
}

/// Piecewise-linear interpolation of (x, y) points, clamped at both ends. x strictly
/// increasing, at least one point.
pub(crate) fn interpolate(points: &[(f64, f64)], x: f64) -> f64 {
    let (first, last) = (points[0], points[points.len() - 1]);
    // NaN must not reach the search.
    if x.is_nan() || x <= first.0 {
        return first.1;
    }
    if x >= last.0 {
        return last.1;
    }
    // Binary: a measured steering trace can hold thousands of points. Here 1 ≤ i ≤ n − 1.
    let i = points.partition_point(|&(xi, _)| xi < x);
    let ((x0, y0), (x1, y1)) = (points[i - 1], points[i]);
    let w = (x - x0) / (x1 - x0);
    y0 + w * (y1 - y0)
}

/// The rear-steer law.
// The table is inline (no allocation in a no_std core); Inputs are copied rarely.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RearSteer {
    /// Constant ratio Kl ∈ [−1, 1]: < 0 negative (opposite) phase, 0 2WS, > 0 positive phase.
    Ratio(f64),
    /// Kl0(u) of MODEL.md §8(d), which zeroes the bicycle model's steady sideslip; clamped to [−1, 1].
    ZeroSideslip,
    /// A user schedule Kl(u).
    Table(KlTable),
}

impl RearSteer {
    /// Kl at forward speed `u_m_s`.
    pub fn kl(&self, params: &Params, u_m_s: f64) -> f64 {
        match self {
            RearSteer::Ratio(k) => *k,
            RearSteer::ZeroSideslip => crate::math::limit(bicycle::zero_sideslip_kl(params, u_m_s), -KL_MAX, KL_MAX),
            RearSteer::Table(t) => t.at(u_m_s),
        }
    }
}

/// What the driver does at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// Front road-wheel angle δf (positive steers right), rad, |δf| ≤ 1.2.
    pub steer_front_rad: f64,
    /// Rear-steer law giving δr = Kl·δf.
    pub rear_steer: RearSteer,
    /// Longitudinal mode and its setting.
    pub longitudinal: Longitudinal,
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs { steer_front_rad: 0.0, rear_steer: RearSteer::Ratio(0.0), longitudinal: Longitudinal::Hold }
    }
}

impl Inputs {
    /// Checks every input against its range.
    pub fn validate(&self) -> Result<(), Error> {
        check_input("steer_front_rad", self.steer_front_rad, -STEER_MAX_RAD, STEER_MAX_RAD)?;
        if let RearSteer::Ratio(k) = self.rear_steer {
            check_input("kl", k, -KL_MAX, KL_MAX)?;
        }
        match self.longitudinal {
            Longitudinal::Hold => {}
            Longitudinal::Throttle { throttle } => check_input("throttle", throttle, 0.0, 1.0)?,
            Longitudinal::Brake { torque_nm } => check_input("brake_torque_nm", torque_nm, 0.0, BRAKE_MAX_NM)?,
            Longitudinal::Track { target_m_s } => check_input("speed_target_m_s", target_m_s, 0.0, SPEED_MAX_M_S)?,
        }
        Ok(())
    }
}
