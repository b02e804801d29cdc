//! Vehicle parameters: MODEL.md §5 (Table 1 plus the documented additions) and the model
//! options of §3.3, §3.4, §3.7 and §9.
//!
//! One macro declares every numeric field once, with its unit, allowed range, default (the
//! paper's value) and meaning, and generates the struct, the [`PARAM_SPECS`] schema that the
//! page and the CLI read, and by-name access. Validation rejects a non-finite or out-of-range
//! value with an [`Error`] naming the field, its value and the range.

use crate::error::{Error, ParamRule};
use crate::math::sqrt;

/// One numeric parameter in the schema: what the page builds its controls from.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ParamSpec {
    /// Field name, as in JSON and in the URL state.
    pub name: &'static str,
    /// SI unit ("-" for dimensionless).
    pub unit: &'static str,
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
    /// Value in the `paper` preset.
    pub default: f64,
    /// Paper symbol, as MODEL.md writes it.
    pub symbol: &'static str,
    /// One-line meaning.
    pub doc: &'static str,
}

/// Lateral tyre law (MODEL.md §3.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize), serde(rename_all = "snake_case"))]
pub enum TyreModel {
    /// The paper's cubic `F = −(C1 α − C3 α³)` (22): loses force past its peak at α = √(C1 / 3 C3)
    /// (33° for the paper's C3 = C1).
    #[default]
    Paper,
    /// The cubic up to its peak, then held at the peak force.
    Saturate,
}

/// Aerodynamic drag law (MODEL.md §3.4, §4.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize), serde(rename_all = "snake_case"))]
pub enum AeroModel {
    /// `½ρ·Cx·Ax·u|u|`: the physical drag.
    #[default]
    Quadratic,
    /// `½ρ·Cx·Ax·u`: (23) as printed (dimensionally not a force).
    PaperLinear,
}

/// Engine torque law (MODEL.md §3.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize), serde(rename_all = "snake_case"))]
pub enum EngineModel {
    /// `Me = τ·engine_torque_nm`.
    #[default]
    Constant,
    /// `Me = τ·9549·(pemax/np)·(c1 + c2 x − x²)`, `x = ne/np`, clamped at 0 (30)–(31).
    Curve,
}

/// Named parameter sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Preset {
    /// Table 1 as MODEL.md decodes it, no damping: the paper's vehicle.
    Paper,
    /// The paper's vehicle with roll and pitch damping at ζ ≈ 0.3 (MODEL.md §9).
    Damped,
}

impl Preset {
    /// Every preset, for listings.
    pub const ALL: [Preset; 2] = [Preset::Paper, Preset::Damped];

    /// Lower-case name used by the CLI and the page.
    pub fn name(self) -> &'static str {
        match self {
            Preset::Paper => "paper",
            Preset::Damped => "damped",
        }
    }

    /// Parses a preset name.
    pub fn from_name(name: &str) -> Option<Preset> {
        Preset::ALL.into_iter().find(|p| p.name() == name)
    }

    /// The parameter set.
    pub fn params(self) -> Params {
        match self {
            Preset::Paper => Params::default(),
            Preset::Damped => {
                let mut p = Params::default();
                p.c_roll_nms_per_rad = p.critical_damping_roll_nms_per_rad() * 0.3;
                p.c_pitch_nms_per_rad = p.critical_damping_pitch_nms_per_rad() * 0.3;
                p
            }
        }
    }
}

