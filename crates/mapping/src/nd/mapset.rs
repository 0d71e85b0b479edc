//! A trained n-joint map set and its evaluation: the mapped Jᵀ, B J⁻¹ (and g) at a state.

use fuzzymap_control::nd::{NdFmtMaps, NdGravityMap, NdSlot};
use fuzzymap_fis::{Evaluator, FisError, NoFirePolicy, SugenoMap, MAX_GRID_INPUTS};
use fuzzymap_real::Real;

use crate::error::{MappingError, Result};
use crate::nd::element::{NdElement, NdMatrix};
use crate::nd::inputs::MapInput;
use crate::nd::model::NdTask;
use crate::nd::structure::{rotate_rows, BaseRotation};

/// What stands for one element: a Sugeno map of some inputs, or a constant (an element that
/// did not vary over the domain needs no map).
#[derive(Debug, Clone)]
pub enum NdElementValue {
    /// A trained map.
    Map(Box<Evaluator<f64>>),
    /// A constant, in the element's units.
    Constant(f64),
}

/// The map of one element.
#[derive(Debug, Clone)]
pub struct NdElementMap {
    /// The element.
    pub element: NdElement,
    /// The map's inputs, in the order the map takes them (empty for a constant).
    pub inputs: Vec<MapInput>,
    /// The map or constant.
    pub value: NdElementValue,
}

/// The maps of one arm: every element of Jᵀ and B J⁻¹ (plain) or of Kᵀ and B K⁻¹ (structured),
/// and of g when mapped, row-major.
#[derive(Debug, Clone)]
pub struct NdMapSet {
    /// Joints N.
    pub joints: usize,
    /// The task (M = 3 or 6 coordinates).
    pub task: NdTask,
    /// `Some` for structured maps: the exact rotation by q1.
    pub rotation: Option<BaseRotation>,
    /// The element maps: N × M of the first matrix, N × M of the second, then N of g.
    pub elements: Vec<NdElementMap>,
}

/// The mapped terms at one state, row-major N × M (`g` empty when not mapped).
#[derive(Debug, Clone, PartialEq)]
pub struct NdMapped<R> {
    /// Mapped Jᵀ.
    pub jt: Vec<R>,
    /// Mapped B J⁻¹.
    pub bjinv: Vec<R>,
    /// Mapped g.
    pub g: Vec<R>,
    /// Maps where no rule fired (the MF midpoint was used).
    pub no_fire: usize,
}

impl NdMapSet {
    /// The element maps of `matrix`.
    pub fn of(&self, matrix: NdMatrix) -> impl Iterator<Item = &NdElementMap> {
        self.elements
            .iter()
            .filter(move |e| e.element.matrix == matrix)
    }

    /// True when g is mapped.
    pub fn maps_gravity(&self) -> bool {
        self.of(NdMatrix::Gravity).next().is_some()
    }

    /// The mapped terms at joint state `q` (rad) and task position `p`, using `evaluators`
    /// (one per element, `None` for constants; e.g. [`NdMapSet::evaluators`] cast to another
    /// scalar). Structured sets rebuild Jᵀ = Kᵀ S(q1)ᵀ and B J⁻¹ = B K⁻¹ S(q1)ᵀ.
    ///
    /// # Errors
    /// [`MappingError::Fis`] when a map cannot be evaluated.
    pub fn mapped_with<R: Real, M: SugenoMap<R>>(
        &self,
        evaluators: &[Option<M>],
        q: &[R],
        p: &[R],
    ) -> Result<NdMapped<R>> {
        let bad_evaluators = || MappingError::Config {
            key: "evaluators".into(),
            value: format!("{} for {} elements", evaluators.len(), self.elements.len()),
            expected: "one evaluator per element, Some for every map (NdMapSet::evaluators)",
        };
        if evaluators.len() != self.elements.len() {
            return Err(bad_evaluators());
        }
        let n = self.joints;
        let mut out = NdMapped {
            jt: Vec::with_capacity(n * self.task.dimension()),
            bjinv: Vec::with_capacity(n * self.task.dimension()),
            g: Vec::with_capacity(n),
            no_fire: 0,
        };
        let mut x = [R::ZERO; fuzzymap_fis::MAX_GRID_INPUTS];
        for (e, ev) in self.elements.iter().zip(evaluators) {
            let v = match (&e.value, ev) {
                (NdElementValue::Constant(c), _) => R::from_f64(*c),
                (NdElementValue::Map(_), Some(ev)) => {
                    let k = e.inputs.len().min(x.len());
                    for (slot, input) in x.iter_mut().zip(&e.inputs) {
                        *slot = input.value(q, p);
                    }
                    let mut y = [R::ZERO];
                    let fired = ev
                        .evaluate(&x[..k], &mut y, NoFirePolicy::Midpoint)
                        .map_err(|source| self.fis_error(e.element, source))?;
                    if !fired.fired {
                        out.no_fire += 1;
                    }
                    y[0]
                }
                (NdElementValue::Map(_), None) => return Err(bad_evaluators()),
            };
            match e.element.matrix {
                NdMatrix::Jt | NdMatrix::Kt => out.jt.push(v),
                NdMatrix::BJinv | NdMatrix::BK => out.bjinv.push(v),
                NdMatrix::Gravity => out.g.push(v),
            }
        }
        if let (Some(rot), Some(&q1)) = (&self.rotation, q.first()) {
            rotate_rows(rot, q1, [&mut out.jt, &mut out.bjinv]);
        }
        Ok(out)
    }

