//! Property tests: the reader never panics, write∘read is exact, compiled ≡ general,
//! f32 ≈ f64.

use fuzzymap_fis::{
    read_fis, write_fis, AndMethod, CompiledGrid, Connection, Consequent, Defuzz, EvalPath,
    Evaluator, Fis, InputVariable, MembershipFn, NoFirePolicy, OrMethod, OutputTerm,
    OutputVariable, Rule, Term,
};
use proptest::prelude::*;

/// A sorted triple a ≤ b ≤ c from three numbers.
fn sorted3(mut v: [f64; 3]) -> [f64; 3] {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v
}

fn any_mf() -> impl Strategy<Value = MembershipFn<f64>> {
    let r = || -10.0..10.0f64;
    let pos = || 0.05..5.0f64;
    prop_oneof![
        prop::array::uniform3(r()).prop_map(|p| MembershipFn::Trimf(sorted3(p))),
        prop::array::uniform4(r()).prop_map(|mut p| {
            p.sort_by(|a, b| a.partial_cmp(b).unwrap());
            MembershipFn::Trapmf(p)
        }),
        (pos(), 0.3..4.0f64, r()).prop_map(|(a, b, c)| MembershipFn::Gbellmf([a, b, c])),
        (pos(), r()).prop_map(|(s, c)| MembershipFn::Gaussmf([s, c])),
        (pos(), r(), pos(), r()).prop_map(|(a, b, c, d)| MembershipFn::Gauss2mf([a, b, c, d])),
        (-5.0..5.0f64, r()).prop_map(|(a, c)| MembershipFn::Sigmf([a, c])),
        (-5.0..5.0f64, r(), -5.0..5.0f64, r())
            .prop_map(|(a, b, c, d)| MembershipFn::Dsigmf([a, b, c, d])),
        (-5.0..5.0f64, r(), -5.0..5.0f64, r())
            .prop_map(|(a, b, c, d)| MembershipFn::Psigmf([a, b, c, d])),
        prop::array::uniform4(r()).prop_map(MembershipFn::Pimf),
        prop::array::uniform2(r()).prop_map(MembershipFn::Smf),
        prop::array::uniform2(r()).prop_map(MembershipFn::Zmf),
    ]
}

/// A random valid system of any shape.
fn any_fis() -> impl Strategy<Value = Fis<f64>> {
    (1usize..4, 1usize..3)
        .prop_flat_map(|(n, m)| {
            let inputs = prop::collection::vec(prop::collection::vec(any_mf(), 1..4), n);
            let outputs = prop::collection::vec(
                prop::collection::vec(
                    prop_oneof![
                        (-10.0..10.0f64).prop_map(Consequent::Constant),
                        prop::collection::vec(-3.0..3.0f64, n + 1).prop_map(Consequent::Linear),
                    ],
                    1..4,
                ),
                m,
            );
            let rules = prop::collection::vec(
                (
                    prop::collection::vec(-3i32..4, n),
                    prop::collection::vec(0i32..4, m),
                    prop_oneof![Just(1.0), 0.0..1.0f64],
                    any::<bool>(),
                ),
                0..10,
            );
            (inputs, outputs, rules, any::<[bool; 3]>(), "[a-z ]{0,8}")
        })
        .prop_map(|(inputs, outputs, rules, flags, name)| {
            let inputs: Vec<InputVariable<f64>> = inputs
                .into_iter()
                .enumerate()
                .map(|(i, mfs)| InputVariable {
                    name: format!("in {i}"),
                    range: [-10.0, 10.0],
                    terms: mfs
                        .into_iter()
                        .enumerate()
                        .map(|(j, mf)| Term {
                            name: format!("mf{j}"),
                            mf,
                        })
                        .collect(),
                })
                .collect();
            let outputs: Vec<OutputVariable<f64>> = outputs
                .into_iter()
                .map(|c| OutputVariable {
                    name: "y".into(),
                    range: [-1.5, 2.25],
                    terms: c
                        .into_iter()
                        .map(|consequent| OutputTerm {
                            name: "o".into(),
                            consequent,
                        })
                        .collect(),
                })
                .collect();
            let rules = rules
                .into_iter()
                .map(|(a, c, weight, or)| Rule {
                    antecedent: a
                        .iter()
                        .zip(&inputs)
                        .map(|(k, v)| k % (v.terms.len() as i32 + 1))
                        .collect(),
                    consequent: c
                        .iter()
                        .zip(&outputs)
                        .map(|(k, v)| k % (v.terms.len() as i32 + 1))
                        .collect(),
                    weight,
                    connection: if or { Connection::Or } else { Connection::And },
                })
                .collect();
            Fis {
                name,
                and_method: if flags[0] {
                    AndMethod::Prod
                } else {
                    AndMethod::Min
                },
                or_method: if flags[1] {
                    OrMethod::Max
                } else {
                    OrMethod::Probor
                },
                imp_method: "prod".into(),
                agg_method: "max".into(),
                defuzz: if flags[2] {
                    Defuzz::WtAver
                } else {
                    Defuzz::WtSum
                },
                inputs,
                outputs,
                rules,
            }
        })
}

