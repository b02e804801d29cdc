//! What a finished run did that no car does: warnings on stderr and in the JSON summary (the run
//! itself succeeded, exit status 0). The same limits as `fourws steady` and the page: a tyre
//! past its peak slip angle, a body rolled or pitched beyond 0.5 rad, a car spun.

use fourws_core::tyre::peak_slip_rad;
use fourws_core::{Params, Sample, CHANNELS};

/// Largest |roll| and |pitch| taken as a car's (0.5 rad ≈ 29°), as `fourws steady`, rad.
const PLAUSIBLE_ANGLE_RAD: f64 = 0.5;
/// |sideslip| beyond which the car counts as spun (30°, as the page), rad.
const SPUN_SIDESLIP_RAD: f64 = 30.0 * std::f64::consts::PI / 180.0;
/// Speed below which sideslip says nothing (a car at rest may point anywhere), m/s.
const SPUN_MIN_SPEED_M_S: f64 = 1.0;

/// Watches the samples of a run.
pub struct Watch {
    peak_front_rad: f64,
    peak_rear_rad: f64,
    col: Columns,
    past_peak: Option<(f64, &'static str)>,
    tilted: Option<(f64, &'static str, f64)>,
    spun: Option<f64>,
}

struct Columns {
    t: usize,
    slips: [(usize, &'static str); 4],
    roll: usize,
    pitch: usize,
    beta: usize,
    speed: usize,
}

fn column(name: &str) -> usize {
    CHANNELS.iter().position(|c| c.name == name).unwrap_or(0)
}

impl Watch {
    /// A watch for a run of the vehicle `p`.
    pub fn new(p: &Params) -> Watch {
        Watch {
            peak_front_rad: peak_slip_rad(p.c1_front_n_per_rad, p.c3_front_n_per_rad3),
            peak_rear_rad: peak_slip_rad(p.c1_rear_n_per_rad, p.c3_rear_n_per_rad3),
            col: Columns {
                t: column("t"),
                slips: [
                    (column("alpha_fr_rad"), "front right"),
                    (column("alpha_fl_rad"), "front left"),
                    (column("alpha_rr_rad"), "rear right"),
                    (column("alpha_rl_rad"), "rear left"),
                ],
                roll: column("phi"),
                pitch: column("theta"),
                beta: column("beta_rad"),
                speed: column("speed_m_s"),
            },
            past_peak: None,
            tilted: None,
            spun: None,
        }
    }

    /// Looks at one sample.
    pub fn sample(&mut self, s: &Sample) {
        let c = &self.col;
        let t = s[c.t];
        if self.past_peak.is_none() {
            for (i, (col, name)) in c.slips.iter().enumerate() {
                let peak = if i < 2 { self.peak_front_rad } else { self.peak_rear_rad };
                if s[*col].abs() > peak {
                    self.past_peak = Some((t, name));
                    break;
                }
            }
        }
        if self.tilted.is_none() {
            for (col, name) in [(c.roll, "rolled"), (c.pitch, "pitched")] {
                if s[col].abs() > PLAUSIBLE_ANGLE_RAD {
                    self.tilted = Some((t, name, s[col]));
                    break;
                }
            }
        }
        if self.spun.is_none() && s[c.beta].abs() > SPUN_SIDESLIP_RAD && s[c.speed] > SPUN_MIN_SPEED_M_S {
            self.spun = Some(t);
        }
    }

    /// The warnings, one sentence each, in the order a reader needs them.
    pub fn warnings(&self) -> Vec<String> {
        let mut w = Vec::new();
        let time = |t: f64| crate::numfmt::sig(t, 10);
        if let Some((t, wheel)) = self.past_peak {
            w.push(format!(
                "a tyre's slip passed its peak slip angle (first the {wheel} wheel, at t = {} s): beyond it the tyre law gives no more grip, so the run left the tyre's useful range",
                time(t)
            ));
        }
        if let Some(t) = self.spun {
            w.push(format!(
                "the car spun (sideslip past 30° at t = {} s): the paper's model is not made for a spinning car",
                time(t)
            ));
        }
        if let Some((t, what, angle)) = self.tilted {
            w.push(format!(
                "the body {what} to {}° at t = {} s, past the {}° no car's suspension allows: the numbers from there on are not a car's",
                crate::numfmt::sig(angle.to_degrees(), 3),
                time(t),
                crate::numfmt::sig(PLAUSIBLE_ANGLE_RAD.to_degrees(), 3)
            ));
        }
        w
    }
}