    /// The mapped terms at `q` and `p` in f64 (see [`NdMapSet::mapped_with`]).
    ///
    /// # Errors
    /// As [`NdMapSet::mapped_with`].
    pub fn mapped(&self, q: &[f64], p: &[f64]) -> Result<NdMapped<f64>> {
        self.mapped_with(&self.evaluators::<f64>()?, q, p)
    }

    /// One evaluator per element in scalar `R` (`None` for constants).
    ///
    /// # Errors
    /// [`MappingError::Fis`] when a cast system does not validate.
    pub fn evaluators<R: Real>(&self) -> Result<Vec<Option<Evaluator<R>>>> {
        self.elements
            .iter()
            .map(|e| match &e.value {
                NdElementValue::Constant(_) => Ok(None),
                NdElementValue::Map(ev) => Evaluator::new(ev.fis().cast::<R>())
                    .map(Some)
                    .map_err(|source| self.fis_error(e.element, source)),
            })
            .collect()
    }

    /// The element's slot for the controller, its map cast to scalar `R`.
    fn slot<R: Real>(&self, e: &NdElementMap) -> Result<NdSlot<Evaluator<R>>> {
        match &e.value {
            NdElementValue::Constant(c) => Ok(NdSlot::Constant(*c)),
            NdElementValue::Map(ev) => {
                if e.inputs.len() > MAX_GRID_INPUTS {
                    return Err(MappingError::Config {
                        key: "inputs".into(),
                        value: format!("{} inputs of {}", e.inputs.len(), e.element),
                        expected: "at most 8 inputs per map",
                    });
                }
                let map = Evaluator::new(ev.fis().cast::<R>())
                    .map_err(|source| self.fis_error(e.element, source))?;
                let mut inputs = [MapInput::Joint(0); MAX_GRID_INPUTS];
                inputs[..e.inputs.len()].copy_from_slice(&e.inputs);
                Ok(NdSlot::Map {
                    map,
                    inputs,
                    count: e.inputs.len(),
                })
            }
        }
    }

    /// The slots of `matrix`, row-major, as an N × C array.
    fn slots<R: Real, const N: usize, const C: usize>(
        &self,
        matrix: NdMatrix,
    ) -> Result<[[NdSlot<Evaluator<R>>; C]; N]> {
        let maps: Vec<&NdElementMap> = self.of(matrix).collect();
        if self.joints != N || maps.len() != N * C {
            return Err(MappingError::Config {
                key: "joints".into(),
                value: format!(
                    "{} joints, {} {} elements; asked for {N} × {C}",
                    self.joints,
                    maps.len(),
                    matrix.as_str()
                ),
                expected: "the set's joint count (and g mapped for a gravity map)",
            });
        }
        let mut slots = Vec::with_capacity(N * C);
        for e in maps {
            slots.push(self.slot::<R>(e)?);
        }
        let mut it = slots.into_iter();
        let mut next = || it.next().unwrap_or(NdSlot::Constant(f64::NAN));
        Ok(core::array::from_fn(|_| core::array::from_fn(|_| next())))
    }

    /// The Jᵀ and B J⁻¹ maps as the n-joint PD+FMT takes them (`fuzzymap_control::nd::PdFmt`),
    /// cast to scalar `R`; N must be the set's joint count and task dimension (square task).
    ///
    /// # Errors
    /// [`MappingError::Config`] when N differs from the set's joints or a map has more than
    /// 8 inputs; [`MappingError::Fis`] when a cast system does not validate.
    pub fn to_fmt_maps<R: Real, const N: usize>(&self) -> Result<NdFmtMaps<Evaluator<R>, N, N>> {
        let (a, b) = match self.rotation {
            Some(_) => (NdMatrix::Kt, NdMatrix::BK),
            None => (NdMatrix::Jt, NdMatrix::BJinv),
        };
        Ok(NdFmtMaps {
            jt: self.slots(a)?,
            bjinv: self.slots(b)?,
            rotation: self.rotation,
        })
    }

    /// The g maps as a `GravityMap` of the n-joint laws (`GravityCompensation::Mapped`), or
    /// `None` when g is not mapped.
    ///
    /// # Errors
    /// As [`NdMapSet::to_fmt_maps`].
    pub fn to_gravity_map<R: Real, const N: usize>(
        &self,
    ) -> Result<Option<NdGravityMap<Evaluator<R>, N, R>>> {
        if !self.maps_gravity() {
            return Ok(None);
        }
        let slots = self.slots::<R, N, 1>(NdMatrix::Gravity)?.map(|[x]| x);
        NdGravityMap::new(slots)
            .map(Some)
            .map_err(|e| MappingError::Config {
                key: "g".into(),
                value: e.to_string(),
                expected: "maps of one output",
            })
    }

    fn fis_error(&self, element: NdElement, source: FisError) -> MappingError {
        MappingError::Fis {
            setup: if self.rotation.is_some() {
                "nd_structured"
            } else {
                "nd"
            }
            .to_string(),
            element: element.to_string(),
            source,
        }
    }
}
