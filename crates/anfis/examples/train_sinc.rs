//! Trains Jang's sinc example (4 gbellmf per input, linear) and prints the learning curve.
//!
//! `cargo run -p fuzzymap-anfis --example train_sinc --release [epochs]`

use fuzzymap_anfis::{genfis_grid, train, AnfisOptions, Dataset, EpochRecord, MfType, Observer};
use fuzzymap_anfis::{Control, OutputType, Result};

struct Print;

impl Observer for Print {
    fn on_epoch(&mut self, r: &EpochRecord) -> Control {
        println!("{:4} {:.9} step {:.6}", r.epoch, r.trn_rmse, r.step_size);
        Control::Continue
    }
}

fn main() -> Result<()> {
    let epochs = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(50);
    let data = Dataset::parse(
        include_str!("../tests/data/sinc_train.csv"),
        "sinc_train.csv",
    )?;
    let init = genfis_grid(&data, &[4], MfType::Gbellmf, OutputType::Linear)?;
    let options = AnfisOptions {
        epochs,
        ..AnfisOptions::default()
    };
    let t = train(&init, &data, None, &options, &mut Print)?;
    println!(
        "best training RMSE {:.6} at epoch {}",
        t.best_trn.1, t.best_trn.0
    );
    println!("stopped: {:?}", t.termination);
    Ok(())
}
