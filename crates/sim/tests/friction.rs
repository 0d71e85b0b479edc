//! The Coulomb + Stribeck friction map and the actuator lag (crates/sim/src/friction.rs):
//! derived properties of each term (odd symmetry, continuity, the limits q̇ → 0± and q̇ → ∞),
//! the refused settings, and the lag's exact step response.

use approx::assert_relative_eq;
use fuzzymap_arm::ArmParams;
use fuzzymap_sim::{ActuatorLag, CoulombModel, Friction, Plant, SimError};
use proptest::prelude::*;

const EPS: f64 = 1e-3;

/// Exact equality of floats, bit for bit.
fn bits(v: [f64; 2]) -> [u64; 2] {
    v.map(f64::to_bits)
}

fn stribeck(sign: CoulombModel) -> Friction {
    Friction {
        coulomb_nm: [1.0, 0.5],
        static_nm: [1.5, 0.8],
        stribeck_velocity_rad_s: [0.02, 0.05],
        sign,
    }
}

fn tanh() -> CoulombModel {
    CoulombModel::Tanh {
        velocity_scale: EPS,
    }
}

#[test]
fn at_rest_the_smooth_model_gives_zero_and_the_limits_0_plus_minus_are_plus_minus_f_s() {
    let f = stribeck(CoulombModel::Sign);
    assert_eq!(bits(f.torque([0.0, 0.0])), bits([0.0, 0.0]));
    // q̇ → 0±: the Stribeck level tends to F_s (sign form: a jump of 2 F_s).
    assert_relative_eq!(f.joint(0, 1e-9), 1.5, max_relative = 1e-12);
    assert_relative_eq!(f.joint(0, -1e-9), -1.5, max_relative = 1e-12);
    assert_relative_eq!(f.joint(1, 1e-9), 0.8, max_relative = 1e-12);
    // Smooth form: continuous through 0, slope F_s / ε there.
    let s = stribeck(tanh());
    assert_eq!(s.joint(0, 0.0).to_bits(), 0.0f64.to_bits());
    let h = 1e-9;
    assert_relative_eq!(s.joint(0, h) / h, 1.5 / EPS, max_relative = 1e-6);
}

#[test]
fn far_from_rest_the_level_is_the_coulomb_level() {
    for sign in [CoulombModel::Sign, tanh()] {
        let f = stribeck(sign);
        // q̇ ≫ v_s (and ≫ ε): e^{−(q̇/v_s)²} vanishes, tanh → 1.
        assert_relative_eq!(f.joint(0, 10.0), 1.0, max_relative = 1e-12);
        assert_relative_eq!(f.joint(1, -10.0), -0.5, max_relative = 1e-12);
    }
}

#[test]
fn at_the_stribeck_velocity_the_excess_has_decayed_by_one_over_e() {
    let f = stribeck(CoulombModel::Sign);
    let expected = 1.0 + 0.5 * (-1.0f64).exp();
    assert_relative_eq!(f.joint(0, 0.02), expected, max_relative = 1e-12);
}

#[test]
fn equal_static_and_coulomb_levels_are_exactly_the_coulomb_model() {
    let f = Friction::coulomb([1.25, 0.75], tanh());
    for v in [-3.0, -1e-3, 0.0, 2e-4, 0.5] {
        let expected = [1.25 * (v / EPS).tanh(), 0.75 * (v / EPS).tanh()];
        assert_eq!(bits(f.torque([v, v])), bits(expected));
    }
}

#[test]
fn refused_settings_name_the_key_and_what_was_expected() {
    let plant = Plant::new(ArmParams::table1()).unwrap();
    let cases = [
        (
            Friction {
                static_nm: [0.5, 0.5],
                ..stribeck(tanh())
            },
            "plant.static_friction_nm",
        ),
        (
            Friction {
                coulomb_nm: [-1.0, 0.0],
                ..Friction::default()
            },
            "plant.coulomb_nm",
        ),
        (
            Friction {
                stribeck_velocity_rad_s: [0.0, 0.01],
                ..stribeck(tanh())
            },
            "plant.stribeck_velocity_rad_s",
        ),
        (
            Friction {
                sign: CoulombModel::Tanh {
                    velocity_scale: f64::NAN,
                },
                ..Friction::default()
            },
            "plant.coulomb_velocity_scale_rad_s",
        ),
    ];
    for (f, key) in cases {
        match plant.with_friction(f) {
            Err(SimError::InvalidSetting { key: k, .. }) => assert_eq!(k, key),
            other => panic!("{key}: expected an InvalidSetting error, got {other:?}"),
        }
    }
    let e = plant.with_friction(cases_static()).unwrap_err().to_string();
    assert!(e.contains("0.5") && e.contains("≥"), "{e}");
    assert!(matches!(
        plant.with_actuator_lag(Some(-1e-3)),
        Err(SimError::InvalidSetting {
            key: "plant.actuator_lag_s",
            ..
        })
    ));
}

fn cases_static() -> Friction {
    Friction {
        static_nm: [0.5, 0.5],
        ..stribeck(tanh())
    }
}

#[test]
fn the_lag_follows_the_exact_step_response_and_no_lag_is_the_identity() {
    let t = 2e-3;
    let dt = 1e-4;
    let mut lag = ActuatorLag::new(Some(t)).unwrap();
    let mut applied = [0.0; 2];
    let n = 20;
    let mut sum = 0.0;
    for _ in 0..n {
        applied = lag.advance([10.0, -4.0], dt);
        sum += applied[0] * dt;
    }
    // ∫₀^{n dt} 10 (1 − e^{−s/T}) ds, exactly (the step means are exact).
    let horizon = n as f64 * dt;
    let integral = 10.0 * (horizon - t * (1.0 - (-horizon / t).exp()));
    assert_relative_eq!(sum, integral, max_relative = 1e-12);
    assert!(applied[0] < 10.0 && applied[1] > -4.0);
    let mut none = ActuatorLag::none();
    assert_eq!(bits(none.advance([3.5, -1.25], dt)), bits([3.5, -1.25]));
}

proptest! {
    #[test]
    fn friction_is_odd_bounded_and_dissipative(
        v in -5.0f64..5.0,
        fc in 0.0f64..5.0,
        extra in 0.0f64..5.0,
        vs in 1e-3f64..0.5,
        smooth in any::<bool>(),
    ) {
        let sign = if smooth { tanh() } else { CoulombModel::Sign };
        let f = Friction {
            coulomb_nm: [fc, fc],
            static_nm: [fc + extra, fc + extra],
            stribeck_velocity_rad_s: [vs, vs],
            sign,
        };
        let (p, m) = (f.joint(0, v), f.joint(0, -v));
        prop_assert!((p + m).abs() <= 0.0, "{} vs {}", p, m);
        prop_assert!(p.abs() <= fc + extra + 1e-12);
        prop_assert!(p * v >= 0.0);
    }

    #[test]
    fn the_smooth_form_is_continuous(v in -1.0f64..1.0) {
        let f = stribeck(tanh());
        let h = 1e-10;
        // Lipschitz with a constant below F_s/ε + 2 (F_s − F_c)/v_s·(max of x e^{−x²}).
        let slope = (f.joint(0, v + h) - f.joint(0, v)).abs() / h;
        prop_assert!(slope <= 1.5 / EPS + 2.0 * 0.5 / 0.02 + 1.0, "slope {}", slope);
    }
}
