//! `fourws steady`: the steady turn of the full model at constant speed and steer, from
//! `fourws_core::steady::steady_state` (Newton's method on v̇ = ṙ = ṗ = q̇ = 0 in hold mode),
//! with the linear bicycle model's yaw rate beside it.

use crate::args::{self, Flag};
use crate::core_errors::input_error;
use crate::failure::{usage, Failure};
use crate::numfmt::{range, sig};
use crate::simulate::DEFAULT_SPEED_M_S;
use crate::vehicle::{self, Vehicle, VehicleSummary};
use crate::{help, output, tables};
use fourws_core::inputs::{KL_MAX, SPEED_MAX_M_S};
use fourws_core::scenario::AMPLITUDE_MAX_DEG;
use fourws_core::steady::{steady_state, SteadyState};
use fourws_core::RearSteer;
use serde::Serialize;

/// Largest final residual accepted as converged (m/s², rad/s²).
const RESIDUAL_MAX: f64 = 1.0e-8;
/// Largest |roll| and |pitch| of a steady turn taken as a car's (0.5 rad ≈ 29°), rad; also the
/// limit past which `simulate` warns.
pub const PLAUSIBLE_ANGLE_RAD: f64 = 0.5;

#[derive(Clone, Copy, PartialEq, Eq)]
enum Format {
    Text,
    Json,
}

/// The options of `fourws steady`.
pub fn flags() -> Vec<Flag> {
    let mut f = vec![
        Flag::new("Turn", "--speed", "U", "forward speed u, held constant, m/s (at least standstill_blend_m_s: the paper model's regime)")
            .allowed(format!("a number in {} (lower bound: standstill_blend_m_s, 2 in both presets)", range(2.0, SPEED_MAX_M_S)))
            .default(sig(DEFAULT_SPEED_M_S, 6)),
        Flag::new("Turn", "--amplitude-deg", "A", "front road-wheel angle δf, degrees (positive steers right)")
            .allowed(format!("a number in {}", range(-AMPLITUDE_MAX_DEG, AMPLITUDE_MAX_DEG)))
            .default("2"),
        Flag::new("Turn", "--kl", "K", "rear/front steer ratio Kl, δr = Kl·δf")
            .allowed(format!("a number in {}", range(-KL_MAX, KL_MAX)))
            .default("0"),
        Flag::new("Turn", "--kl-schedule", "SPEC", "Kl from a schedule evaluated at --speed: zero_sideslip = Kl0(u) of MODEL.md §8 d, held within [−1, 1] (below about 6 m/s the paper car's Kl0 lies past −1, and the sideslip is then not zero), or a CSV file of speed_m_s,kl lines")
            .allowed("zero_sideslip or a CSV file"),
    ];
    f.extend(vehicle::flags_without_engine());
    f.push(
        Flag::new("Output", "--format", "FMT", "text = a report for people; json = one object with every number in full precision (radius null when straight)")
            .allowed("one of text, json")
            .default("text"),
    );
    f
}

