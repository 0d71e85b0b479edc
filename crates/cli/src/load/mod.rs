//! The computational load of one controller step, measured (paper §6.2; issue 6).
//!
//! # Method
//!
//! **Controllers.** PD (Eq. 8, Table 2 PD gains), PD+MBT carefully evaluated (shared
//! subexpressions: the fair baseline), PD+MBT as the paper writes Eq. 10 (J, J⁻¹, B and their
//! products), PD+FMT (Eq. 11) with the Table 3 Jᵀ maps and the low-cost (Table 5) or accurate
//! (Table 4) B J⁻¹ maps, PD+FMT with the six structured radius maps, and the complete model
//! law. The maps are trained by `fuzzymap_mapping` with the paper's mapping configuration
//! ([`fuzzymap_mapping::MappingConfig::default`]) or loaded from a directory, then cast to each
//! scalar type (`Fis::cast`, compiled grid evaluator where it applies).
//!
//! **States.** Samples equally spaced over the 20 s of Eq. 19: the reference p_d, ṗ_d, p̈_d and
//! a measured state q = IK(p_d + δp) (q2 > 0), q̇ = J⁻¹(ṗ_d + δv) with deterministic
//! |δp| ≤ 1 mm, |δv| ≤ 1 cm/s, so the tracking errors are not zero ([`setup::samples`]).
//!
//! **Operation counts.** Each controller runs with the operation-counting scalar
//! `fuzzymap_real::Counted` on every count sample; the counters are reset right before and read
//! right after one `torque` call, so they hold exactly that step's operations, counted by the
//! code and not by hand. The table reports, per kind of operation, the **maximum over the
//! samples** (a bound for any single step; the mean of the flops is given beside it). flops =
//! additions (incl. subtractions) + multiplications. For the FMT laws the operations inside the
//! fuzzy maps alone are also counted (every map evaluated at the sample's polar coordinates).
//!
//! **Timing.** Each controller, in f64 and in f32, runs over the whole sequence of timing
//! samples once unchecked for warm-up and validation (every step must succeed), then in
//! `batches` batches, each one pass over the samples (`samples` steps), timed with
//! `Instant` around the batch; inputs and outputs go through `std::hint::black_box`. The time
//! per step is the **median over the batches** of batch time / steps. Timings depend on the
//! machine, its load and the build profile (run it with `--release`); the counts do not.
//!
//! **Embedded estimates.** Counts × assumed cycles per operation ([`cost::COST_MODELS`]:
//! assumptions written out as data, not measurements).

pub(crate) mod cost;
mod render;
pub(crate) mod setup;

use std::hint::black_box;
use std::time::Instant;

use anyhow::Context;
use fuzzymap_arm::Arm;
use fuzzymap_control::{Controller, Evaluator, NoFirePolicy};
use fuzzymap_mapping::MapSet;
use fuzzymap_real::{Counted, OpCounts, Real};

use setup::{arm, cast_samples, samples, with_controller, ControllerMaps, Kind, Sample};

/// How much to measure.
///
/// | Name | Full | Quick | Unit | Meaning |
/// |---|---|---|---|---|
/// | `samples` | 1000 | 200 | steps | timing samples along Eq. 19 (one batch = one pass) |
/// | `batches` | 201 | 11 | – | timed batches; the median is reported |
/// | `count_samples` | 200 | 20 | steps | samples run with the counting scalar |
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct LoadOptions {
    /// Timing samples per batch.
    pub(crate) samples: usize,
    /// Timed batches.
    pub(crate) batches: usize,
    /// Samples run with `Counted`.
    pub(crate) count_samples: usize,
}

impl LoadOptions {
    /// The full measurement (a few seconds in release).
    pub(crate) fn full() -> Self {
        LoadOptions {
            samples: 1000,
            batches: 201,
            count_samples: 200,
        }
    }

    /// A quick measurement for tests (same counts method, noisy timings).
    pub(crate) fn quick() -> Self {
        LoadOptions {
            samples: 200,
            batches: 11,
            count_samples: 20,
        }
    }
}

/// The load of one controller step.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct LoadRow {
    /// Which controller.
    pub(crate) kind: Kind,
    /// Median time per step in f64, ns.
    pub(crate) ns_f64: f64,
    /// Median time per step in f32, ns.
    pub(crate) ns_f32: f64,
    /// Operations of one step, per kind the maximum over the count samples.
    pub(crate) counts: OpCounts,
    /// Mean flops (additions + multiplications) per step over the count samples.
    pub(crate) flops_mean: f64,
    /// Operations inside the fuzzy maps alone (FMT laws), per kind the maximum.
    pub(crate) map_counts: Option<OpCounts>,
}

/// The load of every controller step: what `fuzzymap bench` prints and what the report's
/// "computational load" section shows ([`LoadTable::to_report`]).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct LoadTable {
    /// One row per controller, in [`Kind::ALL`] order.
    pub(crate) rows: Vec<LoadRow>,
    /// What was measured how (samples, batches, build profile).
    pub(crate) method: String,
}

impl LoadTable {
    /// The row of `kind`.
    pub(crate) fn row(&self, kind: Kind) -> Option<&LoadRow> {
        self.rows.iter().find(|r| r.kind == kind)
    }

    /// The careful PD+MBT row (the baseline of every ratio).
    pub(crate) fn baseline(&self) -> Option<&LoadRow> {
        self.row(Kind::Mbt)
    }
}

