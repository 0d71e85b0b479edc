//! The evaluator that picks the fastest applicable path.

use fuzzymap_real::Real;

use crate::compiled::CompiledGrid;
use crate::error::{FisError, Result};
use crate::eval::{Firing, NoFirePolicy};
use crate::model::Fis;

/// Which evaluation path an [`Evaluator`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EvalPath {
    /// [`CompiledGrid`]: only the active rules of a grid-partitioned trimf system.
    Compiled,
    /// [`Fis::evaluate`]: every rule.
    General,
}

impl EvalPath {
    /// `"compiled"` or `"general"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Compiled => "compiled",
            Self::General => "general",
        }
    }
}

impl core::fmt::Display for EvalPath {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A validated system with the fastest evaluation path that applies to it.
///
/// # Example
/// ```
/// use fuzzymap_fis::{read_fis, EvalPath, Evaluator, NoFirePolicy};
/// let text = "[System]\nType='sugeno'\nNumInputs=1\nNumOutputs=1\nNumRules=2\n\
///     [Input1]\nRange=[0 1]\nNumMFs=2\nMF1='lo':'trimf',[-1 0 1]\nMF2='hi':'trimf',[0 1 2]\n\
///     [Output1]\nRange=[0 1]\nNumMFs=2\nMF1='a':'constant',[0]\nMF2='b':'constant',[1]\n\
///     [Rules]\n1, 1 (1) : 1\n2, 2 (1) : 1\n";
/// let (fis, _) = read_fis(text)?;
/// let ev = Evaluator::new(fis)?;
/// assert_eq!(ev.path(), EvalPath::Compiled);
/// let y = ev.eval1(&[0.75], NoFirePolicy::Midpoint)?;
/// assert!((y - 0.75).abs() < 1e-12);
/// # Ok::<(), fuzzymap_fis::FisError>(())
/// ```
#[derive(Debug, Clone)]
// The compiled variant is the large one and the hot path: boxing it would add an indirection
// to every evaluation.
#[allow(clippy::large_enum_variant)]
pub enum Evaluator<R> {
    /// The compiled grid path.
    Compiled(CompiledGrid<R>),
    /// The general path.
    General(Fis<R>),
}

impl<R: Real> Evaluator<R> {
    /// Validates `fis` and compiles it when [`CompiledGrid`] applies.
    ///
    /// # Errors
    /// [`Fis::validate`]'s errors.
    pub fn new(fis: Fis<R>) -> Result<Self> {
        fis.validate()?;
        match CompiledGrid::compile(&fis) {
            Ok(c) => Ok(Self::Compiled(c)),
            Err(FisError::NotCompilable { .. }) => Ok(Self::General(fis)),
            Err(e) => Err(e),
        }
    }

    /// Validates `fis` and always uses the general path.
    ///
    /// # Errors
    /// [`Fis::validate`]'s errors.
    pub fn general(fis: Fis<R>) -> Result<Self> {
        fis.validate()?;
        Ok(Self::General(fis))
    }

    /// The path in use.
    pub fn path(&self) -> EvalPath {
        match self {
            Self::Compiled(_) => EvalPath::Compiled,
            Self::General(_) => EvalPath::General,
        }
    }

    /// The system.
    pub fn fis(&self) -> &Fis<R> {
        match self {
            Self::Compiled(c) => c.fis(),
            Self::General(f) => f,
        }
    }

    /// Number of inputs.
    pub fn num_inputs(&self) -> usize {
        self.fis().inputs.len()
    }

    /// Number of outputs.
    pub fn num_outputs(&self) -> usize {
        self.fis().outputs.len()
    }

    /// Evaluates at `inputs` into `outputs` (see [`Fis::evaluate`]). Allocates nothing.
    ///
    /// # Errors
    /// As [`Fis::evaluate`].
    #[inline]
    pub fn evaluate(
        &self,
        inputs: &[R],
        outputs: &mut [R],
        policy: NoFirePolicy,
    ) -> Result<Firing> {
        match self {
            Self::Compiled(c) => c.evaluate(inputs, outputs, policy),
            Self::General(f) => f.evaluate(inputs, outputs, policy),
        }
    }

    /// The single output y of a one-output system at `inputs` (the no-fire case follows
    /// `policy` and is not otherwise reported: use [`Evaluator::evaluate`] to see it).
    ///
    /// # Errors
    /// As [`Fis::evaluate`]; [`FisError::OutputCount`] if the system has several outputs.
    #[inline]
    pub fn eval1(&self, inputs: &[R], policy: NoFirePolicy) -> Result<R> {
        match self {
            Self::Compiled(c) => c.eval1(inputs, policy),
            Self::General(f) => {
                let mut y = [R::ZERO];
                f.evaluate(inputs, &mut y, policy)?;
                Ok(y[0])
            }
        }
    }
}
