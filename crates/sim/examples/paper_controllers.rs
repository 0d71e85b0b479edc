//! Runs PD, PD+MBT and the full model-based law on Eq. 19 and prints the paper's metrics.
//!
//! `cargo run --release -p fuzzymap-sim --example paper_controllers`

use fuzzymap_arm::{Arm, ArmParams};
use fuzzymap_control::{Controller, FullModel, Gains, Pd, PdMbt};
use fuzzymap_sim::{Eq19, Plant, SimConfig, Simulator};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let arm = Arm::new(ArmParams::table1())?;
    let sim = Simulator::new(SimConfig::default(), Plant::new(ArmParams::table1())?)?;
    let controllers: [(&str, Box<dyn Controller<f64>>); 3] = [
        ("pd", Box::new(Pd::new(arm, Gains::pd_table2())?)),
        ("mbt", Box::new(PdMbt::new(arm, Gains::mbt_table2())?)),
        ("full", Box::new(FullModel::new(arm, Gains::mbt_table2())?)),
    ];
    println!(
        "controller  rms_mm  var_m2     max_mm | excl: rms_mm  var_m2     max_mm | rms_tau_nm"
    );
    for (name, mut c) in controllers {
        let start = std::time::Instant::now();
        let out = sim.run(c.as_mut(), &Eq19::paper(), &mut ())?;
        let (w, x) = (out.metrics.whole, out.metrics.excl);
        println!(
            "{name:<10} {:7.4} {:10.3e} {:7.4} | {:7.4} {:10.3e} {:7.4} | {:.3} {:.3}  ({:.0} ms)",
            w.rms_error_m * 1e3,
            w.variance_m2,
            w.max_error_m * 1e3,
            x.rms_error_m * 1e3,
            x.variance_m2,
            x.max_error_m * 1e3,
            w.rms_torque_nm[0],
            w.rms_torque_nm[1],
            start.elapsed().as_secs_f64() * 1e3,
        );
    }
    Ok(())
}
