//! Integration tests of the `fuzzymap` binary (one test binary, one module per subcommand).

mod eval;
