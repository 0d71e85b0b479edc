//! The criterion bench `closed_loop/pd_mbt_eq19_20s` as a distribution: N runs of the 20 s
//! closed loop of PD+MBT on Eq. 19 (1 kHz, 10 RK4 substeps, no log), each timed alone, and
//! their minimum, quartiles and maximum (issue 12).
//!
//! On a shared machine whose speed drifts by tens of per cent from one minute to the next, the
//! minimum is the run least disturbed by the other tenants and the quartiles show the spread;
//! criterion's estimate (a mean over its samples) moves with the drift. Build it with the bench
//! profile to time what the bench times:
//!
//! `cargo run --profile bench -p fuzzymap-sim --example closed_loop_timing -- [RUNS]`
//! (RUNS: 40 by default).

use core::hint::black_box;
use std::time::Instant;

use fuzzymap_arm::{Arm, ArmParams};
use fuzzymap_control::{Gains, PdMbt};
use fuzzymap_sim::{Eq19, Plant, SimConfig, Simulator};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let runs: usize = match std::env::args().nth(1) {
        Some(a) => a
            .parse()
            .map_err(|_| format!("RUNS: expected a whole number ≥ 1, got {a:?}"))?,
        None => 40,
    };
    if runs == 0 {
        return Err("RUNS: expected a whole number ≥ 1, got 0".into());
    }
    let arm = Arm::new(ArmParams::table1())?;
    let sim = Simulator::new(SimConfig::default(), Plant::new(ArmParams::table1())?)?;
    let trajectory = Eq19::paper();
    let mut ms = Vec::with_capacity(runs);
    for _ in 0..runs {
        let start = Instant::now();
        let mut mbt = PdMbt::new(arm, Gains::mbt_table2())?;
        black_box(sim.run(&mut mbt, &trajectory, &mut ())?.metrics);
        ms.push(start.elapsed().as_secs_f64() * 1e3);
    }
    ms.sort_by(f64::total_cmp);
    let at = |q: f64| ms[((ms.len() - 1) as f64 * q).round() as usize];
    println!(
        "closed_loop/pd_mbt_eq19_20s over {runs} runs: min {:.2} ms, p25 {:.2} ms, median {:.2} \
         ms, p75 {:.2} ms, max {:.2} ms",
        at(0.0),
        at(0.25),
        at(0.5),
        at(0.75),
        at(1.0)
    );
    Ok(())
}
