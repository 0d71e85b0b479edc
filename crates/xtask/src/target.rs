//! The two cores, their Rust targets and QEMU boards.

use crate::cycles::Core;

/// A core the firmware is built for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Target {
    /// Key in `embedded.json`.
    pub key: &'static str,
    /// Rust target triple.
    pub triple: &'static str,
    /// QEMU board (`-machine`).
    pub board: &'static str,
    /// QEMU `-cpu`, when the board needs one named.
    pub cpu: Option<&'static str>,
    /// Timing table.
    pub core: Core,
    /// Description for the report.
    pub describe: &'static str,
    /// RAM the firmware may use (its `memory.x`), bytes.
    pub ram_bytes: u32,
}

/// Cortex-M4F on QEMU's MPS2 AN386, and Cortex-M0 on QEMU's BBC micro:bit (nRF51822,
/// 16 KiB RAM, 256 KiB flash).
pub const TARGETS: [Target; 2] = [
    Target {
        key: "cortex-m4f",
        triple: "thumbv7em-none-eabihf",
        board: "mps2-an386",
        cpu: Some("cortex-m4"),
        core: Core::M4,
        describe: "Cortex-M4F (FPv4-SP single-precision FPU), QEMU mps2-an386",
        ram_bytes: 64 * 1024,
    },
    Target {
        key: "cortex-m0",
        triple: "thumbv6m-none-eabi",
        board: "microbit",
        cpu: None,
        core: Core::M0,
        describe: "Cortex-M0 (no FPU: f32 in software), QEMU microbit (nRF51822, 16 KiB RAM, 256 KiB flash)",
        ram_bytes: 16 * 1024,
    },
];

impl Target {
    /// QEMU arguments before `-kernel ELF`.
    pub fn qemu_args(&self) -> Vec<String> {
        let mut a: Vec<String> = ["-machine", self.board]
            .iter()
            .map(|s| s.to_string())
            .collect();
        if let Some(cpu) = self.cpu {
            a.extend(["-cpu".to_string(), cpu.to_string()]);
        }
        a.extend(
            [
                "-display",
                "none",
                "-monitor",
                "none",
                "-serial",
                "none",
                "-semihosting-config",
                "enable=on,target=native",
            ]
            .iter()
            .map(|s| s.to_string()),
        );
        a
    }
}
