//! Mapping errors over the whole domain: the analogue of the paper's Tables 3–5.

use std::collections::BTreeMap;

use fuzzymap_arm::Arm;

use crate::domain::{Domain, Polar};
use crate::element::{ExactPoint, Matrix, SetupKind};
use crate::error::{MappingError, Result};
use crate::ids::ElementId;
use crate::mapset::TrainedSetup;

/// The exact matrices on a grid of the domain (computed once, shared by every setup).
#[derive(Debug, Clone)]
pub struct ExactGrid {
    /// The points, angle-major.
    pub points: Vec<ExactPoint>,
}

impl ExactGrid {
    /// The exact matrices at `points` on the domain's elbow branch.
    ///
    /// # Errors
    /// [`MappingError::Arm`] for an unreachable or singular point.
    pub fn new(arm: &Arm<f64>, domain: &Domain, points: &[Polar]) -> Result<Self> {
        let points = points
            .iter()
            .map(|&(a, r)| ExactPoint::new(arm, domain.elbow, a, r))
            .collect::<Result<Vec<_>>>()?;
        Ok(ExactGrid { points })
    }

    /// The exact matrices on the domain's dense evaluation grid.
    ///
    /// # Errors
    /// As [`ExactGrid::new`].
    pub fn eval(arm: &Arm<f64>, domain: &Domain) -> Result<Self> {
        Self::new(arm, domain, &domain.eval_grid())
    }
}

/// The error of one map over a grid.
///
/// | Field | Unit | Meaning |
/// |---|---|---|
/// | `max_abs_error` | element's | max over the grid of \|mapped − exact\| |
/// | `rms_error` | element's | √(mean of (mapped − exact)²) |
/// | `max_rel_error` | – | `max_abs_error / range` |
/// | `rms_rel_error` | – | `rms_error / range` |
/// | `range` | element's | max − min of the exact element over the grid |
/// | `worst` | rad, m | where the absolute error is largest |
/// | `no_fire` | – | grid points where no rule fired (MATLAB's midpoint was used) |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ErrorStats {
    /// Maximum absolute error.
    pub max_abs_error: f64,
    /// RMS error.
    pub rms_error: f64,
    /// Maximum absolute error relative to the element's range.
    pub max_rel_error: f64,
    /// RMS error relative to the element's range.
    pub rms_rel_error: f64,
    /// The element's range over the grid.
    pub range: f64,
    /// (angle, rad; radius, m) of the largest error.
    pub worst: Polar,
    /// Points where no rule fired.
    pub no_fire: usize,
}

/// Accumulates errors point by point.
#[derive(Debug, Clone, Copy)]
struct Acc {
    max: f64,
    sq: f64,
    lo: f64,
    hi: f64,
    n: usize,
    worst: Polar,
    no_fire: usize,
}

impl Acc {
    fn new() -> Self {
        Acc {
            max: -1.0,
            sq: 0.0,
            lo: f64::INFINITY,
            hi: f64::NEG_INFINITY,
            n: 0,
            worst: (f64::NAN, f64::NAN),
            no_fire: 0,
        }
    }

    fn push(&mut self, mapped: f64, exact: f64, at: Polar, fired: bool) {
        let e = (mapped - exact).abs();
        // A NaN error must not hide: it becomes the maximum.
        if e > self.max || e.is_nan() {
            self.max = if e.is_nan() { f64::INFINITY } else { e };
            self.worst = at;
        }
        self.sq += e * e;
        self.lo = self.lo.min(exact);
        self.hi = self.hi.max(exact);
        self.n += 1;
        if !fired {
            self.no_fire += 1;
        }
    }

    fn finish(self) -> ErrorStats {
        let rms = (self.sq / self.n.max(1) as f64).sqrt();
        let range = self.hi - self.lo;
        let rel = |v: f64| if range > 0.0 { v / range } else { f64::NAN };
        ErrorStats {
            max_abs_error: self.max.max(0.0),
            rms_error: rms,
            max_rel_error: rel(self.max.max(0.0)),
            rms_rel_error: rel(rms),
            range,
            worst: self.worst,
            no_fire: self.no_fire,
        }
    }
}

/// The error of every element map of `setup` over `grid`, by element.
///
/// # Errors
/// [`MappingError::Fis`] when a map cannot be evaluated.
pub fn element_errors(
    setup: &TrainedSetup,
    grid: &ExactGrid,
) -> Result<BTreeMap<ElementId, ErrorStats>> {
    let mut out = BTreeMap::new();
    for map in &setup.maps {
        let mut acc = Acc::new();
        for p in &grid.points {
            let v = map
                .eval(p.angle, p.radius)
                .map_err(|source| MappingError::Fis {
                    setup: setup.name.clone(),
                    element: map.element.name().to_string(),
                    source,
                })?;
            let exact = p.element(setup.kind, map.element).unwrap_or(f64::NAN);
            acc.push(v.value, exact, (p.angle, p.radius), v.fired);
        }
        out.insert(map.element, acc.finish());
    }
    Ok(out)
}

/// The error of each element of the matrix `m` that `setup` provides (for a structured setup:
/// the rebuilt Jᵀ or B J⁻¹), by element 11 … 22; `None` if it does not provide `m`.
///
/// # Errors
/// [`MappingError::Fis`].
pub(crate) fn matrix_errors(
    setup: &TrainedSetup,
    m: Matrix,
    grid: &ExactGrid,
) -> Result<Option<BTreeMap<ElementId, ErrorStats>>> {
    if !setup.kind.matrices().contains(&m) {
        return Ok(None);
    }
    if setup.kind != SetupKind::Structured {
        return element_errors(setup, grid).map(Some);
    }
    let mut acc = [Acc::new(); 4];
    for p in &grid.points {
        let Some((mapped, fired)) = setup.mapped(m, p.angle, p.radius)? else {
            return Ok(None);
        };
        let exact = p.matrix(m);
        for (k, e) in crate::Element::ALL.into_iter().enumerate() {
            acc[k].push(e.of(&mapped), e.of(&exact), (p.angle, p.radius), fired);
        }
    }
    Ok(Some(
        ElementId::MATRIX
            .into_iter()
            .zip(acc)
            .map(|(id, a)| (id, a.finish()))
            .collect(),
    ))
}
