//! The paper's section-6 experiments, defined once so that `fourws figures` and the page draw
//! the same figures with the same notes: "Compare 2WS and 4WS".
//!
//! * Three steering inputs ([`INPUTS`]): `ramp` (§6.1, Figs 7–15), `saw` (§6.2, Figs 16–19)
//!   and `halfsaw` (§6.2, Figs 20–23), with the MODEL.md §6 defaults: A = 2°, t0 = 0.5 s,
//!   ramp 1 s, period 2 s; hold mode at [`SPEED_M_S`] = 20 m/s; 10 s; RK4 at 1 ms.
//! * Three rear/front steer ratios ([`KL_CASES`]): Kl = −0.3 (negative phase), 0 (2WS),
//!   +0.3 (positive phase), each with a legend label and a colour; [`REFERENCE_COLOUR`] is a
//!   fourth colour for a channel drawn once (the front steer angle).
//! * Ten figures ([`FIGURES`]), each plotting one channel of [`crate::CHANNELS`] against another
//!   in display units, with one [`FigureNote`] per input: what the paper's text reports (its
//!   figures themselves are not available to us) and what this model shows, including where
//!   the two differ (MODEL.md §4, §8 e).
//!
//! Every number and ordering in a note was measured with the `paper` preset and is checked
//! by `tests/experiments.rs`: orderings at 10, 20 and 30 m/s, numbers at 20 m/s
//! ([`NOTES_CHECKED_FOR`]). With other settings the figures still show the model; the notes
//! may then not apply.
//!
//! `fourws figures` and the tests run RK4 at 1 ms ([`experiment_run`]). The page recomputes the
//! figures while a setting changes, so it uses [`experiment_run_dense`]: Dormand–Prince 5(4) at
//! [`DENSE_RTOL`]/[`DENSE_ATOL`] with the plotted samples taken from its continuous extension,
//! about 13 times fewer evaluations; its curves agree with RK4's to well below plotting accuracy
//! (yaw rate within 1e-6 of its peak, `tests/experiments_dense.rs`).

use crate::channels::index_of;
use crate::error::Error;
use crate::inputs::{Inputs, Longitudinal, RearSteer};
use crate::integrate::Method;
use crate::math::PI;
use crate::params::Params;
use crate::run::{run, run_dense, RunConfig, RunSummary};
use crate::scenario::{Scenario, ScenarioKind};
use crate::state::State;
use crate::Sample;

/// Forward speed of the experiments unless the caller chooses another, m/s (MODEL.md §6).
pub const SPEED_M_S: f64 = 20.0;
/// Front steer amplitude A, degrees (MODEL.md §6).
pub const AMPLITUDE_DEG: f64 = 2.0;
/// Simulated time, s.
pub const DURATION_S: f64 = 10.0;
/// RK4 step, s.
pub const DT_S: f64 = 1.0e-3;
/// Keep every n-th step for plots: 1001 points per series at 10 ms, which resolves every kink
/// of the inputs (they fall on multiples of 0.25 s).
pub const PLOT_EVERY: usize = 10;
/// The settings every note was checked with (by `tests/experiments.rs`).
pub const NOTES_CHECKED_FOR: &str = "paper preset, hold mode, A = 2°: orderings at 10, 20 and 30 m/s, \
     numbers at 20 m/s";

/// Degrees per radian: the display scale of angles and angular rates.
pub const DEG_PER_RAD: f64 = 180.0 / PI;

/// One rear/front steer ratio of the comparison.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct KlCase {
    /// Rear/front steer ratio Kl (δr = Kl·δf).
    pub kl: f64,
    /// Legend label, e.g. "Kl = −0.3 (negative phase)".
    pub label: &'static str,
    /// Series colour as `#rrggbb`.
    pub colour: &'static str,
}

/// Kl = −0.3, 0, +0.3, in legend order.
pub const KL_CASES: [KlCase; 3] = [
    KlCase { kl: -0.3, label: "Kl = −0.3 (negative phase)", colour: "#d1495b" },
    KlCase { kl: 0.0, label: "Kl = 0 (2WS)", colour: "#2e4057" },
    KlCase { kl: 0.3, label: "Kl = +0.3 (positive phase)", colour: "#00798c" },
];

/// Colour of a [`Reference`] series (drawn once, e.g. the front steer angle), `#rrggbb`.
pub const REFERENCE_COLOUR: &str = "#edae49";

/// One steering input of the paper's section 6.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Input {
    /// Short name: the scenario's name, used in file names (`ramp`, `saw`, `halfsaw`).
    pub id: &'static str,
    /// The steering scenario (MODEL.md §6 defaults).
    #[cfg_attr(feature = "serde", serde(skip))]
    pub kind: ScenarioKind,
    /// Heading, e.g. "Ramp steer".
    pub title: &'static str,
    /// Where the paper treats it, e.g. "§6.1, Figs 7–15".
    pub paper: &'static str,
    /// What the paper reports for this input and what the model shows, in a few sentences.
    pub note: &'static str,
}

