//! Steering scenarios, MODEL.md §6, defined once for the tests, the CLI, the benchmarks and
//! the page's presets. Angles in degrees here (scenario parameters); δf(t) comes out in rad.
//!
//! * `ramp` (Fig. 7): 0 until t0, linear to A over t_r, then A.
//! * `saw` (Fig. 16): one period P of a symmetric triangle 0 → +A → −A → 0 from t0.
//! * `halfsaw` (Fig. 20): the first half of `saw`: 0 → +A in P/4, back to 0 at t0 + P/2.
//! * `step`: 0 until t0, then A. `sine`: A·sin(2πf(t − t0)) from t0. `constant`: A always.
//!   `none`: 0. `table`: piecewise-linear (t, δf) points, clamped at the ends.
//!
//! Every scenario reports its kinks so adaptive integration can restart on them (§7).

use crate::error::{check_input, Error};
use crate::inputs::{interpolate, Inputs, Longitudinal, STEER_MAX_RAD};
use crate::math::{sin, PI};

/// Largest |A| accepted, degrees (the road-wheel limit).
pub const AMPLITUDE_MAX_DEG: f64 = STEER_MAX_RAD * 180.0 / PI;

/// The shape of δf(t).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ScenarioKind {
    /// δf ≡ 0.
    None,
    /// δf ≡ A.
    Constant,
    /// The paper's ramp ("linear angular turning displacement").
    Ramp,
    /// The paper's saw: one triangle period.
    Saw,
    /// The paper's half-saw: the first half of the saw.
    HalfSaw,
    /// A step to A at t0.
    Step,
    /// A sine of amplitude A and frequency f from t0.
    Sine,
    /// A piecewise-linear table of (t, δf).
    Table,
}

impl ScenarioKind {
    /// Every kind, in the order the CLI and the page list them.
    pub const ALL: [ScenarioKind; 8] = [
        ScenarioKind::Ramp,
        ScenarioKind::Saw,
        ScenarioKind::HalfSaw,
        ScenarioKind::Step,
        ScenarioKind::Sine,
        ScenarioKind::Constant,
        ScenarioKind::None,
        ScenarioKind::Table,
    ];

    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            ScenarioKind::None => "none",
            ScenarioKind::Constant => "constant",
            ScenarioKind::Ramp => "ramp",
            ScenarioKind::Saw => "saw",
            ScenarioKind::HalfSaw => "halfsaw",
            ScenarioKind::Step => "step",
            ScenarioKind::Sine => "sine",
            ScenarioKind::Table => "table",
        }
    }

    /// Parses a name.
    pub fn from_name(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == s)
    }

    /// One line for listings.
    pub fn describe(self) -> &'static str {
        match self {
            ScenarioKind::None => "no steering",
            ScenarioKind::Constant => "constant steer A from t = 0",
            ScenarioKind::Ramp => "0 until t0, then linear to A over the ramp time (paper Fig. 7)",
            ScenarioKind::Saw => "one triangle period 0 → +A → −A → 0 from t0 (paper Fig. 16)",
            ScenarioKind::HalfSaw => "0 → +A → 0 over half a period from t0 (paper Fig. 20)",
            ScenarioKind::Step => "0 until t0, then A",
            ScenarioKind::Sine => "A·sin(2πf(t − t0)) from t0",
            ScenarioKind::Table => "piecewise-linear (t, δf) table",
        }
    }

    /// Whether the steer swings both ways (±A: the saw and the sine) rather than from 0 to A
    /// and back at most; the table has no amplitude of its own.
    pub fn two_sided(self) -> bool {
        matches!(self, ScenarioKind::Saw | ScenarioKind::Sine)
    }
}

/// A piecewise-linear steering table: (t s, δf degrees) points, times strictly increasing,
/// borrowed rather than copied (a measured trace can hold many thousands of points, and a
/// no_std core has no allocator to own them).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteerTable<'a> {
    points: &'a [(f64, f64)],
}

impl<'a> SteerTable<'a> {
    /// Checks at least one point (t ≥ 0 strictly increasing, |δf| within the steer limit).
    pub fn new(points: &'a [(f64, f64)]) -> Result<SteerTable<'a>, Error> {
        if points.is_empty() {
            return Err(Error::BadTable { name: "steer table", reason: "needs at least one (t, steer_deg) point" });
        }
        for (i, &(ti, di)) in points.iter().enumerate() {
            check_input("steer table t_s", ti, 0.0, 1.0e6)?;
            check_input("steer table steer_deg", di, -AMPLITUDE_MAX_DEG, AMPLITUDE_MAX_DEG)?;
            if i > 0 && ti <= points[i - 1].0 {
                return Err(Error::BadTable { name: "steer table", reason: "times must increase strictly" });
            }
        }
        Ok(SteerTable { points })
    }

    /// The points as (t s, δf degrees).
    pub fn points(&self) -> &'a [(f64, f64)] {
        self.points
    }

