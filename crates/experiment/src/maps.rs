//! What an experiment builds: the controllers of [`crate::CONTROLLERS`] with their fuzzy maps.
//!
//! A map bundle carries each map's input variables ([`ElementMap::inputs`]) into the
//! controller ([`MapInputs`] beside each map of `FmtMaps`), so `PdFmt` feeds every Jᵀ and
//! B J⁻¹ map the variables it was trained on: the angle, the radius, or both in either order.
//! `PdFmtStructured` feeds its maps the radius. Any other `inputs` is refused when the
//! experiment is loaded ([`check_inputs`]) and when maps from a directory are bound to a
//! controller.

use std::path::Path;

use fuzzymap_arm::Arm;
use fuzzymap_control::{
    Controller, FmtMaps, FullModel, MapInputs, Pd, PdFmt, PdFmtStructured, PdMbt, PdMbtPaper,
    StructuredMaps,
};
use fuzzymap_fis::Evaluator;
use fuzzymap_mapping::{
    train_setups, ElementMap, InputVar, MapSet, MappingConfig, Progress, TrainedSetup,
};

use crate::error::{ExperimentError, Result, ResultExt};
use crate::ids::{ControllerId, SetupId};
use crate::load::Experiment;
use fuzzymap_mapping::{Element, ElementId, Factor};

/// The inputs a PD+FMT controller feeds the maps of `setup`, and their text.
fn fed_inputs(setup: SetupId) -> (&'static [&'static [InputVar]], &'static str) {
    use InputVar::{Angle, Radius};
    match setup {
        SetupId::Jt | SetupId::BjinvAccurate | SetupId::BjinvLowcost => (
            &[&[Angle], &[Radius], &[Angle, Radius], &[Radius, Angle]],
            "[\"angle\"], [\"radius\"] or both (the variables PdFmt can feed a map)",
        ),
        SetupId::Structured => (&[&[Radius]], "[\"radius\"]"),
        // Not used by a controller: any valid inputs.
        SetupId::Jt2d => (&[&[Angle], &[Radius], &[Angle, Radius]], "any"),
    }
}

/// Refuses map inputs that the controllers using the setup cannot honour (issue 10: a
/// `[mapping.jt] inputs = ["radius"]` map would be fed the angle).
///
/// # Errors
/// [`ExperimentError::Invalid`] naming `mapping.SETUP.inputs`.
pub(crate) fn check_inputs(m: &MappingConfig) -> Result<()> {
    for (key, _, s) in m.setups() {
        let Some(id) = SetupId::from_key(key) else {
            continue;
        };
        let (accepted, text) = fed_inputs(id);
        if !accepted.contains(&s.inputs.as_slice()) {
            return Err(ExperimentError::invalid(
                format!("mapping.{key}.inputs"),
                format!("{:?}", s.inputs),
                text,
            ));
        }
    }
    Ok(())
}

/// The maps `id` needs: loaded from `dir` if given, else trained from the experiment's
/// `[mapping]` (only the setups it needs). Empty for the model-based controllers.
///
/// # Errors
/// An unreadable map directory, or a training failure.
pub fn maps_for(
    exp: &Experiment,
    id: ControllerId,
    dir: Option<&Path>,
    progress: &dyn Progress,
) -> Result<MapSet> {
    let setups = id.info().setups;
    if setups.is_empty() {
        return Ok(MapSet::default());
    }
    match dir {
        Some(d) => {
            MapSet::load_dir(d).context_with(|| format!("loading the maps of {}", d.display()))
        }
        None => {
            let arm = Arm::new(exp.arm)?;
            let names: Vec<&str> = setups.iter().map(|s| s.key()).collect();
            Ok(train_setups(&arm, &exp.mapping, &names, progress)
                .context_with(|| "training the maps".into())?
                .maps)
        }
    }
}

fn setup(maps: &MapSet, id: SetupId) -> Result<&TrainedSetup> {
    let name = id.key();
    maps.setup(name).ok_or_else(|| {
        ExperimentError::invalid(
            "maps",
            format!("no setup `{name}`"),
            format!("a setup `{name}` (directory `{name}/`)"),
        )
    })
}

/// The map of element `name` of `s`, checked to take the inputs the controller feeds it.
fn map(s: &TrainedSetup, id: SetupId, name: ElementId) -> Result<&ElementMap> {
    let m = s.element_map(name).ok_or_else(|| {
        ExperimentError::invalid(
            format!("maps.{}", s.name),
            format!("no map `{name}`"),
            format!("a map `{name}.fis`"),
        )
    })?;
    let (accepted, text) = fed_inputs(id);
    if !accepted.contains(&m.inputs.as_slice()) {
        return Err(ExperimentError::invalid(
            format!("maps.{}.{name}.inputs", s.name),
            format!("{:?}", m.inputs),
            text,
        ));
    }
    Ok(m)
}