/// A random grid-partitioned trimf system: ordered, overlapping MFs (neighbours' vertices
/// chained, optional shoulders at the ends), the full rule grid in grid order.
fn any_grid(max_inputs: usize) -> impl Strategy<Value = Fis<f64>> {
    (1..=max_inputs)
        .prop_flat_map(|n| {
            (
                prop::collection::vec(
                    (
                        prop::collection::vec(0.1..3.0f64, 3..7),
                        any::<[bool; 2]>(),
                        -5.0..5.0f64,
                    ),
                    n,
                ),
                any::<bool>(),
                any::<bool>(),
                any::<u64>(),
                any::<bool>(),
            )
        })
        .prop_map(|(ins, linear, wtsum, seed, dense)| {
            let n = ins.len();
            let inputs: Vec<InputVariable<f64>> = ins
                .into_iter()
                .map(|(gaps, shoulders, start)| {
                    // Vertices v0 < v1 < … ; MF j is [v_j, v_{j+1}, v_{j+2}].
                    let mut v = vec![start];
                    for g in &gaps {
                        v.push(v.last().unwrap() + g);
                    }
                    let k = v.len() - 2;
                    let mut terms: Vec<Term<f64>> = (0..k)
                        .map(|j| Term {
                            name: format!("m{j}"),
                            mf: MembershipFn::Trimf([v[j], v[j + 1], v[j + 2]]),
                        })
                        .collect();
                    if shoulders[0] {
                        terms[0].mf = MembershipFn::Trimf([v[1], v[1], v[2]]);
                    }
                    if shoulders[1] {
                        terms[k - 1].mf = MembershipFn::Trimf([v[k - 1], v[k], v[k]]);
                    }
                    if dense && start < 0.0 {
                        // A gbellmf input instead (all MFs active on the compiled path).
                        for t in &mut terms {
                            let [a, b, c] = match t.mf {
                                MembershipFn::Trimf(p) => p,
                                _ => unreachable!(),
                            };
                            t.mf = MembershipFn::Gbellmf([(c - a).max(0.1) / 2.0, 2.0, b]);
                        }
                    }
                    InputVariable {
                        name: "x".into(),
                        range: [v[1], v[k]],
                        terms,
                    }
                })
                .collect();
            let combos: usize = inputs.iter().map(|v| v.terms.len()).product();
            let mut state = seed | 1;
            let mut rnd = move || {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state % 2001) as f64 / 100.0 - 10.0
            };
            let terms: Vec<OutputTerm<f64>> = (0..combos)
                .map(|_| OutputTerm {
                    name: "o".into(),
                    consequent: if linear {
                        Consequent::Linear((0..=n).map(|_| rnd()).collect())
                    } else {
                        Consequent::Constant(rnd())
                    },
                })
                .collect();
            let mut rules = Vec::with_capacity(combos);
            for r in 0..combos {
                let mut rest = r;
                let mut a = vec![0; n];
                for i in (0..n).rev() {
                    let len = inputs[i].terms.len();
                    a[i] = (rest % len) as i32 + 1;
                    rest /= len;
                }
                rules.push(Rule {
                    antecedent: a,
                    consequent: vec![r as i32 + 1],
                    weight: 1.0,
                    connection: Connection::And,
                });
            }
            Fis {
                name: "grid".into(),
                and_method: AndMethod::Prod,
                or_method: OrMethod::Max,
                imp_method: "prod".into(),
                agg_method: "sum".into(),
                defuzz: if wtsum { Defuzz::WtSum } else { Defuzz::WtAver },
                inputs,
                outputs: vec![OutputVariable {
                    name: "y".into(),
                    range: [-10.0, 10.0],
                    terms,
                }],
                rules,
            }
        })
}

