//! ANFIS Editor mode: repeated two-epoch runs with the step size held.

use fuzzymap_anfis::{genfis_grid, train, AnfisOptions, MfType, OutputType, Termination};

use crate::common::{data, Recorder, MG_CHK, MG_TRN};

#[test]
fn editor_mode_equals_repeated_two_epoch_runs() {
    let trn = data(MG_TRN, "mg_train.csv");
    let chk = data(MG_CHK, "mg_check.csv");
    let init = genfis_grid(&trn, &[2], MfType::Gbellmf, OutputType::Linear).unwrap();
    let editor = AnfisOptions {
        epochs: 6,
        initial_step: 0.05,
        editor_mode: true,
        ..AnfisOptions::default()
    };
    let mut rec = Recorder::default();
    let e = train(&init, &trn, Some(&chk), &editor, &mut rec).unwrap();
    assert_eq!(e.termination, Termination::MaxEpochs);
    assert_eq!(e.history.len(), 6);
    assert_eq!(rec.seen, e.history);
    assert!(e.history.iter().all(|r| (r.step_size - 0.05).abs() < 1e-18));

    // The GUI loop by hand: anfis(trn, fis, 2 epochs, chk) six times.
    let two = AnfisOptions {
        epochs: 2,
        editor_mode: false,
        ..editor
    };
    let mut fis = init.clone();
    let mut last = None;
    for (i, rec) in e.history.iter().enumerate() {
        let t = train(&fis, &trn, Some(&chk), &two, &mut ()).unwrap();
        assert_eq!(rec.epoch, i + 1);
        assert!((rec.trn_rmse - t.history[0].trn_rmse).abs() < 1e-15);
        assert!((rec.chk_rmse.unwrap() - t.history[0].chk_rmse.unwrap()).abs() < 1e-15);
        fis = t.fis.clone();
        last = Some(t);
    }
    let last = last.unwrap();
    assert_eq!(e.fis, last.fis);
    assert_eq!(e.check_fis, last.check_fis);
    assert!((e.best_trn.1 - last.best_trn.1).abs() < 1e-18);
    assert_eq!(e.best_trn.0, 6);
    // Training improves.
    assert!(e.history[5].trn_rmse < e.history[0].trn_rmse);
}

#[test]
fn editor_mode_stops_on_observer_and_goal() {
    let trn = data(MG_TRN, "mg_train.csv");
    let init = genfis_grid(&trn, &[2], MfType::Gbellmf, OutputType::Linear).unwrap();
    let opts = AnfisOptions {
        epochs: 10,
        editor_mode: true,
        ..AnfisOptions::default()
    };
    let mut rec = Recorder {
        stop_after: Some(3),
        ..Recorder::default()
    };
    let t = train(&init, &trn, None, &opts, &mut rec).unwrap();
    assert_eq!((t.termination, t.history.len()), (Termination::Stopped, 3));
    assert!(t.check_fis.is_none() && t.best_chk.is_none());
    let goal = AnfisOptions {
        error_goal: 1.0,
        ..opts
    };
    let t = train(&init, &trn, None, &goal, &mut ()).unwrap();
    assert_eq!(
        (t.termination, t.history.len()),
        (Termination::ErrorGoal, 1)
    );
}