impl Input {
    /// The steering scenario: MODEL.md §6 defaults with A = [`AMPLITUDE_DEG`].
    pub fn scenario(&self) -> Scenario<'static> {
        Scenario::new(self.kind).with_amplitude_deg(AMPLITUDE_DEG)
    }

    /// The input called `id`.
    pub fn from_id(id: &str) -> Option<&'static Input> {
        INPUTS.iter().find(|i| i.id == id)
    }

    /// Position in [`INPUTS`] (and so in every [`Figure::notes`]).
    pub fn index(&self) -> usize {
        INPUTS.iter().position(|i| i.id == self.id).unwrap_or(0)
    }
}

/// The three inputs, in the paper's order.
pub const INPUTS: [Input; 3] = [
    Input {
        id: "ramp",
        kind: ScenarioKind::Ramp,
        title: "Ramp steer",
        paper: "§6.1, Figs 7–15",
        note: "The paper's \"linear angular turning displacement\": the front wheels are turned steadily to \
               a fixed angle and held. Our reconstruction: 0 until 0.5 s, then to 2° over 1 s, \
               held; the speed is held constant. The paper reports that negative phase turns tightest with the \
               highest yaw rate, positive phase widest with the lowest and slowest-rising yaw rate, and that \
               roll and pitch settle smoothly. The model agrees on the turning and yaw-rate orderings. It \
               differs on roll: the body rolls with the lateral acceleration, so negative phase, which turns \
               hardest, rolls most.",
    },
    Input {
        id: "saw",
        kind: ScenarioKind::Saw,
        title: "Saw-tooth steer",
        paper: "§6.2, Figs 16–19",
        note: "A saw-tooth steering input, as in a lane change or an obstacle avoidance. Our reconstruction: one \
               triangle 0 → +2° → −2° → 0 over 2 s from 0.5 s. The paper reports that positive phase has the \
               smallest peak yaw rate and the narrowest swing of yaw rate and lateral acceleration. The model \
               agrees, and shows the car ending the manoeuvre on its original heading, moved sideways: \
               furthest with negative phase, least with positive phase.",
    },
    Input {
        id: "halfsaw",
        kind: ScenarioKind::HalfSaw,
        title: "Half-saw steer",
        paper: "§6.2, Figs 20–23",
        note: "The first half of the saw: 0 → +2° → 0 over 1 s from 0.5 s, a single steering pulse that leaves \
               the car on a new heading. The paper reports the smallest peak yaw rate for positive phase, as \
               for the saw, but a wider range of lateral acceleration for positive phase than for 2WS. The \
               model agrees on the yaw rate; on the lateral acceleration it differs at 20 and 30 m/s, where \
               positive phase has the narrowest range (at 10 m/s the two are equal).",
    },
];

/// One axis of a figure: a channel in display units.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Axis {
    /// Channel name in [`crate::CHANNELS`].
    pub channel: &'static str,
    /// Axis label with its unit, e.g. "yaw rate r (°/s)".
    pub label: &'static str,
    /// Display unit, e.g. "°/s".
    pub unit: &'static str,
    /// Display value = channel value (SI) × scale.
    pub scale: f64,
    /// Whether the axis is drawn with its values growing downwards: the path's Y (to the right
    /// of the initial heading), so that the path is seen from above as in the live top view and
    /// a right turn curves clockwise.
    pub downward: bool,
}

impl Axis {
    /// Index of the channel in a [`Sample`] (`None` only if the channel list changed).
    pub fn index(&self) -> Option<usize> {
        index_of(self.channel)
    }

    /// The channel's value in `s`, in display units (NaN if the channel does not exist).
    pub fn value(&self, s: &Sample) -> f64 {
        self.index().map_or(f64::NAN, |i| s[i] * self.scale)
    }
}

/// A channel drawn once (from the 2WS run, as it is the same for every Kl) on a figure's y
/// axis, in [`REFERENCE_COLOUR`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Reference {
    /// Channel name in [`crate::CHANNELS`]; same unit and scale as the figure's y axis.
    pub channel: &'static str,
    /// Legend label.
    pub label: &'static str,
}

impl Reference {
    /// The channel's value in `s`, in the units of `y` (NaN if the channel does not exist).
    pub fn value(&self, y: &Axis, s: &Sample) -> f64 {
        index_of(self.channel).map_or(f64::NAN, |i| s[i] * y.scale)
    }
}

/// What the paper and the model say about one figure under one input.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct FigureNote {
    /// The paper's figure number for this plot and input, if it has one.
    pub paper_figure: Option<u8>,
    /// What the paper's text reports (its figures are unavailable to us).
    pub paper: &'static str,
    /// What this model shows, including where it differs from the paper.
    pub model: &'static str,
}

