//! The n-joint laws on the cores (issue 14 item 6): for each URDF experiment of
//! [`EXPERIMENTS`], states from its host closed loop, PD+FMT's maps trained as `reproduce`
//! trains them, the chain and the maps generated as Rust for the firmware, and the host's f32
//! torques the target's must equal bit for bit.

pub mod codegen;
mod host;
pub mod train;

use core::fmt::Write as _;
use std::collections::BTreeMap;
use std::path::Path;

use anyhow::{Context, Result};
use fuzzymap_control::{Gains, JointState, TaskReference};
use fuzzymap_experiment::chain::{load_chain, position_coordinates, ChainExperiment};
use fuzzymap_manipulator::TaskChain;
use fuzzymap_sim::{start_on, NdConfig, NdRecording, NdSimulator};

pub use host::HostLaws;

use crate::schema::{ControllerReport, NdExperimentReport};

/// The measured experiments: key (firmware module and `embedded.json` key) and file. Each
/// has 3 or 6 joints (= task coordinates); [`prepare`] dispatches on the file's count.
pub const EXPERIMENTS: [(&str, &str); 4] = [
    ("planar3", "experiments/planar3.toml"),
    ("ur5_position", "experiments/ur5-position.toml"),
    ("so100_position", "experiments/so100-position.toml"),
    ("ur5_pose", "experiments/ur5-pose.toml"),
];

/// An n-joint law as one firmware binary (`nd_<experiment>_<name>`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum NdLaw {
    /// PD (`nd::Pd`).
    Pd,
    /// PD+MBT, Eq. 10 (`nd::PdMbt`), with the exact g(q) where gravity acts.
    Mbt,
    /// PD+FMT, Eq. 11 (`nd::PdFmt`), with the trained maps baked, g mapped where it acts.
    Fmt,
    /// The complete law (`nd::FullModel`), with the exact g(q) where gravity acts.
    Full,
}

impl NdLaw {
    /// Every law, in report order.
    pub const ALL: [NdLaw; 4] = [NdLaw::Pd, NdLaw::Mbt, NdLaw::Fmt, NdLaw::Full];

    /// The name in `embedded.json` and the firmware's function in `gen/nd_<exp>.rs`.
    pub fn name(self) -> &'static str {
        match self {
            NdLaw::Pd => "pd",
            NdLaw::Mbt => "mbt",
            NdLaw::Fmt => "fmt",
            NdLaw::Full => "full",
        }
    }

    /// The label in tables.
    pub fn label(self) -> &'static str {
        match self {
            NdLaw::Pd => "PD",
            NdLaw::Mbt => "PD+MBT",
            NdLaw::Fmt => "PD+FMT",
            NdLaw::Full => "full model",
        }
    }

    /// The firmware binary of this law on experiment `key`.
    pub fn bin(self, key: &str) -> String {
        format!("nd_{key}_{}", self.name())
    }
}

/// One controller input in f32 (the firmware's `NdSample`).
#[derive(Debug, Clone, Copy)]
pub struct NdSample<const N: usize> {
    /// t, s.
    pub t: f32,
    /// Measured joint state.
    pub state: JointState<f32, N>,
    /// The task reference at t.
    pub reference: TaskReference<f32, N>,
}

/// One experiment, ready to build and compare.
#[derive(Debug)]
pub struct NdExperiment {
    /// Key of [`EXPERIMENTS`].
    pub key: &'static str,
    /// The experiment file, relative to the repository.
    pub file: &'static str,
    /// Does gravity do work (PD+MBT and the full law add the exact g, PD+FMT a mapped g)?
    pub gravity: bool,
    /// Structured maps (rotation by q1 exact) or plain.
    pub structured: bool,
    /// Joints N (= task coordinates).
    pub joints: usize,
    /// How many samples the firmware runs.
    pub samples: usize,
    /// The host's f32 torques per law, per sample, N m.
    pub host: Vec<(NdLaw, Vec<Vec<f32>>)>,
    /// How many maps and constants PD+FMT has.
    pub maps_described: String,
}

impl NdExperiment {
    /// The experiment's part of `embedded.json`, with its measured `targets`.
    pub fn report(
        &self,
        states: usize,
        traced: usize,
        stride: usize,
        targets: BTreeMap<String, BTreeMap<String, ControllerReport>>,
    ) -> NdExperimentReport {
        NdExperimentReport {
            experiment: self.file.to_string(),
            joints: self.joints,
            gravity: self.gravity,
            maps: self.maps_described.clone(),
            states,
            states_traced: traced,
            states_source: format!(
                "{states} samples of the experiment's closed loop of PD+MBT (f64, {} g, the \
                 experiment's plant and rate), evenly spaced in time, rounded to f32; run in \
                 stride-{stride} order",
                if self.gravity { "exact" } else { "no" }
            ),
            targets,
            not_fitting: BTreeMap::new(),
        }
    }
}