fn evaluator(s: &TrainedSetup, id: SetupId, name: ElementId) -> Result<Evaluator<f64>> {
    Ok(map(s, id, name)?.evaluator().clone())
}

/// The controller-side input variables of a map trained on `inputs`.
///
/// # Errors
/// Inputs no controller feeds (refused at load already; this guards maps from a directory).
pub(crate) fn map_inputs(what: &str, inputs: &[InputVar]) -> Result<MapInputs> {
    use InputVar::{Angle, Radius};
    Ok(match inputs {
        [Angle] => MapInputs::Angle,
        [Radius] => MapInputs::Radius,
        [Angle, Radius] => MapInputs::AngleRadius,
        [Radius, Angle] => MapInputs::RadiusAngle,
        other => {
            return Err(ExperimentError::invalid(
                format!("{what}.inputs"),
                format!("{other:?}"),
                "[\"angle\"], [\"radius\"] or both",
            ))
        }
    })
}

/// The inputs of the four element maps of `s`, in element order.
pub(crate) fn element_inputs(s: &TrainedSetup) -> Result<[MapInputs; 4]> {
    let one = |e: Element| -> Result<MapInputs> {
        let m = s.element_map(ElementId::Matrix(e)).ok_or_else(|| {
            ExperimentError::invalid(
                format!("maps.{}", s.name),
                format!("no map `{}`", e.name()),
                format!("a map `{}.fis`", e.name()),
            )
        })?;
        map_inputs(&format!("maps.{}.{}", s.name, e.name()), &m.inputs)
    };
    let [a, b, c, d] = Element::ALL;
    Ok([one(a)?, one(b)?, one(c)?, one(d)?])
}

/// The Jᵀ and B J⁻¹ maps of a PD+FMT controller, in element order, with their inputs.
fn fmt_maps(maps: &MapSet, jt: SetupId, bjinv: SetupId) -> Result<FmtMaps<f64>> {
    let (sj, sb) = (setup(maps, jt)?, setup(maps, bjinv)?);
    let four = |s: &TrainedSetup, id: SetupId| -> Result<[Evaluator<f64>; 4]> {
        let [a, b, c, d] = ElementId::MATRIX;
        Ok([
            evaluator(s, id, a)?,
            evaluator(s, id, b)?,
            evaluator(s, id, c)?,
            evaluator(s, id, d)?,
        ])
    };
    Ok(FmtMaps {
        jt: four(sj, jt)?,
        jt_inputs: element_inputs(sj)?,
        bjinv: four(sb, bjinv)?,
        bjinv_inputs: element_inputs(sb)?,
    })
}

fn structured_maps(maps: &MapSet) -> Result<StructuredMaps<f64>> {
    let s = setup(maps, SetupId::Structured)?;
    let e = |f: Factor| evaluator(s, SetupId::Structured, ElementId::Factor(f));
    Ok(StructuredMaps {
        kt21: e(Factor::Kt21)?,
        kt22: e(Factor::Kt22)?,
        bk11: e(Factor::Bk11)?,
        bk12: e(Factor::Bk12)?,
        bk21: e(Factor::Bk21)?,
        bk22: e(Factor::Bk22)?,
    })
}

/// The controller `id` for the experiment's arm and gains, with its maps from `maps`.
///
/// # Errors
/// A missing setup or map, a map whose inputs the controller cannot feed, or a controller that
/// refuses its parameters.
pub fn controller(
    exp: &Experiment,
    id: ControllerId,
    maps: &MapSet,
) -> Result<Box<dyn Controller<f64> + Send>> {
    let arm = Arm::new(exp.arm)?;
    let g = &exp.gains;
    let fmt = |bjinv: SetupId| -> Result<Box<dyn Controller<f64> + Send>> {
        let mut c = PdFmt::new(arm, g.fmt, fmt_maps(maps, SetupId::Jt, bjinv)?)?;
        c.set_no_fire_policy(exp.no_fire);
        Ok(Box::new(c))
    };
    Ok(match id {
        ControllerId::Pd => Box::new(Pd::new(arm, g.pd)?),
        ControllerId::Mbt => Box::new(PdMbt::new(arm, g.mbt)?),
        ControllerId::MbtPaper => Box::new(PdMbtPaper::new(arm, g.mbt)?),
        ControllerId::Full => Box::new(FullModel::new(arm, g.full)?),
        ControllerId::FmtLowcost => fmt(SetupId::BjinvLowcost)?,
        ControllerId::FmtAccurate => fmt(SetupId::BjinvAccurate)?,
        ControllerId::FmtStructured => {
            let mut c = PdFmtStructured::new(arm, g.fmt, structured_maps(maps)?)?;
            c.set_no_fire_policy(exp.no_fire);
            Box::new(c)
        }
    })
}
