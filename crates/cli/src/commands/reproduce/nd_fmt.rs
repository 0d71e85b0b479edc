//! PD+FMT on an n-joint arm (issue 14 item 4, from the `ndmaps` work): the maps of Jᵀ and
//! B J⁻¹ (and of g where gravity does work) trained over the joint box that covers the path,
//! structured by the rotation about the base's first axis when the inputs allow it.
//!
//! Inputs from `[mapping] inputs` ([`ChainMapSettings`]; default q2 … qN structured, or
//! q1 … qN plain when the first axis cannot be factored out), triangular MFs, step size 0.01;
//! the MF count, consequents, epochs, the box margin around the path's joint states, the grid
//! points per joint and the joint-sum analysis from the experiment's `[mapping]` (defaults
//! 3, linear, 20, 0.1 rad, 7, off).

use fuzzymap_control::nd::{MappedGravity, PdFmt};
use fuzzymap_experiment::chain::{BoxedController, ChainExperiment};
use fuzzymap_manipulator::TaskChain;
use fuzzymap_mapping::nd::{
    input_name, train_nd_maps, JointBox, MapInput, NdMapConfig, NdMapSet, NdMatrix, NdModel,
    NdTask, NdTrainedMaps,
};
use fuzzymap_report::{NdCostRow, NdMapErrors, NdMapTables, NdMarginRow};
use serde_json::Value;

/// The trained PD+FMT and what the report, the console and `maps.json` say of it.
pub(super) struct NdFmt<const N: usize> {
    /// The law.
    pub law: BoxedController<N>,
    /// Sentences for the report.
    pub facts: Vec<String>,
    /// Mapping errors along the path.
    pub along: NdMapErrors,
    /// The maps' error, cost and margin tables (`NdTrainedMaps::to_json`).
    pub tables: Value,
    /// Set when §4's precondition fails somewhere: the sentence that says so.
    pub margin_failure: Option<String>,
    /// The report's cost and margin tables.
    pub report_tables: NdMapTables,
}

/// The §4 term of a margin's matrix.
fn psi(m: NdMatrix) -> &'static str {
    match m {
        NdMatrix::Jt => "Ψ2 (Jᵀ)",
        _ => "Ψ1 (B J⁻¹)",
    }
}

/// The report's tables of `trained`: the step cost with and without the dependence analysis,
/// and §4's margins.
fn report_tables(trained: &NdTrainedMaps) -> NdMapTables {
    let row = |label: &str, maps: usize, c: &fuzzymap_mapping::MapCost| NdCostRow {
        label: label.to_string(),
        maps,
        rules: c.rules,
        params: c.params,
        flops: c.flops,
        divisions: c.divisions,
    };
    let mapped = trained.elements.iter().filter(|e| e.cost.rules > 0).count();
    let margins = trained
        .margins
        .iter()
        .map(|m| NdMarginRow {
            term: psi(m.matrix).to_string(),
            domain: m.min_eig,
            trajectory: trained
                .trajectory_margins
                .iter()
                .find(|t| t.matrix == m.matrix)
                .map_or(f64::NAN, |t| t.min_eig),
        })
        .collect();
    NdMapTables {
        cost: vec![
            row("this set", mapped, &trained.step_cost),
            row(
                "all elements, all inputs",
                trained.elements.len(),
                &trained.unreduced_step_cost,
            ),
        ],
        margins,
    }
}

/// Trains the maps as `[mapping]` says: its `inputs` once, or by default q2 … qN structured
/// and, if the arm has no such structure, q1 … qN plain.
fn train<const N: usize>(
    exp: &ChainExperiment,
    model: &TaskChain<f64, N, N>,
    path_states: &[Vec<f64>],
    gravity: bool,
) -> Result<(NdTrainedMaps, NdMapConfig), String>
where
    TaskChain<f64, N, N>: NdModel,
{
    let set = &exp.mapping;
    let domain = JointBox::covering(path_states, set.box_margin_rad, &[set.points_per_joint; N])
        .map_err(|e| e.to_string())?;
    let attempt = |c: NdMapConfig| {
        train_nd_maps(model, &c, path_states, &())
            .map(|t| (t, c))
            .map_err(|e| e.to_string())
    };
    match &set.inputs {
        Some(inputs) => {
            attempt(set.map_config(inputs.clone(), set.structured(exp.task), gravity, domain))
        }
        None => {
            let structured = set.map_config(
                (1..N).map(MapInput::Joint).collect(),
                true,
                gravity,
                domain.clone(),
            );
            attempt(structured).or_else(|_| {
                attempt(set.map_config(
                    (0..N).map(MapInput::Joint).collect(),
                    false,
                    gravity,
                    domain,
                ))
            })
        }
    }
}

