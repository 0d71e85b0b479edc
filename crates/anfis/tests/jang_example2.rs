//! Jang 1993 Example 2: output = (1 + x^0.5 + y^−1 + z^−1.5)², data generated here.

use fuzzymap_anfis::{genfis_grid, predict, train, AnfisOptions, Dataset, MfType, OutputType};

fn target(x: f64, y: f64, z: f64) -> f64 {
    (1.0 + x.sqrt() + 1.0 / y + z.powf(-1.5)).powi(2)
}

fn grid(values: &[f64]) -> Dataset {
    let mut rows = Vec::new();
    for &x in values {
        for &y in values {
            for &z in values {
                rows.push(vec![x, y, z, target(x, y, z)]);
            }
        }
    }
    Dataset::from_rows(&rows).unwrap()
}

/// APE = mean(|T − O| / |T|) × 100 %.
fn ape(fis: &fuzzymap_fis::Fis<f64>, d: &Dataset) -> f64 {
    let o = predict(fis, d).unwrap();
    let s: f64 = o
        .iter()
        .zip(d.targets())
        .map(|(o, t)| (t - o).abs() / t.abs())
        .sum();
    100.0 * s / d.len() as f64
}

#[test]
fn jang_example_2_ape() {
    let trn = grid(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
    let chk = grid(&[1.5, 2.5, 3.5, 4.5, 5.5]);
    assert_eq!((trn.len(), chk.len()), (216, 125));
    let init = genfis_grid(&trn, &[2], MfType::Gbellmf, OutputType::Linear).unwrap();
    let opts = AnfisOptions {
        epochs: 200,
        initial_step: 0.1,
        ..AnfisOptions::default()
    };
    let t = train(&init, &trn, Some(&chk), &opts, &mut ()).unwrap();
    let (a_trn, a_chk) = (ape(&t.fis, &trn), ape(&t.fis, &chk));
    eprintln!("Jang example 2: APE_trn {a_trn:.5} % APE_chk {a_chk:.5} %");
    assert!((a_trn / 0.0433 - 1.0).abs() < 0.02, "APE_trn {a_trn}");
    assert!((a_chk / 1.0658 - 1.0).abs() < 0.02, "APE_chk {a_chk}");
}