/// One figure, drawn for every input with one series per [`KlCase`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Figure {
    /// Short name used in file names, e.g. "yaw-rate".
    pub id: &'static str,
    /// Title, e.g. "Yaw rate".
    pub title: &'static str,
    /// Horizontal axis.
    pub x: Axis,
    /// Vertical axis.
    pub y: Axis,
    /// A series drawn once besides the Kl series, if any.
    pub reference: Option<Reference>,
    /// One note per input, in [`INPUTS`] order.
    pub notes: [FigureNote; 3],
}

impl Figure {
    /// The figure called `id`.
    pub fn from_id(id: &str) -> Option<&'static Figure> {
        FIGURES.iter().find(|f| f.id == id)
    }

    /// The note for `input`.
    pub fn note(&self, input: &Input) -> &FigureNote {
        &self.notes[input.index()]
    }
}

const fn axis(channel: &'static str, label: &'static str, unit: &'static str, scale: f64) -> Axis {
    Axis { channel, label, unit, scale, downward: false }
}

const fn note(paper_figure: Option<u8>, paper: &'static str, model: &'static str) -> FigureNote {
    FigureNote { paper_figure, paper, model }
}

const TIME: Axis = axis("t", "time t (s)", "s", 1.0);
const NO_FIGURE: &str = "The paper shows no such figure for this input.";