/// The trained PD+FMT, sentences for the report (what was trained, what the dependence
/// analysis saved, its errors and §4's margins) and its mapping errors along the path
/// (`path_states` every `path_step_s`), or why it could not be built.
pub(super) fn pd_fmt<const N: usize>(
    exp: &ChainExperiment,
    model: &TaskChain<f64, N, N>,
    path_states: &[Vec<f64>],
    path_step_s: f64,
    gravity: bool,
) -> Result<NdFmt<N>, String>
where
    TaskChain<f64, N, N>: NdModel,
{
    let (trained, config) = train(exp, model, path_states, gravity)?;
    let maps = trained
        .maps
        .to_fmt_maps::<f64, N>()
        .map_err(|e| e.to_string())?;
    let gains = exp.gains.fmt;
    let law: BoxedController<N> = match trained
        .maps
        .to_gravity_map::<f64, N>()
        .map_err(|e| e.to_string())?
    {
        Some(g) => Box::new(
            PdFmt::with_gravity(model.clone(), gains, maps, MappedGravity(g))
                .map_err(|e| e.to_string())?,
        ),
        None => Box::new(PdFmt::new(model.clone(), gains, maps).map_err(|e| e.to_string())?),
    };
    let (mut facts, margin_failure) = facts(exp, &trained, &config, gravity);
    if let Some(f) = &margin_failure {
        facts.push(f.clone());
    }
    let along = errors_along(model, &trained.maps, path_states, path_step_s)?;
    Ok(NdFmt {
        law,
        facts,
        along,
        tables: trained.to_json(),
        margin_failure,
        report_tables: report_tables(&trained),
    })
}

/// The input names of `config` for `task`.
fn input_list(config: &NdMapConfig, task: NdTask) -> String {
    config
        .inputs
        .iter()
        .map(|&i| input_name(i, task))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The worst max error / range of the mapped `matrices`.
fn worst(trained: &NdTrainedMaps, matrices: &[NdMatrix]) -> f64 {
    trained
        .errors
        .iter()
        .filter(|(e, _)| matrices.contains(&e.matrix))
        .map(|(_, s)| s.max_rel_error)
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max)
}

