//! `key=value` overrides (issue 12, `fuzzymap sweep --vary`): scalars, arrays, one element,
//! unknown keys named with the table's known keys, values validated as usual.

use fuzzymap_experiment::{
    apply_overrides, known_keys, parse, parse_varied, parse_with_overrides, Override,
    OverrideValue, PAPER_TOML,
};
use fuzzymap_sim::{Plant, PlantScales};

fn set(key: &str, value: OverrideValue) -> Override {
    Override {
        key: key.into(),
        value,
    }
}

fn close(a: [f64; 2], b: [f64; 2]) {
    assert!(
        (a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12,
        "{a:?} != {b:?}"
    );
}

fn plant_of(text: &str, o: &[Override]) -> Plant {
    *parse_with_overrides(text, "t.toml", None, o)
        .unwrap()
        .sim
        .plant()
}

#[test]
fn a_scalar_key_takes_the_value() {
    let exp = parse_with_overrides(
        PAPER_TOML,
        "paper",
        None,
        &[set("plant.mass_scale", OverrideValue::Float(1.2))],
    )
    .unwrap();
    let base = parse(PAPER_TOML, "paper", None).unwrap();
    let scaled = PlantScales {
        mass: 1.2,
        ..PlantScales::default()
    }
    .apply(&base.arm);
    assert_eq!(exp.sim.plant().arm().params(), &scaled);
    assert_eq!(exp.arm, base.arm, "the controllers' model is unchanged");
}

#[test]
fn an_array_key_takes_a_scalar_in_every_element_or_one_element() {
    let all = plant_of(
        PAPER_TOML,
        &[set("plant.coulomb_nm", OverrideValue::Float(1.5))],
    );
    close(all.coulomb([1.0, 1.0]), [1.5, 1.5]);
    let one = plant_of(
        PAPER_TOML,
        &[set("plant.coulomb_nm[1]", OverrideValue::Int(2))],
    );
    close(one.coulomb([1.0, 1.0]), [0.0, 2.0]);
    // Absent from the file: the schema's two-element form.
    let absent = plant_of("", &[set("plant.coulomb_nm", OverrideValue::Float(0.5))]);
    close(absent.coulomb([-1.0, 1.0]), [-0.5, 0.5]);
    let e = apply_overrides("", &[set("plant.coulomb_nm[0]", OverrideValue::Float(1.0))])
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("plant.coulomb_nm[0]") && e.contains("array"),
        "{e}"
    );
    let e = apply_overrides(
        PAPER_TOML,
        &[set("plant.coulomb_nm[2]", OverrideValue::Float(1.0))],
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("length 2"), "{e}");
}

#[test]
fn an_unknown_key_is_named_with_the_known_keys_of_its_table() {
    let e = apply_overrides(
        PAPER_TOML,
        &[set("plant.mas_scale", OverrideValue::Float(1.0))],
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("`plant.mas_scale`"), "{e}");
    assert!(e.contains("mass_scale") && e.contains("noise_seed"), "{e}");
    let e = apply_overrides(
        PAPER_TOML,
        &[set("plnt.mass_scale", OverrideValue::Float(1.0))],
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("plnt") && e.contains("plant") && e.contains("arm"),
        "{e}"
    );
    let e = apply_overrides(
        PAPER_TOML,
        &[set("controllers.mbt.kq", OverrideValue::Float(1.0))],
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("kp") && e.contains("kd"), "{e}");
    assert!(known_keys(&["plant"]).unwrap().contains(&"coulomb_nm"));
    assert!(known_keys(&["trajectory"]).is_none());
}

#[test]
fn values_are_validated_as_usual() {
    let e = parse_with_overrides(
        PAPER_TOML,
        "paper",
        None,
        &[set("plant.mass_scale", OverrideValue::Float(-1.0))],
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("mass_scale") && e.contains("-1"), "{e}");
    let e = parse_with_overrides(
        PAPER_TOML,
        "paper",
        None,
        &[set(
            "plant.coulomb_model",
            OverrideValue::Text("cubic".into()),
        )],
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("coulomb_model"), "{e}");
    let seeded = parse_with_overrides(
        PAPER_TOML,
        "paper",
        None,
        &[set("plant.noise_seed", OverrideValue::Int(7))],
    );
    assert!(seeded.is_ok());
    let gains = parse_with_overrides(
        PAPER_TOML,
        "paper",
        None,
        &[set("controllers.mbt.kp", OverrideValue::Float(150.0))],
    )
    .unwrap();
    assert!((gains.gains.mbt.kp - 150.0).abs() < 1e-12);
}

#[test]
fn a_later_override_wins_and_the_text_round_trips() {
    let o = [
        set("plant.inertia_scale", OverrideValue::Float(0.9)),
        set("plant.inertia_scale", OverrideValue::Float(1.1)),
    ];
    let text = apply_overrides(PAPER_TOML, &o).unwrap();
    let a = parse(&text, "t", None).unwrap();
    let b = parse_with_overrides(PAPER_TOML, "t", None, &o[1..]).unwrap();
    assert_eq!(a.sim, b.sim);
    assert_eq!(
        parse(&apply_overrides(PAPER_TOML, &[]).unwrap(), "t", None)
            .unwrap()
            .sim,
        parse(PAPER_TOML, "t", None).unwrap().sim
    );
}

/// A sweep run's loader (`parse_varied`) skips the trajectory check only when no override can
/// change its verdict: a plant key gives the experiment `parse_with_overrides` gives; a key of
/// `[simulation]` that makes Eq. 19 unreachable is refused as `parse_with_overrides` refuses it.
#[test]
fn a_sweep_run_checks_the_trajectory_when_a_key_it_depends_on_varies() {
    let plant_key = [set("plant.mass_scale", OverrideValue::Float(1.1))];
    let varied = parse_varied(PAPER_TOML, "paper", None, &plant_key).unwrap();
    let full = parse_with_overrides(PAPER_TOML, "paper", None, &plant_key).unwrap();
    assert_eq!(varied.sim, full.sim);
    assert_eq!(varied.settings, full.settings);
    // r_max = l1 + l2 − 0.2 = 0.3 m, inside Eq. 19's 0.31 … 0.47 m.
    let margin = [set(
        "simulation.singularity_margin_m",
        OverrideValue::Float(0.2),
    )];
    let want = parse_with_overrides(PAPER_TOML, "paper", None, &margin).unwrap_err();
    let got = parse_varied(PAPER_TOML, "paper", None, &margin).unwrap_err();
    assert_eq!(got.to_string(), want.to_string());
    assert!(got.to_string().contains("trajectory"), "{got}");
}
