//! Every conformance set evaluates to `expected` within 1e-12 relative to max(1, |expected|),
//! on the general path and (where it applies) the compiled path, in f64.

use std::path::{Path, PathBuf};

use fuzzymap_fis::{read_fis, CompiledGrid, EvalPath, Evaluator, Fis, NoFirePolicy};

pub(crate) fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/conformance")
}

/// A set: the system and its rows (inputs, expected outputs).
pub(crate) struct Set {
    pub(crate) name: String,
    pub(crate) fis: Fis<f64>,
    pub(crate) rows: Vec<(Vec<f64>, Vec<f64>)>,
}

pub(crate) fn sets() -> Vec<Set> {
    let mut names: Vec<PathBuf> = std::fs::read_dir(data_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "fis"))
        .collect();
    names.sort();
    assert!(names.len() >= 18, "conformance sets missing");
    names
        .into_iter()
        .map(|p| {
            let (fis, warnings) = read_fis(&std::fs::read_to_string(&p).unwrap()).unwrap();
            assert!(warnings.is_empty(), "{p:?}: {warnings:?}");
            let csv = std::fs::read_to_string(p.with_extension("csv")).unwrap();
            let mut lines = csv.lines();
            let header: Vec<&str> = lines.next().unwrap().split(',').collect();
            let n = fis.inputs.len();
            let m = fis.outputs.len();
            assert_eq!(header[n], "expected");
            if m > 1 {
                assert_eq!(header[n + 1], "expected_2");
            }
            let rows = lines
                .filter(|l| !l.trim().is_empty())
                .map(|l| {
                    let v: Vec<&str> = l.split(',').collect();
                    let num = |s: &str| s.parse::<f64>().unwrap();
                    (
                        v[..n].iter().map(|s| num(s)).collect(),
                        v[n..n + m].iter().map(|s| num(s)).collect(),
                    )
                })
                .collect();
            Set {
                name: p.file_stem().unwrap().to_string_lossy().into_owned(),
                fis,
                rows,
            }
        })
        .collect()
}

fn check(name: &str, path: &str, got: &[f64], want: &[f64], x: &[f64]) {
    for (g, w) in got.iter().zip(want) {
        let tol = 1e-12 * w.abs().max(1.0);
        assert!(
            (g - w).abs() <= tol,
            "{name} ({path}) at {x:?}: got {g:?}, expected {w:?}"
        );
    }
}

#[test]
fn every_set_matches_expected_on_every_path() {
    let mut compiled_sets = Vec::new();
    for set in sets() {
        let m = set.fis.outputs.len();
        let compiled = CompiledGrid::compile(&set.fis).ok();
        if compiled.is_some() {
            compiled_sets.push(set.name.clone());
        }
        for (x, want) in &set.rows {
            let mut y = vec![0.0; m];
            set.fis.evaluate(x, &mut y, NoFirePolicy::Midpoint).unwrap();
            check(&set.name, "general", &y, want, x);
            if let Some(c) = &compiled {
                let mut yc = vec![0.0; m];
                c.evaluate(x, &mut yc, NoFirePolicy::Midpoint).unwrap();
                check(&set.name, "compiled", &yc, want, x);
                // The one- and two-input trimf kernels multiply by precomputed reciprocals
                // (not bit-identical to MATLAB's divisions); the rest is bit-identical.
                assert!(
                    (yc[0] - y[0]).abs() <= 1e-12 * y[0].abs().max(1.0),
                    "{}: compiled {} and general {} differ at {x:?}",
                    set.name,
                    yc[0],
                    y[0]
                );
            }
        }
    }
    // The trimf grid layouts (the paper's low-cost maps) must take the compiled path.
    for must in ["t01", "t02", "t09", "t11", "t12"] {
        assert!(
            compiled_sets.iter().any(|s| s.starts_with(must)),
            "{must} not compiled: {compiled_sets:?}"
        );
    }
}

#[test]
fn evaluator_picks_the_compiled_path_for_prod_grids_only() {
    for set in sets() {
        let ev = Evaluator::new(set.fis.clone()).unwrap();
        let prefix = &set.name[..3];
        // Full grids, AND prod, weights 1, one output: trimf (t01, t02, t09, t11, t12) and
        // dense gbellmf/gaussmf (t03, t04, t08, t10, t14) layouts.
        let compiled = [
            "t01", "t02", "t03", "t04", "t08", "t09", "t10", "t11", "t12", "t14",
        ];
        // min AND (t05, t06), weights/NOT/OR (t07, t18, t20), several outputs (t19).
        let general = ["t05", "t06", "t07", "t18", "t19", "t20"];
        if compiled.contains(&prefix) {
            assert_eq!(ev.path(), EvalPath::Compiled, "{}", set.name);
        }
        if general.contains(&prefix) {
            assert_eq!(ev.path(), EvalPath::General, "{}", set.name);
        }
    }
}

#[test]
fn f32_is_close_to_expected() {
    for set in sets() {
        let f = set.fis.cast::<f32>();
        let m = f.outputs.len();
        for (x, want) in &set.rows {
            let x32: Vec<f32> = x.iter().map(|v| *v as f32).collect();
            let mut y = vec![0.0f32; m];
            f.evaluate(&x32, &mut y, NoFirePolicy::Midpoint).unwrap();
            for (g, w) in y.iter().zip(want) {
                // Rounding the inputs and parameters to f32 moves the output by a few
                // f32 ulps times the system's sensitivity; the sets' outputs are O(10).
                assert!(
                    (f64::from(*g) - w).abs() <= 2e-4 * w.abs().max(1.0),
                    "{}: f32 {g} vs {w} at {x:?}",
                    set.name
                );
            }
        }
    }
}

