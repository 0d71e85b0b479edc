//! Table 1 arm against Pinocchio 4.1 (`tests/data/dynamics.csv`, 200 random states): B, C q̇,
//! q̈, x, y and J within 1e-12.

use fuzzymap_arm::{Arm, ArmParams};

const DATA: &str = include_str!("data/dynamics.csv");

struct Row {
    q: [f64; 2],
    qd: [f64; 2],
    tau: [f64; 2],
    qdd: [f64; 2],
    b: [f64; 4],
    cqd: [f64; 2],
    p: [f64; 2],
    j: [f64; 4],
}

fn rows() -> Vec<Row> {
    let mut lines = DATA
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty());
    let header = lines.next().unwrap();
    assert_eq!(
        header,
        "q1,q2,qd1,qd2,tau1,tau2,qdd1,qdd2,B11,B12,B21,B22,Cqd1,Cqd2,x,y,J11,J12,J21,J22"
    );
    lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|s| s.trim().parse().unwrap()).collect();
            assert_eq!(v.len(), 20);
            Row {
                q: [v[0], v[1]],
                qd: [v[2], v[3]],
                tau: [v[4], v[5]],
                qdd: [v[6], v[7]],
                b: [v[8], v[9], v[10], v[11]],
                cqd: [v[12], v[13]],
                p: [v[14], v[15]],
                j: [v[16], v[17], v[18], v[19]],
            }
        })
        .collect()
}

fn close(a: f64, b: f64, what: &str, i: usize, worst: &mut f64) {
    assert!(
        (a - b).abs() <= 1e-12,
        "row {i} {what}: {a} vs Pinocchio {b}"
    );
    *worst = worst.max((a - b).abs());
}

#[test]
fn table1_arm_matches_pinocchio() {
    let arm = Arm::new(ArmParams::table1()).unwrap();
    let rows = rows();
    assert_eq!(rows.len(), 200);
    let mut worst: f64 = 0.0;
    for (i, r) in rows.iter().enumerate() {
        let b = arm.mass_matrix(r.q);
        let cqd = arm.coriolis(r.q, r.qd).mul_vec(r.qd);
        let qdd = arm.forward_dynamics(r.q, r.qd, r.tau).unwrap();
        let p = arm.forward_kinematics(r.q);
        let j = arm.jacobian(r.q);
        for k in 0..4 {
            close(b.at(k / 2, k % 2), r.b[k], "B", i, &mut worst);
            close(j.at(k / 2, k % 2), r.j[k], "J", i, &mut worst);
        }
        for k in 0..2 {
            close(cqd[k], r.cqd[k], "C qd", i, &mut worst);
            close(qdd[k], r.qdd[k], "qdd", i, &mut worst);
            close(p[k], r.p[k], "p", i, &mut worst);
        }
    }
    eprintln!("largest deviation from Pinocchio: {worst:e}");
}

#[test]
fn derived_constants_of_table1() {
    // spec/experiment.md: h = 0.78425, a2 = 0.841142, a1 = 3.1673756, B22 = 1.341142 kg m².
    let arm = Arm::new(ArmParams::table1()).unwrap();
    let half_pi = core::f64::consts::FRAC_PI_2;
    let b = arm.mass_matrix([0.0, half_pi]); // cos q2 = 0: B = [[a1, a2], [a2, B22]]
    assert!((arm.h() - 0.78425).abs() < 1e-12);
    assert!((b.at(0, 0) - 3.1673756).abs() < 1e-12);
    assert!((b.at(0, 1) - 0.841142).abs() < 1e-12);
    assert!((b.at(1, 1) - 1.341142).abs() < 1e-12);
}

#[test]
fn start_posture_of_the_paper_trajectory() {
    // spec/experiment.md: the rest state at the IK of p_d(0) = 0.39 (cos 10°, sin 10°) m on the
    // q2 > 0 branch is q0 = (−0.501598, 1.352261) rad.
    let arm = Arm::new(ArmParams::table1()).unwrap();
    let phi = core::f64::consts::PI / 18.0;
    let q0 = arm
        .inverse_kinematics(
            [0.39 * phi.cos(), 0.39 * phi.sin()],
            fuzzymap_arm::Elbow::Positive,
        )
        .unwrap();
    assert!((q0[0] + 0.501598).abs() < 1e-6, "{q0:?}");
    assert!((q0[1] - 1.352261).abs() < 1e-6, "{q0:?}");
}