fn gains32(g: Gains<f64>) -> Gains<f32> {
    Gains {
        kp: g.kp as f32,
        kd: g.kd as f32,
    }
}

/// `count` samples of PD+MBT's closed loop (f64, the experiment's plant and rate, the exact g
/// where gravity acts) along the experiment's path, evenly spaced in time, rounded to f32, in
/// stride-`stride` order.
fn closed_loop_samples<const N: usize>(
    exp: &ChainExperiment,
    model: &TaskChain<f64, N, N>,
    start: JointState<f64, N>,
    gravity: bool,
    count: usize,
    stride: usize,
) -> Result<Vec<NdSample<N>>> {
    let trajectory = exp.trajectory.build::<N>()?;
    let config = NdConfig {
        control_rate_hz: exp.sim.control_rate_hz,
        substeps: exp.sim.substeps,
        duration_s: exp.sim.duration_s,
        error_bound_m: exp.sim.error_bound_m,
        position_coordinates: position_coordinates(exp.task),
        exclude_start_s: 0.5,
    };
    let sim = NdSimulator::new(model.clone(), config)?;
    let mut rec = NdRecording::default();
    let g = exp.gains.mbt;
    let mut law: Box<dyn fuzzymap_control::Controller<f64, N, N>> = if gravity {
        Box::new(fuzzymap_control::nd::PdMbt::with_exact_gravity(
            model.clone(),
            g,
        )?)
    } else {
        Box::new(fuzzymap_control::nd::PdMbt::new(model.clone(), g)?)
    };
    sim.run(&mut *law, &*trajectory, start, &mut rec)
        .with_context(|| format!("simulating PD+MBT on {}", exp.source))?;
    let n = rec.samples.len();
    anyhow::ensure!(
        count >= 1 && count <= n,
        "{count} states requested, the run has {n} samples"
    );
    let c32 = |v: &[f64; N]| v.map(|x| x as f32);
    let picked: Vec<NdSample<N>> = (0..count)
        .map(|i| {
            let s = &rec.samples[if count == 1 {
                0
            } else {
                i * (n - 1) / (count - 1)
            }];
            NdSample {
                t: s.t as f32,
                state: JointState {
                    q: c32(&s.state.q),
                    qd: c32(&s.state.qd),
                },
                reference: TaskReference {
                    p: c32(&s.reference.p),
                    v: c32(&s.reference.v),
                    a: c32(&s.reference.a),
                },
            }
        })
        .collect();
    let stride = stride.max(1);
    Ok((0..stride)
        .flat_map(|o| (o..count).step_by(stride))
        .map(|i| picked[i])
        .collect())
}

/// Prepares experiment `key` (file `file` under `root`): samples, maps, the generated
/// `gen/chain_<key>.rs`, `gen/nd_<key>.rs` and `gen/nd_maps_<key>.rs`, the host torques.
/// Arms of 3 and 6 joints.
pub fn prepare(
    root: &Path,
    (key, file): (&'static str, &'static str),
    count: usize,
    stride: usize,
    gen: &Path,
) -> Result<NdExperiment> {
    let exp = load_chain(&root.join(file))?;
    match exp.joints() {
        3 => prepare_n::<3>(&exp, (key, file), count, stride, gen),
        6 => prepare_n::<6>(&exp, (key, file), count, stride, gen),
        n => anyhow::bail!("{file}: {n} joints, expected 3 or 6"),
    }
}

