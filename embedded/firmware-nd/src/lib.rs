//! The n-joint firmware (issue 14 item 6): [`nd_experiment!`](crate::nd_experiment) makes the
//! module of one URDF experiment with its chain (`$FUZZYMAP_EMBEDDED_GEN/chain_<exp>.rs`:
//! `Chain::new` from literal f32 bits), its states, gains, baked maps and law constructors
//! (`nd_<exp>.rs`, `nd_maps_<exp>.rs`); [`run_nd`] runs one of those laws like
//! `fuzzymap_firmware::run` runs a SCARA law, with that crate's markers, output and stack paint.

#![no_std]

use fuzzymap_control::{Controller, JointState, TaskReference};

use fuzzymap_firmware::{fuzzymap_step_begin, fuzzymap_step_end, host, stack};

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

/// The module `$name` of one URDF experiment, from the generated `chain_$name.rs`,
/// `nd_$name.rs` and `nd_maps_$name.rs` (file names given as literals). Expanded in each n-joint
/// firmware binary, so that the library (which every SCARA firmware links) holds no n-joint code.
#[macro_export]
macro_rules! nd_experiment {
    ($name:ident, $chain:literal, $laws:literal, $maps:literal) => {
        #[allow(missing_docs, clippy::approx_constant, clippy::excessive_precision)]
        pub mod $name {
            #[allow(unused_imports)]
            use fuzzymap_control::nd::{
                self, MappedGravity, NdFmtMaps, NdGravityMap, NdInput, NdRotation, NdSlot,
            };
            #[allow(unused_imports)]
            use fuzzymap_control::{Controller, Gains, JointState, TaskReference};
            #[allow(unused_imports)]
            use fuzzymap_fis::BakedMap;

            use $crate::NdSample;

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

/// `u` in decimal, into `buf`; returns the digits.
fn decimal(mut u: usize, buf: &mut [u8; 10]) -> &[u8] {
    let mut i = buf.len();
    loop {
        i -= 1;
        buf[i] = b'0' + (u % 10) as u8;
        u /= 10;
        if u == 0 || i == 0 {
            return &buf[i..];
        }
    }
}

/// `bits` as 8 lower-case hex digits.
fn hex(bits: u32) -> [u8; 8] {
    let mut out = [0u8; 8];
    for (i, o) in out.iter_mut().enumerate() {
        let nibble = (bits >> (28 - 4 * i)) & 0xf;
        *o = b"0123456789abcdef"[nibble as usize];
    }
    out
}

/// `tau K HEX1 … HEXN`: the torque of state K as the bits of its N f32 (N ≤ 8), N m.
fn torque<const N: usize>(k: usize, tau: &[f32; N]) {
    let mut buf = [0u8; 10];
    let mut hexes = [[0u8; 8]; 8];
    let n = N.min(hexes.len());
    for (h, t) in hexes.iter_mut().zip(tau) {
        *h = hex(t.to_bits());
    }
    let mut parts: [&[u8]; 18] = [b""; 18];
    parts[0] = b"tau ";
    parts[1] = decimal(k, &mut buf);
    for (i, h) in hexes[..n].iter().enumerate() {
        parts[2 + 2 * i] = b" ";
        parts[3 + 2 * i] = h;
    }
    host::line(&parts[..2 + 2 * n]);
}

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
    mut controller: Option<C>,
) -> ! {
    // SAFETY: called once, first thing in `main`; paints only below the current stack pointer.
    unsafe { stack::paint() };
    host::line(&[b"firmware ", name.as_bytes()]);
    // Used where the caller built it: moving it out of the Option copied the whole law (its
    // maps' slot tables, ~3 KB for PD+FMT) into this frame on the Cortex-M0.
    let Some(controller) = controller.as_mut() else {
        host::fail(b"error building the controller")
    };
    for (k, sample) in samples.iter().enumerate() {
        fuzzymap_step_begin();
        let tau = step(controller, sample);
        fuzzymap_step_end();
        match tau {
            Ok(tau) => torque(k, &tau),
            Err(_) => host::fail(b"controller error"),
        }
    }
    host::stack_report(stack::high_water_bytes());
    host::line(&[b"done"]);
    host::exit_success()
}
