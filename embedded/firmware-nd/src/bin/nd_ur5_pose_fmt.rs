//! Firmware `nd_ur5_pose_fmt`: PD+FMT (Eq. 11) with the baked maps (g mapped where gravity acts) on the 6-joint arm of `experiments/ur5-pose.toml`, f32.

#![no_std]
#![no_main]

use cortex_m_rt::entry;
use fuzzymap_firmware_nd::run_nd;

fuzzymap_firmware_nd::nd_experiment!(
    arm,
    "chain_ur5_pose.rs",
    "nd_ur5_pose.rs",
    "nd_maps_ur5_pose.rs"
);

fuzzymap_firmware::firmware_support!();

#[entry]
fn main() -> ! {
    run_nd("nd_ur5_pose_fmt", &arm::SAMPLES, arm::fmt())
}
