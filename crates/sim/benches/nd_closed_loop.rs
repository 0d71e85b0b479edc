//! A 20 s closed loop of a 3-joint arm (issue 14 goal: ≤ 50 ms): PD+MBT (Eq. 10) on the planar
//! 3-link arm of `experiments/planar3.toml` (its URDF, task (x, y, φ), the circle of that file,
//! 1 kHz zero-order hold), and PD+MBT + exact g on the UR5 with the wrist locked
//! (`experiments/ur5-position.toml`), each with 1 RK4 substep per period (the experiments'
//! setting: 20,001 controller steps, 20,000 RK4 steps = 80,000 forward dynamics) and with 10
//! (800,000 forward dynamics), no log.

use criterion::{criterion_main, Criterion};
use fuzzymap_chain::{ChainSpec, UrdfChain};
use fuzzymap_control::{nd, Gains};
use fuzzymap_manipulator::{TaskChain, TaskKind};
use fuzzymap_sim::{start_on, NdConfig, NdSimulator, TaskCircle};

const PLANAR3: &str = include_str!("../../../experiments/urdf/planar3.urdf");
const UR5: &str = include_str!("../../../experiments/urdf/ur5_robot.urdf");

fn config(substeps: usize) -> NdConfig {
    NdConfig {
        control_rate_hz: 1000.0,
        substeps,
        duration_s: 20.0,
        error_bound_m: 0.1,
        position_coordinates: 3,
        exclude_start_s: 0.5,
    }
}

fn planar3() -> (TaskChain<f64, 3, 3>, TaskCircle<3>, [f64; 3]) {
    let chain =
        UrdfChain::<f64, 3>::from_str_named(PLANAR3, "planar3.urdf", &ChainSpec::new("tool"))
            .unwrap()
            .chain;
    let model = TaskChain::new(chain, TaskKind::Planar).unwrap();
    let circle = TaskCircle::new(
        [0.30, 0.30, 1.8],
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        0.08,
        4.0,
        0.0,
        20.0,
    )
    .unwrap();
    (model, circle, [0.0, 1.0, 1.0])
}

fn ur5() -> (TaskChain<f64, 3, 3>, TaskCircle<3>, [f64; 3]) {
    let spec = ChainSpec::new("tool0")
        .lock("wrist_1_joint", 0.0)
        .lock("wrist_2_joint", 0.0)
        .lock("wrist_3_joint", 0.0);
    let chain = UrdfChain::<f64, 3>::from_str_named(UR5, "ur5_robot.urdf", &spec)
        .unwrap()
        .chain;
    let model = TaskChain::new(chain, TaskKind::Position).unwrap();
    let circle = TaskCircle::new(
        [0.45, 0.19145, 0.30],
        [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
        0.10,
        5.0,
        0.0,
        20.0,
    )
    .unwrap();
    (model, circle, [0.0, -1.2, 1.8])
}

fn closed_loop(c: &mut Criterion) {
    let mut g = c.benchmark_group("nd_closed_loop");
    g.sample_size(10);
    // The experiments' PD+MBT gains (kd = 20 N s/m on planar3, whose φ row has a small task
    // inertia; 200 N s/m on the UR5).
    for (name, (model, circle, guess), gravity, kd) in [
        ("planar3", planar3(), false, 20.0),
        ("ur5_arm3", ur5(), true, 200.0),
    ] {
        let start = start_on(&model, &circle, &guess).unwrap();
        let gains = Gains { kp: 100.0, kd };
        for substeps in [10, 1] {
            let sim = NdSimulator::new(model.clone(), config(substeps)).unwrap();
            g.bench_function(format!("{name}_pd_mbt_20s_{substeps}_substeps"), |b| {
                b.iter(|| {
                    let term = if gravity {
                        nd::GravityCompensation::Exact
                    } else {
                        nd::GravityCompensation::None
                    };
                    let mut law: nd::PdMbt<_, f64, 3, nd::GravityCompensation> =
                        nd::PdMbt::with_gravity(model.clone(), gains, term).unwrap();
                    sim.run(&mut law, &circle, start, &mut ()).unwrap().metrics
                })
            });
        }
    }
    g.finish();
}

mod group {
    #![allow(missing_docs)]
    criterion::criterion_group!(benches, super::closed_loop);
}
criterion_main!(group::benches);
