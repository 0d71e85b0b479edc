//! A 20 s closed-loop run of PD+MBT on Eq. 19 (1 kHz, 10 RK4 substeps).

use criterion::{criterion_main, Criterion};
use fuzzymap_arm::{Arm, ArmParams};
use fuzzymap_control::{Gains, PdMbt};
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

mod group {
    #![allow(missing_docs)]
    criterion::criterion_group!(benches, super::closed_loop);
}
criterion_main!(group::benches);
