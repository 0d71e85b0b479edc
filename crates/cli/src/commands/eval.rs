//! `fuzzymap eval MODEL.fis [INPUTS]`: MATLAB `evalfis` on rows of inputs.
//!
//! INPUTS is a file, or stdin when absent or `-`: rows of numbers separated by commas and/or
//! whitespace; blank lines, `#` lines and a non-numeric first line (a header) are skipped.
//! Each row prints one line: the outputs separated by commas, each in the shortest form that
//! reads back exactly (`NaN` for NaN). Warnings (no rule fired, input outside its Range) go to
//! stderr, at most [`MAX_LISTED`] of each kind listed, the rest summarised.

use core::fmt::Write as _;
use core::hint::black_box;
use std::io::{self, BufRead, BufWriter, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{bail, Context};
use fuzzymap_fis::{read_fis_file, Evaluator, FisError, NoFirePolicy};

/// Warnings of one kind listed one by one before the rest is summarised.
const MAX_LISTED: usize = 10;

/// What to output when no rule fires on a row.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum NoFire {
    /// The midpoint of each output's Range (MATLAB's behaviour).
    Midpoint,
    /// NaN.
    Nan,
    /// Stop with an error naming the row.
    Error,
}

impl From<NoFire> for NoFirePolicy {
    fn from(v: NoFire) -> Self {
        match v {
            NoFire::Midpoint => NoFirePolicy::Midpoint,
            NoFire::Nan => NoFirePolicy::Nan,
            NoFire::Error => NoFirePolicy::Error,
        }
    }
}

/// Arguments of `fuzzymap eval`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// The MATLAB .fis file (Sugeno).
    model: PathBuf,
    /// Rows of input values (commas and/or whitespace); stdin when absent or `-`.
    inputs: Option<PathBuf>,
    /// What to output when no rule fires on a row.
    #[arg(long, value_enum, default_value_t = NoFire::Midpoint)]
    no_fire: NoFire,
    /// Instead of reading inputs, time the evaluation on inputs spread over the input ranges.
    #[arg(long)]
    benchmark: bool,
    /// Number of evaluations timed by --benchmark.
    #[arg(long, default_value_t = 1_000_000, requires = "benchmark")]
    samples: usize,
}

/// Runs `fuzzymap eval`.
pub(crate) fn run(args: Args) -> anyhow::Result<ExitCode> {
    let (fis, warnings) = read_fis_file(&args.model)?;
    for w in &warnings {
        eprintln!("warning: {}: {w}", args.model.display());
    }
    let evaluator = Evaluator::new(fis).map_err(|e| FisError::InFile {
        path: args.model.display().to_string(),
        source: Box::new(e),
    })?;
    if args.benchmark {
        return benchmark(&evaluator, args.samples);
    }
    let policy = NoFirePolicy::from(args.no_fire);
    let (name, reader): (String, Box<dyn BufRead>) = match &args.inputs {
        None => ("<stdin>".into(), Box::new(io::stdin().lock())),
        Some(p) if p.as_os_str() == "-" => ("<stdin>".into(), Box::new(io::stdin().lock())),
        Some(p) => {
            let f = std::fs::File::open(p).with_context(|| format!("{}", p.display()))?;
            (p.display().to_string(), Box::new(io::BufReader::new(f)))
        }
    };
    let stdout = io::stdout();
    let mut out = BufWriter::new(stdout.lock());
    let mut report = Report::default();
    let result = eval_rows(&evaluator, policy, &name, reader, &mut out, &mut report);
    let flushed = out.flush();
    report.print(&name);
    match (result, flushed) {
        (Err(e), _) => Err(e),
        (Ok(()), Err(e)) if e.kind() == io::ErrorKind::BrokenPipe => Ok(ExitCode::SUCCESS),
        (Ok(()), Err(e)) => Err(e).context("writing the outputs"),
        (Ok(()), Ok(())) => Ok(ExitCode::SUCCESS),
    }
}

/// The warnings of a run: line numbers of the rows concerned.
#[derive(Debug, Default)]
struct Report {
    no_fire: Vec<usize>,
    out_of_range: Vec<(usize, String)>,
}

impl Report {
    fn print(&self, name: &str) {
        for line in self.no_fire.iter().take(MAX_LISTED) {
            eprintln!("warning: {name}: line {line}: no rule fired");
        }
        if self.no_fire.len() > MAX_LISTED {
            eprintln!(
                "warning: {name}: no rule fired on {} rows in all ({} more not listed)",
                self.no_fire.len(),
                self.no_fire.len() - MAX_LISTED
            );
        }
        for (line, what) in self.out_of_range.iter().take(MAX_LISTED) {
            eprintln!("warning: {name}: line {line}: input out of range: {what}");
        }
        if self.out_of_range.len() > MAX_LISTED {
            eprintln!(
                "warning: {name}: input out of range on {} rows in all ({} more not listed)",
                self.out_of_range.len(),
                self.out_of_range.len() - MAX_LISTED
            );
        }
    }
}