/// The figures, in the paper's order (Figs 7–15, then the lateral acceleration of Figs 19 and 23).
pub const FIGURES: [Figure; 10] = [
    Figure {
        id: "steer",
        title: "Steering input",
        x: TIME,
        // The Kl series are the rear wheels' angles (the legend names only their Kl); short enough
        // for the page's plot height.
        y: axis("delta_r_rad", "rear δr, front δf (°)", "°", DEG_PER_RAD),
        reference: Some(Reference { channel: "delta_f_rad", label: "front δf (every Kl)" }),
        notes: [
            note(
                Some(7),
                "Fig. 7, \"turning angle versus time\": a linear ramp to a constant angle; the paper gives no \
                 numbers.",
                "The front wheels (yellow) stay straight until 0.5 s, turn to 2° over 1 s and hold. The rear \
                 wheels follow δr = Kl·δf: −0.6° (against the front wheels) for Kl = −0.3, 0 for 2WS, +0.6° \
                 (with them) for Kl = +0.3.",
            ),
            note(
                Some(16),
                "Fig. 16: a saw-tooth turning angle; the paper gives no numbers.",
                "One triangle of the front wheels: 0 → +2° at 1.0 s → −2° at 2.0 s → 0 at 2.5 s, then straight. \
                 The rear wheels swing ±0.6° against (Kl = −0.3) or with (Kl = +0.3) the front wheels.",
            ),
            note(
                Some(20),
                "Fig. 20: half a saw tooth; the paper gives no numbers.",
                "The front wheels go 0 → +2° at 1.0 s → 0 at 1.5 s, then stay straight; the rear wheels follow \
                 with ±0.6°.",
            ),
        ],
    },
    Figure {
        id: "path",
        title: "Path",
        x: axis("x", "X, along the initial heading (m)", "m", 1.0),
        y: Axis { downward: true, ..axis("y", "Y, right of the initial heading (m)", "m", 1.0) },
        reference: None,
        notes: [
            note(
                Some(8),
                "Fig. 8: turning radii R*(−0.3) < R*(0) < R*(+0.3). Negative phase turns tightest (better \
                 manoeuvrability), positive phase widest (\"insufficient turning\"); the radius is \
                 \"proportional to the travelling speed\".",
                "Same order at every speed: steady radii 114 m, 149 m and 214 m at 20 m/s. The radius grows \
                 with speed but not in proportion: 93 m, 149 m and 242 m for 2WS at 10, 20 and 30 m/s, \
                 roughly as 1 + K·u², K being the car's stability factor (0.0024 s²/m²).",
            ),
            note(
                Some(17),
                "Fig. 17: the paths show 4WS more manoeuvrable than front-wheel steering, needing less space.",
                "A lane change: the car ends on its original heading (within 0.01°), moved sideways by 1.75 m \
                 (Kl = −0.3), 1.34 m (2WS) and 0.93 m (Kl = +0.3) at 20 m/s. For the same steering, negative \
                 phase moves the car furthest at every speed; positive phase needs more steering for the same \
                 lane change.",
            ),
            note(
                Some(21),
                "Fig. 21: shows how easily a 4WS vehicle makes the turn.",
                "The pulse leaves the car on a new straight heading, turned by 5.02° (Kl = −0.3), 3.85° (2WS) \
                 and 2.68° (Kl = +0.3) at 20 m/s; negative phase turns furthest at every speed.",
            ),
        ],
    },
    Figure {
        id: "lateral-velocity",
        title: "Lateral velocity",
        x: TIME,
        y: axis("v", "lateral velocity v (m/s)", "m/s", 1.0),
        reference: None,
        notes: [
            note(
                Some(9),
                "Fig. 9: the lateral velocity is not constant: it varies for a while, then settles.",
                "Agrees: v is within 5 % of its final value from 4 s on. At 20 m/s it settles at −0.42 m/s \
                 (Kl = −0.3), −0.16 m/s (2WS) and +0.10 m/s (Kl = +0.3); negative v points to the outside of \
                 this right turn. The order v(−0.3) < v(0) < v(+0.3) holds at every speed, but which is nearest \
                 zero depends on speed: the linear model's zero-sideslip ratio Kl0, which cancels it, is about \
                 +0.19 at 20 m/s and −0.43 at 10 m/s.",
            ),
            note(
                None,
                NO_FIGURE,
                "v swings one way and then the other with the steering, |v| peaking at 0.36 m/s (Kl = −0.3), \
                 0.16 m/s (2WS) and 0.14 m/s (Kl = +0.3) at 20 m/s, and dies away after the manoeuvre (below \
                 3 % of its peak after 7 s). The order of the peaks turns with speed, as the ramp's v does: at \
                 30 m/s it is the same, at 10 m/s, where Kl = −0.3 is near the zero-sideslip ratio, the \
                 reverse.",
            ),
            note(
                None,
                NO_FIGURE,
                "|v| peaks at 0.35 m/s (Kl = −0.3), 0.16 m/s (2WS) and 0.14 m/s (Kl = +0.3) at 20 m/s and dies \
                 away after the pulse (below 3 % of its peak after 7 s). The order of the peaks turns with speed, \
                 as the ramp's v does: at 30 m/s it is the same, at 10 m/s, where Kl = −0.3 is near the \
                 zero-sideslip ratio, the reverse.",
            ),
        ],
    },
    Figure {
        id: "yaw-rate",
        title: "Yaw rate",
        x: TIME,
        y: axis("r", "yaw rate r (°/s)", "°/s", DEG_PER_RAD),
        reference: None,
        notes: [
            note(
                Some(10),
                "Fig. 10: 2WS and negative phase reach relatively large yaw rates, positive phase a smaller \
                 one, which also rises more slowly (a longer response time, preferred at high speed).",
                "Agrees: the steady yaw rate is 10.0, 7.7 and 5.4 °/s at 20 m/s (Kl = −0.3, 0, +0.3), and r \
                 reaches half of it at 1.03 s, 1.06 s and 1.12 s (the ramp starts at 0.5 s); both orders hold \
                 at every speed. The overshoot is small: 4 %, 3 % and 1 % at 20 m/s.",
            ),
            note(
                Some(18),
                "Fig. 18: (a) the absolute peak yaw rate is smallest in positive phase; (b) in positive phase \
                 the yaw rate varies over a smaller range than for 2WS.",
                "Agrees at every speed: peak |r| is 10.1, 7.4 and 4.7 °/s at 20 m/s (Kl = −0.3, 0, +0.3) and its \
                 range (maximum − minimum) 20.1, 14.7 and 9.4 °/s. For every Kl, r falls below 2 % of its peak \
                 by 7 s.",
            ),
            note(
                Some(22),
                "Fig. 22: as for the saw, positive phase has the smallest peak yaw rate and the smallest range.",
                "Agrees at every speed: peak r is 10.0, 7.3 and 4.7 °/s at 20 m/s (Kl = −0.3, 0, +0.3). After the \
                 steering returns, r dips briefly below zero, most with negative phase (−0.85 °/s at 20 m/s), \
                 and falls below 2 % of its peak by 7 s.",
            ),
        ],
    },
    Figure {
        id: "roll",
        title: "Roll angle",
        x: TIME,
        y: axis("phi", "roll angle φ (°)", "°", DEG_PER_RAD),
        reference: None,
        notes: [
            note(
                Some(11),
                "Fig. 11. The text says roll, yaw and pitch \"varied for a while and then stabilized\", and \
                 that roll and pitch are smooth and small, \"especially for the negative-phase steering\".",
                "The body rolls to the outside of the turn (φ < 0 in this right turn) and settles about −0.56°, \
                 −0.43° and −0.30° at 20 m/s (Kl = −0.3, 0, +0.3). Roll grows with lateral acceleration, so \
                 negative phase, which turns hardest, rolls most, at every speed: the paper's remark may read \
                 otherwise. The paper's car has no suspension damping: the roll rings around its final value \
                 and dies down slowly, through the tyres only (the damped car adds damping: --preset damped \
                 on the command line).",
            ),
            note(
                None,
                NO_FIGURE,
                "The body rolls outward in each direction of the steering: peak |φ| is 0.57°, 0.44° and 0.36° at \
                 20 m/s (Kl = −0.3, 0, +0.3), in this order at every speed. Without suspension damping the roll \
                 keeps ringing after the manoeuvre, dying down slowly.",
            ),
            note(
                None,
                NO_FIGURE,
                "The body rolls outward during the pulse: peak |φ| is 0.54°, 0.41° and 0.31° at 20 m/s (Kl = \
                 −0.3, 0, +0.3), in this order at every speed; without suspension damping it keeps ringing \
                 afterwards, dying down slowly.",
            ),
        ],
    },
    Figure {
        id: "pitch",
        title: "Pitch angle",
        x: TIME,
        y: axis("theta", "pitch angle θ (°)", "°", DEG_PER_RAD),
        reference: None,
        notes: [
            note(
                Some(12),
                "Fig. 12: the pitch motion is smooth and small.",
                "Tiny: |θ| stays below 0.02° at 20 m/s, and below 0.002 rad (0.11°) and a fifth of the roll in \
                 every run at 10–30 m/s. The paper's car has no pitch damping, so the small pitch swing does not \
                 die out (the damped car damps it: --preset damped on the command line).",
            ),
            note(
                None,
                NO_FIGURE,
                "Tiny: |θ| stays below 0.04° at 20 m/s. Without pitch damping the swing excited by the \
                 manoeuvre keeps its size after the steering ends.",
            ),
            note(
                None,
                NO_FIGURE,
                "Tiny: |θ| stays below 0.02° at 20 m/s. Without pitch damping the swing excited by the pulse \
                 keeps its size afterwards.",
            ),
        ],
    },
    Figure {
        id: "yaw-phase",
        title: "Yaw rate against yaw angle",
        x: axis("psi", "yaw angle ψ (°)", "°", DEG_PER_RAD),
        y: axis("r", "yaw rate r (°/s)", "°/s", DEG_PER_RAD),
        reference: None,
        notes: [
            note(
                Some(13),
                "Fig. 13: yaw rate against yaw angle; with Fig. 10 it shows the larger yaw rates of 2WS and \
                 negative phase.",
                "Each curve climbs to its steady yaw rate and then runs level while the heading keeps turning: \
                 by 10 s the car has turned through 90°, 69° and 48° (Kl = −0.3, 0, +0.3, at 20 m/s).",
            ),
            note(
                None,
                NO_FIGURE,
                "A loop from the origin back to it: the heading turns right by up to 5.3°, 4.0° and 2.7° (Kl = \
                 −0.3, 0, +0.3, at 20 m/s), then back to the original heading.",
            ),
            note(
                None,
                NO_FIGURE,
                "The curve leaves the origin and ends at r = 0 on the new heading (5.02°, 3.85° and 2.68° at \
                 20 m/s), after overshooting it slightly (to 5.28°, 3.98° and 2.72°).",
            ),
        ],
    },
    Figure {
        id: "roll-phase",
        title: "Roll rate against roll angle",
        x: axis("phi", "roll angle φ (°)", "°", DEG_PER_RAD),
        y: axis("p_rad_s", "roll rate p (°/s)", "°/s", DEG_PER_RAD),
        reference: None,
        notes: [
            note(
                Some(14),
                "Fig. 14: roll rate against roll angle; the roll motion is smooth and small, \"especially for the \
                 negative-phase steering\".",
                "A slowly tightening spiral around the final roll angle, furthest left (most roll) for Kl = −0.3. \
                 The roll rate peaks at 0.72, 0.59 and 0.54 °/s (Kl = −0.3, 0, +0.3, at 20 m/s).",
            ),
            note(
                None,
                NO_FIGURE,
                "The curve swings out to both sides during the manoeuvre, then circles the origin in a slowly \
                 shrinking loop (the paper's car has no suspension damping).",
            ),
            note(
                None,
                NO_FIGURE,
                "The curve swings out during the pulse, then circles the origin in a slowly shrinking loop (the \
                 paper's car has no suspension damping).",
            ),
        ],
    },
    Figure {
        id: "pitch-phase",
        title: "Pitch rate against pitch angle",
        x: axis("theta", "pitch angle θ (°)", "°", DEG_PER_RAD),
        y: axis("q_rad_s", "pitch rate q (°/s)", "°/s", DEG_PER_RAD),
        reference: None,
        notes: [
            note(
                Some(15),
                "Fig. 15: pitch rate against pitch angle; the pitch motion is smooth and small.",
                "Loops that do not shrink, as the paper's car has no pitch damping; |q| stays below 0.03 °/s at \
                 20 m/s.",
            ),
            note(
                None,
                NO_FIGURE,
                "Loops that do not shrink after the manoeuvre (no pitch damping); |q| stays below 0.25 °/s at \
                 20 m/s, largest for Kl = −0.3 (at 20 and 30 m/s; at 10 m/s, where every |q| stays below \
                 0.04 °/s, smallest).",
            ),
            note(
                None,
                NO_FIGURE,
                "Loops that do not shrink after the pulse (no pitch damping); |q| reaches 0.10 °/s for Kl = −0.3 \
                 and stays below 0.03 °/s for the others at 20 m/s (at 10 m/s every |q| stays below 0.02 °/s, \
                 smallest for Kl = −0.3).",
            ),
        ],
    },
    Figure {
        id: "lateral-acceleration",
        title: "Lateral acceleration",
        x: TIME,
        y: axis("ay", "lateral acceleration ay (m/s²)", "m/s²", 1.0),
        reference: None,
        notes: [
            note(
                None,
                "The paper shows no ay figure for this input; its text notes that \"the lateral force acting at \
                 the vehicle's centre of mass is relatively large in the case of positive-phase steering\".",
                "True only at the very start: until 0.73 s (the first 0.23 s of the ramp) positive phase has the \
                 largest ay, as its rear wheels push sideways at once; from 0.8 s on it has the smallest. The \
                 steady ay = r·u is 3.50, 2.68 and 1.86 m/s² at 20 m/s (Kl = −0.3, 0, +0.3).",
            ),
            note(
                Some(19),
                "Fig. 19: a slightly higher transient acceleration that settles quickly; (a) positive-phase \
                 peaks are more symmetric and smooth than 2WS's; (b) in positive phase ay varies over a smaller \
                 range than for 2WS.",
                "(b) agrees at every speed: the range is 5.34, 4.10 and 3.28 m/s² at 20 m/s (Kl = −0.3, 0, +0.3). \
                 On (a), the right and left peaks match within 5 % for every Kl, so symmetry does not single \
                 out positive phase here; positive phase's ay peaks exactly when the steering does (1.0 s and \
                 2.0 s), negative phase's lags (by 0.14 s at 20 m/s). After 7 s, |ay| stays below 0.02 m/s².",
            ),
            note(
                Some(23),
                "Fig. 23: here positive phase's ay varies over a larger range than 2WS's (owing to its larger \
                 lateral force), though much less than under the saw; 2WS's ay varies sharply.",
                "Differs at 20 and 30 m/s, where positive phase has the narrowest range: 1.67 m/s² against \
                 2.06 m/s² for 2WS and 2.70 m/s² for Kl = −0.3 at 20 m/s. At 10 m/s the positive-phase and 2WS \
                 ranges are equal within 1 % (1.12 m/s²), as positive phase's ay swings below zero (to \
                 −0.19 m/s²) when the steering returns. Every range is about half (50–61 %) of that under the saw.",
            ),
        ],
    },
];

