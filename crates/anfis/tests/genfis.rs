//! Grid-partition initialisation as MATLAB's genfis1 (spec §3).

use fuzzymap_anfis::{genfis_grid, AnfisError, MfType, OutputType};
use fuzzymap_fis::{Consequent, Defuzz, MembershipFn};

use crate::common::{data, MG_TRN, SINC};

#[test]
fn sinc_grid_parameters_names_and_rules() {
    let d = data(SINC, "sinc_train.csv");
    let f = genfis_grid(&d, &[4], MfType::Gbellmf, OutputType::Linear).unwrap();
    assert_eq!(f.name, "anfis");
    assert_eq!(f.defuzz, Defuzz::WtAver);
    assert_eq!(f.inputs[1].name, "input2");
    assert_eq!(f.inputs[1].terms[2].name, "in2mf3");
    assert_eq!(
        f.inputs[0].range.map(f64::to_bits),
        [-10.0, 10.0f64].map(f64::to_bits)
    );
    let a = 20.0 / 6.0;
    let centres = [-10.0, -10.0 + 20.0 / 3.0, -10.0 + 40.0 / 3.0, 10.0];
    for (t, c) in f.inputs[0].terms.iter().zip(centres) {
        assert_eq!(t.mf, MembershipFn::Gbellmf([a, 2.0, c]));
    }
    assert_eq!(f.rules.len(), 16);
    assert_eq!(f.rules[1].antecedent, [1, 2]);
    assert_eq!(f.rules[4].antecedent, [2, 1]);
    assert_eq!(f.rules[15].consequent, [16]);
    let out = &f.outputs[0];
    assert_eq!(out.name, "output");
    assert_eq!(out.terms[3].name, "out1mf4");
    assert_eq!(out.terms[0].consequent, Consequent::Linear(vec![0.0; 3]));
    assert_eq!(
        out.range.map(f64::to_bits),
        d.target_range().map(f64::to_bits)
    );
}

#[test]
fn mf_shapes_follow_the_table() {
    let d = data(SINC, "sinc_train.csv");
    let a: f64 = 10.0; // 2 MFs on [-10, 10]
    let g = genfis_grid(&d, &[2, 3], MfType::Gaussmf, OutputType::Constant).unwrap();
    assert_eq!(g.rules.len(), 6);
    let MembershipFn::Gaussmf(p) = g.inputs[0].terms[1].mf else {
        panic!("gaussmf expected")
    };
    assert!(
        (p[0] - a / (2.0 * 2f64.ln()).sqrt()).abs() < 1e-15 && p[1].to_bits() == 10.0f64.to_bits()
    );
    assert_eq!(g.outputs[0].terms[5].consequent, Consequent::Constant(0.0));
    let t = genfis_grid(&d, &[2], MfType::Trimf, OutputType::Linear).unwrap();
    assert_eq!(
        t.inputs[0].terms[0].mf,
        MembershipFn::Trimf([-30.0, -10.0, 10.0])
    );
    let z = genfis_grid(&d, &[2], MfType::Trapmf, OutputType::Linear).unwrap();
    let MembershipFn::Trapmf(q) = z.inputs[0].terms[1].mf else {
        panic!("trapmf expected")
    };
    let expected = [10.0 - 14.0, 10.0 - 6.0, 10.0 + 6.0, 10.0 + 14.0];
    assert!(
        q.iter().zip(expected).all(|(x, e)| (x - e).abs() < 1e-12),
        "{q:?}"
    );
}

#[test]
fn mackey_glass_grid() {
    let d = data(MG_TRN, "mg_train.csv");
    let f = genfis_grid(&d, &[2], MfType::Gbellmf, OutputType::Linear).unwrap();
    assert_eq!((f.inputs.len(), f.rules.len()), (4, 16));
    let [lo, hi] = d.input_range(0);
    assert_eq!(
        f.inputs[0].terms[1].mf,
        MembershipFn::Gbellmf([(hi - lo) / 2.0, 2.0, hi])
    );
}

#[test]
fn bad_mf_counts() {
    let d = data(SINC, "sinc_train.csv");
    let e = genfis_grid(&d, &[2, 2, 2], MfType::Gbellmf, OutputType::Linear).unwrap_err();
    assert_eq!(
        e,
        AnfisError::MfCountLength {
            given: 3,
            inputs: 2
        }
    );
    let e = genfis_grid(&d, &[3, 1], MfType::Gbellmf, OutputType::Linear).unwrap_err();
    assert_eq!(e, AnfisError::TooFewMfs { input: 2, count: 1 });
}
