//! A 20 s closed-loop run of PD+MBT on Eq. 19 (1 kHz, 10 RK4 substeps: 20,001 controller
//! steps, 200,000 RK4 steps, no log), one RK4 step of the paper's plant (compared with
//! MuJoCo's `mj_step` by `crates/sim/scripts/mujoco_step_speed.py`) and ten RK4 steps as one
//! control period of a run takes them.

use criterion::{black_box, criterion_main, Criterion};
use fuzzymap_arm::{Arm, ArmParams};
use fuzzymap_control::{Gains, JointState, PdMbt};
use fuzzymap_sim::{Eq19, Plant, SimConfig, Simulator};

fn closed_loop(c: &mut Criterion) {
    let arm = Arm::new(ArmParams::table1()).unwrap();
    let sim = Simulator::new(
        SimConfig::default(),
        Plant::new(ArmParams::table1()).unwrap(),
    )
    .unwrap();
    let traj = Eq19::paper();
    let mut g = c.benchmark_group("closed_loop");
    g.sample_size(10);
    g.bench_function("pd_mbt_eq19_20s", |b| {
        b.iter(|| {
            let mut mbt = PdMbt::new(arm, Gains::mbt_table2()).unwrap();
            sim.run(&mut mbt, &traj, &mut ()).unwrap().metrics
        })
    });
    g.finish();
}

/// One RK4 step (1e-4 s) under a constant torque from q0 = IK(p_d(0)), the state carried from
/// step to step (as in a run).
fn rk4_step(c: &mut Criterion) {
    let plant = Plant::new(ArmParams::table1()).unwrap();
    let start = JointState {
        q: [-0.501598, 1.352261],
        qd: [0.0, 0.0],
    };
    let mut g = c.benchmark_group("plant");
    g.bench_function("rk4_step", |b| {
        let mut s = start;
        let mut n = 0_u32;
        b.iter(|| {
            n += 1;
            if n == 100_000 {
                (s, n) = (start, 0);
            }
            s = plant
                .rk4_step(black_box(&s), black_box([2.0, 1.0]), 1e-4)
                .unwrap();
        })
    });
    // Ten steps as a control period runs them (`Plant::rk4_steps`: one `sin_cos`, at the first
    // step's q2, for the stages of all ten).
    g.bench_function("rk4_steps_x10", |b| {
        let mut s = start;
        let mut n = 0_u32;
        b.iter(|| {
            n += 1;
            if n == 10_000 {
                (s, n) = (start, 0);
            }
            s = plant
                .rk4_steps(black_box(&s), 10, 1e-4, || black_box([2.0, 1.0]))
                .unwrap();
        })
    });
    g.finish();
}

mod group {
    #![allow(missing_docs)]
    criterion::criterion_group!(benches, super::closed_loop, super::rk4_step);
}
criterion_main!(group::benches);