/// A field's doc text without the space `///` leaves in front of it (the schema shows it).
const fn trim_doc(doc: &'static str) -> &'static str {
    match doc.as_bytes() {
        [b' ', rest @ ..] => match core::str::from_utf8(rest) {
            Ok(rest) => rest,
            Err(_) => doc,
        },
        _ => doc,
    }
}

macro_rules! define_params {
    ($( $(#[doc = $doc:literal])+ $name:ident [$sym:literal, $unit:literal] = $def:expr, [$min:expr, $max:expr]; )*) => {
        /// Every parameter of the model. `Default` is the `paper` preset (MODEL.md §5).
        ///
        /// Read-only during a step; every value in the unit its name ends with (SI but for
        /// `engine_pmax_kw` and `engine_np_rpm`, in the units engine data sheets use).
        #[derive(Debug, Clone, Copy, PartialEq)]
        #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize),
            serde(deny_unknown_fields, default))]
        pub struct Params {
            $(
                $(#[doc = $doc])+
                #[doc = ""]
                #[doc = concat!("Allowed: ", stringify!($min), " to ", stringify!($max), " ", $unit,
                    " (checked by `validate` and `set`); paper value ", stringify!($def), ".")]
                pub $name: f64,
            )*
            /// Lateral tyre law: `paper` (cubic) or `saturate`.
            pub tyre_model: TyreModel,
            /// Drag law: `quadratic` or `paper_linear`.
            pub aero_model: AeroModel,
            /// Engine law: `constant` or `curve`.
            pub engine_model: EngineModel,
        }

        impl Default for Params {
            fn default() -> Self {
                Params {
                    $( $name: $def, )*
                    tyre_model: TyreModel::Paper,
                    aero_model: AeroModel::Quadratic,
                    engine_model: EngineModel::Constant,
                }
            }
        }

        /// The schema of every numeric parameter, in declaration order.
        pub const PARAM_SPECS: &[ParamSpec] = &[
            $( ParamSpec {
                name: stringify!($name), unit: $unit, min: $min, max: $max, default: $def,
                symbol: $sym, doc: trim_doc(concat!($($doc),+)),
            }, )*
        ];

        impl Params {
            /// The numeric value of the parameter `name`, if there is one.
            pub fn get(&self, name: &str) -> Option<f64> {
                match name {
                    $( stringify!($name) => Some(self.$name), )*
                    _ => None,
                }
            }

            /// Sets the numeric parameter `name` after checking it against its range.
            pub fn set(&mut self, name: &str, value: f64) -> Result<(), Error> {
                let spec = spec_of(name).ok_or(Error::UnknownParameter)?;
                check_range(spec, value)?;
                match name {
                    $( stringify!($name) => self.$name = value, )*
                    _ => return Err(Error::UnknownParameter),
                }
                Ok(())
            }

            /// Numeric values in [`PARAM_SPECS`] order.
            pub fn values(&self) -> [f64; PARAM_SPECS.len()] {
                [ $( self.$name, )* ]
            }
        }
    };
}

