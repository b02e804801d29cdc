//! The `summary` object at the end of `--format json`: the settings as run and what the run did.

use super::setup::Setup;
use crate::scenario_settings::{self, SETTINGS};
use crate::vehicle::VehicleSummary;
use fourws_core::{Longitudinal, Method, RearSteer, RunSummary, State};
use serde::Serialize;

impl Setup {
    /// The summary of a finished run that wrote `rows` samples, with its warnings.
    pub fn summary<'a>(&'a self, s: &RunSummary, rows: u64, warnings: &'a [String]) -> Summary<'a> {
        let sc = &self.scenario;
        let used = |flag: &str| scenario_settings::used_by(sc.kind).contains(&flag);
        let setting = |flag: &str| {
            SETTINGS
                .iter()
                .find(|x| x.flag == flag)
                .filter(|_| used(flag))
                .map(|x| (x.get)(sc))
        };
        let (rtol, atol) = match self.config.method {
            Method::Dopri5 { rtol, atol } => (Some(rtol), Some(atol)),
            Method::Rk4 => (None, None),
        };
        Summary {
            scenario: ScenarioSummary {
                input: sc.kind.name(),
                amplitude_deg: setting("--amplitude-deg"),
                t0_s: setting("--t0"),
                ramp_s: setting("--ramp-time"),
                period_s: setting("--period"),
                frequency_hz: setting("--frequency"),
                table_file: self.table_file.as_deref(),
                table_points: sc.table.map(|t| t.points().len()),
            },
            rear_steer: match self.rear {
                RearSteer::Ratio(k) => RearSummary {
                    kl: Some(k),
                    kl_schedule: None,
                    points: None,
                },
                RearSteer::ZeroSideslip => RearSummary {
                    kl: None,
                    kl_schedule: Some("zero_sideslip"),
                    points: None,
                },
                RearSteer::Table(t) => RearSummary {
                    kl: None,
                    kl_schedule: self.rear_file.as_deref(),
                    points: Some(t.points().count()),
                },
            },
            longitudinal: match self.longitudinal {
                Longitudinal::Hold => LongitudinalSummary {
                    mode: "hold",
                    ..Default::default()
                },
                Longitudinal::Throttle { throttle } => LongitudinalSummary {
                    mode: "throttle",
                    throttle: Some(throttle),
                    ..Default::default()
                },
                Longitudinal::Brake { torque_nm } => LongitudinalSummary {
                    mode: "brake",
                    brake_torque_nm: Some(torque_nm),
                    ..Default::default()
                },
                Longitudinal::Track { target_m_s } => LongitudinalSummary {
                    mode: "track",
                    target_speed_m_s: Some(target_m_s),
                    ..Default::default()
                },
            },
            initial_speed_m_s: self.speed,
            vehicle: self.vehicle.summary(),
            integration: IntegrationSummary {
                method: self.config.method.name(),
                dt_s: self.config.dt_s,
                // As run: --duration rounded to whole steps.
                duration_s: s.steps as f64 * self.config.dt_s,
                every: self.config.every,
                rtol,
                atol,
            },
            samples: rows,
            steps: s.steps,
            evaluations: s.evaluations,
            accepted_steps: s.accepted,
            rejected_steps: s.rejected,
            final_state: s.final_state,
            warnings,
        }
    }
}

/// The `summary` of the JSON output: the settings as run, and what the run did.
#[derive(Serialize)]
pub struct Summary<'a> {
    scenario: ScenarioSummary<'a>,
    rear_steer: RearSummary<'a>,
    longitudinal: LongitudinalSummary,
    initial_speed_m_s: f64,
    vehicle: VehicleSummary<'a>,
    integration: IntegrationSummary,
    samples: u64,
    steps: u64,
    evaluations: u64,
    accepted_steps: u64,
    rejected_steps: u64,
    final_state: State,
    /// What the run did that no car does (empty: nothing); also printed on stderr.
    warnings: &'a [String],
}

#[derive(Serialize)]
struct ScenarioSummary<'a> {
    input: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    amplitude_deg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    t0_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    ramp_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    period_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    frequency_hz: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    table_file: Option<&'a str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    table_points: Option<usize>,
}

#[derive(Serialize)]
struct RearSummary<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    kl: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    kl_schedule: Option<&'a str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    points: Option<usize>,
}

#[derive(Serialize, Default)]
struct LongitudinalSummary {
    mode: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    throttle: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    brake_torque_nm: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    target_speed_m_s: Option<f64>,
}

#[derive(Serialize)]
struct IntegrationSummary {
    method: &'static str,
    dt_s: f64,
    duration_s: f64,
    every: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    rtol: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    atol: Option<f64>,
}