fn prepare_n<const N: usize>(
    exp: &ChainExperiment,
    (key, file): (&'static str, &'static str),
    count: usize,
    stride: usize,
    gen: &Path,
) -> Result<NdExperiment> {
    let model = exp.model::<N>()?;
    let trajectory = exp.trajectory.build::<N>()?;
    let guess: [f64; N] = exp
        .sim
        .initial_q_guess
        .as_slice()
        .try_into()
        .context("simulation.initial_q_guess_rad")?;
    let start = start_on(&model, &*trajectory, &guess)?;
    let gravity = exp.gravity_acts::<N>()?;
    let samples = closed_loop_samples(exp, &model, start, gravity, count, stride)?;
    let (maps, structured) = train::train(exp, &model, &*trajectory, &start.q, gravity)?;
    let chain32 = fuzzymap_chain::UrdfChain::<f32, N>::from_str_named(
        &exp.urdf_text,
        &exp.urdf.display().to_string(),
        &exp.spec,
    )?
    .chain;
    let arm = TaskChain::new(chain32, exp.task)?;
    std::fs::write(
        gen.join(format!("chain_{key}.rs")),
        codegen::chain_to_rust(&arm, file),
    )?;
    let laws = HostLaws {
        arm,
        pd: gains32(exp.gains.pd),
        mbt: gains32(exp.gains.mbt),
        full: gains32(exp.gains.full),
        fmt: gains32(exp.gains.fmt),
        gravity,
    };
    let baked = host::Baked::new(&maps)?;
    std::fs::write(
        gen.join(format!("nd_maps_{key}.rs")),
        baked.to_rust(&maps, &format!("{file} (trained by the xtask)"))?,
    )?;
    let host = NdLaw::ALL
        .iter()
        .map(|&law| Ok((law, laws.torques(law, &baked, &maps, &samples)?)))
        .collect::<Result<Vec<_>>>()?;
    std::fs::write(
        gen.join(format!("nd_{key}.rs")),
        to_rust(&laws, &samples, &baked.slots_rust::<N>(&maps)?),
    )?;
    Ok(NdExperiment {
        key,
        file,
        gravity,
        structured,
        joints: N,
        samples: samples.len(),
        host,
        maps_described: baked.describe(&maps),
    })
}

fn pair<const N: usize>(v: &[f32; N]) -> String {
    let s: Vec<String> = v.iter().map(|&x| codegen::f32_bits(x)).collect();
    format!("[{}]", s.join(", "))
}

/// `gen/nd_<key>.rs`: gains, samples, PD+FMT's slots and one constructor per law.
fn to_rust<const N: usize>(laws: &HostLaws<N>, samples: &[NdSample<N>], slots: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "// Generated by `cargo run -p xtask -- embedded`: closed-loop PD+MBT samples of the \
         experiment, f32 bits, and its laws. Do not edit."
    );
    for (name, g) in [
        ("PD_GAINS", laws.pd),
        ("MBT_GAINS", laws.mbt),
        ("FULL_GAINS", laws.full),
        ("FMT_GAINS", laws.fmt),
    ] {
        let _ = writeln!(
            s,
            "/// Gains in f32.\npub static {name}: Gains<f32> = Gains {{ kp: {}, kd: {} }};",
            codegen::f32_bits(g.kp),
            codegen::f32_bits(g.kd)
        );
    }
    let _ = writeln!(
        s,
        "/// The states, in the order the firmware runs them.\npub static SAMPLES: [NdSample<{N}>; {}] = [",
        samples.len()
    );
    for x in samples {
        let _ = writeln!(
            s,
            "    NdSample {{ t: {}, state: JointState {{ q: {}, qd: {} }}, reference: TaskReference {{ p: {}, v: {}, a: {} }} }},",
            codegen::f32_bits(x.t),
            pair(&x.state.q),
            pair(&x.state.qd),
            pair(&x.reference.p),
            pair(&x.reference.v),
            pair(&x.reference.a)
        );
    }
    s.push_str("];\n");
    s.push_str(slots);
    let (mbt, full) = if laws.gravity {
        (
            "nd::PdMbt::with_exact_gravity",
            "nd::FullModel::with_exact_gravity",
        )
    } else {
        ("nd::PdMbt::new", "nd::FullModel::new")
    };
    let fmt = if laws.gravity {
        format!(
            "nd::PdFmt::with_gravity(chain::task_chain()?, FMT_GAINS, FMT_MAPS.clone(), \
             MappedGravity(NdGravityMap::<_, {N}, f32>::new(G_SLOTS.clone()).ok()?)).ok()"
        )
    } else {
        "nd::PdFmt::new(chain::task_chain()?, FMT_GAINS, FMT_MAPS.clone()).ok()".to_string()
    };
    let _ = writeln!(
        s,
        "/// PD.\npub fn pd() -> Option<impl Controller<f32, {N}, {N}>> {{\n    \
         nd::Pd::new(chain::task_chain()?, PD_GAINS).ok()\n}}\n\
         /// PD+MBT (Eq. 10).\npub fn mbt() -> Option<impl Controller<f32, {N}, {N}>> {{\n    \
         {mbt}(chain::task_chain()?, MBT_GAINS).ok()\n}}\n\
         /// The complete law.\npub fn full() -> Option<impl Controller<f32, {N}, {N}>> {{\n    \
         {full}(chain::task_chain()?, FULL_GAINS).ok()\n}}\n\
         /// PD+FMT (Eq. 11) with the baked maps.\npub fn fmt() -> Option<impl Controller<f32, {N}, {N}>> {{\n    \
         {fmt}\n}}"
    );
    s
}
