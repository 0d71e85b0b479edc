//! criterion group `eval`: ns per evaluation of t02 ([3 2] trimf, constant: the paper's
//! low-cost layout) and t03 ([3 3] gbellmf, linear: the accurate layout), general and compiled
//! paths, f64 and f32. Inputs cycle through 64 points spread over the ranges.
//!
//! Run: `cargo bench -p fuzzymap-fis --bench eval -- --warm-up-time 1 --measurement-time 2`

// criterion_group! generates an undocumented pub fn.
#![allow(missing_docs)]

use core::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use fuzzymap_fis::{read_fis, CompiledGrid, Fis, NoFirePolicy};
use fuzzymap_real::Real;

const T02: &str = include_str!("../tests/data/conformance/t02_2in_32_trimf_const.fis");
const T03: &str = include_str!("../tests/data/conformance/t03_2in_33_gbell_linear.fis");

fn points<R: Real>(fis: &Fis<R>) -> Vec<[R; 2]> {
    (0..64)
        .map(|k| {
            let u = [(k % 8) as f64 / 7.0, (k / 8) as f64 / 7.0];
            let mut p = [R::ZERO; 2];
            for (i, v) in fis.inputs.iter().enumerate() {
                let (lo, hi) = (v.range[0].to_f64(), v.range[1].to_f64());
                p[i] = R::from_f64(lo + (u[i] * 0.98 + 0.01) * (hi - lo));
            }
            p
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
    for (name, text) in [("t02", T02), ("t03", T03)] {
        let (fis, _) = read_fis(text).expect("conformance file");
        bench_system(c, name, &fis, "f64");
        bench_system(c, name, &fis.cast::<f32>(), "f32");
    }
}

criterion_group!(benches, eval);
criterion_main!(benches);
