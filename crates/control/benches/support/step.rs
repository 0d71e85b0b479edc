//! The one timed loop of the n-joint benches: one law step at the next of the samples.

use criterion::{black_box, Criterion};
use fuzzymap_control::{Controller, JointState, TaskReference};

/// A measured state and the reference at the same sample.
pub(crate) type Sample<const N: usize> = (JointState<f64, N>, TaskReference<f64, N>);

/// Times one step of `law` per iteration in `group`/`name`, cycling through `samples`.
pub(crate) fn bench_law<C: Controller<f64, N, N>, const N: usize>(
    c: &mut Criterion,
    group: &str,
    name: &str,
    mut law: C,
    samples: &[Sample<N>],
) {
    let mut g = c.benchmark_group(group);
    let mut k = 0;
    g.bench_function(name, |b| {
        b.iter(|| {
            let (x, r) = &samples[k % samples.len()];
            k += 1;
            black_box(law.torque(0.0, black_box(x), black_box(r)))
        })
    });
    g.finish();
}