/// The run settings of the experiments: RK4 at [`DT_S`] for [`DURATION_S`], keeping every
/// `every`-th sample (1 = all; [`PLOT_EVERY`] for plots).
pub fn run_config(every: usize) -> RunConfig {
    RunConfig { duration_s: DURATION_S, dt_s: DT_S, method: Method::Rk4, every }
}

/// The driver inputs of the experiments besides the front steer: constant `kl`, hold mode.
pub fn base_inputs(kl: f64) -> Inputs {
    Inputs { steer_front_rad: 0.0, rear_steer: RearSteer::Ratio(kl), longitudinal: Longitudinal::Hold }
}

/// Runs one experiment: `input` with ratio `kl`, starting straight at `speed_m_s` in hold mode,
/// with `params`; hands every `every`-th sample to `emit` (see [`crate::run()`]).
pub fn experiment_run<F: FnMut(&Sample)>(
    input: &Input,
    kl: f64,
    speed_m_s: f64,
    params: &Params,
    every: usize,
    emit: F,
) -> Result<RunSummary, Error> {
    let drive = input.scenario().drive(base_inputs(kl));
    run(params, &State::straight(speed_m_s), &drive, &run_config(every), emit)
}

/// Relative tolerance of [`experiment_run_dense`].
pub const DENSE_RTOL: f64 = 1.0e-8;
/// Absolute tolerance of [`experiment_run_dense`]. The paper's car has no suspension damping,
/// so the roll keeps ringing for the whole run: its small states need a tight absolute tolerance
/// for the phase of that ringing (and through it the yaw rate) to stay within 1e-6 of RK4's.
pub const DENSE_ATOL: f64 = 1.0e-8;

