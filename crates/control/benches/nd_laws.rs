//! One step of each n-joint law (nd::Pd, nd::PdMbt, nd::FullModel; f64, gravity exact where it
//! acts) per arm: one criterion group per arm (`nd_scara`, `nd_planar3`, `nd_ur5_position`,
//! `nd_ur5_pose`), functions `pd`, `mbt`, `full`. Each iteration is one step at the next of 256
//! states near a joint-space sine (examples/support/nd_arms.rs); monomorphic calls.
//! Counted operations of the same steps: `cargo run --release -p fuzzymap-control --example
//! nd_load`.
//!
//! `cargo bench -p fuzzymap-control --bench nd_laws -- --warm-up-time 1 --measurement-time 2`

#[path = "../examples/support/nd_arms.rs"]
#[allow(dead_code)] // `cast` is the example's (Counted states), not the bench's.
mod nd_arms;
#[path = "support/step.rs"]
mod step;

use criterion::{criterion_main, Criterion};
use fuzzymap_arm::{Arm, ArmParams};
use fuzzymap_control::{nd, Gains, JointState, TaskReference};
use fuzzymap_manipulator::Manipulator;
use step::{bench_law, Sample};

fn bench_arm<A: Manipulator<f64, N, N> + Clone, const N: usize>(
    c: &mut Criterion,
    group: &str,
    arm: A,
    samples: &[Sample<N>],
) {
    let (pd, mbt) = (Gains::pd_table2(), Gains::mbt_table2());
    if arm.has_gravity() {
        let law = nd::Pd::with_exact_gravity(arm.clone(), pd).unwrap();
        bench_law(c, group, "pd", law, samples);
        let law = nd::PdMbt::with_exact_gravity(arm.clone(), mbt).unwrap();
        bench_law(c, group, "mbt", law, samples);
        let law = nd::FullModel::with_exact_gravity(arm, mbt).unwrap();
        bench_law(c, group, "full", law, samples);
    } else {
        bench_law(
            c,
            group,
            "pd",
            nd::Pd::new(arm.clone(), pd).unwrap(),
            samples,
        );
        bench_law(
            c,
            group,
            "mbt",
            nd::PdMbt::new(arm.clone(), mbt).unwrap(),
            samples,
        );
        bench_law(
            c,
            group,
            "full",
            nd::FullModel::new(arm, mbt).unwrap(),
            samples,
        );
    }
}

fn scara_samples(arm: &Arm<f64>, n: usize) -> Vec<Sample<2>> {
    (0..n)
        .map(|k| {
            let t = 10.0 * k as f64 / n as f64;
            let q = [
                0.3 + 0.2 * (2.0 * t).sin(),
                1.2 + 0.2 * (2.0 * t + 1.0).sin(),
            ];
            let qd = [0.4 * (2.0 * t).cos(), 0.4 * (2.0 * t + 1.0).cos()];
            let reference = TaskReference {
                p: arm.forward_kinematics(q),
                v: arm.task_velocity(q, qd),
                a: [0.1, -0.2],
            };
            let x = JointState {
                q: [q[0] + 5e-3, q[1] - 5e-3],
                qd,
            };
            (x, reference)
        })
        .collect()
}

fn laws(c: &mut Criterion) {
    let n = 256;
    let scara = Arm::new(ArmParams::table1()).unwrap();
    bench_arm(c, "nd_scara", scara, &scara_samples(&scara, n));
    let p3 = nd_arms::planar3::<f64>();
    let s = nd_arms::samples(&p3, nd_arms::PLANAR3_Q0, n);
    bench_arm(c, "nd_planar3", p3, &s);
    let u3 = nd_arms::ur5_position::<f64>();
    let s = nd_arms::samples(&u3, nd_arms::UR5_ARM3_Q0, n);
    bench_arm(c, "nd_ur5_position", u3, &s);
    let u6 = nd_arms::ur5_pose::<f64>();
    let s = nd_arms::samples(&u6, nd_arms::UR5_Q0, n);
    bench_arm(c, "nd_ur5_pose", u6, &s);
}

/// The group (what `criterion_group!` would generate, written out so that it has docs).
fn benches() {
    let mut c = Criterion::default().configure_from_args();
    laws(&mut c);
}
criterion_main!(benches);
