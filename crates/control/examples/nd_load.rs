//! Counted operations per step (the `Counted` scalar of fuzzymap-real) of each n-joint law on
//! the SCARA (Table 1, N = 2), planar3 (x, y, φ), the UR5 with the wrist locked (position) and
//! the 6-joint UR5 (pose): a Markdown table, mean over 200 states per arm (issue 14 item 6).
//!
//! `cargo run --release -p fuzzymap-control --example nd_load`

#[path = "support/nd_arms.rs"]
mod nd_arms;

use fuzzymap_arm::{Arm, ArmParams};
use fuzzymap_control::{nd, Controller, Gains, JointState, TaskReference};
use fuzzymap_manipulator::{Manipulator, TaskChain};
use fuzzymap_real::{Counted, OpCounts};

type Sample<const N: usize> = (JointState<f64, N>, TaskReference<f64, N>);

/// Mean counts of one law over the samples (torque errors are a bug here: states are regular).
fn mean_counts<const N: usize>(
    law: &mut dyn Controller<Counted, N, N>,
    samples: &[Sample<N>],
) -> [f64; 7] {
    let mut sum = [0u64; 7];
    for s in samples {
        let (x, r) = nd_arms::cast::<Counted, N>(s);
        OpCounts::reset();
        law.torque(Counted(0.0), &x, &r).expect("regular state");
        let c = OpCounts::read();
        let row = [
            c.additions,
            c.multiplications,
            c.divisions,
            c.sqrts,
            c.transcendentals,
            c.comparisons,
            c.flops(),
        ];
        for (a, b) in sum.iter_mut().zip(row) {
            *a += b;
        }
    }
    sum.map(|v| v as f64 / samples.len() as f64)
}

fn print_row(arm: &str, law: &str, c: [f64; 7]) {
    let cells: Vec<String> = c.iter().map(|v| format!("{v:.0}")).collect();
    println!("| {arm} | {law} | {} |", cells.join(" | "));
}

/// The four laws on one arm (R = Counted), gravity exact where it acts.
fn arm_rows<A: Manipulator<Counted, N, N> + Clone, const N: usize>(
    name: &str,
    arm: A,
    samples: &[Sample<N>],
) {
    let (pd_gains, gains) = (Gains::pd_table2(), Gains::mbt_table2());
    let gravity = arm.has_gravity();
    let g = if gravity { " + g" } else { "" };
    let rows: [(String, Box<dyn Controller<Counted, N, N>>); 3] = if gravity {
        [
            (
                format!("PD{g}"),
                Box::new(nd::Pd::with_exact_gravity(arm.clone(), pd_gains).unwrap()),
            ),
            (
                format!("PD+MBT{g}"),
                Box::new(nd::PdMbt::with_exact_gravity(arm.clone(), gains).unwrap()),
            ),
            (
                format!("full{g}"),
                Box::new(nd::FullModel::with_exact_gravity(arm, gains).unwrap()),
            ),
        ]
    } else {
        [
            (
                "PD".into(),
                Box::new(nd::Pd::new(arm.clone(), pd_gains).unwrap()),
            ),
            (
                "PD+MBT".into(),
                Box::new(nd::PdMbt::new(arm.clone(), gains).unwrap()),
            ),
            (
                "full".into(),
                Box::new(nd::FullModel::new(arm, gains).unwrap()),
            ),
        ]
    };
    for (law, mut c) in rows {
        print_row(name, &law, mean_counts(c.as_mut(), samples));
    }
}

fn scara_samples(n: usize) -> Vec<Sample<2>> {
    // The SCARA's states: a planar3-style joint sine around (0.3, 1.2) rad.
    let arm = Arm::new(ArmParams::table1()).unwrap();
    (0..n)
        .map(|k| {
            let t = 10.0 * k as f64 / n as f64;
            let q = [
                0.3 + 0.2 * (2.0 * t).sin(),
                1.2 + 0.2 * (2.0 * t + 1.0).sin(),
            ];
            let qd = [0.4 * (2.0 * t).cos(), 0.4 * (2.0 * t + 1.0).cos()];
            let p = arm.forward_kinematics(q);
            let v = arm.task_velocity(q, qd);
            let x = JointState {
                q: [q[0] + 5e-3, q[1] - 5e-3],
                qd,
            };
            (
                x,
                TaskReference {
                    p,
                    v,
                    a: [0.1, -0.2],
                },
            )
        })
        .collect()
}

fn main() {
    let n = 200;
    println!("| arm | law | add | mul | div | sqrt | trans | cmp | flops (add + mul) |");
    println!("|---|---|---:|---:|---:|---:|---:|---:|---:|");
    let scara = Arm::new(ArmParams::table1().cast::<Counted>()).unwrap();
    arm_rows("SCARA (N = 2)", scara, &scara_samples(n));
    let p3: TaskChain<f64, 3, 3> = nd_arms::planar3();
    let s = nd_arms::samples(&p3, nd_arms::PLANAR3_Q0, n);
    arm_rows("planar3 (x, y, φ)", nd_arms::planar3::<Counted>(), &s);
    let u3: TaskChain<f64, 3, 3> = nd_arms::ur5_position();
    let s = nd_arms::samples(&u3, nd_arms::UR5_ARM3_Q0, n);
    arm_rows(
        "UR5 position (3 joints)",
        nd_arms::ur5_position::<Counted>(),
        &s,
    );
    let u6: TaskChain<f64, 6, 6> = nd_arms::ur5_pose();
    let s = nd_arms::samples(&u6, nd_arms::UR5_Q0, n);
    arm_rows("UR5 pose (6 joints)", nd_arms::ur5_pose::<Counted>(), &s);
}
