//! Backpropagation-only learning and the consequent solvers.

use fuzzymap_anfis::{genfis_grid, train, AnfisOptions, Lse, Method, MfType, OutputType};
use fuzzymap_fis::Consequent;

use crate::common::{assert_curve, curve, data, MG_CHK, MG_CURVE, MG_TRN, SINC};

#[test]
fn backprop_learns_premises_and_consequents() {
    let d = data(SINC, "sinc_train.csv");
    let init = genfis_grid(&d, &[3], MfType::Gaussmf, OutputType::Constant).unwrap();
    let opts = AnfisOptions {
        epochs: 60,
        initial_step: 0.05,
        method: Method::Backprop,
        ..AnfisOptions::default()
    };
    let t = train(&init, &d, None, &opts, &mut ()).unwrap();
    let first = t.history[0].trn_rmse;
    assert!(t.best_trn.1 < 0.9 * first, "{} vs {first}", t.best_trn.1);
    let moved = t.fis.outputs[0]
        .terms
        .iter()
        .any(|term| !matches!(term.consequent, Consequent::Constant(c) if c.abs() < 1e-12));
    assert!(moved);
    assert_ne!(t.fis.inputs[0].terms[0].mf, init.inputs[0].terms[0].mf);
}

#[test]
fn ridge_lse_follows_the_mackey_glass_reference() {
    let trn = data(MG_TRN, "mg_train.csv");
    let chk = data(MG_CHK, "mg_check.csv");
    let init = genfis_grid(&trn, &[2], MfType::Gbellmf, OutputType::Linear).unwrap();
    let opts = AnfisOptions {
        epochs: 20,
        lse: Lse::Ridge,
        ..AnfisOptions::default()
    };
    let t = train(&init, &trn, Some(&chk), &opts, &mut ()).unwrap();
    assert_curve(&t.history, &curve(MG_CURVE), 20, 1e-7);
}
