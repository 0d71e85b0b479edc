//! PD+FMT on an n-joint arm (issue 14 item 4, from the `ndmaps` work): the maps of Jᵀ and
//! B J⁻¹ (and of g where gravity does work) trained over the joint box that covers the path,
//! structured by the rotation about the base's vertical axis when the arm has one.
//!
//! Inputs q2 … qN (structured) or q1 … qN (plain, when the first axis is not vertical),
//! triangular MFs, step size 0.01; the MF count, consequents, epochs, the box margin around the
//! path's joint states and the grid points per joint from the experiment's `[mapping]`
//! ([`ChainMapSettings`]; defaults 3, linear, 20, 0.1 rad, 7).

use fuzzymap_control::nd::{MappedGravity, PdFmt};
use fuzzymap_experiment::chain::{BoxedController, ChainExperiment, ChainMapSettings};
use fuzzymap_manipulator::TaskChain;
use fuzzymap_mapping::nd::{
    train_nd_maps, JointBox, MapInput, NdBudget, NdMapConfig, NdMapSet, NdMatrix, NdModel,
};
use fuzzymap_mapping::{MfType, OutputType};
use fuzzymap_report::NdMapErrors;

fn config(
    n: usize,
    set: &ChainMapSettings,
    structured: bool,
    gravity: bool,
    domain: JointBox,
) -> NdMapConfig {
    let first = usize::from(structured);
    NdMapConfig {
        inputs: (first..n).map(MapInput::Joint).collect(),
        mfs: vec![set.mfs_per_input; n - first],
        mf_type: MfType::Trimf,
        output_type: if set.linear_outputs {
            OutputType::Linear
        } else {
            OutputType::Constant
        },
        epochs: set.epochs,
        step_size: 0.01,
        structured,
        gravity,
        prune: true,
        domain,
        budget: NdBudget::default(),
    }
}

/// The trained PD+FMT, sentences for the report (what was trained, its errors and §4's
/// margins over the box) and its mapping errors along the path (`path_states` every
/// `path_step_s`), or why it could not be built.
pub(super) fn pd_fmt<const N: usize>(
    exp: &ChainExperiment,
    model: &TaskChain<f64, N, N>,
    path_states: &[Vec<f64>],
    path_step_s: f64,
    gravity: bool,
) -> Result<(BoxedController<N>, Vec<String>, NdMapErrors), String>
where
    TaskChain<f64, N, N>: NdModel,
{
    let set = &exp.mapping;
    if N > 3 {
        return Err(format!(
            "this path trains PD+FMT for up to 3 joints ({} MFs per input and {} points per \
             joint give {}^{} rules per element and {}^{N} training points for {N} joints); \
             `cargo run --release -p fuzzymap-mapping --example nd_ur5_pose` trains and costs \
             the 6-joint maps instead",
            set.mfs_per_input,
            set.points_per_joint,
            set.mfs_per_input,
            N - 1,
            set.points_per_joint,
        ));
    }
    let domain = JointBox::covering(path_states, set.box_margin_rad, &[set.points_per_joint; N])
        .map_err(|e| e.to_string())?;
    let (trained, structured) = match train_nd_maps(
        model,
        &config(N, set, true, gravity, domain.clone()),
        path_states,
        &(),
    ) {
        Ok(t) => (t, true),
        Err(_) => (
            train_nd_maps(
                model,
                &config(N, set, false, gravity, domain),
                path_states,
                &(),
            )
            .map_err(|e| e.to_string())?,
            false,
        ),
    };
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
    let worst = |m: &[NdMatrix]| {
        trained
            .errors
            .iter()
            .filter(|(e, _)| m.contains(&e.matrix))
            .map(|(_, s)| s.max_rel_error)
            .filter(|v| v.is_finite())
            .fold(0.0, f64::max)
    };
    let s = &trained.step_cost;
    let margins: Vec<String> = trained
        .margins
        .iter()
        .map(|m| format!("{:?} {:.4}", m.matrix, m.min_eig))
        .collect();
    let facts = vec![
        format!(
            "PD+FMT: {} maps ({}; {} trimf per input, {} consequents, {} epochs) over the \
             joint box around the path ± {} rad, {} points per joint; \
             one step costs {} rules, {} parameters, {} flops; worst max error / range of the \
             mapped matrices: Jᵀ {:.2e}, B J⁻¹ {:.2e}{}.",
            if structured { "structured" } else { "plain" },
            if structured {
                "inputs q2 … qN, rotation by q1 exact"
            } else {
                "inputs q1 … qN"
            },
            set.mfs_per_input,
            if set.linear_outputs {
                "linear"
            } else {
                "constant"
            },
            set.epochs,
            set.box_margin_rad,
            set.points_per_joint,
            s.rules,
            s.params,
            s.flops,
            worst(&[NdMatrix::Jt, NdMatrix::Kt]),
            worst(&[NdMatrix::BJinv, NdMatrix::BK]),
            if gravity {
                format!(", g {:.2e}", worst(&[NdMatrix::Gravity]))
            } else {
                String::new()
            },
        ),
        format!(
            "§4 margins (min eigenvalue of sym(I + Ψ), > 0 required): {}.",
            margins.join(", ")
        ),
    ];
    let along = errors_along(model, &trained.maps, path_states, path_step_s)?;
    Ok((law, facts, along))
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
