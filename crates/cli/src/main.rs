//! The `fuzzymap` command: the whole command line is [`fuzzymap::main`] (in the library, so
//! that the Python binding and the binary share one module tree).

#![forbid(unsafe_code)]

fn main() -> std::process::ExitCode {
    fuzzymap::main()
}