define_params! {
    /// Offset of the roll/pitch pivot A ahead of O (no effect: the paper's equations drop it). Typ. 0–0.1 m.
    c_m ["c", "m"] = 0.026, [-1.0, 1.0];
    /// Crank length: sprung CG above the pivot A. Typ. 0.1–0.5 m.
    h_m ["h", "m"] = 0.2, [0.0, 1.0];
    /// Unsprung mass. Typ. 200–1000 kg.
    mass_unsprung_kg ["Mu", "kg"] = 670.0, [20.0, 10000.0];
    /// Sprung mass. Typ. 800–2500 kg.
    mass_sprung_kg ["Ms", "kg"] = 1160.0, [50.0, 20000.0];
    /// Whole-vehicle yaw inertia about z through O. Typ. 1500–5000 kg·m².
    iz_kgm2 ["Iz", "kg·m²"] = 2500.0, [50.0, 100000.0];
    /// Sprung product of inertia Isxz (couples roll and yaw). Typ. 0 kg·m².
    ixz_sprung_kgm2 ["Isxz", "kg·m²"] = 0.0, [-5000.0, 5000.0];
    /// Sprung roll inertia (Table 1's "Izx"). Typ. 400–1000 kg·m².
    ix_sprung_kgm2 ["Isx", "kg·m²"] = 750.0, [10.0, 50000.0];
    /// Sprung pitch inertia. Typ. 1000–3000 kg·m².
    iy_sprung_kgm2 ["Isy", "kg·m²"] = 1600.0, [10.0, 100000.0];
    /// Distance from O to the front axle. Typ. 0.9–1.5 m.
    a_m ["a", "m"] = 0.9, [0.1, 5.0];
    /// Distance from O to the rear axle. Typ. 1.2–1.8 m.
    b_m ["b", "m"] = 1.7, [0.1, 5.0];
    /// Track width: wheels at ±d/2. Typ. 1.3–1.7 m.
    track_m ["d", "m"] = 1.33, [0.3, 4.0];
    /// Linear cornering stiffness per front tyre. Typ. 30 000–100 000 N/rad.
    c1_front_n_per_rad ["C1f", "N/rad"] = 44400.0, [100.0, 1.0e6];
    /// Linear cornering stiffness per rear tyre. Typ. 30 000–100 000 N/rad.
    c1_rear_n_per_rad ["C1r", "N/rad"] = 43600.0, [100.0, 1.0e6];
    /// Cubic tyre coefficient, front. Typ. equal to C1f numerically (N/rad³).
    c3_front_n_per_rad3 ["C3f", "N/rad³"] = 44400.0, [0.0, 1.0e7];
    /// Cubic tyre coefficient, rear. Typ. equal to C1r numerically (N/rad³).
    c3_rear_n_per_rad3 ["C3r", "N/rad³"] = 43600.0, [0.0, 1.0e7];
    /// Air density. Typ. 1.1–1.3 kg/m³.
    air_density_kg_m3 ["ρ", "kg/m³"] = 1.2258, [0.0, 5.0];
    /// Drag coefficient. Typ. 0.25–0.45.
    cx ["Cx", "-"] = 0.32, [0.0, 3.0];
    /// Side-force coefficient. Typ. 0.3–1.
    cy ["Cy", "-"] = 0.35, [0.0, 3.0];
    /// Frontal area. Typ. 1.8–3 m².
    area_x_m2 ["Ax", "m²"] = 2.1, [0.0, 20.0];
    /// Side area. Typ. 4–8 m².
    area_y_m2 ["Ay", "m²"] = 5.7, [0.0, 50.0];
    /// Sprung CG height above ground (includes h). Typ. 0.45–0.7 m.
    hsg_m ["hsg", "m"] = 0.556, [0.0, 3.0];
    /// Whole-vehicle CG height above ground. Typ. 0.4–0.7 m.
    hcg_m ["hcg", "m"] = 0.5, [0.0, 3.0];
    /// Roll stiffness (Table 1's "Kw"). Typ. 40 000–150 000 N·m/rad.
    k_roll_nm_per_rad ["Kφ", "N·m/rad"] = 85000.0, [100.0, 1.0e7];
    /// Pitch stiffness (Table 1's "Kh"). Typ. 40 000–150 000 N·m/rad.
    k_pitch_nm_per_rad ["Kθ", "N·m/rad"] = 76185.0, [100.0, 1.0e7];
    /// Roll damping (an addition to the paper, which has none: 0). Typ. 0–8 000 N·m·s/rad.
    c_roll_nms_per_rad ["c_roll", "N·m·s/rad"] = 0.0, [0.0, 1.0e6];
    /// Pitch damping (an addition to the paper, which has none: 0). Typ. 0–10 000 N·m·s/rad.
    c_pitch_nms_per_rad ["c_pitch", "N·m·s/rad"] = 0.0, [0.0, 1.0e6];
    /// Spin inertia of each wheel, all four (the paper names it for the front wheels). Typ. 0.5–3 kg·m².
    i_wheel_front_kgm2 ["If", "kg·m²"] = 2.1, [0.0, 100.0];
    /// Driveline inertia added to each driven (rear) wheel while the drive is engaged. Typ. 0–1 kg·m².
    i_driveline_kgm2 ["It", "kg·m²"] = 0.136, [0.0, 100.0];
    /// Tyre rolling radius. Typ. 0.28–0.35 m.
    wheel_radius_m ["R", "m"] = 0.3, [0.05, 2.0];
    /// Normal-load offset: rolling resistance coefficient times R. Typ. 0.003–0.015 m.
    rr_offset_m ["e", "m"] = 0.014, [0.0, 0.2];
    /// Front share of the brake torque (28). Typ. 0.5–0.7.
    brake_front_share ["Kbf", "-"] = 0.55, [0.0, 1.0];
    /// Front share of the lateral load transfer. Typ. 0.4–0.6.
    krsf ["KRSF", "-"] = 0.444, [0.0, 1.0];
    /// Engine torque at full throttle (constant engine law). Typ. 100–300 N·m.
    engine_torque_nm ["Me", "N·m"] = 170.0, [0.0, 5000.0];
    /// Gear ratio. Only the product with the final drive matters.
    gear_ratio ["ig", "-"] = 13.7, [0.05, 50.0];
    /// Final-drive ratio.
    final_drive_ratio ["i0", "-"] = 0.85, [0.05, 50.0];
    /// Transmission efficiency ηT. Typ. 0.85–0.98.
    driveline_efficiency ["ηT", "-"] = 0.97, [0.01, 1.0];
    /// Gravitational acceleration. 9.81 m/s².
    gravity_m_s2 ["g", "m/s²"] = 9.81, [0.0, 30.0];
    /// Peak engine power (curve engine law only). Typ. 50–200 kW.
    engine_pmax_kw ["pemax", "kW"] = 80.0, [1.0, 2000.0];
    /// Engine speed at peak power (curve engine law only). Typ. 4 000–7 000 rpm.
    engine_np_rpm ["np", "rpm"] = 5600.0, [100.0, 30000.0];
    /// Engine power-curve coefficient c1 (curve law only).
    engine_c1 ["c1", "-"] = 1.0, [0.0, 10.0];
    /// Engine power-curve coefficient c2 (curve law only).
    engine_c2 ["c2", "-"] = 1.0, [0.0, 10.0];
    /// Floor on the wheel forward speed in the slip angle (21) and in (D3). 1 m/s.
    u_floor_m_s ["u_floor", "m/s"] = 1.0, [0.01, 10.0];
    /// Speed at and above which the paper model holds exactly; below it the standstill regime blends in (§9). Typ. 1–3 m/s.
    standstill_blend_m_s ["u_blend", "m/s"] = 2.0, [0.1, 10.0];
    /// Speed below which throttle and brake modes hold the car by static friction when its resistances can (§9). Typ. 0.05–0.2 m/s.
    standstill_friction_m_s ["u_fric", "m/s"] = 0.1, [0.001, 5.0];
    /// Relaxation time of v and r towards their kinematic values at standstill (§9). Typ. 0.05–0.3 s.
    kinematic_relax_s ["τ_kin", "s"] = 0.1, [0.005, 5.0];
    /// Time constant of the speed tracker (track mode, §9). Typ. 1–4 s.
    track_tau_s ["τ_u", "s"] = 2.0, [0.05, 100.0];
    /// Largest acceleration the speed tracker asks for. Typ. 2–4 m/s².
    track_accel_max_m_s2 ["a_drive", "m/s²"] = 3.0, [0.0, 20.0];
    /// Largest deceleration the speed tracker asks for. Typ. 4–8 m/s².
    track_decel_max_m_s2 ["a_brake", "m/s²"] = 6.0, [0.0, 30.0];
    /// Smallest deceleration of the speed tracker when it brings the car to rest (target below the static-friction band, §9 extension). Typ. 0.3–1 m/s².
    track_stop_decel_m_s2 ["a_stop", "m/s²"] = 0.5, [0.0, 10.0];
    /// Largest retarding torque per rear wheel the speed tracker may use (its drive side is limited by the engine at full throttle). Typ. 1 000–3 000 N·m.
    track_retard_torque_nm ["T_retard", "N·m"] = 2000.0, [0.0, 20000.0];
}

