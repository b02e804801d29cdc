//! Guards the serde form of `Params` (feature `serde`): what the page and the CLI exchange as
//! JSON. A parameter set round-trips bit for bit, unknown keys are rejected (a typo must not
//! silently leave the paper value in place), missing keys take the paper defaults, and the
//! options travel as their snake_case names.

use fourws_core::{AeroModel, EngineModel, Params, TyreModel, PARAM_SPECS};

#[test]
fn params_round_trip_bit_for_bit() {
    let mut p = Params::paper();
    // Values that do not print short in decimal, and every option off its default.
    p.h_m = 0.1 + 0.2;
    p.iz_kgm2 = 2500.0 / 3.0;
    p.ixz_sprung_kgm2 = -1.0e-7;
    p.c_roll_nms_per_rad = std::f64::consts::PI * 1000.0;
    p.tyre_model = TyreModel::Saturate;
    p.aero_model = AeroModel::PaperLinear;
    p.engine_model = EngineModel::Curve;
    let json = serde_json::to_string(&p).unwrap();
    let back: Params = serde_json::from_str(&json).unwrap();
    assert_eq!(back.values().map(f64::to_bits), p.values().map(f64::to_bits));
    assert_eq!(back, p);
    // Every numeric field is in the JSON under its schema name, and the options by name.
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let obj = v.as_object().unwrap();
    assert_eq!(obj.len(), PARAM_SPECS.len() + 3);
    for spec in PARAM_SPECS {
        assert_eq!(obj[spec.name].as_f64(), p.get(spec.name), "{}", spec.name);
    }
    assert_eq!(obj["tyre_model"], "saturate");
    assert_eq!(obj["aero_model"], "paper_linear");
    assert_eq!(obj["engine_model"], "curve");
}

#[test]
fn unknown_keys_are_rejected() {
    let err = serde_json::from_str::<Params>(r#"{"h_m": 0.3, "mass_sprung": 1200}"#).unwrap_err();
    assert!(err.to_string().contains("mass_sprung"), "{err}");
    assert!(serde_json::from_str::<Params>(r#"{"tyre_model": "magic"}"#).is_err());
    assert!(serde_json::from_str::<Params>(r#"{"h_m": "0.3"}"#).is_err());
}

#[test]
fn missing_keys_take_the_paper_defaults() {
    let empty: Params = serde_json::from_str("{}").unwrap();
    assert_eq!(empty, Params::paper());
    let one: Params = serde_json::from_str(r#"{"k_roll_nm_per_rad": 90000, "tyre_model": "saturate"}"#).unwrap();
    assert_eq!(one, Params { k_roll_nm_per_rad: 90000.0, tyre_model: TyreModel::Saturate, ..Params::paper() });
}

#[test]
fn deserialising_does_not_validate_but_validate_catches_it() {
    // serde takes any number; the range check is Params::validate's job (run calls it).
    let p: Params = serde_json::from_str(r#"{"h_m": 7.0}"#).unwrap();
    assert!(matches!(p.validate(), Err(fourws_core::Error::ParamOutOfRange { name: "h_m", .. })));
}