/// The page's integrator, in words.
pub const DENSE_METHOD: &str = "Dormand–Prince 5(4) at rtol = atol = 1e-8, samples from its continuous extension";

/// [`experiment_run`] with Dormand–Prince 5(4) at [`DENSE_RTOL`], [`DENSE_ATOL`] and dense
/// output ([`crate::run_dense`]): the same sample times, the same samples to within the
/// integration error, at a fraction of the cost. For the page, which recomputes the figures
/// while a setting changes; the checked notes and `fourws figures` use RK4.
pub fn experiment_run_dense<F: FnMut(&Sample)>(
    input: &Input,
    kl: f64,
    speed_m_s: f64,
    params: &Params,
    every: usize,
    emit: F,
) -> Result<RunSummary, Error> {
    let drive = input.scenario().drive(base_inputs(kl));
    run_dense(params, &State::straight(speed_m_s), &drive, &run_config(every), DENSE_RTOL, DENSE_ATOL, emit)
}

/// The whole catalog as JSON, for the page's experiments view (`web/experiments.html`): scripts/
/// build.sh writes it to `experiments-catalog.json` beside the page (examples/
/// experiment_catalog.rs), so that the text stays out of the wasm the main page loads. Keys are
/// camelCase: `{speedMps, amplitudeDeg, durationS, dtS, plotEvery, pageMethod, notesCheckedFor,
/// kls: [{kl, label, colour}], referenceColour, inputs: [{id, title, paper, note}], figures: [{id,
/// title, x: {channel, label, unit, scale, downward}, y: {…}, reference: {channel, label} | null, notes:
/// [{paperFigure, paper, model}] (one per input, in inputs order)}]}`; display value = channel
/// value × scale.
pub fn write_catalog_json<W: core::fmt::Write>(w: &mut W) -> core::fmt::Result {
    fn axis<W: core::fmt::Write>(w: &mut W, a: &Axis) -> core::fmt::Result {
        JsonObj::new(w)?.str("channel", a.channel)?.str("label", a.label)?.str("unit", a.unit)?.num("scale", a.scale)?.num("downward", a.downward)?.end()
    }
    fn or_null<W: core::fmt::Write>(w: &mut W, x: Option<impl core::fmt::Display>) -> core::fmt::Result {
        match x {
            Some(x) => write!(w, "{x}"),
            None => w.write_str("null"),
        }
    }
    JsonObj::new(w)?
        .num("speedMps", SPEED_M_S)?
        .num("amplitudeDeg", AMPLITUDE_DEG)?
        .num("durationS", DURATION_S)?
        .num("dtS", DT_S)?
        .num("plotEvery", PLOT_EVERY)?
        .str("pageMethod", DENSE_METHOD)?
        .str("notesCheckedFor", NOTES_CHECKED_FOR)?
        .with("kls", |w| {
            json_list(w, KL_CASES.iter(), |w, k| {
                JsonObj::new(w)?.num("kl", k.kl)?.str("label", k.label)?.str("colour", k.colour)?.end()
            })
        })?
        .str("referenceColour", REFERENCE_COLOUR)?
        .with("inputs", |w| {
            json_list(w, INPUTS.iter(), |w, i| {
                JsonObj::new(w)?.str("id", i.id)?.str("title", i.title)?.str("paper", i.paper)?.str("note", i.note)?.end()
            })
        })?
        .with("figures", |w| {
            json_list(w, FIGURES.iter(), |w, f| {
                JsonObj::new(w)?
                    .str("id", f.id)?
                    .str("title", f.title)?
                    .with("x", |w| axis(w, &f.x))?
                    .with("y", |w| axis(w, &f.y))?
                    .with("reference", |w| match &f.reference {
                        Some(r) => JsonObj::new(w)?.str("channel", r.channel)?.str("label", r.label)?.end(),
                        None => w.write_str("null"),
                    })?
                    .with("notes", |w| {
                        json_list(w, f.notes.iter(), |w, n| {
                            JsonObj::new(w)?
                                .with("paperFigure", |w| or_null(w, n.paper_figure))?
                                .str("paper", n.paper)?
                                .str("model", n.model)?
                                .end()
                        })
                    })?
                    .end()
            })
        })?
        .end()?;
    w.write_char('\n')
}