/// `fourws steady ARGS`.
pub fn command(argv: &[String]) -> Result<(), Failure> {
    let args = args::parse("steady", argv, flags())?;
    if args.help {
        return output::print(&help::command_help("steady", args.flags()));
    }
    let vehicle = vehicle::build(&args)?;
    vehicle.engine_law_only_with(&args, false, "fourws simulate --mode throttle or track: a steady turn holds its speed, so no engine torque law acts")?;
    let p = &vehicle.params;
    let speed = args.number("--speed")?.unwrap_or(DEFAULT_SPEED_M_S);
    if !(p.standstill_blend_m_s..=SPEED_MAX_M_S).contains(&speed) {
        return Err(usage(format!(
            "--speed {} is outside the allowed range {}: a steady turn needs the paper model's regime, at least standstill_blend_m_s",
            args.text("--speed").unwrap_or(""),
            range(p.standstill_blend_m_s, SPEED_MAX_M_S)
        )));
    }
    let amplitude = args
        .number_in("--amplitude-deg", -AMPLITUDE_MAX_DEG, AMPLITUDE_MAX_DEG)?
        .unwrap_or(2.0);
    let (kl, kl_source) = match (
        args.number_in("--kl", -KL_MAX, KL_MAX)?,
        args.text("--kl-schedule"),
    ) {
        (Some(_), Some(_)) => {
            return Err(usage(
                "--kl and --kl-schedule cannot be combined: give a constant ratio or a schedule",
            ));
        }
        (Some(k), None) => (k, "constant".to_string()),
        (None, Some("zero_sideslip")) => (
            RearSteer::ZeroSideslip.kl(p, speed),
            "zero_sideslip".to_string(),
        ),
        (None, Some(path)) => (
            RearSteer::Table(tables::kl_table(path)?).kl(p, speed),
            path.to_string(),
        ),
        (None, None) => (0.0, "constant".to_string()),
    };
    let format = args
        .choice(
            "--format",
            &[("text", Format::Text), ("json", Format::Json)],
        )?
        .unwrap_or(Format::Text);
    let steer = amplitude.to_radians();
    let st = steady_state(p, speed, steer, kl).map_err(|e| input_error(&args, e))?;
    let values = [
        st.v_m_s,
        st.r_rad_s,
        st.phi_rad,
        st.theta_rad,
        st.drive_torque_nm,
        st.residual,
    ];
    if st.residual > RESIDUAL_MAX || values.iter().any(|x| !x.is_finite()) {
        return Err(Failure::Run(format!(
            "no steady turn found: Newton's method ended after {} iterations with residual {} (> {}); the inputs may be beyond the tyre peak — try --tyre saturate or a smaller --amplitude-deg",
            st.iterations,
            sig(st.residual, 3),
            sig(RESIDUAL_MAX, 1)
        )));
    }
    // Newton may also converge to a root no car can be in (far beyond the tyre peak): say so.
    if st.phi_rad.abs() > PLAUSIBLE_ANGLE_RAD
        || st.theta_rad.abs() > PLAUSIBLE_ANGLE_RAD
        || st.v_m_s.abs() > st.u_m_s
    {
        return Err(Failure::Run(format!(
            "no plausible steady turn found: Newton's method converged to roll {}°, pitch {}°, v = {} m/s at u = {} m/s; the inputs are beyond what the model can hold in a steady turn — try a smaller --amplitude-deg",
            sig(st.phi_rad.to_degrees(), 3),
            sig(st.theta_rad.to_degrees(), 3),
            sig(st.v_m_s, 3),
            sig(st.u_m_s, 3)
        )));
    }
    let report = Report {
        st,
        amplitude,
        kl,
        kl_source,
        vehicle: &vehicle,
    };
    match format {
        Format::Text => output::print(&report.text()),
        Format::Json => {
            let text = serde_json::to_string_pretty(&report.json())
                .map_err(|e| Failure::Run(format!("cannot serialise the result: {e}")))?;
            output::print(&format!("{text}\n"))
        }
    }
}

struct Report<'a> {
    st: SteadyState,
    amplitude: f64,
    kl: f64,
    kl_source: String,
    vehicle: &'a Vehicle,
}

