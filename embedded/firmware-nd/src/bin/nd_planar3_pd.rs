//! Firmware `nd_planar3_pd`: PD on the 3-joint arm of `experiments/planar3.toml`, f32.

#![no_std]
#![no_main]

use cortex_m_rt::entry;
use fuzzymap_firmware_nd::run_nd;

fuzzymap_firmware_nd::nd_experiment!(
    arm,
    "chain_planar3.rs",
    "nd_planar3.rs",
    "nd_maps_planar3.rs"
);

fuzzymap_firmware::firmware_support!();

#[entry]
fn main() -> ! {
    run_nd("nd_planar3_pd", &arm::SAMPLES, arm::pd())
}
