//! A plain (untraced) run of one firmware under QEMU: its torques and stack high-water mark.

use core::time::Duration;
use std::io::Read;
use std::path::Path;
use std::process::{Command, Stdio};
use std::thread;
use std::time::Instant;

use anyhow::{bail, Context, Result};

use crate::target::Target;

/// What the firmware printed.
#[derive(Debug, Clone)]
pub struct Output {
    /// Torque per state (one value per joint), in the firmware's order, N m.
    pub torques: Vec<Vec<f32>>,
    /// Stack high-water mark, bytes.
    pub stack_bytes: u64,
}

/// Longest a plain run may take.
const TIMEOUT: Duration = Duration::from_secs(120);

/// Runs `elf` on `target`'s board and parses its semihosting output.
pub fn run(target: &Target, elf: &Path) -> Result<Output> {
    let mut child = Command::new("qemu-system-arm")
        .args(target.qemu_args())
        .arg("-kernel")
        .arg(elf)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .context("starting qemu-system-arm (install qemu-system-arm)")?;
    let mut stdout = child.stdout.take().context("qemu stdout")?;
    let reader = thread::spawn(move || {
        let mut s = String::new();
        stdout.read_to_string(&mut s).map(|_| s)
    });
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait()? {
            break status;
        }
        if start.elapsed() > TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            bail!("{}: no exit within {TIMEOUT:?}", elf.display());
        }
        thread::sleep(Duration::from_millis(5));
    };
    let text = reader
        .join()
        .map_err(|_| anyhow::anyhow!("stdout reader panicked"))??;
    let mut stderr = String::new();
    if let Some(mut e) = child.stderr.take() {
        let _ = e.read_to_string(&mut stderr);
    }
    if !status.success() {
        bail!(
            "{} exited with {status} on {}:\n{}{}",
            elf.display(),
            target.board,
            text.lines().rev().take(3).collect::<Vec<_>>().join("\n"),
            stderr
        );
    }
    parse(&text).with_context(|| format!("output of {}", elf.display()))
}

fn hex_f32(s: Option<&str>) -> Option<f32> {
    u32::from_str_radix(s?, 16).ok().map(f32::from_bits)
}

/// Parses `tau K HEX …` (one HEX per joint, every line as many), `stack N` and `done` lines.
pub fn parse(text: &str) -> Result<Output> {
    let mut torques = Vec::new();
    let mut stack = None;
    let mut done = false;
    for (n, line) in text.lines().enumerate() {
        let mut it = line.split_whitespace();
        match it.next() {
            Some("tau") => {
                let k: usize = it.next().and_then(|k| k.parse().ok()).with_context(|| {
                    format!("line {}: `{line}`: expected `tau K HEX HEX`", n + 1)
                })?;
                if k != torques.len() {
                    bail!("line {}: torque {k} out of order", n + 1);
                }
                let tau: Option<Vec<f32>> = it.map(|h| hex_f32(Some(h))).collect();
                match tau {
                    Some(tau)
                        if !tau.is_empty()
                            && torques
                                .first()
                                .map_or(true, |f: &Vec<f32>| f.len() == tau.len()) =>
                    {
                        torques.push(tau)
                    }
                    _ => bail!(
                        "line {}: `{line}`: expected `tau K HEX …` (as many HEX as the first line)",
                        n + 1
                    ),
                }
            }
            Some("stack") => {
                stack = it.next().and_then(|s| s.parse().ok());
            }
            Some("done") => done = true,
            Some("error:") => bail!("line {}: the firmware reported `{line}`", n + 1),
            _ => {}
        }
    }
    if !done {
        bail!("the firmware did not print `done`");
    }
    Ok(Output {
        torques,
        stack_bytes: stack.context("no `stack N` line")?,
    })
}

/// Distance in units in the last place between two f32: 0 only for the same bits (+0 and −0
/// count 1 apart); `u64::MAX` when one is NaN.
pub fn ulp_distance(a: f32, b: f32) -> u64 {
    fn ordered(x: f32) -> i64 {
        let i = x.to_bits() as i32;
        i64::from(if i < 0 { i32::MIN.wrapping_sub(i) } else { i })
    }
    if a.to_bits() == b.to_bits() {
        return 0;
    }
    if a.is_nan() || b.is_nan() {
        return u64::MAX;
    }
    ordered(a).abs_diff(ordered(b)).max(1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn output_parses() {
        let o = parse("firmware pd\ntau 0 3f800000 c0000000\nstack 440\ndone\n").unwrap();
        assert_eq!(o.torques, vec![vec![1.0, -2.0]]);
        assert_eq!(o.stack_bytes, 440);
        let o = parse("tau 0 3f800000 c0000000 00000000\nstack 8\ndone\n").unwrap();
        assert_eq!(o.torques, vec![vec![1.0, -2.0, 0.0]]);
        assert!(parse("tau 0 3f800000 c0000000\ntau 1 3f800000\nstack 8\ndone\n").is_err());
        assert!(parse("tau 0 3f800000 c0000000\n").is_err());
        assert!(parse("error: panic\ndone\n").is_err());
    }

    #[test]
    fn ulps_count_representable_steps() {
        assert_eq!(ulp_distance(1.0, 1.0), 0);
        assert_eq!(ulp_distance(1.0, f32::from_bits(1.0f32.to_bits() + 3)), 3);
        assert_eq!(
            ulp_distance(-1.0, f32::from_bits((-1.0f32).to_bits() + 2)),
            2
        );
        assert_eq!(ulp_distance(f32::from_bits(1), -f32::from_bits(1)), 2);
    }
}
