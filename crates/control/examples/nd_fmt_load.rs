//! Counted operations per step of the n-joint PD+FMT (`nd::PdFmt`, structured maps trained by
//! `fuzzymap_mapping::nd` on the box around the samples) against PD+MBT (`nd::PdMbt`), on
//! planar3, the UR5 with the wrist locked (position) and the 6-joint UR5 (pose); gravity exact
//! in both where it acts, and PD+FMT also with mapped g. Mean over 200 states per arm (the
//! samples of `nd_load`).
//!
//! `cargo run --release -p fuzzymap-control --example nd_fmt_load`

#[path = "support/fmt_config.rs"]
mod fmt_config;
#[path = "support/nd_arms.rs"]
mod nd_arms;

use fuzzymap_control::nd::{self, MappedGravity};
use fuzzymap_control::{Controller, Gains, JointState, TaskReference};
use fuzzymap_manipulator::{Manipulator, TaskChain};
use fuzzymap_mapping::nd::{train_nd_maps, NdModel};
use fuzzymap_mapping::OutputType;
use fuzzymap_real::{Counted, OpCounts};

type Sample<const N: usize> = (JointState<f64, N>, TaskReference<f64, N>);

fn flops<const N: usize>(
    law: &mut dyn Controller<Counted, N, N>,
    samples: &[Sample<N>],
) -> [f64; 3] {
    let mut sum = [0u64; 3];
    for s in samples {
        let (x, r) = nd_arms::cast::<Counted, N>(s);
        OpCounts::reset();
        law.torque(Counted(0.0), &x, &r)
            .expect("state inside the maps");
        let c = OpCounts::read();
        for (a, b) in sum
            .iter_mut()
            .zip([c.flops(), c.divisions, c.sqrts + c.transcendentals])
        {
            *a += b;
        }
    }
    sum.map(|v| v as f64 / samples.len() as f64)
}

fn rows<const N: usize>(
    name: &str,
    arm: TaskChain<f64, N, N>,
    counted: TaskChain<Counted, N, N>,
    samples: &[Sample<N>],
    mfs: usize,
    output: OutputType,
) -> Result<(), Box<dyn std::error::Error>>
where
    TaskChain<f64, N, N>: NdModel,
{
    let states: Vec<Vec<f64>> = samples.iter().map(|(x, _)| x.q.to_vec()).collect();
    let gravity = Manipulator::has_gravity(&arm);
    let config = fmt_config::fmt_config::<N>(&states, gravity, mfs, output)?;
    let t = train_nd_maps(&arm, &config, &states, &())?;
    let maps = t.maps.to_fmt_maps::<Counted, N>()?;
    let gains = Gains::mbt_table2();
    let label = format!("{mfs} trimf/input, {} outputs", output.as_str());
    let mut laws: Vec<(String, Box<dyn Controller<Counted, N, N>>)> = Vec::new();
    if gravity {
        laws.push((
            "PD+MBT + g".into(),
            Box::new(nd::PdMbt::with_exact_gravity(counted.clone(), gains)?),
        ));
        laws.push((
            format!("PD+FMT + g ({label})"),
            Box::new(nd::PdFmt::with_exact_gravity(
                counted.clone(),
                gains,
                maps.clone(),
            )?),
        ));
        let g = t
            .maps
            .to_gravity_map::<Counted, N>()?
            .ok_or("g is mapped")?;
        laws.push((
            format!("PD+FMT + mapped g ({label})"),
            Box::new(nd::PdFmt::with_gravity(
                counted,
                gains,
                maps,
                MappedGravity(g),
            )?),
        ));
    } else {
        laws.push((
            "PD+MBT".into(),
            Box::new(nd::PdMbt::new(counted.clone(), gains)?),
        ));
        laws.push((
            format!("PD+FMT ({label})"),
            Box::new(nd::PdFmt::new(counted, gains, maps)?),
        ));
    }
    for (law, mut c) in laws {
        let [f, d, t] = flops(c.as_mut(), samples);
        println!("| {name} | {law} | {f:.0} | {d:.0} | {t:.0} |");
    }
    let worst = t
        .margins
        .iter()
        .chain(&t.trajectory_margins)
        .map(|m| m.min_eig)
        .fold(f64::INFINITY, f64::min);
    let rel = t
        .errors
        .values()
        .map(|e| e.max_rel_error)
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    eprintln!("{name} ({label}): worst margin over the box and the samples {worst:.4}, worst max/range {rel:.3}");
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let n = 200;
    println!("| arm | law | flops (add + mul) | div | sqrt + transc |\n|---|---|---:|---:|---:|");
    let p3: TaskChain<f64, 3, 3> = nd_arms::planar3();
    let s = nd_arms::samples(&p3, nd_arms::PLANAR3_Q0, n);
    for (mfs, out) in [(2, OutputType::Constant), (3, OutputType::Linear)] {
        rows(
            "planar3 (x, y, φ)",
            p3.clone(),
            nd_arms::planar3::<Counted>(),
            &s,
            mfs,
            out,
        )?;
    }
    let u3: TaskChain<f64, 3, 3> = nd_arms::ur5_position();
    let s = nd_arms::samples(&u3, nd_arms::UR5_ARM3_Q0, n);
    for (mfs, out) in [(2, OutputType::Constant), (3, OutputType::Linear)] {
        rows(
            "UR5 position (3 joints)",
            u3.clone(),
            nd_arms::ur5_position::<Counted>(),
            &s,
            mfs,
            out,
        )?;
    }
    let u6: TaskChain<f64, 6, 6> = nd_arms::ur5_pose();
    let s = nd_arms::samples(&u6, nd_arms::UR5_Q0, n);
    rows(
        "UR5 pose (6 joints)",
        u6,
        nd_arms::ur5_pose::<Counted>(),
        &s,
        2,
        OutputType::Constant,
    )?;
    Ok(())
}