impl Report<'_> {
    fn g(&self) -> f64 {
        self.vehicle.params.gravity_m_s2
    }

    /// (r − r_linear)/r_linear; NaN (null in JSON, no comparison in the text) when the linear
    /// model does not turn: straight ahead, or Kl = 1, where its r is zero to rounding.
    fn linear_difference(&self) -> f64 {
        let st = &self.st;
        let scale = st.u_m_s * self.amplitude.to_radians().abs() / self.vehicle.params.wheelbase_m();
        if st.linear_r_rad_s.abs() <= 1e-9 * scale {
            return f64::NAN;
        }
        (st.r_rad_s - st.linear_r_rad_s) / st.linear_r_rad_s
    }

    fn text(&self) -> String {
        let st = &self.st;
        let p = &self.vehicle.params;
        let kl0 = fourws_core::bicycle::zero_sideslip_kl(p, st.u_m_s);
        let kl_text = if self.kl_source == "constant" {
            sig(self.kl, 6)
        } else if self.kl_source == "zero_sideslip" && kl0.abs() > KL_MAX {
            // Below about 6 m/s (the paper car) Kl0 lies past −1: say that the law is held.
            format!(
                "{} (zero_sideslip's Kl0 is {} at this speed, past the ±1 rear steer can give, so Kl is held at {} and even the linear model's sideslip is not zero)",
                sig(self.kl, 6),
                sig(kl0, 4),
                sig(self.kl, 6)
            )
        } else {
            format!(
                "{} (from {} at this speed)",
                sig(self.kl, 6),
                self.kl_source
            )
        };
        let radius = if st.radius_m.is_finite() {
            format!("{} m", sig(st.radius_m, 6))
        } else {
            "∞ (straight)".into()
        };
        let mut s = String::new();
        s.push_str(&help::wrap(&format!(
            "Steady turn at {} m/s, front steer {}° ({} rad), Kl {}, rear steer {}°; hold mode; preset {}, tyre {}, aero {}",
            sig(st.u_m_s, 6),
            sig(self.amplitude, 6),
            sig(self.amplitude.to_radians(), 6),
            kl_text,
            sig(self.kl * self.amplitude, 6),
            self.vehicle.origin(),
            p.tyre_model.name(),
            p.aero_model.name(),
        ), 0, 2));
        let rows = [
            (
                "yaw rate r",
                format!("{} rad/s", sig(st.r_rad_s, 6)),
                format!("{} deg/s", sig(st.r_rad_s.to_degrees(), 6)),
            ),
            ("turning radius R*", radius, "√(u²+v²)/r".to_string()),
            (
                "lateral acceleration ay",
                format!("{} m/s²", sig(st.ay_m_s2, 6)),
                format!(
                    "{} g (g = {} m/s²)",
                    sig(st.ay_m_s2 / self.g(), 6),
                    sig(self.g(), 6)
                ),
            ),
            (
                "sideslip β",
                format!("{} rad", sig(st.sideslip_rad, 6)),
                format!("{} deg", sig(st.sideslip_rad.to_degrees(), 6)),
            ),
            (
                "lateral velocity v",
                format!("{} m/s", sig(st.v_m_s, 6)),
                String::new(),
            ),
            (
                "roll φ",
                format!("{} rad", sig(st.phi_rad, 6)),
                format!("{} deg", sig(st.phi_rad.to_degrees(), 6)),
            ),
            (
                "pitch θ",
                format!("{} rad", sig(st.theta_rad, 6)),
                format!("{} deg", sig(st.theta_rad.to_degrees(), 6)),
            ),
            (
                "drive torque T",
                format!("{} N·m", sig(st.drive_torque_nm, 6)),
                "per rear wheel, holds u".to_string(),
            ),
            (
                "slip angles α front",
                format!("{}°, {}°", sig(st.slip_rad[0].to_degrees(), 4), sig(st.slip_rad[1].to_degrees(), 4)),
                format!("right, left; the tyre peaks at {}°", sig(st.peak_slip_rad[0].to_degrees(), 4)),
            ),
            (
                "slip angles α rear",
                format!("{}°, {}°", sig(st.slip_rad[2].to_degrees(), 4), sig(st.slip_rad[3].to_degrees(), 4)),
                format!("right, left; the tyre peaks at {}°", sig(st.peak_slip_rad[1].to_degrees(), 4)),
            ),
        ];
        for (name, a, b) in rows {
            s.push_str(format!("  {name:<24} {a:<18} {b}").trim_end());
            s.push('\n');
        }
        if st.past_tyre_peak() {
            let beyond = if p.tyre_model == fourws_core::TyreModel::Saturate {
                "where the saturating tyre holds its peak force, so more slip gives no more grip"
            } else {
                "where the paper's cubic tyre loses force as the slip grows"
            };
            s.push_str(&help::wrap(
                &format!(
                    "Warning: past the tyre's peak. A tyre's slip exceeds its peak slip angle, {beyond}: the equations balance, but the turn lies outside the tyre's useful range (the page shows \"tyre slip past its peak\" there), and the car need not settle into it."
                ),
                0,
                2,
            ));
        }
        if st.unstable() {
            s.push_str(&help::wrap(
                &format!(
                    "Warning: unstable. The equations balance, but a disturbance of this turn grows (e-fold time {} s): no car settles into it, and a `fourws simulate` run with these inputs ends elsewhere (it spins, or settles into another turn), as a car with weak rear tyres does above its critical speed.",
                    sig(1.0 / st.growth_rate_per_s, 3)
                ),
                0,
                2,
            ));
        }
        s.push_str(&help::wrap(
            &format!(
                "Found by Newton's method on v̇ = ṙ = ṗ = q̇ = 0 over (v, r, φ, θ), hold mode (u fixed, p = q = 0), started from the extended linear limit of MODEL.md §8 (c2): {} iterations, largest residual {}.",
                st.iterations,
                sig(st.residual, 3)
            ),
            0,
            2,
        ));
        let d = self.linear_difference();
        let cmp = if d.is_finite() {
            format!(
                "; the full model is {}% {} it",
                sig(d.abs() * 100.0, 3),
                if d < 0.0 { "below" } else { "above" }
            )
        } else if self.amplitude != 0.0 {
            " (it does not turn: with Kl = 1 the rear wheels steer as far as the front, so the linear car slides sideways without yawing)".to_string()
        } else {
            String::new()
        };
        s.push_str(&help::wrap(
            &format!(
                "Linear bicycle model (MODEL.md §8 c1) at the same inputs: r = {} rad/s{}.",
                sig(if d.is_finite() { st.linear_r_rad_s } else { 0.0 }, 6),
                cmp
            ),
            0,
            2,
        ));
        s
    }

    fn json(&self) -> SteadyJson<'_> {
        let st = &self.st;
        SteadyJson {
            inputs: SteadyInputs {
                speed_m_s: st.u_m_s,
                amplitude_deg: self.amplitude,
                steer_front_rad: self.amplitude.to_radians(),
                kl: self.kl,
                kl_source: &self.kl_source,
                mode: "hold",
                vehicle: self.vehicle.summary(),
            },
            yaw_rate_rad_s: st.r_rad_s,
            yaw_rate_deg_s: st.r_rad_s.to_degrees(),
            radius_m: st.radius_m,
            ay_m_s2: st.ay_m_s2,
            ay_g: st.ay_m_s2 / self.g(),
            sideslip_rad: st.sideslip_rad,
            sideslip_deg: st.sideslip_rad.to_degrees(),
            v_m_s: st.v_m_s,
            roll_rad: st.phi_rad,
            roll_deg: st.phi_rad.to_degrees(),
            pitch_rad: st.theta_rad,
            pitch_deg: st.theta_rad.to_degrees(),
            drive_torque_nm: st.drive_torque_nm,
            slip_rad: Slips { front_right: st.slip_rad[0], front_left: st.slip_rad[1], rear_right: st.slip_rad[2], rear_left: st.slip_rad[3] },
            peak_slip_rad: Peaks { front: st.peak_slip_rad[0], rear: st.peak_slip_rad[1] },
            past_tyre_peak: st.past_tyre_peak(),
            unstable: st.unstable(),
            growth_rate_per_s: st.growth_rate_per_s,
            solver: Solver {
                method: "newton",
                equations: "v̇ = ṙ = ṗ = q̇ = 0 over (v, r, φ, θ), hold mode, p = q = 0",
                start: "extended linear limit, MODEL.md §8 (c2)",
                iterations: st.iterations,
                residual: st.residual,
            },
            linear_bicycle: Linear {
                yaw_rate_rad_s: st.linear_r_rad_s,
                relative_difference: self.linear_difference(),
            },
        }
    }
}

