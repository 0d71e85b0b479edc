//! stdout and stderr without panics.
//!
//! `println!` panics when stdout is closed or full ("failed printing to stdout"). Every command
//! writes its results with [`out!`]/[`outln!`] instead: they return a [`StdoutError`] through
//! `?`, and `main` turns it into the exit status (see [`exit_for`]), as ripgrep does:
//!
//! - a **broken pipe** (`fuzzymap … | head -1`) ends the program quietly with status 0: the
//!   reader has what it wanted;
//! - any other failure (`> /dev/full`: no space left on device) is an error naming stdout,
//!   status 2.
//!
//! Warnings and progress go to stderr with [`errln!`], which never fails: when stderr itself
//! is gone there is nowhere left to report to, so the text is dropped (the exit status still
//! tells). Progress bars (indicatif) already ignore failed draws.

use core::fmt;
use std::io::{self, Write as _};
use std::process::ExitCode;

/// Writing the results to stdout failed.
#[derive(Debug, thiserror::Error)]
#[error("writing to stdout: {0}")]
pub(crate) struct StdoutError(#[source] pub(crate) io::Error);

impl StdoutError {
    /// Whether the reader went away (a closed pipe), which is not an error of ours.
    pub(crate) fn is_broken_pipe(&self) -> bool {
        self.0.kind() == io::ErrorKind::BrokenPipe
    }
}

/// Writes `args` to stdout (locked, so concurrent lines do not interleave).
///
/// # Errors
/// [`StdoutError`] when the write fails.
pub(crate) fn write_out(args: fmt::Arguments<'_>) -> Result<(), StdoutError> {
    io::stdout().lock().write_fmt(args).map_err(StdoutError)
}

/// Flushes stdout (its buffer holds the last partial line).
///
/// # Errors
/// [`StdoutError`] when the flush fails.
pub(crate) fn flush_out() -> Result<(), StdoutError> {
    io::stdout().lock().flush().map_err(StdoutError)
}

/// Writes `args` to stderr, ignoring failure (see the module documentation).
pub(crate) fn write_err(args: fmt::Arguments<'_>) {
    let _ = io::stderr().lock().write_fmt(args);
}

/// The exit status and the message (if any) for a command's error: a broken pipe on stdout is
/// success without a message; everything else is status 2 with the error's text.
pub(crate) fn exit_for(e: &anyhow::Error) -> (ExitCode, Option<String>) {
    let broken_pipe = e.chain().any(|c| {
        c.downcast_ref::<StdoutError>()
            .is_some_and(StdoutError::is_broken_pipe)
    });
    if broken_pipe {
        (ExitCode::SUCCESS, None)
    } else {
        (ExitCode::from(2), Some(error_text(e)))
    }
}

/// The text of an error and its causes, `outer: inner: innermost`, each cause once: many error
/// types already print their source inside their own message (`{path}: {source}`), so a cause
/// whose text the message so far already ends with is not repeated.
pub fn error_text(e: &anyhow::Error) -> String {
    let mut text = String::new();
    for cause in e.chain() {
        let c = cause.to_string();
        if text.is_empty() {
            text = c;
        } else if !text.contains(&c) {
            text.push_str(": ");
            text.push_str(&c);
        }
    }
    text
}

/// `print!` that returns a [`StdoutError`] through `?` instead of panicking.
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::stdio::write_out(format_args!($($arg)*))?
    };
}

/// `println!` that returns a [`StdoutError`] through `?` instead of panicking.
macro_rules! outln {
    () => {
        $crate::stdio::write_out(format_args!("\n"))?
    };
    ($($arg:tt)*) => {
        $crate::stdio::write_out(format_args!("{}\n", format_args!($($arg)*)))?
    };
}

/// `eprintln!` that never panics (a failed write to stderr is dropped).
macro_rules! errln {
    ($($arg:tt)*) => {
        $crate::stdio::write_err(format_args!("{}\n", format_args!($($arg)*)))
    };
}

pub(crate) use {errln, out, outln};

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, thiserror::Error)]
    #[error("inner.fis: line 1: missing [System] section")]
    struct Inner;

    #[derive(Debug, thiserror::Error)]
    #[error("outer: {0}")]
    struct PrintsItsSource(#[source] Inner);

    #[test]
    fn error_text_prints_each_cause_once() {
        let e = anyhow::Error::new(PrintsItsSource(Inner)).context("loading maps");
        assert_eq!(
            error_text(&e),
            "loading maps: outer: inner.fis: line 1: missing [System] section"
        );
    }

    #[test]
    fn error_text_keeps_causes_not_yet_printed() {
        let e = anyhow::Error::new(Inner).context("loading maps");
        assert_eq!(
            error_text(&e),
            "loading maps: inner.fis: line 1: missing [System] section"
        );
    }

    #[test]
    fn broken_pipe_on_stdout_is_success_without_a_message() {
        let e = anyhow::Error::new(StdoutError(io::Error::from(io::ErrorKind::BrokenPipe)))
            .context("printing the table");
        let (code, msg) = exit_for(&e);
        assert_eq!(
            (format!("{code:?}"), msg),
            (format!("{:?}", ExitCode::SUCCESS), None)
        );
    }

    /// A terminal whose every write fails (closed, hung up).
    #[derive(Debug)]
    struct DeadTerminal;

    impl indicatif::TermLike for DeadTerminal {
        fn width(&self) -> u16 {
            80
        }
        fn move_cursor_up(&self, _: usize) -> io::Result<()> {
            Err(io::ErrorKind::BrokenPipe.into())
        }
        fn move_cursor_down(&self, _: usize) -> io::Result<()> {
            Err(io::ErrorKind::BrokenPipe.into())
        }
        fn move_cursor_right(&self, _: usize) -> io::Result<()> {
            Err(io::ErrorKind::BrokenPipe.into())
        }
        fn move_cursor_left(&self, _: usize) -> io::Result<()> {
            Err(io::ErrorKind::BrokenPipe.into())
        }
        fn write_line(&self, _: &str) -> io::Result<()> {
            Err(io::ErrorKind::BrokenPipe.into())
        }
        fn write_str(&self, _: &str) -> io::Result<()> {
            Err(io::ErrorKind::BrokenPipe.into())
        }
        fn clear_line(&self) -> io::Result<()> {
            Err(io::ErrorKind::BrokenPipe.into())
        }
        fn flush(&self) -> io::Result<()> {
            Err(io::ErrorKind::BrokenPipe.into())
        }
    }

    #[test]
    fn progress_bar_on_a_dead_terminal_does_not_panic() {
        // What anfis, train and reproduce do with their bars (never `set_tab_width`, the one
        // indicatif call that unwraps a failed draw).
        let target = indicatif::ProgressDrawTarget::term_like(Box::new(DeadTerminal));
        let bar = indicatif::ProgressBar::with_draw_target(Some(10), target);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{pos}/{len} {bar:30} {msg}").unwrap(),
        );
        for i in 0..10 {
            bar.set_position(i);
            bar.set_message(format!("step {i}"));
            bar.inc(1);
            bar.println("a line above the bar");
        }
        bar.finish_and_clear();
    }

    #[test]
    fn a_full_stdout_is_an_error_naming_stdout() {
        let e = anyhow::Error::new(StdoutError(io::Error::from_raw_os_error(28)));
        let (code, msg) = exit_for(&e);
        assert_eq!(format!("{code:?}"), format!("{:?}", ExitCode::from(2)));
        assert!(msg.unwrap().starts_with("writing to stdout: "));
    }
}
