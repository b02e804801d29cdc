//! Guards the `paper` preset against MODEL.md §5 (Table 1 as decoded there, plus the
//! documented additions) and the derived numbers MODEL.md quotes: a mistyped parameter is a
//! wrong model even when every equation is right. Also the `damped` preset of §9.

use fourws_core::{evaluate, Inputs, Params, Preset, State};

#[test]
fn paper_preset_is_table_1() {
    let p = Params::paper();
    let table: &[(&str, f64)] = &[
        ("c_m", 0.026),
        ("h_m", 0.2),
        ("mass_unsprung_kg", 670.0),
        ("mass_sprung_kg", 1160.0),
        ("iz_kgm2", 2500.0),
        ("ixz_sprung_kgm2", 0.0),
        ("ix_sprung_kgm2", 750.0),
        ("iy_sprung_kgm2", 1600.0),
        ("a_m", 0.9),
        ("b_m", 1.7),
        ("track_m", 1.33),
        ("c1_front_n_per_rad", 44_400.0),
        ("c1_rear_n_per_rad", 43_600.0),
        ("c3_front_n_per_rad3", 44_400.0),
        ("c3_rear_n_per_rad3", 43_600.0),
        ("air_density_kg_m3", 1.2258),
        ("cx", 0.32),
        ("cy", 0.35),
        ("area_x_m2", 2.1),
        ("area_y_m2", 5.7),
        ("hsg_m", 0.556),
        ("hcg_m", 0.5),
        ("k_roll_nm_per_rad", 85_000.0),
        ("k_pitch_nm_per_rad", 76_185.0),
        ("i_wheel_front_kgm2", 2.1),
        ("i_driveline_kgm2", 0.136),
        ("wheel_radius_m", 0.3),
        ("rr_offset_m", 0.014),
        ("brake_front_share", 0.55),
        ("krsf", 0.444),
        ("engine_torque_nm", 170.0),
        ("gear_ratio", 13.7),
        ("final_drive_ratio", 0.85),
        ("driveline_efficiency", 0.97),
        ("gravity_m_s2", 9.81),
        ("engine_pmax_kw", 80.0),
        ("engine_np_rpm", 5600.0),
        ("engine_c1", 1.0),
        ("engine_c2", 1.0),
        ("u_floor_m_s", 1.0),
        // §9 extensions, neutral in the paper preset.
        ("c_roll_nms_per_rad", 0.0),
        ("c_pitch_nms_per_rad", 0.0),
    ];
    for &(name, value) in table {
        assert_eq!(p.get(name), Some(value), "{name}");
    }
    assert_eq!(p.tyre_model, fourws_core::TyreModel::Paper);
    assert_eq!(p.aero_model, fourws_core::AeroModel::Quadratic);
    assert_eq!(p.engine_model, fourws_core::EngineModel::Constant);
    assert_eq!(Params::default(), p);
}

#[test]
fn derived_numbers_quoted_by_model_md() {
    let p = Params::paper();
    assert_eq!(p.mass_kg(), 1830.0);
    assert!((p.wheelbase_m() - 2.6).abs() < 1e-15);
    // Static loads per wheel: front 5 869 N, rear 3 107 N, straight at constant speed.
    let ev = evaluate(&p, 0.0, &State::straight(20.0).vector(), &Inputs::default()).unwrap();
    let fz = ev.outputs.normal_force_n;
    assert!((fz[0] - 5869.0).abs() < 0.5 && fz[1] == fz[0], "{fz:?}");
    assert!((fz[2] - 3107.0).abs() < 0.5 && fz[3] == fz[2], "{fz:?}");
    // T = ½·ig·i0·ηT·Me = 960 N·m per wheel at full throttle (§4.15).
    assert!((p.full_drive_torque_nm() - 960.0).abs() < 0.5);
    // Tyre peak at √(C1/(3C3)) = 0.577 rad (§4.17).
    assert!((fourws_core::tyre::peak_slip_rad(p.c1_front_n_per_rad, p.c3_front_n_per_rad3) - 0.577).abs() < 5e-4);
}

#[test]
fn damped_preset_is_the_paper_car_with_zeta_0_3() {
    let p = Params::paper();
    let d = Preset::Damped.params();
    // MODEL.md §9: c_roll ≈ 4 900, c_pitch ≈ 6 600 N·m·s/rad, c = 2ζ√((K − Ms g h)(I + Ms h²)).
    let msgh = p.mass_sprung_kg * p.gravity_m_s2 * p.h_m;
    let ms_h2 = p.mass_sprung_kg * p.h_m * p.h_m;
    let c_roll = 0.6 * ((p.k_roll_nm_per_rad - msgh) * (p.ix_sprung_kgm2 + ms_h2)).sqrt();
    let c_pitch = 0.6 * ((p.k_pitch_nm_per_rad - msgh) * (p.iy_sprung_kgm2 + ms_h2)).sqrt();
    assert!((d.c_roll_nms_per_rad - c_roll).abs() < 1e-9 && (d.c_roll_nms_per_rad - 4900.0).abs() < 100.0, "{}", d.c_roll_nms_per_rad);
    assert!((d.c_pitch_nms_per_rad - c_pitch).abs() < 1e-9 && (d.c_pitch_nms_per_rad - 6600.0).abs() < 100.0, "{}", d.c_pitch_nms_per_rad);
    let rest = Params { c_roll_nms_per_rad: 0.0, c_pitch_nms_per_rad: 0.0, ..d };
    assert_eq!(rest, p, "the damped preset must differ from the paper's only in the damping");
    assert_eq!(Preset::from_name("damped"), Some(Preset::Damped));
    assert_eq!(Preset::from_name("paper").map(|p| p.params()), Some(p));
}