/// `fourws steady --format json`. Non-finite values (the radius when straight) print as null.
#[derive(Serialize)]
struct SteadyJson<'a> {
    inputs: SteadyInputs<'a>,
    yaw_rate_rad_s: f64,
    yaw_rate_deg_s: f64,
    radius_m: f64,
    ay_m_s2: f64,
    ay_g: f64,
    sideslip_rad: f64,
    sideslip_deg: f64,
    v_m_s: f64,
    roll_rad: f64,
    roll_deg: f64,
    pitch_rad: f64,
    pitch_deg: f64,
    drive_torque_nm: f64,
    slip_rad: Slips,
    peak_slip_rad: Peaks,
    /// Any tyre past its peak slip angle.
    past_tyre_peak: bool,
    /// A disturbance of the turn grows: no run settles there.
    unstable: bool,
    /// How fast a disturbance grows, 1/s (about 0 or below for a stable turn).
    growth_rate_per_s: f64,
    solver: Solver,
    linear_bicycle: Linear,
}

#[derive(Serialize)]
struct SteadyInputs<'a> {
    speed_m_s: f64,
    amplitude_deg: f64,
    steer_front_rad: f64,
    kl: f64,
    kl_source: &'a str,
    mode: &'static str,
    #[serde(flatten)]
    vehicle: VehicleSummary<'a>,
}

#[derive(Serialize)]
struct Solver {
    method: &'static str,
    equations: &'static str,
    start: &'static str,
    iterations: u32,
    residual: f64,
}

#[derive(Serialize)]
struct Linear {
    yaw_rate_rad_s: f64,
    relative_difference: f64,
}

#[derive(Serialize)]
struct Slips {
    front_right: f64,
    front_left: f64,
    rear_right: f64,
    rear_left: f64,
}

#[derive(Serialize)]
struct Peaks {
    front: f64,
    rear: f64,
}
