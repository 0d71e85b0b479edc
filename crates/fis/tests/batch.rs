//! The column-batched evaluator gives [`Fis::evaluate`]'s outputs bit for bit on every
//! conformance set it accepts (and so MATLAB's to 1e-12), over full and partial blocks, with
//! every no-fire policy; it refuses the systems it does not batch.

use fuzzymap_fis::{BatchEvaluator, FisError, NoFirePolicy, BATCH_ROWS};

use crate::conformance::sets;

/// Evaluates `rows` through the batch evaluator, `BATCH_ROWS` at a time.
fn batched(
    b: &BatchEvaluator<f64>,
    rows: &[Vec<f64>],
    policy: NoFirePolicy,
) -> Result<Vec<f64>, (usize, FisError)> {
    let (n, m) = (b.num_inputs(), b.num_outputs());
    let mut out = vec![0.0; rows.len() * m];
    let mut cols = vec![0.0; n * BATCH_ROWS];
    for (c, (block, y)) in rows
        .chunks(BATCH_ROWS)
        .zip(out.chunks_mut(BATCH_ROWS * m))
        .enumerate()
    {
        for (r, row) in block.iter().enumerate() {
            for (i, &v) in row.iter().enumerate() {
                cols[i * BATCH_ROWS + r] = v;
            }
        }
        b.evaluate_block(&cols, block.len(), y, policy)
            .map_err(|(r, e)| (c * BATCH_ROWS + r, e))?;
    }
    Ok(out)
}

#[test]
fn batch_is_bit_identical_to_the_general_path() {
    let mut batched_sets = Vec::new();
    for set in sets() {
        let Some(b) = BatchEvaluator::new(&set.fis) else {
            continue;
        };
        // Repeat the rows past two blocks, ending in a partial one.
        let rows: Vec<Vec<f64>> = set
            .rows
            .iter()
            .map(|(x, _)| x.clone())
            .cycle()
            .take(2 * BATCH_ROWS + 37)
            .collect();
        for policy in [NoFirePolicy::Midpoint, NoFirePolicy::Nan] {
            let got = batched(&b, &rows, policy).unwrap();
            let m = set.fis.outputs.len();
            for (x, g) in rows.iter().zip(got.chunks(m)) {
                let mut want = vec![0.0; m];
                set.fis.evaluate(x, &mut want, policy).unwrap();
                let bits = |v: &[f64]| v.iter().map(|f| f.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(g), bits(&want), "{} at {x:?}", set.name);
            }
        }
        batched_sets.push(set.name);
    }
    for name in [
        "t03_2in_33_gbell_linear",
        "t04_2in_23_gauss_linear",
        "t14_gbell_nonint_b",
    ] {
        assert!(
            batched_sets.iter().any(|s| s == name),
            "{name} not batched: {batched_sets:?}"
        );
    }
}

#[test]
fn batch_reports_the_first_row_where_no_rule_fired() {
    let set = sets()
        .into_iter()
        .find(|s| s.name == "t09_zero_firing_gaps")
        .unwrap();
    let b = BatchEvaluator::new(&set.fis).unwrap();
    let rows: Vec<Vec<f64>> = set.rows.iter().map(|(x, _)| x.clone()).collect();
    let first = rows
        .iter()
        .position(|x| {
            let mut y = vec![0.0; set.fis.outputs.len()];
            set.fis.evaluate(x, &mut y, NoFirePolicy::Error).is_err()
        })
        .unwrap();
    let err = batched(&b, &rows, NoFirePolicy::Error).unwrap_err();
    assert_eq!(err.0, first);
    assert!(matches!(err.1, FisError::NoRuleFired));
}

#[test]
fn or_rules_min_and_not_are_not_batched() {
    for set in sets() {
        let f = &set.fis;
        let unbatchable = f.and_method != fuzzymap_fis::AndMethod::Prod
            || f.rules.iter().any(|r| {
                r.connection != fuzzymap_fis::Connection::And || r.antecedent.iter().any(|&c| c < 0)
            });
        assert_eq!(
            BatchEvaluator::new(f).is_none(),
            unbatchable,
            "{}",
            set.name
        );
    }
}

#[test]
fn wrong_buffer_lengths_are_errors() {
    let set = sets().into_iter().next().unwrap();
    let b = BatchEvaluator::new(&set.fis).unwrap();
    let mut out = vec![0.0; 3 * b.num_outputs()];
    let short = vec![0.0; BATCH_ROWS * b.num_inputs() - 1];
    assert!(b
        .evaluate_block(&short, 3, &mut out, NoFirePolicy::Nan)
        .is_err());
    let cols = vec![0.0; BATCH_ROWS * b.num_inputs()];
    assert!(b
        .evaluate_block(&cols, 4, &mut out, NoFirePolicy::Nan)
        .is_err());
    assert!(b
        .evaluate_block(&cols, BATCH_ROWS + 1, &mut out, NoFirePolicy::Nan)
        .is_err());
}