/// Evaluation points for a system: inside and around every input's range, plus vertices.
fn points(fis: &Fis<f64>, u: &[f64]) -> Vec<Vec<f64>> {
    let n = fis.inputs.len();
    let mut pts = Vec::new();
    for chunk in u.chunks(n).filter(|c| c.len() == n) {
        pts.push(
            chunk
                .iter()
                .zip(&fis.inputs)
                .map(|(t, v)| {
                    let (lo, hi) = (v.range[0], v.range[1]);
                    lo - 1.0 + t * (hi - lo + 2.0)
                })
                .collect(),
        );
    }
    // Exactly on vertices (segment boundaries).
    for j in 0..u.len().min(8) {
        pts.push(
            fis.inputs
                .iter()
                .enumerate()
                .map(|(i, v)| {
                    let t = &v.terms[(j + i) % v.terms.len()];
                    t.mf.params()[(j + i) % t.mf.params().len()]
                })
                .collect(),
        );
    }
    pts
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn reader_never_panics_on_arbitrary_text(text in "\\PC{0,400}") {
        let _ = read_fis(&text);
    }

    #[test]
    fn reader_never_panics_on_mutated_files(
        edits in prop::collection::vec((any::<prop::sample::Index>(), 0u8..4, "[\\[\\]'=:,()0-9.eE+\\- \\n\\r%#a-z\\x00\u{feff}]"), 1..8),
        which in 0usize..3,
    ) {
        let base = [
            include_str!("data/conformance/t07_weights_dontcare_not_or.fis"),
            include_str!("data/conformance/t17_sigmoid_s_z_pi_gauss2.fis"),
            include_str!("data/conformance/t19_3in_2out_multi_consequent.fis"),
        ][which];
        let mut chars: Vec<char> = base.chars().collect();
        for (idx, op, s) in &edits {
            let i = idx.index(chars.len() + 1);
            let c = s.chars().next().unwrap_or(' ');
            match op {
                0 => chars.insert(i, c),
                1 if i < chars.len() => { chars.remove(i); }
                2 if i < chars.len() => chars[i] = c,
                _ => {
                    // Duplicate or cut a whole line.
                    let text: String = chars.iter().collect();
                    let lines: Vec<&str> = text.lines().collect();
                    let l = i % lines.len().max(1);
                    let mut out: Vec<&str> = lines.clone();
                    if i % 2 == 0 { out.insert(l, lines[l]); } else { out.remove(l); }
                    chars = out.join("\n").chars().collect();
                }
            }
        }
        let text: String = chars.into_iter().collect();
        if let Ok((fis, _)) = read_fis(&text) {
            // What the reader accepts is valid and evaluates without panicking.
            prop_assert!(fis.validate().is_ok());
            let ev = Evaluator::new(fis).unwrap();
            let x = vec![0.5; ev.num_inputs()];
            let mut y = vec![0.0; ev.num_outputs()];
            let _ = ev.evaluate(&x, &mut y, NoFirePolicy::Nan);
        }
    }

    #[test]
    fn write_read_is_exact(fis in any_fis(), u in prop::collection::vec(0.0..1.0f64, 12)) {
        prop_assert!(fis.validate().is_ok(), "{:?}", fis.validate());
        let text = write_fis(&fis);
        let (back, warnings) = read_fis(&text).map_err(|e| TestCaseError::fail(format!("{e}\n{text}")))?;
        prop_assert!(warnings.is_empty());
        prop_assert_eq!(&back, &fis);
        prop_assert_eq!(write_fis(&back), text);
        let m = fis.outputs.len();
        for x in points(&fis, &u) {
            let (mut a, mut b) = (vec![0.0; m], vec![0.0; m]);
            fis.evaluate(&x, &mut a, NoFirePolicy::Nan).unwrap();
            back.evaluate(&x, &mut b, NoFirePolicy::Nan).unwrap();
            for (p, q) in a.iter().zip(&b) {
                prop_assert_eq!(p.to_bits(), q.to_bits());
            }
        }
    }

    #[test]
    fn compiled_equals_general_on_grids(fis in any_grid(3), u in prop::collection::vec(0.0..1.0f64, 60)) {
        let c = CompiledGrid::compile(&fis).unwrap();
        prop_assert_eq!(Evaluator::new(fis.clone()).unwrap().path(), EvalPath::Compiled);
        for x in points(&fis, &u) {
            let (mut a, mut b) = ([0.0], [0.0]);
            let fa = fis.evaluate(&x, &mut a, NoFirePolicy::Nan).unwrap();
            let fb = c.evaluate(&x, &mut b, NoFirePolicy::Nan).unwrap();
            prop_assert_eq!(fa, fb);
            // Grid order: the same sums in the same order; the one- and two-input trimf
            // kernels multiply by reciprocals (a few ulps), the other layouts are bit-identical.
            prop_assert!((a[0] - b[0]).abs() <= 1e-12 * a[0].abs().max(1.0) || (a[0].is_nan() && b[0].is_nan()), "{:?}: {} vs {}", x, a[0], b[0]);
        }
    }

    #[test]
    fn compiled_equals_general_with_shuffled_rules(fis in any_grid(2), u in prop::collection::vec(0.0..1.0f64, 40), rot in 1usize..50) {
        let mut shuffled = fis.clone();
        let k = rot % shuffled.rules.len().max(1);
        shuffled.rules.rotate_left(k);
        shuffled.rules.reverse();
        let c = CompiledGrid::compile(&shuffled).unwrap();
        for x in points(&fis, &u) {
            let (mut a, mut b) = ([0.0], [0.0]);
            shuffled.evaluate(&x, &mut a, NoFirePolicy::Nan).unwrap();
            c.evaluate(&x, &mut b, NoFirePolicy::Nan).unwrap();
            prop_assert!((a[0] - b[0]).abs() <= 1e-12 * a[0].abs().max(1.0) || (a[0].is_nan() && b[0].is_nan()));
        }
    }

    #[test]
    fn f32_close_to_f64(fis in any_grid(2), u in prop::collection::vec(0.0..1.0f64, 40)) {
        // The f32 system's parameters, exactly, in f64: the comparison then sees only the
        // rounding of the arithmetic, not of the vertices (which can change what fires).
        let ev64 = Evaluator::new(fis.cast::<f32>().cast::<f64>()).unwrap();
        let ev32 = Evaluator::new(fis.cast::<f32>()).unwrap();
        let general32 = fis.cast::<f32>();
        // Outputs are O(10) with linear terms O(100): f32 keeps about 1e-4 of that.
        for x in points(&fis, &u) {
            let x32: Vec<f32> = x.iter().map(|v| *v as f32).collect();
            let y32 = ev32.eval1(&x32, NoFirePolicy::Nan).unwrap();
            let mut g = [0.0f32];
            general32.evaluate(&x32, &mut g, NoFirePolicy::Nan).unwrap();
            // Reciprocals on the compiled trimf kernels: a few f32 ulps of the O(100) terms.
            prop_assert!((g[0] - y32).abs() <= 1e-4 * g[0].abs().max(1.0) || (g[0].is_nan() && y32.is_nan()), "{} vs {}", g[0], y32);
            let xr: Vec<f64> = x32.iter().map(|v| f64::from(*v)).collect();
            let yr = ev64.eval1(&xr, NoFirePolicy::Nan).unwrap();
            if yr.is_nan() {
                prop_assert!(y32.is_nan());
            } else {
                prop_assert!((f64::from(y32) - yr).abs() <= 1e-3 * yr.abs().max(1.0), "{} vs {}", y32, yr);
            }
        }
    }

    #[test]
    fn random_systems_evaluate_on_every_scalar(fis in any_fis(), u in prop::collection::vec(0.0..1.0f64, 6)) {
        let m = fis.outputs.len();
        let f32s = fis.cast::<f32>();
        for x in points(&fis, &u) {
            let mut y = vec![0.0; m];
            let firing = fis.evaluate(&x, &mut y, NoFirePolicy::Midpoint).unwrap();
            if !firing.fired {
                for (k, v) in y.iter().enumerate() {
                    prop_assert!((v - fis.output_midpoint(k)).abs() < 1e-15);
                }
            }
            let x32: Vec<f32> = x.iter().map(|v| *v as f32).collect();
            let mut y32 = vec![0.0f32; m];
            prop_assert!(f32s.evaluate(&x32, &mut y32, NoFirePolicy::Midpoint).is_ok());
        }
    }
}
