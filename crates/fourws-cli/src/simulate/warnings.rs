//! What a finished run did that no car does: warnings on stderr and in the JSON summary (the run
//! itself succeeded, exit status 0). The same limits as `fourws steady` and the page: a tyre
//! past its peak slip angle, a body rolled or pitched beyond 0.5 rad, a car spun; a car past
//! 60 m/s, the top of the speeds the inputs accept (the constant engine law drives it on for ever);
//! a spun car whose speed runs past 100 m/s (the page's "no longer physical", readouts.js
//! PLAUSIBLE: a spinning car slides and slows, it never gains speed); and a zero-sideslip
//! schedule held at Kl = ±1, where it no longer zeroes the sideslip.

use crate::steady_cmd::PLAUSIBLE_ANGLE_RAD;
use fourws_core::channels::index_of;
use fourws_core::state::spun;
use fourws_core::tyre::wheel_past_peak;
use fourws_core::bicycle::zero_sideslip_kl;
use fourws_core::inputs::{KL_MAX, SPEED_MAX_M_S};
use fourws_core::{Params, RearSteer, Sample};


/// Watches the samples of a run.
pub struct Watch {
    params: Params,
    col: Columns,
    past_peak: Option<(f64, &'static str)>,
    tilted: Option<(f64, &'static str, f64)>,
    spun: Option<f64>,
    /// First t at which the forward speed u passed [`SPEED_MAX_M_S`].
    too_fast: Option<f64>,
    /// First t at which a spun car's speed passed [`RUNAWAY_SPEED_M_S`].
    ran_away: Option<f64>,
    /// The run steers its rear by `--kl-schedule zero_sideslip`.
    zero_sideslip: bool,
    /// First (t, u, Kl0) at which Kl0 lay past ±1 and was held there.
    kl0_clamped: Option<(f64, f64, f64)>,
}

struct Columns {
    t: usize,
    slips: [usize; 4],
    roll: usize,
    pitch: usize,
    beta: usize,
    speed: usize,
    u: usize,
}

/// The speed in m/s (360 km/h) past which a spun car's numbers ran away: the page's bound too.
pub const RUNAWAY_SPEED_M_S: f64 = 100.0;

/// The wheels, in the order of the slip channels.
const WHEELS: [&str; 4] = ["front right", "front left", "rear right", "rear left"];

fn column(name: &str) -> usize {
    index_of(name).expect("a channel of the core")
}

impl Watch {
    /// A watch for a run of the vehicle `p` with the rear-steer law `rear`.
    pub fn new(p: &Params, rear: &RearSteer) -> Watch {
        Watch {
            params: *p,
            col: Columns {
                t: column("t"),
                slips: ["alpha_fr_rad", "alpha_fl_rad", "alpha_rr_rad", "alpha_rl_rad"].map(column),
                roll: column("phi"),
                pitch: column("theta"),
                beta: column("beta_rad"),
                speed: column("speed_m_s"),
                u: column("u"),
            },
            past_peak: None,
            tilted: None,
            spun: None,
            too_fast: None,
            ran_away: None,
            zero_sideslip: matches!(rear, RearSteer::ZeroSideslip),
            kl0_clamped: None,
        }
    }

    /// Looks at one sample.
    pub fn sample(&mut self, s: &Sample) {
        let c = &self.col;
        let t = s[c.t];
        if self.past_peak.is_none() {
            if let Some(i) = wheel_past_peak(&self.params, &c.slips.map(|col| s[col])) {
                self.past_peak = Some((t, WHEELS[i]));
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
        if self.spun.is_none() && spun(s[c.beta], s[c.speed]) {
            self.spun = Some(t);
        }
        // The forward speed: a spinning car's sideways speed is the spin's, which has its own warning.
        if self.too_fast.is_none() && s[c.u] > SPEED_MAX_M_S {
            self.too_fast = Some(t);
        }
        // Held u or not (hold mode keeps u at its value), the sideways speed of a spin can run
        // away: past the bound the equations no longer describe a car.
        if self.ran_away.is_none() && self.spun.is_some() && s[c.speed].abs() > RUNAWAY_SPEED_M_S {
            self.ran_away = Some(t);
        }
        if self.zero_sideslip && self.kl0_clamped.is_none() {
            let kl0 = zero_sideslip_kl(&self.params, s[c.u]);
            if kl0.abs() > KL_MAX {
                self.kl0_clamped = Some((t, s[c.u], kl0));
            }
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
        if let Some(t) = self.ran_away {
            w.push(format!(
                "after the spin the car's speed ran away, past {} m/s (360 km/h) at t = {} s: a sliding car slows, so the numbers from there on are not a car's",
                crate::numfmt::sig(RUNAWAY_SPEED_M_S, 3),
                time(t),
            ));
        }
        if let Some(t) = self.too_fast {
            let why = match self.params.engine_model {
                fourws_core::EngineModel::Constant => " (the constant engine law keeps its torque at any speed; --engine curve has the power curve's top speed)",
                _ => "",
            };
            w.push(format!(
                "the car passed {} m/s forwards at t = {} s, the top of the speeds the inputs accept{why}: the paper's model and car are not checked there",
                crate::numfmt::sig(SPEED_MAX_M_S, 3),
                time(t),
            ));
        }
        if let Some((t, u, kl0)) = self.kl0_clamped {
            let held = crate::numfmt::sig(KL_MAX.copysign(kl0), 1);
            w.push(format!(
                "the zero_sideslip schedule's Kl0 lay past {held} (Kl0 = {} at u = {} m/s, t = {} s) and Kl was held at {held}: where it is held, even the linear model's steady sideslip is not zero",
                crate::numfmt::sig(kl0, 3),
                crate::numfmt::sig(u, 3),
                time(t),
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