/// The schema entry of `name`.
pub fn spec_of(name: &str) -> Option<&'static ParamSpec> {
    PARAM_SPECS.iter().find(|s| s.name == name)
}

fn check_range(spec: &ParamSpec, value: f64) -> Result<(), Error> {
    if value.is_finite() && value >= spec.min && value <= spec.max {
        Ok(())
    } else {
        Err(Error::ParamOutOfRange { name: spec.name, value, min: spec.min, max: spec.max })
    }
}

impl Params {
    /// The `paper` preset (Table 1 as MODEL.md decodes it).
    pub fn paper() -> Params {
        Preset::Paper.params()
    }

    /// Checks every field against its range and the cross-field conditions a running model
    /// needs (roll and pitch stiffness above the gravity destabilisation `Ms·g·h`, the friction
    /// band inside the blend band, heights consistent: h ≤ hsg, hcg ≤ hsg).
    pub fn validate(&self) -> Result<(), Error> {
        for (spec, value) in PARAM_SPECS.iter().zip(self.values()) {
            check_range(spec, value)?;
        }
        let msgh = self.mass_sprung_kg * self.gravity_m_s2 * self.h_m;
        if self.k_roll_nm_per_rad <= msgh {
            return Err(Error::ParamConstraint {
                name: "k_roll_nm_per_rad",
                value: self.k_roll_nm_per_rad,
                rule: &ParamRule { text: "must exceed mass_sprung_kg·gravity_m_s2·h_m", why: "else the body falls over" },
                limit: msgh,
            });
        }
        if self.k_pitch_nm_per_rad <= msgh {
            return Err(Error::ParamConstraint {
                name: "k_pitch_nm_per_rad",
                value: self.k_pitch_nm_per_rad,
                rule: &ParamRule { text: "must exceed mass_sprung_kg·gravity_m_s2·h_m", why: "else the body falls over" },
                limit: msgh,
            });
        }
        // Yaw and roll share Isxz: their inertia matrix must stay positive definite.
        let ixz_limit = sqrt(self.iz_kgm2 * (self.ix_sprung_kgm2 + self.mass_sprung_kg * self.h_m * self.h_m));
        if self.ixz_sprung_kgm2.abs() >= ixz_limit {
            return Err(Error::ParamConstraint {
                name: "ixz_sprung_kgm2",
                value: self.ixz_sprung_kgm2,
                rule: &ParamRule { text: "must be smaller in size than √(iz_kgm2·(ix_sprung_kgm2 + mass_sprung_kg·h_m²))", why: "else yaw and roll lose their inertia" },
                limit: ixz_limit,
            });
        }
        if self.standstill_friction_m_s >= self.standstill_blend_m_s {
            return Err(Error::ParamConstraint {
                name: "standstill_friction_m_s",
                value: self.standstill_friction_m_s,
                rule: &ParamRule { text: "must be below standstill_blend_m_s", why: "the friction band lies inside the blend band" },
                limit: self.standstill_blend_m_s,
            });
        }
        if self.h_m > self.hsg_m {
            return Err(Error::ParamConstraint {
                name: "h_m",
                value: self.h_m,
                rule: &ParamRule { text: "must not exceed hsg_m", why: "else the pivot is below ground" },
                limit: self.hsg_m,
            });
        }
        if self.hcg_m > self.hsg_m {
            return Err(Error::ParamConstraint {
                name: "hcg_m",
                value: self.hcg_m,
                rule: &ParamRule { text: "must not exceed hsg_m", why: "the wheels sit below the body" },
                limit: self.hsg_m,
            });
        }
        Ok(())
    }

