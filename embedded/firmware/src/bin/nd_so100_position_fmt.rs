//! Firmware `nd_so100_position_fmt`: PD+FMT (Eq. 11) with the baked maps (g mapped where gravity acts) on the 3-joint arm of `experiments/so100-position.toml`, f32.

#![no_std]
#![no_main]

use cortex_m_rt::entry;
use fuzzymap_firmware::nd::{run_nd, so100_position as arm};

fuzzymap_firmware::firmware_support!();

#[entry]
fn main() -> ! {
    run_nd("nd_so100_position_fmt", &arm::SAMPLES, arm::fmt())
}
