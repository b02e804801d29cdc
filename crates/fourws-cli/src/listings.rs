//! `fourws scenarios` and `fourws channels`: what can be run and what comes out.

use crate::args::{self, Flag};
use crate::failure::Failure;
use crate::numfmt::sig;
use crate::scenario_settings::{self, SETTINGS};
use crate::simulate::DEFAULT_SPEED_M_S;
use crate::{help, output};
use fourws_core::{RunConfig, ScenarioKind, CHANNELS};

/// `fourws scenarios`.
pub fn scenarios(argv: &[String]) -> Result<(), Failure> {
    let args = args::parse("scenarios", argv, Vec::<Flag>::new())?;
    if args.help {
        return output::print(&help::command_help("scenarios", args.flags()));
    }
    let mut s = String::from(
        "Steering scenarios (--input NAME): the front road-wheel angle δf(t), A in degrees; the rear wheels steer δr = Kl·δf (MODEL.md §6).\n",
    );
    for kind in ScenarioKind::ALL {
        s.push_str(&format!("  {:<10} {}\n", kind.name(), kind.describe()));
        let settings: Vec<String> = scenario_settings::used_by(kind)
            .iter()
            .map(|flag| match SETTINGS.iter().find(|x| x.flag == *flag) {
                Some(x) => format!(
                    "{} {}",
                    flag,
                    sig(scenario_settings::default_of(x, kind), 6)
                ),
                None => format!("{flag} FILE.csv (lines t_s,steer_deg; required)"),
            })
            .collect();
        let settings = if settings.is_empty() {
            "no settings".to_string()
        } else {
            settings.join("  ")
        };
        s.push_str(&format!("  {:<10} {}\n", "", settings));
    }
    s.push_str(
        "\nLongitudinal modes (--mode NAME), one per run; the drive is at the rear wheels:\n\
         \x20 hold       u̇ ≡ 0: the rear drive torque that holds the speed is solved for (default; the paper's manoeuvres)\n\
         \x20 throttle   engine torque from --throttle X in [0, 1]; --throttle 0 is coast-down with the clutch open\n\
         \x20 brake      no drive; brake torque Tbrk = --brake-torque NM per axle pair, as eq. (28) splits it: Kbf·Tbrk on each front wheel, (1 − Kbf)·Tbrk on each rear one (Kbf = brake_front_share; 2·Tbrk in all)\n\
         \x20 track      u̇ = clamp((U_set − u)/τ_u, −a_brake, a_drive) with U_set = --target-speed U, torque solved for (MODEL.md §9)\n\
         \nRear-steer laws: --kl K (constant, default 0); --kl-schedule zero_sideslip (Kl0(u), MODEL.md §8 d); --kl-schedule FILE.csv (speed_m_s,kl).\n",
    );
    let cfg = RunConfig::default();
    s.push_str(&format!(
        "Run defaults: --speed {} m/s, --duration {} s, --dt {} s, --method rk4, --preset paper.\n",
        sig(DEFAULT_SPEED_M_S, 6),
        sig(cfg.duration_s, 6),
        sig(cfg.dt_s, 6)
    ));
    output::print(&s)
}

/// `fourws channels`.
pub fn channels(argv: &[String]) -> Result<(), Failure> {
    let args = args::parse("channels", argv, Vec::<Flag>::new())?;
    if args.help {
        return output::print(&help::command_help("channels", args.flags()));
    }
    let name_w = CHANNELS
        .iter()
        .map(|c| c.name.len())
        .max()
        .unwrap_or(0)
        .max(4);
    let unit_w = CHANNELS
        .iter()
        .map(|c| c.unit.chars().count())
        .max()
        .unwrap_or(0)
        .max(4);
    let mut s = format!(
        "Columns of `fourws simulate` (CSV header order; JSON \"channels\"). Body axes: x forward, y right, z down; positive r, ay, δ = right turn.\n{:<name_w$}  {:<unit_w$}  meaning\n",
        "name", "unit"
    );
    for c in CHANNELS {
        let pad = unit_w - c.unit.chars().count();
        s.push_str(&format!(
            "{:<name_w$}  {}{}  {}\n",
            c.name,
            c.unit,
            " ".repeat(pad),
            c.doc
        ));
    }
    output::print(&s)
}
