//! One controller step (f64) of every law, with map layouts of the paper's setups:
//! Jᵀ maps 3 trimf on the angle, constant (Table 3); B J⁻¹ low cost trimf [3 2] / [2 2],
//! constant (Table 5); B J⁻¹ accurate [3 3] gbellmf, linear (Table 4); structured maps
//! 5 trimf on the radius, constant. Consequents are the exact elements at the MF centres.
//!
//! `cargo bench -p fuzzymap-control --bench step -- --warm-up-time 1 --measurement-time 2`

use core::f64::consts::FRAC_PI_2;

use criterion::{black_box, criterion_main, Criterion};
use fuzzymap_arm::{structured_factors, Arm, ArmParams, Elbow};
use fuzzymap_control::{
    Controller, Evaluator, FmtMaps, FullModel, Gains, JointState, Pd, PdFmt, PdFmtStructured,
    PdMbt, PdMbtPaper, StructuredMaps, TaskReference,
};
use fuzzymap_fis::{
    AndMethod, Connection, Consequent, Defuzz, Fis, InputVariable, MembershipFn, OrMethod,
    OutputTerm, OutputVariable, Rule, Term,
};

#[derive(Clone, Copy)]
enum Kind {
    Trimf,
    Gbell,
}

fn input(name: &str, lo: f64, hi: f64, n: usize, kind: Kind) -> InputVariable<f64> {
    let a = (hi - lo) / (2.0 * (n - 1) as f64);
    let terms = (0..n)
        .map(|j| {
            let c = lo + 2.0 * a * j as f64;
            Term {
                name: format!("{name}{j}"),
                mf: match kind {
                    Kind::Trimf => MembershipFn::Trimf([c - 2.0 * a, c, c + 2.0 * a]),
                    Kind::Gbell => MembershipFn::Gbellmf([a, 2.0, c]),
                },
            }
        })
        .collect();
    InputVariable {
        name: name.into(),
        range: [lo, hi],
        terms,
    }
}

/// A grid system over `axes` (lo, hi, n), rule outputs `f` at the MF centres (constant) or
/// that constant plus a zero slope (linear, to exercise the linear consequent).
fn grid(
    axes: &[(f64, f64, usize)],
    kind: Kind,
    linear: bool,
    f: impl Fn(&[f64]) -> f64,
) -> Evaluator<f64> {
    let inputs: Vec<_> = axes
        .iter()
        .enumerate()
        .map(|(i, &(lo, hi, n))| input(&format!("in{i}"), lo, hi, n, kind))
        .collect();
    let mut combos: Vec<Vec<usize>> = vec![vec![]];
    for &(_, _, n) in axes {
        combos = combos
            .into_iter()
            .flat_map(|p| (0..n).map(move |j| [p.clone(), vec![j]].concat()))
            .collect();
    }
    let centre = |i: usize, j: usize| {
        let (lo, hi, n) = axes[i];
        lo + (hi - lo) * j as f64 / (n - 1) as f64
    };
    let mut terms = Vec::new();
    let mut rules = Vec::new();
    for (r, combo) in combos.iter().enumerate() {
        let x: Vec<f64> = combo
            .iter()
            .enumerate()
            .map(|(i, &j)| centre(i, j))
            .collect();
        let v = f(&x);
        let consequent = if linear {
            let mut p = vec![0.0; axes.len()];
            p.push(v);
            Consequent::Linear(p)
        } else {
            Consequent::Constant(v)
        };
        terms.push(OutputTerm {
            name: format!("o{r}"),
            consequent,
        });
        rules.push(Rule {
            antecedent: combo.iter().map(|&j| j as i32 + 1).collect(),
            consequent: vec![r as i32 + 1],
            weight: 1.0,
            connection: Connection::And,
        });
    }
    Evaluator::new(Fis {
        name: "bench".into(),
        and_method: AndMethod::Prod,
        or_method: OrMethod::Max,
        imp_method: "prod".into(),
        agg_method: "max".into(),
        defuzz: Defuzz::WtAver,
        inputs,
        outputs: vec![OutputVariable {
            name: "out".into(),
            range: [-100.0, 100.0],
            terms,
        }],
        rules,
    })
    .unwrap()
}

const ANGLE: (f64, f64) = (0.0, FRAC_PI_2);
const RADIUS: (f64, f64) = (0.295, 0.495);

