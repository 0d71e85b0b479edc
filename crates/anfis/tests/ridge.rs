//! The consequent solvers against a dense reference: QR of the augmented [A; √λ I].

use fuzzymap_anfis::{RidgeSolver, RIDGE_LAMBDA};
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;

fn dense_reference(a: &[f64], y: &[f64], n: usize) -> Vec<f64> {
    let m = y.len();
    let mut aug = DMatrix::<f64>::zeros(m + n, n);
    let mut rhs = DVector::<f64>::zeros(m + n);
    for k in 0..m {
        for j in 0..n {
            aug[(k, j)] = a[k * n + j];
        }
        rhs[k] = y[k];
    }
    for j in 0..n {
        aug[(m + j, j)] = RIDGE_LAMBDA.sqrt();
    }
    let qr = aug.qr();
    let qty = qr.q().transpose() * rhs;
    let r = qr.r();
    let sol = r
        .solve_upper_triangular(&qty.rows(0, n).into_owned())
        .unwrap();
    sol.as_slice().to_vec()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn ridge_solve_equals_dense_reference(
        (n, extra) in (1usize..24, 0usize..40),
        seed in prop::collection::vec(-1.0f64..1.0, 64 * 64 + 64),
    ) {
        let m = n + extra;
        let a: Vec<f64> = seed[..m * n].to_vec();
        let y: Vec<f64> = seed[m * n..m * n + m].to_vec();
        let reference = dense_reference(&a, &y, n);
        let mut solver = RidgeSolver::new(n);
        let mut p = vec![0.0; n];
        solver.solve(&a, &y, &mut p).unwrap();
        let scale = reference.iter().fold(1.0f64, |s, v| s.max(v.abs()));
        for (x, r) in p.iter().zip(&reference) {
            prop_assert!((x - r).abs() <= 1e-9 * scale, "ridge {} vs {}", x, r);
        }
        // Solving again reuses the buffers and gives the same answer.
        let mut q = vec![0.0; n];
        solver.solve(&a, &y, &mut q).unwrap();
        prop_assert_eq!(&p, &q);
        // MATLAB's recursive estimate solves the same problem (less accurately).
        solver.solve_recursive(&a, &y, &mut q).unwrap();
        for (x, r) in q.iter().zip(&reference) {
            prop_assert!((x - r).abs() <= 1e-5 * scale, "recursive {} vs {}", x, r);
        }
    }
}

/// Underdetermined and rank-deficient problems are still solved (the ridge makes them
/// well posed): the minimum-norm-like ridge solution.
#[test]
fn rank_deficient_problem_is_solved() {
    let a = [1.0, 1.0, 2.0, 2.0, 3.0, 3.0]; // two identical columns
    let y = [1.0, 2.0, 3.0];
    let mut p = [0.0; 2];
    RidgeSolver::new(2).solve(&a, &y, &mut p).unwrap();
    let reference = dense_reference(&a, &y, 2);
    assert!((p[0] - reference[0]).abs() < 1e-9 && (p[1] - reference[1]).abs() < 1e-9);
    assert!((p[0] - 0.5).abs() < 1e-6 && (p[1] - 0.5).abs() < 1e-6);
}