/// Operation counts with the counting scalar: deterministic, platform-independent cost.
#[test]
fn compiled_path_does_fewer_operations() {
    use fuzzymap_real::{Counted, OpCounts};
    // (flops, divisions, comparisons, transcendentals) per evaluation on the compiled path:
    // t02 ([3 2] trimf, constant) takes the two-input kernel: 2 × 2 degrees (a subtraction
    // and a multiplication by a precomputed reciprocal each), 4 rules, one division Σwz/Σw,
    // and one comparison per vertex for the segment search; t03 ([3 3] gbellmf, linear) is
    // dense: 6 degrees with a division each, 9 rules, 9 linear consequents.
    for (name, expected) in [("t02", (24, 1, 9, 0)), ("t03", (111, 13, 0, 0))] {
        let set = sets()
            .into_iter()
            .find(|s| s.name.starts_with(name))
            .unwrap();
        let fis = set.fis.cast::<Counted>();
        let compiled = CompiledGrid::compile(&fis).unwrap();
        let (mut general_ops, mut compiled_ops) = (OpCounts::default(), OpCounts::default());
        for (x, _) in &set.rows {
            let x: Vec<Counted> = x.iter().map(|v| Counted(*v)).collect();
            let mut y = [Counted(0.0)];
            OpCounts::reset();
            fis.evaluate(&x, &mut y, NoFirePolicy::Midpoint).unwrap();
            let g = OpCounts::read();
            OpCounts::reset();
            compiled
                .evaluate(&x, &mut y, NoFirePolicy::Midpoint)
                .unwrap();
            let c = OpCounts::read();
            for (acc, v) in [(&mut general_ops, g), (&mut compiled_ops, c)] {
                acc.additions += v.additions;
                acc.multiplications += v.multiplications;
                acc.divisions += v.divisions;
                acc.transcendentals += v.transcendentals;
                acc.comparisons += v.comparisons;
            }
        }
        let n = set.rows.len() as u64;
        let per = |o: &OpCounts| {
            (
                o.flops() / n,
                o.divisions / n,
                o.comparisons / n,
                o.transcendentals / n,
            )
        };
        println!(
            "{name}: general (flops, div, cmp, transc)/eval = {:?}, compiled = {:?}",
            per(&general_ops),
            per(&compiled_ops)
        );
        assert_eq!(per(&compiled_ops), expected, "{name}");
        assert!(compiled_ops.flops() < general_ops.flops());
        assert!(compiled_ops.divisions <= general_ops.divisions);
        assert_eq!(compiled_ops.transcendentals, 0);
    }
}

/// Non-finite inputs take exactly the general path's semantics on the compiled path.
#[test]
fn non_finite_inputs_match_the_general_path() {
    for set in sets() {
        let Ok(c) = CompiledGrid::compile(&set.fis) else {
            continue;
        };
        let n = set.fis.inputs.len();
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for i in 0..n {
                let mut x = set.rows[0].0.clone();
                x[i] = bad;
                let (mut a, mut b) = ([0.0], [0.0]);
                let fa = set
                    .fis
                    .evaluate(&x, &mut a, NoFirePolicy::Midpoint)
                    .unwrap();
                let fb = c.evaluate(&x, &mut b, NoFirePolicy::Midpoint).unwrap();
                assert_eq!(fa, fb, "{} at {x:?}", set.name);
                assert!(a[0].to_bits() == b[0].to_bits(), "{} at {x:?}", set.name);
            }
        }
    }
}

/// Whether the compiled grid path of `fis` is documented as bit-identical to the general path:
/// no trimf input (those take the reciprocal kernels) and no gbellmf with a non-integer b (raised
/// as exp(b ln t)); see `CompiledGrid`.
fn grid_path_is_exact(fis: &Fis<f64>) -> bool {
    use fuzzymap_fis::MembershipFn;
    fis.inputs.iter().all(|v| {
        v.terms.iter().all(|t| match t.mf {
            MembershipFn::Trimf(_) => false,
            MembershipFn::Gbellmf([_, b, _]) => b.fract() == 0.0,
            _ => true,
        })
    })
}

/// The general compiled grid path (shared with the baked maps, `grid_kernel.rs`) gives the
/// general path's bits on every row and on a dense sweep of each set's input ranges.
#[test]
fn the_general_grid_path_is_bit_identical_to_the_general_path() {
    let mut checked = Vec::new();
    for set in sets() {
        let Ok(c) = CompiledGrid::compile(&set.fis) else {
            continue;
        };
        if !grid_path_is_exact(&set.fis) {
            continue;
        }
        let mut points: Vec<Vec<f64>> = set.rows.iter().map(|(x, _)| x.clone()).collect();
        for k in 0..=40 {
            let t = f64::from(k) / 40.0;
            let x = set
                .fis
                .inputs
                .iter()
                .map(|v| v.range[0] + t * (v.range[1] - v.range[0]));
            points.push(x.collect());
        }
        for x in &points {
            let (mut a, mut b) = ([0.0], [0.0]);
            let fa = set.fis.evaluate(x, &mut a, NoFirePolicy::Midpoint).unwrap();
            let fb = c.evaluate(x, &mut b, NoFirePolicy::Midpoint).unwrap();
            assert_eq!(fa, fb, "{} at {x:?}", set.name);
            assert_eq!(a[0].to_bits(), b[0].to_bits(), "{} at {x:?}", set.name);
        }
        checked.push(set.name);
    }
    // The gbellmf b = 2 grids with linear consequents (the ANFIS-initialised maps) are among them.
    assert!(
        checked.iter().any(|s| s.starts_with("t03")),
        "no exact grid set checked: {checked:?}"
    );
}
