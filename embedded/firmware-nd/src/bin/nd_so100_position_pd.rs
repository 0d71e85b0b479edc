//! Firmware `nd_so100_position_pd`: PD on the 3-joint arm of `experiments/so100-position.toml`, f32.

#![no_std]
#![no_main]

use cortex_m_rt::entry;
use fuzzymap_firmware_nd::run_nd;

fuzzymap_firmware_nd::nd_experiment!(
    arm,
    "chain_so100_position.rs",
    "nd_so100_position.rs",
    "nd_maps_so100_position.rs"
);

fuzzymap_firmware::firmware_support!();

#[entry]
fn main() -> ! {
    run_nd("nd_so100_position_pd", &arm::SAMPLES, arm::pd())
}
