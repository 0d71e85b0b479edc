//! Per-call cost of RNEA, CRBA and FK + J for each reference arm (f64), on the 200 states of
//! the Pinocchio vectors (tests/data). `scripts/pinocchio_bench.py` times Pinocchio on the
//! same states. Each iteration runs all 200 states: divide the time by 200 for one call
//! (the throughput line gives calls per second).

#![allow(missing_docs)] // criterion's macros generate undocumented functions

use core::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};

#[allow(dead_code, unreachable_pub)]
#[path = "../tests/common.rs"]
mod common;

use common::{vector, Case, PANDA, PLANAR3, SO100, SO100_ARM3, UR5, UR5_ARM3};

type States<const N: usize> = Vec<([f64; N], [f64; N], [f64; N])>;

fn bench_arm<const N: usize>(c: &mut Criterion, case: &Case) {
    let chain = case.chain::<f64, N>().chain;
    let states: States<N> = case
        .rows()
        .iter()
        .map(|r| (vector(r, "q"), vector(r, "v"), vector(r, "a")))
        .collect();
    let mut group = c.benchmark_group(case.name);
    group.throughput(Throughput::Elements(states.len() as u64));
    group.bench_function("rnea", |b| {
        b.iter(|| {
            for (q, v, a) in &states {
                black_box(chain.inverse_dynamics(black_box(q), black_box(v), black_box(a)));
            }
        })
    });
    group.bench_function("crba", |b| {
        b.iter(|| {
            for (q, _, _) in &states {
                black_box(chain.mass_matrix(black_box(q)));
            }
        })
    });
    group.bench_function("fk_jacobian", |b| {
        b.iter(|| {
            for (q, _, _) in &states {
                black_box(chain.forward_kinematics_and_jacobian(black_box(q)));
            }
        })
    });
    group.finish();
}

fn arms(c: &mut Criterion) {
    bench_arm::<3>(c, &PLANAR3);
    bench_arm::<6>(c, &UR5);
    bench_arm::<3>(c, &UR5_ARM3);
    bench_arm::<7>(c, &PANDA);
    bench_arm::<6>(c, &SO100);
    bench_arm::<3>(c, &SO100_ARM3);
}

criterion_group!(benches, arms);
criterion_main!(benches);
