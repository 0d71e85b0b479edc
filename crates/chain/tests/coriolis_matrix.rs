//! C(q, q̇) w against Pinocchio 4.1's `computeCoriolisMatrix` (issue 14: the full law's
//! C q̇_r term needs C times a vector other than q̇). Vectors written by
//! `crates/chain/scripts/pinocchio_coriolis.py` on the first 20 states of each arm.
//!
//! Pinocchio's C is the one whose Ḃ − 2C is skew-symmetric that its derivation produces; ours
//! is the Christoffel C (symmetric in its two velocity arguments). The test measures how far
//! the two are apart, which tells whether they are the same matrix.

use fuzzymap_chain::Chain;

use crate::common::{rows_of, vector, Case, PANDA, PLANAR3, SO100, SO100_ARM3, UR5, UR5_ARM3};

/// The largest |ours − Pinocchio| / max(1, ‖Pinocchio‖∞) of C w and of C q̇ over the states.
fn worst<const N: usize>(case: &Case) -> (f64, f64) {
    let chain: Chain<f64, N> = case.chain::<f64, N>().chain;
    let rows = rows_of(&format!("{}_coriolis.csv", case.name));
    assert_eq!(rows.len(), 20, "{}: 20 reference states", case.name);
    let rel = |ours: &[f64; N], reference: &[f64; N]| {
        let scale = reference.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
        let e = ours
            .iter()
            .zip(reference)
            .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
        e / scale
    };
    let (mut cw_err, mut cv_err) = (0.0_f64, 0.0_f64);
    for row in &rows {
        let (q, v, w) = (
            vector::<N>(row, "q"),
            vector::<N>(row, "v"),
            vector::<N>(row, "w"),
        );
        let posture = chain.posture(&q);
        cw_err = cw_err.max(rel(
            &chain.coriolis_mul(&posture, &v, &w),
            &vector(row, "Cw"),
        ));
        cv_err = cv_err.max(rel(
            &chain.coriolis_mul(&posture, &v, &v),
            &vector(row, "Cv"),
        ));
    }
    (cw_err, cv_err)
}

#[test]
fn coriolis_times_any_vector_is_pinocchios_coriolis_matrix_times_it() {
    let results = [
        ("planar3", worst::<3>(&PLANAR3)),
        ("ur5", worst::<6>(&UR5)),
        ("ur5_arm3", worst::<3>(&UR5_ARM3)),
        ("panda", worst::<7>(&PANDA)),
        ("so100", worst::<6>(&SO100)),
        ("so100_arm3", worst::<3>(&SO100_ARM3)),
    ];
    for (name, (cw, cv)) in results {
        eprintln!("{name}: C w {cw:.2e}, C q̇ {cv:.2e}");
        assert!(
            cv <= 1e-12,
            "{name}: C q̇ differs from Pinocchio's by {cv:e}"
        );
        assert!(
            cw <= 1e-12,
            "{name}: C w differs from Pinocchio's C by {cw:e}"
        );
    }
}
