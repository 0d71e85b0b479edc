//! The mapping crate's hot paths: training one element map (the default 300 epochs), training
//! all 22 default maps, and the stability margin of one setup over the 91 × 51 domain grid.
#![allow(missing_docs)] // criterion's macros generate undocumented functions

use criterion::{criterion_group, criterion_main, Criterion};
use fuzzymap_arm::{Arm, ArmParams};
use fuzzymap_mapping::{
    setup_margins, train_all, train_element, train_setups, Domain, ElementId, ExactGrid, Factor,
    MappingConfig, SetupKind,
};

fn bench(c: &mut Criterion) {
    let arm = Arm::new(ArmParams::table1()).expect("Table 1 is valid");
    let config = MappingConfig::default();
    let domain = Domain::new(&config.domain);
    let mut g = c.benchmark_group("train");
    g.sample_size(10);
    for (setup, kind, element, settings) in [
        (
            "bjinv_lowcost",
            SetupKind::BJinv,
            ElementId::MATRIX[0],
            config.bjinv_lowcost.element(ElementId::MATRIX[0]),
        ),
        (
            "bjinv_accurate",
            SetupKind::BJinv,
            ElementId::MATRIX[0],
            config.bjinv_accurate.element(ElementId::MATRIX[0]),
        ),
        (
            "structured",
            SetupKind::Structured,
            ElementId::Factor(Factor::Bk11),
            config.structured.element(ElementId::Factor(Factor::Bk11)),
        ),
    ] {
        g.bench_function(format!("{setup}_{element}"), |b| {
            b.iter(|| train_element(&arm, &domain, setup, kind, element, &settings).expect("train"))
        });
    }
    g.bench_function("all_default_setups", |b| {
        b.iter(|| train_all(&arm, &config, &()).expect("train"))
    });
    g.finish();

    let trained = train_setups(&arm, &config, &["bjinv_lowcost"], &()).expect("train");
    let grid = ExactGrid::eval(&arm, &domain).expect("domain reachable");
    let mut g = c.benchmark_group("stability");
    g.bench_function("bjinv_lowcost_margin_91x51", |b| {
        b.iter(|| setup_margins(&trained.maps.setups[0], &grid).expect("margins"))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
