//! The training error and its analytic premise gradient at a given system (for users who
//! check or drive the learning themselves, and for the finite-difference tests).

use fuzzymap_fis::Fis;

use crate::dataset::Dataset;
use crate::error::{AnfisError, Result};
use crate::flat::Flat;
use crate::learner::Learner;

/// E = Σ_k (y_k − o_k)² and ∂E/∂θ over the premise parameters, at `fis` as given (its
/// consequents are used as they are: no least squares).
#[derive(Debug, Clone, PartialEq)]
pub struct ErrorGradient {
    /// E, the sum of squared errors (target units²).
    pub sse: f64,
    /// ∂E/∂θ in FIS order: input by input, MF by MF, each MF's parameters in MATLAB's order.
    pub premise: Vec<f64>,
}

/// The sum of squared errors of `fis` on `data` and its analytic premise gradient (the
/// gradient of spec §4 step 5, before normalisation).
///
/// # Errors
/// As [`crate::train`] for an untrainable system or mismatched data;
/// [`AnfisError::NoRuleFires`] (epoch 0).
///
/// # Example
/// ```
/// use fuzzymap_anfis::{error_gradient, genfis_grid, Dataset, MfType, OutputType};
/// let d = Dataset::from_rows(&[vec![0.0, 1.0], vec![0.5, 0.0], vec![1.0, 2.0]])?;
/// let fis = genfis_grid(&d, &[2], MfType::Gaussmf, OutputType::Constant)?;
/// let g = error_gradient(&fis, &d)?;
/// assert_eq!(g.premise.len(), 4);
/// # Ok::<(), fuzzymap_anfis::AnfisError>(())
/// ```
pub fn error_gradient(fis: &Fis<f64>, data: &Dataset) -> Result<ErrorGradient> {
    let flat = Flat::from_fis(fis)?;
    if data.n_inputs() != flat.n {
        return Err(AnfisError::InputCountMismatch {
            fis_inputs: flat.n,
            data_inputs: data.n_inputs(),
            what: "training",
        });
    }
    let n_par = flat.params.len();
    let mut l = Learner::new(flat, data, None, None);
    let (rmse, _) = l.evaluate(0)?;
    let premise = l.gradient_now()[..n_par].to_vec();
    Ok(ErrorGradient {
        sse: rmse * rmse * data.len() as f64,
        premise,
    })
}

/// The outputs o_k = Σ_r w̄_r z_r of a trainable `fis` on the inputs of `data` (MATLAB's
/// `evalfis` for the systems ANFIS trains), in target units.
///
/// # Errors
/// As [`error_gradient`]; [`AnfisError::NoRuleFires`] (epoch 0) where Σ w = 0.
pub fn predict(fis: &Fis<f64>, data: &Dataset) -> Result<Vec<f64>> {
    let flat = Flat::from_fis(fis)?;
    if data.n_inputs() != flat.n {
        return Err(AnfisError::InputCountMismatch {
            fis_inputs: flat.n,
            data_inputs: data.n_inputs(),
            what: "evaluation",
        });
    }
    let mut l = Learner::new(flat, data, None, None);
    l.evaluate(0)?;
    Ok(l.training_outputs().to_vec())
}