    fn at_deg(&self, t: f64) -> f64 {
        interpolate(self.points, t)
    }

    fn next_kink_after(&self, t: f64) -> Option<f64> {
        let i = self.points.partition_point(|&(k, _)| k <= t);
        // The filter keeps a NaN `t` from reading as "before the first point".
        self.points.get(i).map(|&(k, _)| k).filter(|&k| k > t)
    }
}

/// A steering scenario: a shape and its settings (MODEL.md §6 defaults).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scenario<'a> {
    /// Shape.
    pub kind: ScenarioKind,
    /// Amplitude A, degrees (front road-wheel angle). Default 2.
    pub amplitude_deg: f64,
    /// Start time t0, s. Default 0.5.
    pub t0_s: f64,
    /// Ramp time t_r (`ramp`), s. Default 1.
    pub ramp_s: f64,
    /// Period P (`saw`, `halfsaw`), s. Default 2.
    pub period_s: f64,
    /// Frequency f (`sine`), Hz. Default 0.5.
    pub frequency_hz: f64,
    /// The table (`table` only).
    pub table: Option<SteerTable<'a>>,
}

impl<'a> Scenario<'a> {
    /// The shape `kind` with the MODEL.md §6 defaults.
    pub fn new(kind: ScenarioKind) -> Scenario<'a> {
        Scenario { kind, amplitude_deg: 2.0, t0_s: 0.5, ramp_s: 1.0, period_s: 2.0, frequency_hz: 0.5, table: None }
    }

    /// The same scenario with amplitude `a_deg`.
    pub fn with_amplitude_deg(mut self, a_deg: f64) -> Scenario<'a> {
        self.amplitude_deg = a_deg;
        self
    }

    /// A table scenario.
    pub fn from_table(table: SteerTable<'a>) -> Scenario<'a> {
        Scenario { table: Some(table), ..Scenario::new(ScenarioKind::Table) }
    }

    /// Checks every setting against its range.
    pub fn validate(&self) -> Result<(), Error> {
        check_input("amplitude_deg", self.amplitude_deg, -AMPLITUDE_MAX_DEG, AMPLITUDE_MAX_DEG)?;
        check_input("t0_s", self.t0_s, 0.0, 1.0e6)?;
        check_input("ramp_s", self.ramp_s, 1.0e-3, 1.0e6)?;
        check_input("period_s", self.period_s, 1.0e-3, 1.0e6)?;
        check_input("frequency_hz", self.frequency_hz, 1.0e-3, 100.0)?;
        if self.kind == ScenarioKind::Table && self.table.is_none() {
            return Err(Error::BadTable { name: "steer table", reason: "the table scenario needs a table" });
        }
        Ok(())
    }

    /// Front road-wheel angle δf(t), degrees. Right-continuous at jumps.
    pub fn steer_deg(&self, t: f64) -> f64 {
        let a = self.amplitude_deg;
        let s = t - self.t0_s;
        match self.kind {
            ScenarioKind::None => 0.0,
            ScenarioKind::Constant => a,
            ScenarioKind::Ramp => {
                if s <= 0.0 {
                    0.0
                } else if s < self.ramp_s {
                    a * s / self.ramp_s
                } else {
                    a
                }
            }
            ScenarioKind::Saw | ScenarioKind::HalfSaw => {
                let end = if self.kind == ScenarioKind::Saw { 1.0 } else { 0.5 };
                let x = s / self.period_s;
                if x <= 0.0 || x >= end {
                    0.0
                } else {
                    a * triangle(x)
                }
            }
            ScenarioKind::Step => {
                if s >= 0.0 {
                    a
                } else {
                    0.0
                }
            }
            ScenarioKind::Sine => {
                if s <= 0.0 {
                    0.0
                } else {
                    a * sin(2.0 * PI * self.frequency_hz * s)
                }
            }
            ScenarioKind::Table => self.table.as_ref().map_or(0.0, |tb| tb.at_deg(t)),
        }
    }

    /// δf(t), rad.
    pub fn steer_rad(&self, t: f64) -> f64 {
        self.steer_deg(t) * (PI / 180.0)
    }

    /// The first kink of δf strictly after `t`.
    pub fn next_kink_after(&self, t: f64) -> Option<f64> {
        let t0 = self.t0_s;
        let p = self.period_s;
        let first_after = |ks: &[f64]| ks.iter().copied().find(|&k| k > t);
        match self.kind {
            ScenarioKind::None | ScenarioKind::Constant => None,
            ScenarioKind::Ramp => first_after(&[t0, t0 + self.ramp_s]),
            ScenarioKind::Saw => first_after(&[t0, t0 + 0.25 * p, t0 + 0.75 * p, t0 + p]),
            ScenarioKind::HalfSaw => first_after(&[t0, t0 + 0.25 * p, t0 + 0.5 * p]),
            ScenarioKind::Step | ScenarioKind::Sine => first_after(&[t0]),
            ScenarioKind::Table => self.table.as_ref().and_then(|tb| tb.next_kink_after(t)),
        }
    }

    /// When the manoeuvre begins, s: t0 for the shapes that wait for it (ramp, saw, half-saw,
    /// step, sine); `None` for those that steer from t = 0 or never (constant, none, table). A run
    /// that ends by then steers nowhere, and the CLI and the page refuse it.
    pub fn start_s(&self) -> Option<f64> {
        use ScenarioKind::*;
        matches!(self.kind, Ramp | Saw | HalfSaw | Step | Sine).then_some(self.t0_s)
    }

    /// Time after which δf stays constant (end of the manoeuvre), s; `None` if it never does.
    pub fn settles_at(&self) -> Option<f64> {
        let t0 = self.t0_s;
        match self.kind {
            ScenarioKind::None | ScenarioKind::Constant => Some(0.0),
            ScenarioKind::Ramp => Some(t0 + self.ramp_s),
            ScenarioKind::Saw => Some(t0 + self.period_s),
            ScenarioKind::HalfSaw => Some(t0 + 0.5 * self.period_s),
            ScenarioKind::Step => Some(t0),
            ScenarioKind::Sine => None,
            ScenarioKind::Table => self.table.as_ref().and_then(|tb| tb.points().last().map(|&(t, _)| t)),
        }
    }

    /// The driver: this steering with the rest of `base` (rear-steer law, longitudinal mode).
    pub fn drive(&self, base: Inputs) -> ScenarioDrive<'a> {
        ScenarioDrive { scenario: *self, base }
    }
}

