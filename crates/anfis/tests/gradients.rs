//! Analytic premise gradients against central finite differences, for every trainable MF.

use fuzzymap_anfis::{error_gradient, Dataset};
use fuzzymap_fis::{
    AndMethod, Connection, Consequent, Defuzz, Fis, InputVariable, MembershipFn, OrMethod,
    OutputTerm, OutputVariable, Rule, Term,
};
use proptest::prelude::*;

/// A 2-input, 2 × 2-rule linear system with the given MFs on both inputs.
fn system(mfs: [[MembershipFn<f64>; 2]; 2], cons: &[f64]) -> Fis<f64> {
    let inputs = mfs
        .into_iter()
        .enumerate()
        .map(|(i, pair)| InputVariable {
            name: format!("input{}", i + 1),
            range: [0.0, 1.0],
            terms: pair
                .into_iter()
                .enumerate()
                .map(|(j, mf)| Term {
                    name: format!("in{}mf{}", i + 1, j + 1),
                    mf,
                })
                .collect(),
        })
        .collect();
    let rules = (0..4)
        .map(|r| Rule {
            antecedent: vec![r / 2 + 1, r % 2 + 1],
            consequent: vec![r + 1],
            weight: 1.0,
            connection: Connection::And,
        })
        .collect();
    let terms = (0..4)
        .map(|r| OutputTerm {
            name: format!("out1mf{}", r + 1),
            consequent: Consequent::Linear(cons[3 * r..3 * r + 3].to_vec()),
        })
        .collect();
    Fis {
        name: "t".into(),
        and_method: AndMethod::Prod,
        or_method: OrMethod::Max,
        imp_method: "prod".into(),
        agg_method: "max".into(),
        defuzz: Defuzz::WtAver,
        inputs,
        outputs: vec![OutputVariable {
            name: "output".into(),
            range: [0.0, 1.0],
            terms,
        }],
        rules,
    }
}

fn mf(kind: usize, p: &[f64]) -> MembershipFn<f64> {
    match kind {
        0 => MembershipFn::Gbellmf([p[0], p[1], p[2]]),
        1 => MembershipFn::Gaussmf([p[0], p[1]]),
        2 => MembershipFn::Trimf([p[0], p[1], p[2]]),
        _ => MembershipFn::Trapmf([p[0], p[1], p[2], p[3]]),
    }
}

/// Parameters of MF `j` (0 or 1) of `kind` on [0, 1], perturbed by `u` ∈ [0, 1)^4.
fn params(kind: usize, j: usize, u: &[f64]) -> Vec<f64> {
    let c = j as f64;
    match kind {
        0 => vec![0.4 + 0.4 * u[0], 1.0 + 2.0 * u[1], c + 0.3 * (u[2] - 0.5)],
        1 => vec![0.3 + 0.4 * u[0], c + 0.3 * (u[1] - 0.5)],
        2 => vec![
            c - 1.3 - 0.3 * u[0],
            c + 0.2 * (u[1] - 0.5),
            c + 1.3 + 0.3 * u[2],
        ],
        _ => vec![
            c - 1.4 - 0.3 * u[0],
            c - 0.2 - 0.1 * u[1],
            c + 0.1 + 0.1 * u[2],
            c + 1.3 + 0.3 * u[3],
        ],
    }
}

fn sse(fis: &Fis<f64>, d: &Dataset) -> f64 {
    error_gradient(fis, d).unwrap().sse
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn premise_gradient_matches_central_differences(
        kind in 0usize..4,
        u in prop::collection::vec(0.0f64..1.0, 16),
        xs in prop::collection::vec((0.0f64..1.0, 0.0f64..1.0), 12),
        cons in prop::collection::vec(-1.0f64..1.0, 12),
    ) {
        let p: Vec<Vec<f64>> = (0..4).map(|m| params(kind, m % 2, &u[4 * m..4 * m + 4])).collect();
        let fis = system([[mf(kind, &p[0]), mf(kind, &p[1])], [mf(kind, &p[2]), mf(kind, &p[3])]], &cons);
        // Keep finite differences off the kinks of trimf/trapmf.
        let h = 1e-6;
        for &(x1, x2) in &xs {
            for (m, q) in p.iter().enumerate() {
                let x = if m < 2 { x1 } else { x2 };
                prop_assume!(kind < 2 || q.iter().all(|v| (v - x).abs() > 1e-3));
            }
        }
        let rows: Vec<Vec<f64>> = xs.iter().enumerate()
            .map(|(k, &(a, b))| vec![a, b, (k as f64 * 0.7).sin()]).collect();
        let d = Dataset::from_rows(&rows).unwrap();
        let g = error_gradient(&fis, &d).unwrap();
        let mut idx = 0;
        for i in 0..2 {
            for j in 0..2 {
                for q in 0..fis.inputs[i].terms[j].mf.params().len() {
                    let mut plus = fis.clone();
                    plus.inputs[i].terms[j].mf.params_mut()[q] += h;
                    let mut minus = fis.clone();
                    minus.inputs[i].terms[j].mf.params_mut()[q] -= h;
                    let fd = (sse(&plus, &d) - sse(&minus, &d)) / (2.0 * h);
                    let an = g.premise[idx];
                    prop_assert!((fd - an).abs() <= 1e-5 * (1.0 + an.abs()),
                        "kind {} input {} mf {} param {}: fd {} analytic {}", kind, i, j, q, fd, an);
                    idx += 1;
                }
            }
        }
        prop_assert_eq!(idx, g.premise.len());
    }
}