    /// Total mass `M = Mu + Ms`, kg.
    pub fn mass_kg(&self) -> f64 {
        self.mass_unsprung_kg + self.mass_sprung_kg
    }

    /// Wheelbase `L = a + b`, m.
    pub fn wheelbase_m(&self) -> f64 {
        self.a_m + self.b_m
    }

    /// Front axle stiffness `C_f = 2·C1f`, N/rad.
    pub fn axle_stiffness_front_n_per_rad(&self) -> f64 {
        2.0 * self.c1_front_n_per_rad
    }

    /// Rear axle stiffness `C_r = 2·C1r`, N/rad.
    pub fn axle_stiffness_rear_n_per_rad(&self) -> f64 {
        2.0 * self.c1_rear_n_per_rad
    }

    /// Drag factor `D = ½ρ·Cx·Ax`, kg/m.
    pub fn drag_factor_kg_per_m(&self) -> f64 {
        0.5 * self.air_density_kg_m3 * self.cx * self.area_x_m2
    }

    /// Drive torque per rear wheel at full throttle with the constant engine law (29), N·m.
    pub fn full_drive_torque_nm(&self) -> f64 {
        0.5 * self.gear_ratio * self.final_drive_ratio * self.driveline_efficiency * self.engine_torque_nm
    }