/// Measures every controller (see the module docs).
///
/// # Errors
/// A map set without the four setups, a controller that cannot be built, a step that fails on
/// one of the samples (e.g. a map that does not fire).
pub(crate) fn measure(maps: &MapSet, opts: &LoadOptions) -> anyhow::Result<LoadTable> {
    let arm64: Arm<f64> = arm()?;
    let timed = samples(&arm64, opts.samples)?;
    let counted = samples(&arm64, opts.count_samples)?;
    let (t64, t32) = (timed.clone(), cast_samples::<f32>(&timed));
    let tc = cast_samples::<Counted>(&counted);
    let (m64, m32) = (
        ControllerMaps::<f64>::new(maps)?,
        ControllerMaps::<f32>::new(maps)?,
    );
    let mc = ControllerMaps::<Counted>::new(maps)?;
    let (arm32, armc) = (arm::<f32>()?, arm::<Counted>()?);
    let mut rows = Vec::new();
    for kind in Kind::ALL {
        let what = || format!("controller {}", kind.key());
        let (counts, flops_mean) =
            with_controller!(kind, armc, &mc, |c| count(&mut c, &tc)).with_context(what)?;
        let ns_f64 = with_controller!(kind, arm64, &m64, |c| time(&mut c, &t64, opts.batches))
            .with_context(what)?;
        let ns_f32 = with_controller!(kind, arm32, &m32, |c| time(&mut c, &t32, opts.batches))
            .with_context(what)?;
        rows.push(LoadRow {
            kind,
            ns_f64,
            ns_f32,
            counts,
            flops_mean,
            map_counts: map_counts(kind, &mc, &tc)?,
        });
    }
    let profile = if cfg!(debug_assertions) {
        "debug build: timings not representative, run with --release"
    } else {
        "release build"
    };
    Ok(LoadTable {
        rows,
        method: format!(
            "median over {} batches of {} steps along Eq. 19, f64 and f32; operation counts: \
             maximum over {} steps with the counting scalar; {profile}",
            opts.batches, opts.samples, opts.count_samples
        ),
    })
}

/// Per-kind maximum of two counts.
fn max_counts(a: OpCounts, b: OpCounts) -> OpCounts {
    OpCounts {
        additions: a.additions.max(b.additions),
        multiplications: a.multiplications.max(b.multiplications),
        divisions: a.divisions.max(b.divisions),
        sqrts: a.sqrts.max(b.sqrts),
        transcendentals: a.transcendentals.max(b.transcendentals),
        comparisons: a.comparisons.max(b.comparisons),
    }
}

/// Counts one step per sample: (per-kind maximum, mean flops).
fn count<C: Controller<Counted>>(
    c: &mut C,
    samples: &[Sample<Counted>],
) -> anyhow::Result<(OpCounts, f64)> {
    let mut max = OpCounts::default();
    let mut flops = 0_u64;
    for (t, state, reference) in samples {
        OpCounts::reset();
        let tau = c.torque(*t, state, reference);
        let n = OpCounts::read();
        tau.with_context(|| format!("counted step at t = {t} s"))?;
        max = max_counts(max, n);
        flops += n.flops();
    }
    Ok((max, flops as f64 / samples.len().max(1) as f64))
}

/// Median ns per step over `batches` timed passes over `samples` (after one checked pass).
fn time<R: Real, C: Controller<R>>(
    c: &mut C,
    samples: &[Sample<R>],
    batches: usize,
) -> anyhow::Result<f64> {
    for (t, state, reference) in samples {
        c.torque(*t, state, reference)
            .with_context(|| format!("step at t = {t} s"))?;
    }
    let mut per_step: Vec<f64> = (0..batches.max(1))
        .map(|_| {
            let start = Instant::now();
            for (t, state, reference) in samples {
                let tau = c.torque(black_box(*t), black_box(state), black_box(reference));
                let _ = black_box(tau);
            }
            start.elapsed().as_nanos() as f64 / samples.len().max(1) as f64
        })
        .collect();
    per_step.sort_by(f64::total_cmp);
    Ok(per_step[per_step.len() / 2])
}

/// Operations inside the fuzzy maps of an FMT law: every map at each sample's polar
/// coordinates of p = FK(q), per kind the maximum; `None` for the other laws.
fn map_counts(
    kind: Kind,
    maps: &ControllerMaps<Counted>,
    samples: &[Sample<Counted>],
) -> anyhow::Result<Option<OpCounts>> {
    let arm: Arm<f64> = arm()?;
    let mut max = OpCounts::default();
    for (_, state, _) in samples {
        let p = arm.forward_kinematics([state.q[0].0, state.q[1].0]);
        let angle = Counted(p[1].atan2(p[0]));
        let radius = Counted(p[0].hypot(p[1]));
        let both = [angle, radius];
        let run = |m: &Evaluator<Counted>, inputs: &[Counted]| -> anyhow::Result<()> {
            m.eval1(inputs, NoFirePolicy::Error)?;
            Ok(())
        };
        OpCounts::reset();
        match kind {
            Kind::FmtLowcost | Kind::FmtAccurate => {
                let m = if kind == Kind::FmtLowcost {
                    &maps.lowcost
                } else {
                    &maps.accurate
                };
                for e in m.jt.iter().chain(&m.bjinv) {
                    run(e, &both[..e.num_inputs().min(2)])?;
                }
            }
            Kind::FmtStructured => {
                let s = &maps.structured;
                for e in [&s.kt21, &s.kt22, &s.bk11, &s.bk12, &s.bk21, &s.bk22] {
                    run(e, &[radius])?;
                }
            }
            _ => return Ok(None),
        }
        max = max_counts(max, OpCounts::read());
    }
    Ok(Some(max))
}
