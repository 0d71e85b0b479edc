//! Trains Jang's Mackey–Glass example (2 gbellmf per input, 16 rules, linear) with checking
//! data and prints the best errors and the NDEI.
//!
//! `cargo run -p fuzzymap-anfis --example mackey_glass --release [epochs]`

use fuzzymap_anfis::{genfis_grid, train, AnfisOptions, Dataset, MfType, OutputType, Result};

fn main() -> Result<()> {
    let epochs = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(500);
    let trn = Dataset::parse(include_str!("../tests/data/mg_train.csv"), "mg_train.csv")?;
    let chk = Dataset::parse(include_str!("../tests/data/mg_check.csv"), "mg_check.csv")?;
    let init = genfis_grid(&trn, &[2], MfType::Gbellmf, OutputType::Linear)?;
    let options = AnfisOptions {
        epochs,
        ..AnfisOptions::default()
    };
    let start = std::time::Instant::now();
    let t = train(&init, &trn, Some(&chk), &options, &mut ())?;
    let per_epoch = start.elapsed().as_secs_f64() / t.history.len() as f64;
    let y = trn.targets();
    let mean = y.iter().sum::<f64>() / y.len() as f64;
    let std = (y.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / y.len() as f64).sqrt();
    println!(
        "best trn RMSE {:.6} at epoch {}",
        t.best_trn.1, t.best_trn.0
    );
    if let Some((e, c)) = t.best_chk {
        println!("best chk RMSE {c:.6} at epoch {e}, NDEI {:.5}", c / std);
    }
    println!("{:.3} ms per epoch", per_epoch * 1e3);
    Ok(())
}