    /// Critical roll damping `2·√((Kφ − Ms g h)(Isx + Ms h²))`, N·m·s/rad.
    pub fn critical_damping_roll_nms_per_rad(&self) -> f64 {
        let k = self.k_roll_nm_per_rad - self.mass_sprung_kg * self.gravity_m_s2 * self.h_m;
        let i = self.ix_sprung_kgm2 + self.mass_sprung_kg * self.h_m * self.h_m;
        2.0 * sqrt(k.max(0.0) * i)
    }

    /// Critical pitch damping `2·√((Kθ − Ms g h)(Isy + Ms h²))`, N·m·s/rad.
    pub fn critical_damping_pitch_nms_per_rad(&self) -> f64 {
        let k = self.k_pitch_nm_per_rad - self.mass_sprung_kg * self.gravity_m_s2 * self.h_m;
        let i = self.iy_sprung_kgm2 + self.mass_sprung_kg * self.h_m * self.h_m;
        2.0 * sqrt(k.max(0.0) * i)
    }
}

/// Options that are not numbers, for the schema: (field, allowed values).
pub const OPTION_SPECS: &[(&str, &[&str])] = &[
    ("tyre_model", &["paper", "saturate"]),
    ("aero_model", &["quadratic", "paper_linear"]),
    ("engine_model", &["constant", "curve"]),
];

impl TyreModel {
    /// Parses `paper` or `saturate`.
    pub fn from_name(s: &str) -> Option<Self> {
        match s {
            "paper" => Some(Self::Paper),
            "saturate" => Some(Self::Saturate),
            _ => None,
        }
    }
    /// The option's name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Paper => "paper",
            Self::Saturate => "saturate",
        }
    }
}

impl AeroModel {
    /// Parses `quadratic` or `paper_linear`.
    pub fn from_name(s: &str) -> Option<Self> {
        match s {
            "quadratic" => Some(Self::Quadratic),
            "paper_linear" => Some(Self::PaperLinear),
            _ => None,
        }
    }
    /// The option's name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Quadratic => "quadratic",
            Self::PaperLinear => "paper_linear",
        }
    }
}

impl EngineModel {
    /// Parses `constant` or `curve`.
    pub fn from_name(s: &str) -> Option<Self> {
        match s {
            "constant" => Some(Self::Constant),
            "curve" => Some(Self::Curve),
            _ => None,
        }
    }
    /// The option's name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Constant => "constant",
            Self::Curve => "curve",
        }
    }
}

impl Params {
    /// Sets a non-numeric option (`tyre_model`, `aero_model`, `engine_model`) by name.
    pub fn set_option(&mut self, name: &str, value: &str) -> Result<(), Error> {
        let bad = |allowed| Error::BadOption { name: static_option_name(name), allowed };
        match name {
            "tyre_model" => self.tyre_model = TyreModel::from_name(value).ok_or(bad("paper, saturate"))?,
            "aero_model" => {
                self.aero_model = AeroModel::from_name(value).ok_or(bad("quadratic, paper_linear"))?
            }
            "engine_model" => {
                self.engine_model = EngineModel::from_name(value).ok_or(bad("constant, curve"))?
            }
            _ => return Err(Error::UnknownParameter),
        }
        Ok(())
    }

    /// The value of a non-numeric option by name.
    pub fn option(&self, name: &str) -> Option<&'static str> {
        match name {
            "tyre_model" => Some(self.tyre_model.name()),
            "aero_model" => Some(self.aero_model.name()),
            "engine_model" => Some(self.engine_model.name()),
            _ => None,
        }
    }
}

fn static_option_name(name: &str) -> &'static str {
    OPTION_SPECS.iter().map(|(n, _)| *n).find(|n| *n == name).unwrap_or("option")
}
