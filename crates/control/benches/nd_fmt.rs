//! One step of the n-joint PD+FMT (`nd::PdFmt`, structured maps trained by
//! `fuzzymap_mapping::nd` over the joint box around the samples, as `examples/nd_fmt_load.rs`
//! trains them) beside PD+MBT (`nd::PdMbt`), f64, per arm: groups `nd_fmt_planar3`,
//! `nd_fmt_ur5_position`, `nd_fmt_ur5_pose`, functions `mbt` (exact g where gravity acts),
//! `fmt` (maps of Jᵀ and B J⁻¹, exact g) and `fmt_mapped_g` (g mapped too). 3 triangular MFs per
//! input with linear outputs on the 3-joint arms, 2 with constant outputs on the 6-joint UR5
//! (the example's settings; its counted operations are the same steps').
//!
//! `cargo bench -p fuzzymap-control --bench nd_fmt -- --warm-up-time 1 --measurement-time 2`

#[path = "../examples/support/fmt_config.rs"]
mod fmt_config;
#[path = "../examples/support/nd_arms.rs"]
#[allow(dead_code)] // `cast` is the example's (Counted states), not the bench's.
mod nd_arms;
#[path = "support/step.rs"]
mod step;

use criterion::{criterion_main, Criterion};
use fuzzymap_control::nd::{self, MappedGravity};
use fuzzymap_control::Gains;
use fuzzymap_manipulator::{Manipulator, TaskChain};
use fuzzymap_mapping::nd::{train_nd_maps, NdModel};
use fuzzymap_mapping::OutputType;
use step::{bench_law, Sample};

fn bench_arm<const N: usize>(
    c: &mut Criterion,
    group: &str,
    arm: TaskChain<f64, N, N>,
    samples: &[Sample<N>],
    mfs: usize,
    output: OutputType,
) where
    TaskChain<f64, N, N>: NdModel,
{
    let states: Vec<Vec<f64>> = samples.iter().map(|(x, _)| x.q.to_vec()).collect();
    let gravity = Manipulator::has_gravity(&arm);
    let config = fmt_config::fmt_config::<N>(&states, gravity, mfs, output).unwrap();
    let trained = train_nd_maps(&arm, &config, &states, &()).unwrap();
    let maps = trained.maps.to_fmt_maps::<f64, N>().unwrap();
    let gains = Gains::mbt_table2();
    if gravity {
        let mbt = nd::PdMbt::with_exact_gravity(arm.clone(), gains).unwrap();
        bench_law(c, group, "mbt", mbt, samples);
        let fmt = nd::PdFmt::with_exact_gravity(arm.clone(), gains, maps.clone()).unwrap();
        bench_law(c, group, "fmt", fmt, samples);
        let g = trained.maps.to_gravity_map::<f64, N>().unwrap().unwrap();
        let fmt = nd::PdFmt::with_gravity(arm, gains, maps, MappedGravity(g)).unwrap();
        bench_law(c, group, "fmt_mapped_g", fmt, samples);
    } else {
        bench_law(
            c,
            group,
            "mbt",
            nd::PdMbt::new(arm.clone(), gains).unwrap(),
            samples,
        );
        bench_law(
            c,
            group,
            "fmt",
            nd::PdFmt::new(arm, gains, maps).unwrap(),
            samples,
        );
    }
}

fn laws(c: &mut Criterion) {
    let n = 200;
    let p3 = nd_arms::planar3::<f64>();
    let s = nd_arms::samples(&p3, nd_arms::PLANAR3_Q0, n);
    bench_arm(c, "nd_fmt_planar3", p3, &s, 3, OutputType::Linear);
    let u3 = nd_arms::ur5_position::<f64>();
    let s = nd_arms::samples(&u3, nd_arms::UR5_ARM3_Q0, n);
    bench_arm(c, "nd_fmt_ur5_position", u3, &s, 3, OutputType::Linear);
    let u6 = nd_arms::ur5_pose::<f64>();
    let s = nd_arms::samples(&u6, nd_arms::UR5_Q0, n);
    bench_arm(c, "nd_fmt_ur5_pose", u6, &s, 2, OutputType::Constant);
}

/// The group (what `criterion_group!` would generate, written out so that it has docs).
fn benches() {
    let mut c = Criterion::default().configure_from_args();
    laws(&mut c);
}
criterion_main!(benches);
