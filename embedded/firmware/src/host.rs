//! Output to the host through semihosting: plain lines, no `core::fmt` (it would cost flash).

use cortex_m_semihosting::{debug, hio};
use fuzzymap_arm::Vec2;

/// Writes the parts, then a newline, to the host's stdout (output errors are ignored: there is
/// nothing to report them to).
pub fn line(parts: &[&[u8]]) {
    if let Ok(mut out) = hio::hstdout() {
        for part in parts {
            let _ = out.write_all(part);
        }
        let _ = out.write_all(b"\n");
    }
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

/// `tau K HEX1 HEX2`: the torque of state K as the bits of its two f32, N m.
pub fn torque(k: usize, tau: Vec2<f32>) {
    let mut buf = [0u8; 10];
    let (a, b) = (hex(tau[0].to_bits()), hex(tau[1].to_bits()));
    line(&[b"tau ", decimal(k, &mut buf), b" ", &a, b" ", &b]);
}

/// `stack BYTES`: the stack high-water mark.
pub fn stack_report(bytes: usize) {
    let mut buf = [0u8; 10];
    line(&[b"stack ", decimal(bytes, &mut buf)]);
}

/// Exits QEMU with success.
pub fn exit_success() -> ! {
    debug::exit(debug::EXIT_SUCCESS);
    #[allow(clippy::empty_loop)]
    loop {}
}

/// Prints `error: WHAT` and exits QEMU with failure.
pub fn fail(what: &[u8]) -> ! {
    line(&[b"error: ", what]);
    debug::exit(debug::EXIT_FAILURE);
    #[allow(clippy::empty_loop)]
    loop {}
}