/// A JSON string: quoted, with `"`, `\` and control characters escaped.
fn json_str<W: core::fmt::Write>(w: &mut W, text: &str) -> core::fmt::Result {
    w.write_char('"')?;
    for c in text.chars() {
        match c {
            '"' => w.write_str("\\\"")?,
            '\\' => w.write_str("\\\\")?,
            '\n' => w.write_str("\\n")?,
            c if (c as u32) < 0x20 => write!(w, "\\u{:04x}", c as u32)?,
            c => w.write_char(c)?,
        }
    }
    w.write_char('"')
}

/// A JSON array of `items`, each written by `item`.
fn json_list<W: core::fmt::Write, T>(
    w: &mut W,
    items: impl IntoIterator<Item = T>,
    mut item: impl FnMut(&mut W, T) -> core::fmt::Result,
) -> core::fmt::Result {
    w.write_char('[')?;
    for (i, x) in items.into_iter().enumerate() {
        if i > 0 {
            w.write_char(',')?;
        }
        item(w, x)?;
    }
    w.write_char(']')
}

/// A JSON object being written (no allocation, so it serves the no_std core): `{` when made, a
/// comma between fields, `}` at `end`.
struct JsonObj<'w, W: core::fmt::Write> {
    w: &'w mut W,
    first: bool,
}

