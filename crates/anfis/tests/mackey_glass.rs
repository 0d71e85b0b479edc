//! Jang 1993 Example 4 (Mackey–Glass), 2 gbellmf per input, linear, defaults.

use fuzzymap_anfis::{genfis_grid, predict, train, AnfisOptions, MfType, OutputType};
use fuzzymap_fis::{read_fis, write_fis, Evaluator, NoFirePolicy};

use crate::common::{assert_curve, curve, data, MG_CHK, MG_CURVE, MG_TRN};

#[test]
fn mackey_glass_500_epochs() {
    let trn = data(MG_TRN, "mg_train.csv");
    let chk = data(MG_CHK, "mg_check.csv");
    let init = genfis_grid(&trn, &[2], MfType::Gbellmf, OutputType::Linear).unwrap();
    let opts = AnfisOptions {
        epochs: 500,
        ..AnfisOptions::default()
    };
    let t = train(&init, &trn, Some(&chk), &opts, &mut ()).unwrap();
    assert_curve(&t.history, &curve(MG_CURVE), 20, 1e-7);
    let last = t.history.last().unwrap();
    let chk_last = last.chk_rmse.unwrap();
    eprintln!(
        "mg: last trn {} chk {chk_last}; best trn {:?} best chk {:?}",
        last.trn_rmse, t.best_trn, t.best_chk
    );
    assert!(last.trn_rmse <= 0.0017 && chk_last <= 0.0017);
    assert!(t.best_trn.1 <= 0.0017 && t.best_chk.unwrap().1 <= 0.0017);
    assert!(t.check_fis.is_some());
}

/// The learner's own evaluation equals fuzzymap-fis's evaluator on the trained system, and
/// the system survives a .fis round trip exactly.
#[test]
fn trained_system_agrees_with_the_fis_engine() {
    let trn = data(MG_TRN, "mg_train.csv");
    let chk = data(MG_CHK, "mg_check.csv");
    let init = genfis_grid(&trn, &[2], MfType::Gbellmf, OutputType::Linear).unwrap();
    let t = train(&init, &trn, Some(&chk), &AnfisOptions::default(), &mut ()).unwrap();
    let (back, warnings) = read_fis(&write_fis(&t.fis)).unwrap();
    assert!(warnings.is_empty());
    assert_eq!(back, t.fis);
    let ours = predict(&t.fis, &chk).unwrap();
    let engine = Evaluator::new(back).unwrap();
    for (k, o) in ours.iter().enumerate() {
        let e = engine.eval1(chk.input(k), NoFirePolicy::Error).unwrap();
        assert!((o - e).abs() < 1e-12, "pair {k}: {o} vs {e}");
    }
}
