//! What evaluating a map costs: rules, parameters and counted operations.

use fuzzymap_fis::{Consequent, Evaluator, Fis, NoFirePolicy};
use fuzzymap_real::{Counted, OpCounts};

use crate::config::InputVar;
use crate::error::{MappingError, Result};
use crate::mapset::ElementMap;

/// What evaluating one map costs, counted by running its evaluator on
/// [`fuzzymap_real::Counted`] (mean over the evaluation points, rounded up).
///
/// | Field | Meaning |
/// |---|---|
/// | `rules` | rules of the system |
/// | `params` | premise + consequent parameters |
/// | `flops` | additions + multiplications per evaluation |
/// | `divisions` | divisions per evaluation |
/// | `transcendentals` | exp/ln/pow/… per evaluation |
/// | `comparisons` | comparisons per evaluation |
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct MapCost {
    /// Rules.
    pub rules: usize,
    /// Parameters.
    pub params: usize,
    /// Additions and multiplications per evaluation.
    pub flops: u64,
    /// Divisions per evaluation.
    pub divisions: u64,
    /// Transcendental calls per evaluation.
    pub transcendentals: u64,
    /// Comparisons per evaluation.
    pub comparisons: u64,
}

impl core::ops::Add for MapCost {
    type Output = MapCost;
    fn add(self, o: MapCost) -> MapCost {
        MapCost {
            rules: self.rules + o.rules,
            params: self.params + o.params,
            flops: self.flops + o.flops,
            divisions: self.divisions + o.divisions,
            transcendentals: self.transcendentals + o.transcendentals,
            comparisons: self.comparisons + o.comparisons,
        }
    }
}

/// The cost of evaluating `map` at `points`.
///
/// # Errors
/// [`MappingError::Fis`].
pub(crate) fn map_cost(setup: &str, map: &ElementMap, points: &[(f64, f64)]) -> Result<MapCost> {
    let fis = map.fis();
    let err = |source| MappingError::Fis {
        setup: setup.to_string(),
        element: map.element.name().to_string(),
        source,
    };
    let ev = Evaluator::new(fis.cast::<Counted>()).map_err(err)?;
    let mut total = OpCounts::default();
    let mut x = [Counted(0.0); 2];
    for &(a, r) in points {
        for (slot, v) in x.iter_mut().zip(&map.inputs) {
            *slot = Counted(match v {
                InputVar::Angle => a,
                InputVar::Radius => r,
            });
        }
        OpCounts::reset();
        let mut y = [Counted(0.0)];
        ev.evaluate(&x[..map.inputs.len()], &mut y, NoFirePolicy::Midpoint)
            .map_err(err)?;
        let c = OpCounts::read();
        total.additions += c.additions;
        total.multiplications += c.multiplications;
        total.divisions += c.divisions;
        total.transcendentals += c.transcendentals;
        total.comparisons += c.comparisons;
    }
    let n = points.len().max(1) as u64;
    let mean = |v: u64| v.div_ceil(n);
    Ok(MapCost {
        rules: fis.rules.len(),
        params: param_count(fis),
        flops: mean(total.additions + total.multiplications),
        divisions: mean(total.divisions),
        transcendentals: mean(total.transcendentals),
        comparisons: mean(total.comparisons),
    })
}

fn param_count(fis: &Fis<f64>) -> usize {
    let premise: usize = fis
        .inputs
        .iter()
        .flat_map(|v| v.terms.iter())
        .map(|t| t.mf.params().len())
        .sum();
    let consequent: usize = fis
        .outputs
        .iter()
        .flat_map(|o| o.terms.iter())
        .map(|t| match &t.consequent {
            Consequent::Constant(_) => 1,
            Consequent::Linear(p) => p.len(),
        })
        .sum();
    premise + consequent
}
