//! Stability margins (§4): exact maps give I + Ψ = I; a bad map violates the precondition.

use approx::assert_abs_diff_eq;
use fuzzymap_mapping::{
    element_errors, margin_along, setup_margins, ExactGrid, MapSet, MappingReport, Matrix,
    SetupKind,
};

use crate::common::{arm, exact_setup, small_domain};

#[test]
fn exact_maps_have_margin_one_everywhere() {
    let arm = arm();
    let domain = small_domain();
    let grid = ExactGrid::eval(&arm, &domain).unwrap();
    for (name, kind) in [
        ("jt", SetupKind::Jt),
        ("bjinv", SetupKind::BJinv),
        ("structured", SetupKind::Structured),
    ] {
        let s = exact_setup(&arm, &domain, name, kind, 1.0);
        let margins = setup_margins(&s, &grid).unwrap();
        assert_eq!(margins.len(), kind.matrices().len());
        for m in &margins {
            assert!(m.holds());
            assert_eq!(m.points, 35);
            assert_abs_diff_eq!(m.min_eig, 1.0, epsilon = 1e-9);
        }
        for e in element_errors(&s, &grid).unwrap().values() {
            assert!(e.max_abs_error < 1e-12, "{name}: {e:?}");
            assert_eq!(e.no_fire, 0);
        }
    }
}

#[test]
fn exact_maps_along_positions() {
    let arm = arm();
    let domain = small_domain();
    let s = exact_setup(&arm, &domain, "bjinv", SetupKind::BJinv, 1.0);
    // Grid nodes given as (x, y) positions.
    let positions: Vec<[f64; 2]> = domain
        .eval_grid()
        .iter()
        .map(|&(a, r)| fuzzymap_arm::from_polar(a, r))
        .collect();
    let m = margin_along(&s, Matrix::BJinv, &arm, &domain, &positions)
        .unwrap()
        .unwrap();
    assert_abs_diff_eq!(m.min_eig, 1.0, epsilon = 1e-9);
    assert!(margin_along(&s, Matrix::Jt, &arm, &domain, &positions)
        .unwrap()
        .is_none());
}

#[test]
fn scaled_maps_have_the_scale_as_margin() {
    // mapped = 0.5 · exact ⇒ I + Ψ = 0.5 I.
    let arm = arm();
    let domain = small_domain();
    let grid = ExactGrid::eval(&arm, &domain).unwrap();
    let s = exact_setup(&arm, &domain, "jt", SetupKind::Jt, 0.5);
    let m = setup_margins(&s, &grid).unwrap();
    assert_abs_diff_eq!(m[0].min_eig, 0.5, epsilon = 1e-9);
}

#[test]
fn a_sign_flipped_map_violates_the_precondition() {
    let arm = arm();
    let domain = small_domain();
    let bad = exact_setup(&arm, &domain, "bjinv_bad", SetupKind::BJinv, -1.0);
    let good = exact_setup(&arm, &domain, "jt", SetupKind::Jt, 1.0);
    let set = MapSet {
        setups: vec![good, bad],
    };
    let report = MappingReport::compute(&arm, &domain, &set, None).unwrap();
    assert!(report.setup("jt").unwrap().holds());
    let b = report.setup("bjinv_bad").unwrap();
    assert!(!b.holds());
    assert_abs_diff_eq!(b.margins[0].min_eig, -1.0, epsilon = 1e-9);
    assert!(!report.holds());
    let json = report.to_json();
    assert_eq!(json["stability"]["bjinv_bad"]["holds"], false);
    assert_eq!(json["stability"]["jt"]["holds"], true);
    assert!(
        json["stability"]["bjinv_bad"]["psi1_min_eig"]
            .as_f64()
            .unwrap()
            < 0.0
    );
    assert!(report.stability_table().contains("VIOLATED"));
}

proptest::proptest! {
    /// I + Ψ recovers the perturbation: mapped = exact (I + E) ⇒ i_plus_psi = I + E.
    #[test]
    fn i_plus_psi_recovers_the_perturbation(
        a in proptest::array::uniform4(-2.0f64..2.0),
        e in proptest::array::uniform4(-0.5f64..0.5),
    ) {
        use fuzzymap_arm::Mat2;
        let exact = Mat2::new(a[0], a[1], a[2], a[3]);
        proptest::prop_assume!(exact.det().abs() > 0.1);
        let ipe = Mat2::new(1.0 + e[0], e[1], e[2], 1.0 + e[3]);
        let got = fuzzymap_mapping::i_plus_psi(&exact, &(exact * ipe), (0.0, 0.4), Matrix::Jt)
            .unwrap();
        for r in 0..2 {
            for c in 0..2 {
                proptest::prop_assert!((got.at(r, c) - ipe.at(r, c)).abs() < 1e-9);
            }
        }
    }
}
