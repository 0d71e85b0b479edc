//! Every quantity against Pinocchio 4.1 on the 200 states of each arm (tests/data/README.md):
//! τ, B, C q̇ + g, g, tool placement, J, J̇ q̇ to 1e-12 relative to the quantity's largest
//! reference entry (absolute 1e-12 where that is below 1).

use std::collections::HashMap;

use crate::common::{vector, Case, PANDA, PLANAR3, SO100, SO100_ARM3, UR5, UR5_ARM3};

/// Largest |ours − reference| / max(1, ‖reference‖∞) over one quantity.
fn rel_error(ours: &[f64], reference: &[f64]) -> f64 {
    let scale = reference.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
    ours.iter()
        .zip(reference)
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()))
        / scale
}

const TOLERANCE: f64 = 1e-12;

fn check<const N: usize>(case: &Case) -> HashMap<&'static str, f64> {
    let chain = case.chain::<f64, N>().chain;
    let rows = case.rows();
    assert_eq!(rows.len(), 200, "{}: 200 states", case.name);
    let mut worst: HashMap<&'static str, f64> = HashMap::new();
    let mut record = |what: &'static str, ours: &[f64], reference: &[f64]| {
        let e = rel_error(ours, reference);
        let w = worst.entry(what).or_insert(0.0);
        *w = w.max(e);
    };
    for row in &rows {
        let q: [f64; N] = vector(row, "q");
        let v: [f64; N] = vector(row, "v");
        let a: [f64; N] = vector(row, "a");
        record(
            "tau",
            &chain.inverse_dynamics(&q, &v, &a),
            &vector::<N>(row, "tau"),
        );
        record(
            "nle",
            &chain.nonlinear_effects(&q, &v),
            &vector::<N>(row, "nle"),
        );
        record("g", &chain.gravity_torque(&q), &vector::<N>(row, "g"));
        let b = chain.mass_matrix(&q);
        let (mut ours, mut reference) = (Vec::new(), Vec::new());
        for i in 0..N {
            for j in i..N {
                ours.push(b[i][j]);
                reference.push(row[&format!("M{i}{j}")]);
                assert_eq!(b[i][j].to_bits(), b[j][i].to_bits(), "B symmetric");
            }
        }
        record("M", &ours, &reference);
        let (tool, jac) = chain.forward_kinematics_and_jacobian(&q);
        let p_ref = [row["px"], row["py"], row["pz"]];
        record("p", &tool.translation, &p_ref);
        let r: Vec<f64> = tool.rotation.iter().flatten().copied().collect();
        let r_ref: Vec<f64> = (0..9)
            .map(|k| row[&format!("R{}{}", k / 3, k % 3)])
            .collect();
        record("R", &r, &r_ref);
        let j: Vec<f64> = jac.iter().flatten().copied().collect();
        let j_ref: Vec<f64> = (0..6 * N)
            .map(|k| row[&format!("J{}{}", k / N, k % N)])
            .collect();
        record("J", &j, &j_ref);
        assert_eq!(chain.jacobian(&q), jac);
        assert_eq!(chain.forward_kinematics(&q), tool);
        record(
            "Jdv",
            &chain.jacobian_dot_qd(&q, &v),
            &vector::<6>(row, "Jdv"),
        );
    }
    let mut report: Vec<_> = worst.iter().collect();
    report.sort_by(|a, b| a.0.cmp(b.0));
    println!(
        "{}: largest relative deviation per quantity {report:?}",
        case.name
    );
    for (what, e) in &worst {
        assert!(
            *e <= TOLERANCE,
            "{}: {what} deviates by {e:e} > {TOLERANCE:e}",
            case.name
        );
    }
    worst
}

#[test]
fn planar3_matches_pinocchio() {
    check::<3>(&PLANAR3);
}

#[test]
fn ur5_matches_pinocchio() {
    check::<6>(&UR5);
}

#[test]
fn ur5_wrist_locked_matches_pinocchio() {
    check::<3>(&UR5_ARM3);
}

#[test]
fn panda_fingers_locked_matches_pinocchio() {
    check::<7>(&PANDA);
}

#[test]
fn so100_matches_pinocchio() {
    check::<6>(&SO100);
}

#[test]
fn so100_wrist_locked_matches_pinocchio() {
    check::<3>(&SO100_ARM3);
}