impl<'w, W: core::fmt::Write> JsonObj<'w, W> {
    fn new(w: &'w mut W) -> Result<Self, core::fmt::Error> {
        w.write_char('{')?;
        Ok(Self { w, first: true })
    }

    /// Any value, written by `value`.
    fn with(mut self, key: &str, value: impl FnOnce(&mut W) -> core::fmt::Result) -> Result<Self, core::fmt::Error> {
        if !self.first {
            self.w.write_char(',')?;
        }
        self.first = false;
        json_str(self.w, key)?;
        self.w.write_char(':')?;
        value(self.w)?;
        Ok(self)
    }

    fn str(self, key: &str, value: &str) -> Result<Self, core::fmt::Error> {
        self.with(key, |w| json_str(w, value))
    }

    fn num(self, key: &str, value: impl core::fmt::Display) -> Result<Self, core::fmt::Error> {
        self.with(key, |w| write!(w, "{value}"))
    }

    fn end(self) -> core::fmt::Result {
        self.w.write_char('}')
    }
}

#[cfg(all(test, feature = "std"))]
mod tests {
    use super::*;

    #[test]
    fn every_axis_names_a_channel() {
        for f in &FIGURES {
            assert!(f.x.index().is_some(), "{}: no channel {}", f.id, f.x.channel);
            assert!(f.y.index().is_some(), "{}: no channel {}", f.id, f.y.channel);
            if let Some(r) = f.reference {
                let unit = crate::CHANNELS[index_of(r.channel).expect("reference channel")].unit;
                let y_unit = crate::CHANNELS[f.y.index().unwrap_or(0)].unit;
                assert_eq!(unit, y_unit, "{}: the reference must share the y axis' unit", f.id);
            }
        }
    }

    #[test]
    fn display_units_match_the_channels() {
        for f in &FIGURES {
            for a in [f.x, f.y] {
                let si = crate::CHANNELS[a.index().unwrap_or(0)].unit;
                let expected = match (si, a.unit) {
                    ("rad", "°") | ("rad/s", "°/s") => DEG_PER_RAD,
                    (s, d) if s == d => 1.0,
                    (s, d) => panic!("{}: {} in {d} from {s}?", f.id, a.channel),
                };
                assert_eq!(a.scale, expected, "{}: {}", f.id, a.channel);
                assert!(a.label.ends_with(&format!("({})", a.unit)), "{}: label {} lacks its unit", f.id, a.label);
            }
        }
    }

    #[test]
    fn ids_are_unique_and_usable_in_file_names() {
        let ok = |s: &str| !s.is_empty() && s.chars().all(|c| c.is_ascii_lowercase() || c == '-');
        for (i, f) in FIGURES.iter().enumerate() {
            assert!(ok(f.id), "{}", f.id);
            assert!(FIGURES[..i].iter().all(|g| g.id != f.id), "{} twice", f.id);
            assert_eq!(Figure::from_id(f.id), Some(f));
            for n in &f.notes {
                assert!(!n.paper.is_empty() && !n.model.is_empty(), "{}: empty note", f.id);
            }
        }
        for (i, input) in INPUTS.iter().enumerate() {
            assert!(ok(input.id));
            assert_eq!(input.index(), i);
            assert_eq!(ScenarioKind::from_name(input.id), Some(input.kind), "the id is the scenario's name");
        }
    }

    #[test]
    fn paper_figure_numbers_follow_section_6() {
        let numbers = |i: usize| FIGURES.iter().filter_map(|f| f.notes[i].paper_figure).collect::<Vec<_>>();
        assert_eq!(numbers(0), [7, 8, 9, 10, 11, 12, 13, 14, 15]);
        assert_eq!(numbers(1), [16, 17, 18, 19]);
        assert_eq!(numbers(2), [20, 21, 22, 23]);
    }

    #[test]
    fn the_settings_are_model_md_section_6() {
        for input in &INPUTS {
            let s = input.scenario();
            let d = Scenario::new(input.kind);
            assert_eq!((s.amplitude_deg, s.t0_s, s.ramp_s, s.period_s), (2.0, d.t0_s, d.ramp_s, d.period_s));
            assert_eq!((d.t0_s, d.ramp_s, d.period_s), (0.5, 1.0, 2.0));
        }
        assert_eq!(KL_CASES.map(|k| k.kl), [-0.3, 0.0, 0.3]);
        let cfg = run_config(1);
        assert_eq!((cfg.duration_s, cfg.dt_s, cfg.method), (10.0, 1.0e-3, Method::Rk4));
        let colours = [KL_CASES[0].colour, KL_CASES[1].colour, KL_CASES[2].colour, REFERENCE_COLOUR];
        for (i, c) in colours.iter().enumerate() {
            assert!(c.len() == 7 && c.starts_with('#') && c[1..].chars().all(|h| h.is_ascii_hexdigit()), "{c}");
            assert!(!colours[..i].contains(c), "{c} twice");
        }
    }
}