/// Parses one row; `Ok(None)` for a line that holds no number-like token.
fn parse_row(line: &str, row: &mut Vec<f64>) -> Result<(), (usize, String)> {
    row.clear();
    let mut col = 1;
    for tok in line.split(|c: char| c == ',' || c.is_whitespace()) {
        if !tok.is_empty() {
            match tok.parse::<f64>() {
                Ok(v) => row.push(v),
                Err(_) => return Err((col, tok.to_string())),
            }
        }
        col += tok.chars().count() + 1;
    }
    Ok(())
}

fn eval_rows(
    ev: &Evaluator<f64>,
    policy: NoFirePolicy,
    name: &str,
    reader: Box<dyn BufRead>,
    out: &mut impl Write,
    report: &mut Report,
) -> anyhow::Result<()> {
    let n = ev.num_inputs();
    let fis = ev.fis();
    let mut row = Vec::with_capacity(n);
    let mut y = vec![0.0; ev.num_outputs()];
    let mut text = String::new();
    let mut first_content = true;
    for (i, line) in reader.lines().enumerate() {
        let lineno = i + 1;
        let line = line.with_context(|| format!("{name}: line {lineno}: reading"))?;
        let t = line.trim().trim_start_matches('\u{feff}');
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        let header = core::mem::replace(&mut first_content, false);
        if let Err((col, tok)) = parse_row(t, &mut row) {
            if header {
                continue;
            }
            bail!("{name}: line {lineno}, column {col}: found '{tok}', expected a number");
        }
        if row.len() != n {
            bail!(
                "{name}: line {lineno}: found {} value(s), expected {n} (one per input of the model)",
                row.len()
            );
        }
        let mut outside = String::new();
        for (k, (x, var)) in row.iter().zip(&fis.inputs).enumerate() {
            if *x < var.range[0] || *x > var.range[1] {
                let _ = write!(
                    outside,
                    "{}input {} = {x} outside Range [{} {}]",
                    if outside.is_empty() { "" } else { "; " },
                    k + 1,
                    var.range[0],
                    var.range[1]
                );
            }
        }
        if !outside.is_empty() {
            report.out_of_range.push((lineno, outside));
        }
        let firing = ev.evaluate(&row, &mut y, policy).map_err(|e| match e {
            FisError::NoRuleFired => {
                anyhow::anyhow!("{name}: line {lineno}: no rule fired (--no-fire error)")
            }
            e => anyhow::anyhow!("{name}: line {lineno}: {e}"),
        })?;
        if !firing.fired {
            report.no_fire.push(lineno);
        }
        text.clear();
        for (k, v) in y.iter().enumerate() {
            if k > 0 {
                text.push(',');
            }
            let _ = write!(text, "{v}");
        }
        text.push('\n');
        if let Err(e) = out.write_all(text.as_bytes()) {
            if e.kind() == io::ErrorKind::BrokenPipe {
                return Ok(());
            }
            return Err(e).context("writing the outputs");
        }
    }
    Ok(())
}

/// Times `samples` evaluations on inputs spread over the ranges (a Halton sequence, so every
/// region of the input space is visited) and prints the rate and the path.
fn benchmark(ev: &Evaluator<f64>, samples: usize) -> anyhow::Result<ExitCode> {
    if samples == 0 {
        bail!("--samples must be at least 1");
    }
    const PRIMES: [u64; 16] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53];
    let n = ev.num_inputs();
    let fis = ev.fis();
    // At most 4096 distinct points, cycled: the timing covers evaluation, not memory traffic.
    let distinct = samples.min(4096);
    let mut points = Vec::with_capacity(distinct * n);
    for s in 0..distinct {
        for (i, var) in fis.inputs.iter().enumerate() {
            let u = halton(s as u64 + 1, PRIMES[i % PRIMES.len()]);
            points.push(var.range[0] + u * (var.range[1] - var.range[0]));
        }
    }
    let mut y = vec![0.0; ev.num_outputs()];
    let mut checksum = 0.0;
    let start = Instant::now();
    for s in 0..samples {
        let k = (s % distinct) * n;
        let x = black_box(&points[k..k + n]);
        // The no-fire case takes the midpoint: it is part of what a control loop pays.
        ev.evaluate(x, &mut y, NoFirePolicy::Midpoint)?;
        checksum += black_box(y[0]);
    }
    let secs = start.elapsed().as_secs_f64();
    black_box(checksum);
    let rate = samples as f64 / secs.max(1e-12);
    println!("evals_per_second: {rate:.0}");
    println!("path: {}", ev.path());
    println!("samples: {samples}");
    println!("ns_per_eval: {:.1}", 1e9 / rate);
    Ok(ExitCode::SUCCESS)
}

/// The radical inverse of `i` in base `b` (Halton sequence), in [0, 1).
fn halton(mut i: u64, b: u64) -> f64 {
    let (mut f, mut r) = (1.0, 0.0);
    while i > 0 {
        f /= b as f64;
        r += f * (i % b) as f64;
        i /= b;
    }
    r
}
