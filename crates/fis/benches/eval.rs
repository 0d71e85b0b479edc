//! criterion group `eval`: ns per evaluation of t01 (one input, 3 trimf, constant: the paper's
//! Jᵀ angle maps), t02 ([3 2] trimf, constant: the paper's low-cost layout), t03 ([3 3]
//! gbellmf b = 2, linear: the accurate layout as grid-initialised) and t14 (gbellmf with
//! non-integer b: the accurate layout after training), general and compiled paths, f64 and
//! f32. Inputs cycle through 64 points spread over the ranges.
//!
//! Run: `cargo bench -p fuzzymap-fis --bench eval -- --warm-up-time 1 --measurement-time 2`

// criterion_group! generates an undocumented pub fn.
#![allow(missing_docs)]

use core::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use fuzzymap_fis::{read_fis, CompiledGrid, Fis, NoFirePolicy};
use fuzzymap_real::Real;

const T01: &str = include_str!("../tests/data/conformance/t01_1in_3trimf_const.fis");
const T02: &str = include_str!("../tests/data/conformance/t02_2in_32_trimf_const.fis");
const T03: &str = include_str!("../tests/data/conformance/t03_2in_33_gbell_linear.fis");
const T14: &str = include_str!("../tests/data/conformance/t14_gbell_nonint_b.fis");

fn points<R: Real>(fis: &Fis<R>) -> Vec<Vec<R>> {
    (0..64)
        .map(|k| {
            let u = [(k % 8) as f64 / 7.0, (k / 8) as f64 / 7.0];
            fis.inputs
                .iter()
                .zip(u)
                .map(|(v, u)| {
                    let (lo, hi) = (v.range[0].to_f64(), v.range[1].to_f64());
                    R::from_f64(lo + (u * 0.98 + 0.01) * (hi - lo))
                })
                .collect()
        })
        .collect()
}

fn bench_system<R: Real>(c: &mut Criterion, name: &str, fis: &Fis<R>, scalar: &str) {
    let pts = points(fis);
    let mut g = c.benchmark_group("eval");
    let mut k = 0;
    g.bench_function(format!("{name}/general/{scalar}"), |b| {
        b.iter(|| {
            k = (k + 1) & 63;
            let mut y = [R::ZERO];
            fis.evaluate(black_box(&pts[k]), &mut y, NoFirePolicy::Midpoint)
                .ok();
            black_box(y[0])
        })
    });
    if let Ok(compiled) = CompiledGrid::compile(fis) {
        g.bench_function(format!("{name}/compiled/{scalar}"), |b| {
            b.iter(|| {
                k = (k + 1) & 63;
                let mut y = [R::ZERO];
                compiled
                    .evaluate(black_box(&pts[k]), &mut y, NoFirePolicy::Midpoint)
                    .ok();
                black_box(y[0])
            })
        });
    }
    g.finish();
}

fn eval(c: &mut Criterion) {
    for (name, text) in [("t01", T01), ("t02", T02), ("t03", T03), ("t14", T14)] {
        let (fis, _) = read_fis(text).expect("conformance file");
        bench_system(c, name, &fis, "f64");
        bench_system(c, name, &fis.cast::<f32>(), "f32");
    }
}

criterion_group!(benches, eval);
criterion_main!(benches);
