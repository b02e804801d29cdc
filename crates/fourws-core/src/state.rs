//! The ten-component state of MODEL.md §2 plus simulated time.

/// Number of integrated states.
pub const N_STATES: usize = 10;

/// |Sideslip| beyond which a moving car counts as spun, rad (30°): the paper's model describes a
/// car that rolls along its wheels, not one sliding sideways.
pub const SPUN_SIDESLIP_RAD: f64 = 30.0 * core::f64::consts::PI / 180.0;

/// Ground speed below which sideslip says nothing (a car at rest may point anywhere), m/s.
pub const SPUN_MIN_SPEED_M_S: f64 = 1.0;

/// Whether a car with this sideslip angle (rad) and ground speed (m/s) has spun. The page's
/// status, the CLI's warnings and their tests share this one test.
pub fn spun(sideslip_rad: f64, speed_m_s: f64) -> bool {
    sideslip_rad.abs() > SPUN_SIDESLIP_RAD && speed_m_s > SPUN_MIN_SPEED_M_S
}

/// Largest yaw, roll or pitch rate a run may start with, rad/s (16 turns a second: far past
/// any car).
pub const RATE_MAX_RAD_S: f64 = 100.0;

/// Names of the integrated states, in vector order.
pub const STATE_NAMES: [&str; N_STATES] =
    ["x_m", "y_m", "psi_rad", "u_m_s", "v_m_s", "r_rad_s", "phi_rad", "p_rad_s", "theta_rad", "q_rad_s"];

/// Vehicle state. Mutable; parameters live apart in [`crate::Params`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize), serde(deny_unknown_fields))]
pub struct State {
    /// Simulated time, s.
    pub t_s: f64,
    /// Ground X of O (along the initial heading), m.
    pub x_m: f64,
    /// Ground Y of O (to the right of the initial heading), m.
    pub y_m: f64,
    /// Yaw angle ψ, positive clockwise seen from above (right turn), rad.
    pub psi_rad: f64,
    /// Forward velocity u of O in body axes, m/s. Typ. 0–60.
    pub u_m_s: f64,
    /// Lateral velocity v of O in body axes (positive right), m/s. Typ. ±2.
    pub v_m_s: f64,
    /// Yaw rate r (positive right turn), rad/s. Typ. ±1.
    pub r_rad_s: f64,
    /// Roll angle φ of the sprung mass (positive right side down), rad. Typ. ±0.1.
    pub phi_rad: f64,
    /// Roll rate p, rad/s.
    pub p_rad_s: f64,
    /// Pitch angle θ of the sprung mass (positive nose up), rad. Typ. ±0.05.
    pub theta_rad: f64,
    /// Pitch rate q, rad/s.
    pub q_rad_s: f64,
}

impl State {
    /// At the origin at t = 0, heading along X, moving straight ahead at `speed_m_s`, no roll or
    /// pitch (MODEL.md §2).
    pub fn straight(speed_m_s: f64) -> State {
        State::from_vector(0.0, &[0.0, 0.0, 0.0, speed_m_s, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    }

    /// The integrated states as a vector `(X, Y, ψ, u, v, r, φ, p, θ, q)`.
    pub fn vector(&self) -> [f64; N_STATES] {
        [
            self.x_m,
            self.y_m,
            self.psi_rad,
            self.u_m_s,
            self.v_m_s,
            self.r_rad_s,
            self.phi_rad,
            self.p_rad_s,
            self.theta_rad,
            self.q_rad_s,
        ]
    }

    /// Builds a state from time and the vector `(X, Y, ψ, u, v, r, φ, p, θ, q)`.
    pub fn from_vector(t_s: f64, s: &[f64; N_STATES]) -> State {
        State {
            t_s,
            x_m: s[0],
            y_m: s[1],
            psi_rad: s[2],
            u_m_s: s[3],
            v_m_s: s[4],
            r_rad_s: s[5],
            phi_rad: s[6],
            p_rad_s: s[7],
            theta_rad: s[8],
            q_rad_s: s[9],
        }
    }

    /// The name of the first non-finite state, if any.
    pub fn first_non_finite(&self) -> Option<&'static str> {
        if !self.t_s.is_finite() {
            return Some("t_s");
        }
        self.vector().iter().position(|x| !x.is_finite()).map(|i| STATE_NAMES[i])
    }

    /// Checks that the state is one a run can start from, naming the first field that is not
    /// (`initial u_m_s`, …): finite time and position; forward speed 0 to 60 m/s (the model
    /// drives forwards, at the speeds it is made for) and |v| no more; roll and pitch within
    /// ±90°; yaw, roll and pitch rates within ±[`RATE_MAX_RAD_S`]. Beyond these the model
    /// describes no car, and an adaptive integrator can spend minutes before giving up.
    pub fn validate(&self) -> Result<(), crate::Error> {
        use crate::inputs::SPEED_MAX_M_S;
        use core::f64::consts::FRAC_PI_2;
        if let Some(name) = self.first_non_finite() {
            return Err(crate::Error::InputOutOfRange { name, value: f64::NAN, min: f64::NEG_INFINITY, max: f64::INFINITY });
        }
        // (vector index, name, min, max); position and heading may be anything finite.
        const LIMITS: [(usize, &str, f64, f64); 7] = [
            (3, "initial u_m_s", 0.0, SPEED_MAX_M_S),
            (4, "initial v_m_s", -SPEED_MAX_M_S, SPEED_MAX_M_S),
            (5, "initial r_rad_s", -RATE_MAX_RAD_S, RATE_MAX_RAD_S),
            (6, "initial phi_rad", -FRAC_PI_2, FRAC_PI_2),
            (7, "initial p_rad_s", -RATE_MAX_RAD_S, RATE_MAX_RAD_S),
            (8, "initial theta_rad", -FRAC_PI_2, FRAC_PI_2),
            (9, "initial q_rad_s", -RATE_MAX_RAD_S, RATE_MAX_RAD_S),
        ];
        let s = self.vector();
        match LIMITS.iter().find(|l| !(s[l.0] >= l.2 && s[l.0] <= l.3)) {
            Some(&(i, name, min, max)) => Err(crate::Error::InputOutOfRange { name, value: s[i], min, max }),
            None => Ok(()),
        }
    }

    /// Speed of O over the ground, m/s.
    pub fn speed_m_s(&self) -> f64 {
        crate::math::hypot(self.u_m_s, self.v_m_s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spun_needs_both_the_sideslip_and_the_speed() {
        let deg = core::f64::consts::PI / 180.0;
        assert!(spun(31.0 * deg, 2.0));
        assert!(spun(-31.0 * deg, 2.0)); // either way round
        assert!(!spun(29.0 * deg, 2.0));
        assert!(!spun(90.0 * deg, 0.5)); // at a crawl the sideslip is the direction of a creep
        assert!(!spun(f64::NAN, 2.0)); // a non-finite state is the "stopped" status, not this one
    }
}
