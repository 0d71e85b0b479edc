//! Per-epoch cost of hybrid learning on sinc (121 pairs, 16 rules, 48 consequents) and on
//! Mackey–Glass (500 + 500 pairs, 16 rules, 80 consequents).
//!
//! Each iteration trains `EPOCHS` epochs from the initial system; the reported time divided
//! by `EPOCHS` is the cost of one epoch (setup included, amortised).
#![allow(missing_docs)] // criterion's macros generate undocumented functions

use criterion::{criterion_group, criterion_main, Criterion};
use fuzzymap_anfis::{genfis_grid, train, AnfisOptions, Dataset, Lse, MfType, OutputType};

const EPOCHS: usize = 20;

fn data(text: &str, name: &str) -> Dataset {
    Dataset::parse(text, name).expect("reference data parse")
}

fn bench(c: &mut Criterion) {
    let sinc = data(include_str!("../tests/data/sinc_train.csv"), "sinc");
    let mg_trn = data(include_str!("../tests/data/mg_train.csv"), "mg_train");
    let mg_chk = data(include_str!("../tests/data/mg_check.csv"), "mg_check");
    let sinc_init = genfis_grid(&sinc, &[4], MfType::Gbellmf, OutputType::Linear).expect("init");
    let mg_init = genfis_grid(&mg_trn, &[2], MfType::Gbellmf, OutputType::Linear).expect("init");
    let mut g = c.benchmark_group(format!("anfis_{EPOCHS}_epochs"));
    for lse in [Lse::Ridge, Lse::Recursive] {
        let opts = AnfisOptions {
            epochs: EPOCHS,
            lse,
            ..AnfisOptions::default()
        };
        g.bench_function(format!("sinc_{lse:?}"), |b| {
            b.iter(|| train(&sinc_init, &sinc, None, &opts, &mut ()).expect("train"))
        });
        g.bench_function(format!("mackey_glass_{lse:?}"), |b| {
            b.iter(|| train(&mg_init, &mg_trn, Some(&mg_chk), &opts, &mut ()).expect("train"))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