/// `tri(s)`: 4s (s < ¼), 2 − 4s (¼ ≤ s < ¾), 4s − 4 (s ≥ ¾).
fn triangle(s: f64) -> f64 {
    if s < 0.25 {
        4.0 * s
    } else if s < 0.75 {
        2.0 - 4.0 * s
    } else {
        4.0 * s - 4.0
    }
}

/// Inputs over time: something the integrators can sample at their stage times.
pub trait Drive {
    /// The inputs at time `t_s`.
    fn inputs_at(&self, t_s: f64) -> Inputs;
    /// Calls `f` with the front steer at `t_s` and the other inputs then (whose own
    /// `steer_front_rad` `f` ignores): what [`Drive::inputs_at`] gives, split so that a drive
    /// that holds the other inputs can lend them rather than copy them. The integrators' stages
    /// call this.
    fn with_inputs_at<R>(&self, t_s: f64, f: impl FnOnce(f64, &Inputs) -> R) -> R
    where
        Self: Sized,
    {
        let inputs = self.inputs_at(t_s);
        f(inputs.steer_front_rad, &inputs)
    }
    /// The first kink of the inputs strictly after `t_s`.
    fn next_kink_after(&self, _t_s: f64) -> Option<f64> {
        None
    }
    /// Checks the drive's own settings (a scenario's amplitude and times), naming the bad one;
    /// [`crate::run()`] and its kin call it before the first step. The default checks nothing
    /// beyond what the run checks anyway: the inputs at the start.
    fn validate(&self) -> Result<(), Error> {
        Ok(())
    }
}

impl Drive for Inputs {
    fn inputs_at(&self, _t_s: f64) -> Inputs {
        *self
    }
    fn with_inputs_at<R>(&self, _t_s: f64, f: impl FnOnce(f64, &Inputs) -> R) -> R {
        f(self.steer_front_rad, self)
    }
}

/// A scenario's steering combined with fixed rear-steer and longitudinal inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScenarioDrive<'a> {
    /// The steering scenario.
    pub scenario: Scenario<'a>,
    /// Everything but the front steer.
    pub base: Inputs,
}

impl ScenarioDrive<'_> {
    /// Whether this drive steers a car that cannot move: started at rest (`u0_m_s` = 0) in hold
    /// mode, which keeps u where it started, its wheels never roll and the steering has no
    /// effect (the CLI and the page refuse it as such).
    pub fn steers_a_car_held_at_rest(&self, u0_m_s: f64) -> bool {
        u0_m_s == 0.0 && self.base.longitudinal == Longitudinal::Hold && self.scenario.kind != ScenarioKind::None
    }
}

impl Drive for ScenarioDrive<'_> {
    fn validate(&self) -> Result<(), Error> {
        self.scenario.validate()?;
        self.base.validate()
    }
    fn inputs_at(&self, t_s: f64) -> Inputs {
        Inputs { steer_front_rad: self.scenario.steer_rad(t_s), ..self.base }
    }
    fn with_inputs_at<R>(&self, t_s: f64, f: impl FnOnce(f64, &Inputs) -> R) -> R {
        f(self.scenario.steer_rad(t_s), &self.base)
    }
    fn next_kink_after(&self, t_s: f64) -> Option<f64> {
        self.scenario.next_kink_after(t_s)
    }
}
