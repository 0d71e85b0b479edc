//! What the dependence analysis saves: the cost of the same set with every element mapped
//! from all the configured inputs (no pruning, no constants, no joint sums), counted the same
//! way as the trained set ([`crate::nd::nd_costs`]).

use fuzzymap_anfis::{genfis_grid, Dataset};
use fuzzymap_fis::Evaluator;

use crate::cost::MapCost;
use crate::error::{MappingError, Result};
use crate::nd::config::NdMapConfig;
use crate::nd::mapset::{NdElementMap, NdElementValue, NdMapSet};
use crate::nd::model::NdExact;
use crate::nd::report::nd_costs;

/// The counted cost of one step of `set` if every element were a grid-partition map of all
/// `config.inputs` (the initial systems of `genfis_grid` over `points`: their sizes and
/// operation counts are those of trained ones; only the parameter values differ).
///
/// # Errors
/// [`MappingError::Anfis`], [`MappingError::Fis`].
pub(crate) fn unreduced_step_cost(
    config: &NdMapConfig,
    set: &NdMapSet,
    points: &[NdExact],
) -> Result<MapCost> {
    let wrap = |element: String| {
        move |source| MappingError::Anfis {
            setup: "nd".into(),
            element,
            source,
        }
    };
    let elements = set
        .elements
        .iter()
        .map(|m| {
            let name = m.element.to_string();
            let mut x = Vec::with_capacity(points.len() * config.inputs.len());
            for e in points {
                x.extend(config.inputs.iter().map(|i| i.value(&e.q, &e.p)));
            }
            let y = points.iter().map(|e| m.element.of(e)).collect();
            let data = Dataset::new(config.inputs.len(), x, y).map_err(wrap(name.clone()))?;
            let fis = genfis_grid(&data, &config.mfs, config.mf_type, config.output_type)
                .map_err(wrap(name.clone()))?;
            let ev = Evaluator::new(fis).map_err(|source| MappingError::Fis {
                setup: "nd".into(),
                element: name,
                source,
            })?;
            Ok(NdElementMap {
                element: m.element,
                inputs: config.inputs.clone(),
                value: NdElementValue::Map(Box::new(ev)),
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let full = NdMapSet {
        elements,
        ..set.clone()
    };
    Ok(nd_costs(&full, points)?.1)
}
