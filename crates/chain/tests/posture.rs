//! The per-posture terms of issue 14 (J at a posture, J̇ v, B v, C v, g): against Pinocchio 4.1
//! (tool placement, J, J̇ q̇) on the 200 states of each arm, and by properties (C q̇ = the
//! RNEA's Coriolis torque, Ḃ − 2C skew-symmetric with Ḃ by central differences, J̇ v by central
//! differences of J, B v = B·v, g = gravity_torque, C(q, a) b = C(q, b) a).

use fuzzymap_chain::Chain;

use crate::common::{vector, Case, PANDA, PLANAR3, SO100, SO100_ARM3, UR5, UR5_ARM3};

/// Largest |ours − reference| / max(1, ‖reference‖∞).
fn rel_error(ours: &[f64], reference: &[f64]) -> f64 {
    let scale = reference.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
    ours.iter()
        .zip(reference)
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()))
        / scale
}

fn axpy<const N: usize>(q: &[f64; N], h: f64, d: &[f64; N]) -> [f64; N] {
    core::array::from_fn(|i| q[i] + h * d[i])
}

fn mat_vec<const N: usize, const M: usize>(a: &[[f64; N]; M], v: &[f64; N]) -> [f64; M] {
    core::array::from_fn(|i| (0..N).map(|k| a[i][k] * v[k]).sum())
}

/// Central difference step, rad.
const H: f64 = 1e-6;

/// The worst deviation of each checked quantity over the case's states.
fn check<const N: usize>(case: &Case) -> [f64; 9] {
    let chain: Chain<f64, N> = case.chain::<f64, N>().chain;
    let mut worst = [0.0_f64; 9];
    let mut record = |k: usize, e: f64| worst[k] = worst[k].max(e);
    for row in &case.rows() {
        let q: [f64; N] = vector(row, "q");
        let qd: [f64; N] = vector(row, "v");
        let v: [f64; N] = vector(row, "a");
        let posture = chain.posture(&q);
        record(
            0,
            rel_error(
                &posture.tool.translation,
                &[row["px"], row["py"], row["pz"]],
            ),
        );
        let j = chain.jacobian_at(&posture);
        let j_ref: Vec<f64> = (0..6 * N)
            .map(|k| row[&format!("J{}{}", k / N, k % N)])
            .collect();
        record(1, rel_error(&j.concat(), &j_ref));
        let drift = chain.jacobian_dot_mul(&posture, &qd, &qd);
        record(2, rel_error(&drift, &vector::<6>(row, "Jdv")));
        // J̇ v by central differences of J along q̇.
        let (jp, jm) = (
            chain.jacobian(&axpy(&q, H, &qd)),
            chain.jacobian(&axpy(&q, -H, &qd)),
        );
        let fd: [f64; 6] = core::array::from_fn(|r| {
            (0..N)
                .map(|k| (jp[r][k] - jm[r][k]) / (2.0 * H) * v[k])
                .sum()
        });
        record(
            3,
            rel_error(&chain.jacobian_dot_mul(&posture, &qd, &v), &fd),
        );
        record(
            4,
            rel_error(
                &chain.coriolis_mul(&posture, &qd, &qd),
                &chain.coriolis(&q, &qd),
            ),
        );
        record(5, skew_residual(&chain, &q, &qd));
        record(
            6,
            rel_error(
                &chain.mass_matrix_mul(&posture, &v),
                &mat_vec(&chain.mass_matrix(&q), &v),
            ),
        );
        record(
            7,
            rel_error(&chain.gravity_at(&posture), &chain.gravity_torque(&q)),
        );
        // Christoffel symbols are symmetric in their last two indices: C(q, a) b = C(q, b) a.
        let (cv, vc) = (
            chain.coriolis_mul(&posture, &qd, &v),
            chain.coriolis_mul(&posture, &v, &qd),
        );
        record(8, rel_error(&cv, &vc));
    }
    worst
}

/// max |(Ḃ − 2C) + (Ḃ − 2C)ᵀ| / max(1, max |Ḃ|), Ḃ by central differences along q̇ and C's
/// columns C e_k from `coriolis_mul`.
fn skew_residual<const N: usize>(chain: &Chain<f64, N>, q: &[f64; N], qd: &[f64; N]) -> f64 {
    let posture = chain.posture(q);
    let (bp, bm) = (
        chain.mass_matrix(&axpy(q, H, qd)),
        chain.mass_matrix(&axpy(q, -H, qd)),
    );
    // Column k of C is C e_k.
    let columns: [[f64; N]; N] = core::array::from_fn(|k| {
        let e: [f64; N] = core::array::from_fn(|i| if i == k { 1.0 } else { 0.0 });
        chain.coriolis_mul(&posture, qd, &e)
    });
    let c = |i: usize, k: usize| columns[k][i];
    let bdot = |a: usize, b: usize| (bp[a][b] - bm[a][b]) / (2.0 * H);
    let (mut worst, mut scale) = (0.0_f64, 1.0_f64);
    for (i, k) in (0..N).flat_map(|i| (0..N).map(move |k| (i, k))) {
        let n_ik = bdot(i, k) - 2.0 * c(i, k);
        let n_ki = bdot(k, i) - 2.0 * c(k, i);
        worst = worst.max((n_ik + n_ki).abs());
        scale = scale.max(bdot(i, k).abs());
    }
    worst / scale
}

/// Tolerances: 1e-12 against Pinocchio and for exact identities, 1e-7 where a central
/// difference (step 1e-6, error O(h²) plus rounding O(ε/h); worst seen 1.9e-9) is the reference.
const EXACT: f64 = 1e-12;
const DIFFERENCE: f64 = 1e-8;

fn assert_case<const N: usize>(case: &Case) {
    let w = check::<N>(case);
    let names = [
        "p",
        "J",
        "Jdot qd",
        "Jdot v (fd)",
        "C qd",
        "Bdot - 2C skew (fd)",
        "B v",
        "g",
        "C(q, a) b = C(q, b) a",
    ];
    for (k, name) in names.iter().enumerate() {
        let tol = if k == 3 || k == 5 { DIFFERENCE } else { EXACT };
        assert!(
            w[k] <= tol,
            "{}: {name} deviates by {:e} > {tol:e}",
            case.name,
            w[k]
        );
    }
}

#[test]
fn planar3() {
    assert_case::<3>(&PLANAR3);
}
#[test]
fn ur5() {
    assert_case::<6>(&UR5);
}
#[test]
fn ur5_arm3() {
    assert_case::<3>(&UR5_ARM3);
}
#[test]
fn panda() {
    assert_case::<7>(&PANDA);
}
#[test]
fn so100() {
    assert_case::<6>(&SO100);
}
#[test]
fn so100_arm3() {
    assert_case::<3>(&SO100_ARM3);
}
