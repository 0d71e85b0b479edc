//! The n-joint laws (issue 14 item 6): one module per URDF experiment with its chain
//! (`$FUZZYMAP_EMBEDDED_GEN/chain_<exp>.rs`: `Chain::new` from literal f32 bits), its states,
//! gains, baked maps and law constructors (`nd_<exp>.rs`, `nd_maps_<exp>.rs`), and the harness
//! [`run_nd`] that runs one of those laws like [`crate::run`] runs a SCARA law.

use fuzzymap_control::{Controller, JointState, TaskReference};

use crate::{fuzzymap_step_begin, fuzzymap_step_end, host, stack};

/// One n-joint controller input: sample time t, s, the measured joint state and the reference.
#[derive(Debug, Clone, Copy)]
pub struct NdSample<const N: usize> {
    /// t, s.
    pub t: f32,
    /// Measured q (rad) and q̇ (rad/s).
    pub state: JointState<f32, N>,
    /// p_d, ṗ_d, p̈_d of the experiment's path at t (m, rad).
    pub reference: TaskReference<f32, N>,
}

macro_rules! experiment {
    ($name:ident, $chain:literal, $laws:literal, $maps:literal) => {
        #[allow(missing_docs, clippy::approx_constant, clippy::excessive_precision)]
        pub mod $name {
            use fuzzymap_control::nd::{
                self, MappedGravity, NdFmtMaps, NdGravityMap, NdInput, NdRotation, NdSlot,
            };
            use fuzzymap_control::{Controller, Gains, JointState, TaskReference};
            use fuzzymap_fis::BakedMap;

            use super::NdSample;

            /// The arm, from generated literals.
            pub mod chain {
                include!(concat!(env!("OUT_DIR"), "/", $chain));
            }
            /// PD+FMT's baked maps (`fuzzymap export`'s Rust generator).
            pub mod maps {
                include!(concat!(env!("OUT_DIR"), "/", $maps));
            }
            include!(concat!(env!("OUT_DIR"), "/", $laws));
        }
    };
}

experiment!(
    planar3,
    "chain_planar3.rs",
    "nd_planar3.rs",
    "nd_maps_planar3.rs"
);
experiment!(
    ur5_position,
    "chain_ur5_position.rs",
    "nd_ur5_position.rs",
    "nd_maps_ur5_position.rs"
);
experiment!(
    so100_position,
    "chain_so100_position.rs",
    "nd_so100_position.rs",
    "nd_maps_so100_position.rs"
);

/// One controller step: what the window between the markers measures.
#[inline(never)]
fn step<C: Controller<f32, N, N>, const N: usize>(
    controller: &mut C,
    sample: &NdSample<N>,
) -> fuzzymap_control::Result<[f32; N]> {
    controller.torque(sample.t, &sample.state, &sample.reference)
}

/// Runs `controller` (`None`: it could not be built) on every state of `samples`, printing
/// the torques (`tau K HEX…`, N per line), the stack high-water mark and `done`; exits QEMU.
pub fn run_nd<C: Controller<f32, N, N>, const N: usize>(
    name: &str,
    samples: &[NdSample<N>],
    controller: Option<C>,
) -> ! {
    // SAFETY: called once, first thing in `main`; paints only below the current stack pointer.
    unsafe { stack::paint() };
    host::line(&[b"firmware ", name.as_bytes()]);
    let Some(mut controller) = controller else {
        host::fail(b"error building the controller")
    };
    for (k, sample) in samples.iter().enumerate() {
        fuzzymap_step_begin();
        let tau = step(&mut controller, sample);
        fuzzymap_step_end();
        match tau {
            Ok(tau) => host::torque_n(k, &tau),
            Err(_) => host::fail(b"controller error"),
        }
    }
    host::stack_report(stack::high_water_bytes());
    host::line(&[b"done"]);
    host::exit_success()
}
