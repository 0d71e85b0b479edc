//! Helpers: maps built by hand that interpolate the exact elements on a grid.

use fuzzymap_arm::{Arm, ArmParams};
use fuzzymap_fis::{
    AndMethod, Connection, Consequent, Defuzz, Fis, InputVariable, MembershipFn, OrMethod,
    OutputTerm, OutputVariable, Rule, Term,
};
use fuzzymap_mapping::{
    Domain, DomainConfig, ElementMap, ExactPoint, InputVar, SetupKind, TrainedSetup,
};

pub(crate) fn arm() -> Arm<f64> {
    Arm::new(ArmParams::table1()).unwrap()
}

/// A small domain whose evaluation grid is 7 × 5 points.
pub(crate) fn small_domain() -> Domain {
    Domain::new(&DomainConfig {
        eval_points: [7, 5],
        ..DomainConfig::default()
    })
}

fn trimf_var(name: &str, nodes: &[f64]) -> InputVariable<f64> {
    let n = nodes.len();
    let terms = (0..n)
        .map(|j| {
            let b = nodes[j];
            let a = if j == 0 {
                b - (nodes[1] - nodes[0])
            } else {
                nodes[j - 1]
            };
            let c = if j + 1 == n {
                b + (nodes[n - 1] - nodes[n - 2])
            } else {
                nodes[j + 1]
            };
            Term {
                name: format!("mf{}", j + 1),
                mf: MembershipFn::Trimf([a, b, c]),
            }
        })
        .collect();
    InputVariable {
        name: name.into(),
        range: [nodes[0], nodes[n - 1]],
        terms,
    }
}

/// A trimf grid system with constant outputs `f(node)`: exact at every grid node.
pub(crate) fn interpolant(axes: &[(&str, Vec<f64>)], f: impl Fn(&[f64]) -> f64) -> Fis<f64> {
    let inputs: Vec<_> = axes.iter().map(|(n, v)| trimf_var(n, v)).collect();
    let mut rules = Vec::new();
    let mut terms = Vec::new();
    let mut idx = vec![0usize; axes.len()];
    loop {
        let x: Vec<f64> = idx.iter().zip(axes).map(|(&i, (_, v))| v[i]).collect();
        terms.push(OutputTerm {
            name: format!("out{}", terms.len() + 1),
            consequent: Consequent::Constant(f(&x)),
        });
        rules.push(Rule {
            antecedent: idx.iter().map(|&i| i as i32 + 1).collect(),
            consequent: vec![terms.len() as i32],
            weight: 1.0,
            connection: Connection::And,
        });
        // Last input varies fastest.
        let mut k = axes.len();
        loop {
            if k == 0 {
                return Fis {
                    name: "interp".into(),
                    and_method: AndMethod::Prod,
                    or_method: OrMethod::Max,
                    imp_method: "prod".into(),
                    agg_method: "max".into(),
                    defuzz: Defuzz::WtAver,
                    inputs,
                    outputs: vec![OutputVariable {
                        name: "y".into(),
                        range: [-100.0, 100.0],
                        terms,
                    }],
                    rules,
                };
            }
            k -= 1;
            idx[k] += 1;
            if idx[k] < axes[k].1.len() {
                break;
            }
            idx[k] = 0;
        }
    }
}

/// A setup of `kind` whose maps equal `scale` × the exact elements at the nodes of `domain`'s
/// evaluation grid (so its errors there are those of the scaling only).
pub(crate) fn exact_setup(
    arm: &Arm<f64>,
    domain: &Domain,
    name: &str,
    kind: SetupKind,
    scale: f64,
) -> TrainedSetup {
    let [na, nr] = domain.eval_points;
    let (angles, radii) = domain.axes([na, nr]);
    let maps = kind
        .elements()
        .iter()
        .map(|&el| {
            let exact = |a: f64, r: f64| {
                let p = ExactPoint::new(arm, domain.elbow, a, r).unwrap();
                scale * p.element(kind, el).unwrap()
            };
            let (inputs, fis) = if kind == SetupKind::Structured {
                let fis = interpolant(&[("radius", radii.clone())], |x| exact(0.0, x[0]));
                (vec![InputVar::Radius], fis)
            } else {
                let fis = interpolant(
                    &[("angle", angles.clone()), ("radius", radii.clone())],
                    |x| exact(x[0], x[1]),
                );
                (vec![InputVar::Angle, InputVar::Radius], fis)
            };
            ElementMap::new(name, el, inputs, fis).unwrap()
        })
        .collect();
    TrainedSetup {
        name: name.into(),
        kind,
        maps,
    }
}