fn element(arm: &Arm<f64>, bjinv: bool, k: usize, angle: f64, radius: f64) -> f64 {
    let q = arm
        .inverse_kinematics(
            [radius * angle.cos(), radius * angle.sin()],
            Elbow::Positive,
        )
        .unwrap();
    let m = if bjinv {
        arm.b_jinv(q).unwrap()
    } else {
        arm.jacobian(q).transpose()
    };
    m.at(k / 2, k % 2)
}

fn fmt_maps(arm: &Arm<f64>, accurate: bool) -> FmtMaps<f64> {
    let r_mid = 0.5 * (RADIUS.0 + RADIUS.1);
    let jt = [0, 1, 2, 3].map(|k| {
        grid(&[(ANGLE.0, ANGLE.1, 3)], Kind::Trimf, false, |x| {
            element(arm, false, k, x[0], r_mid)
        })
    });
    let bjinv = [0, 1, 2, 3].map(|k| {
        let f = |x: &[f64]| element(arm, true, k, x[0], x[1]);
        if accurate {
            grid(
                &[(ANGLE.0, ANGLE.1, 3), (RADIUS.0, RADIUS.1, 3)],
                Kind::Gbell,
                true,
                f,
            )
        } else {
            let n_angle = if k == 0 { 3 } else { 2 };
            grid(
                &[(ANGLE.0, ANGLE.1, n_angle), (RADIUS.0, RADIUS.1, 2)],
                Kind::Trimf,
                false,
                f,
            )
        }
    });
    FmtMaps { jt, bjinv }
}

fn structured_maps(arm: &Arm<f64>) -> StructuredMaps<f64> {
    let make = |k: usize| {
        grid(&[(RADIUS.0, RADIUS.1, 5)], Kind::Trimf, false, |x| {
            let f = structured_factors(arm, x[0], Elbow::Positive).unwrap();
            [
                f.kt21,
                f.kt22,
                f.bk.at(0, 0),
                f.bk.at(0, 1),
                f.bk.at(1, 0),
                f.bk.at(1, 1),
            ][k]
        })
    };
    StructuredMaps {
        kt21: make(0),
        kt22: make(1),
        bk11: make(2),
        bk12: make(3),
        bk21: make(4),
        bk22: make(5),
    }
}

fn bench_steps(c: &mut Criterion) {
    let arm = Arm::new(ArmParams::table1()).unwrap();
    let g = Gains::mbt_table2();
    let q = arm
        .inverse_kinematics([0.3, 0.25], Elbow::Positive)
        .unwrap();
    let state = JointState { q, qd: [0.3, -0.4] };
    let reference = TaskReference {
        p: [0.301, 0.249],
        v: [0.05, 0.1],
        a: [0.2, -0.3],
    };
    let mut laws: Vec<(&str, Box<dyn Controller<f64>>)> = vec![
        ("pd", Box::new(Pd::new(arm, Gains::pd_table2()).unwrap())),
        ("mbt", Box::new(PdMbt::new(arm, g).unwrap())),
        ("mbt_paper", Box::new(PdMbtPaper::new(arm, g).unwrap())),
        ("full", Box::new(FullModel::new(arm, g).unwrap())),
        (
            "fmt_lowcost",
            Box::new(PdFmt::new(arm, g, fmt_maps(&arm, false)).unwrap()),
        ),
        (
            "fmt_accurate",
            Box::new(PdFmt::new(arm, g, fmt_maps(&arm, true)).unwrap()),
        ),
        (
            "fmt_structured",
            Box::new(PdFmtStructured::new(arm, g, structured_maps(&arm)).unwrap()),
        ),
    ];
    let lowcost = fmt_maps(&arm, false);
    let accurate = fmt_maps(&arm, true);
    eprintln!(
        "evaluator paths: jt {}, bjinv low cost {}, bjinv accurate {}, structured {}",
        lowcost.jt[0].path(),
        lowcost.bjinv[0].path(),
        accurate.bjinv[0].path(),
        structured_maps(&arm).kt21.path()
    );
    let mut group = c.benchmark_group("controller_step");
    for (name, law) in laws.iter_mut() {
        group.bench_function(*name, |b| {
            b.iter(|| {
                law.torque(0.0, black_box(&state), black_box(&reference))
                    .unwrap()
            })
        });
    }
    group.finish();
}

/// The group (what `criterion_group!` would generate, written out so that it has docs).
fn benches() {
    let mut c = Criterion::default().configure_from_args();
    bench_steps(&mut c);
}
criterion_main!(benches);