/// What was trained and what it saved, its errors, and §4's margins; the second value is the
/// sentence that says §4's precondition fails, if it does (min eigenvalue ≤ 0 over the box or
/// along the path).
fn facts(
    exp: &ChainExperiment,
    trained: &NdTrainedMaps,
    config: &NdMapConfig,
    gravity: bool,
) -> (Vec<String>, Option<String>) {
    let set = &exp.mapping;
    let task = trained.maps.task;
    let structured = trained.maps.rotation.is_some();
    let (s, u) = (&trained.step_cost, &trained.unreduced_step_cost);
    let mapped = trained.elements.iter().filter(|e| e.cost.rules > 0).count();
    let summed: Vec<String> = trained
        .elements
        .iter()
        .filter(|e| e.inputs.iter().any(|i| i.contains('+')))
        .map(|e| format!("{} ({})", e.element, e.inputs.join(", ")))
        .collect();
    let mut facts =
        vec![
            format!(
            "PD+FMT: {} maps (inputs {}{}; {} trimf per input, {} consequents, {} epochs) over \
             the joint box around the path ± {} rad, {} points per joint; worst max error / \
             range of the mapped matrices: Jᵀ {:.2e}, B J⁻¹ {:.2e}{}.",
            if structured { "structured" } else { "plain" },
            input_list(config, task),
            if structured { ", rotation by q1 exact" } else { "" },
            set.mfs_per_input,
            if set.linear_outputs { "linear" } else { "constant" },
            set.epochs,
            set.box_margin_rad,
            set.points_per_joint,
            worst(trained, &[NdMatrix::Jt, NdMatrix::Kt]),
            worst(trained, &[NdMatrix::BJinv, NdMatrix::BK]),
            if gravity {
                format!(", g {:.2e}", worst(trained, &[NdMatrix::Gravity]))
            } else {
                String::new()
            },
        ),
            format!(
                "Dependence analysis (inputs an element does not vary with dropped, constant \
             elements not mapped{}): {mapped} of {} elements need a map; one step costs {} \
             rules, {} parameters, {} flops, {} divisions, against {} rules, {} parameters, {} \
             flops, {} divisions with every element mapped from all {} inputs.",
                if config.joint_sums {
                    ", joints seen only through their sum merged"
                } else {
                    ""
                },
                trained.elements.len(),
                s.rules,
                s.params,
                s.flops,
                s.divisions,
                u.rules,
                u.params,
                u.flops,
                u.divisions,
                config.inputs.len(),
            ),
        ];
    if !summed.is_empty() {
        facts.push(format!(
            "Elements that see joints only through their sum ({}): {}.",
            summed.len(),
            summed.join("; ")
        ));
    }
    let show = |ms: &[fuzzymap_mapping::nd::NdMargin]| {
        ms.iter()
            .map(|m| format!("{} {:.4}", psi(m.matrix), m.min_eig))
            .collect::<Vec<_>>()
            .join(", ")
    };
    facts.push(format!(
        "§4 margins (min eigenvalue of sym(I + Ψ), > 0 required): {} over the box ({} \
         points); {} along the path ({} states).",
        show(&trained.margins),
        trained.check_points,
        show(&trained.trajectory_margins),
        trained.trajectory_margins.first().map_or(0, |m| m.points),
    ));
    let failing: Vec<String> = trained
        .margins
        .iter()
        .map(|m| (m, "the box"))
        .chain(trained.trajectory_margins.iter().map(|m| (m, "the path")))
        .filter(|(m, _)| !m.holds())
        .map(|(m, where_)| format!("{} {:.4} over {where_}", psi(m.matrix), m.min_eig))
        .collect();
    let failure = (!failing.is_empty()).then(|| {
        format!(
            "§4's precondition Ψ > −I FAILS for these maps ({}): PD+FMT was simulated \
             anyway, but the paper's stability argument does not cover it.",
            failing.join(", ")
        )
    });
    (facts, failure)
}

/// max |mapped − exact| / max |exact| of Jᵀ, B J⁻¹ (and g when mapped) at each path state.
fn errors_along<const N: usize>(
    model: &TaskChain<f64, N, N>,
    maps: &NdMapSet,
    path_states: &[Vec<f64>],
    path_step_s: f64,
) -> Result<NdMapErrors, String>
where
    TaskChain<f64, N, N>: NdModel,
{
    let rel = |mapped: &[f64], exact: &mut dyn Iterator<Item = f64>| {
        let (mut err, mut scale) = (0.0_f64, 0.0_f64);
        for (m, e) in mapped.iter().zip(exact) {
            err = err.max((m - e).abs());
            scale = scale.max(e.abs());
        }
        if scale > 0.0 {
            err / scale
        } else {
            err
        }
    };
    let mut series = vec![
        ("Jᵀ".to_owned(), Vec::new()),
        ("B J⁻¹".to_owned(), Vec::new()),
    ];
    if maps.maps_gravity() {
        series.push(("g".to_owned(), Vec::new()));
    }
    for q in path_states {
        let exact = model.exact(q).map_err(|e| e.to_string())?;
        let mapped = maps.mapped(q, &exact.p).map_err(|e| e.to_string())?;
        // Row-major N × N, as the mapped terms are.
        let jt: Vec<f64> = (0..N * N).map(|k| exact.jt[(k / N, k % N)]).collect();
        let bjinv: Vec<f64> = (0..N * N).map(|k| exact.bjinv[(k / N, k % N)]).collect();
        series[0].1.push(rel(&mapped.jt, &mut jt.into_iter()));
        series[1].1.push(rel(&mapped.bjinv, &mut bjinv.into_iter()));
        if let Some(g) = series.get_mut(2) {
            g.1.push(rel(&mapped.g, &mut exact.g.iter().copied()));
        }
    }
    let t = (0..path_states.len())
        .map(|k| k as f64 * path_step_s)
        .collect();
    Ok(NdMapErrors { t, series })
}
