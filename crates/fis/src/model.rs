//! The data model of a Takagi–Sugeno fuzzy inference system, as MATLAB's `.fis` holds it.
//!
//! Indices follow MATLAB: antecedent and consequent codes in a [`Rule`] are 1-based MF
//! indices, negative for NOT, 0 for "don't care" (antecedent) or "no output" (consequent).

use alloc::string::String;
use alloc::vec::Vec;

use fuzzymap_real::Real;

/// An input membership function with MATLAB's definition and parameter order.
#[derive(Debug, Clone, PartialEq)]
pub enum MembershipFn<R> {
    /// `trimf [a b c]`: max(min((x−a)/(b−a), (c−x)/(c−b)), 0) (Eq. 18); a = b or b = c are
    /// shoulders.
    Trimf([R; 3]),
    /// `trapmf [a b c d]`: plateau on [b, c]; a = b or c = d are shoulders.
    Trapmf([R; 4]),
    /// `gbellmf [a b c]`: 1 / (1 + |(x−c)/a|^(2b)) (Eq. 17).
    Gbellmf([R; 3]),
    /// `gaussmf [sigma c]`: exp(−(x−c)² / (2σ²)).
    Gaussmf([R; 2]),
    /// `gauss2mf [s1 c1 s2 c2]`: left Gaussian shoulder below c1, right above c2.
    Gauss2mf([R; 4]),
    /// `sigmf [a c]`: 1 / (1 + exp(−a (x − c))).
    Sigmf([R; 2]),
    /// `dsigmf [a1 c1 a2 c2]`: |sigmf(a1, c1) − sigmf(a2, c2)|.
    Dsigmf([R; 4]),
    /// `psigmf [a1 c1 a2 c2]`: sigmf(a1, c1) · sigmf(a2, c2).
    Psigmf([R; 4]),
    /// `pimf [a b c d]`: smf(a, b) · zmf(c, d).
    Pimf([R; 4]),
    /// `smf [a b]`: spline S-curve from 0 at a to 1 at b.
    Smf([R; 2]),
    /// `zmf [a b]`: spline Z-curve, 1 − smf.
    Zmf([R; 2]),
}

impl<R: Real> MembershipFn<R> {
    /// MATLAB's type name (`"trimf"`, `"gbellmf"`, ...).
    pub fn type_name(&self) -> &'static str {
        match self {
            Self::Trimf(_) => "trimf",
            Self::Trapmf(_) => "trapmf",
            Self::Gbellmf(_) => "gbellmf",
            Self::Gaussmf(_) => "gaussmf",
            Self::Gauss2mf(_) => "gauss2mf",
            Self::Sigmf(_) => "sigmf",
            Self::Dsigmf(_) => "dsigmf",
            Self::Psigmf(_) => "psigmf",
            Self::Pimf(_) => "pimf",
            Self::Smf(_) => "smf",
            Self::Zmf(_) => "zmf",
        }
    }

    /// The parameters in MATLAB's order.
    pub fn params(&self) -> &[R] {
        match self {
            Self::Trimf(p) | Self::Gbellmf(p) => p,
            Self::Trapmf(p)
            | Self::Gauss2mf(p)
            | Self::Dsigmf(p)
            | Self::Psigmf(p)
            | Self::Pimf(p) => p,
            Self::Gaussmf(p) | Self::Sigmf(p) | Self::Smf(p) | Self::Zmf(p) => p,
        }
    }

    /// The parameters in MATLAB's order, mutable (ANFIS premise learning).
    pub fn params_mut(&mut self) -> &mut [R] {
        match self {
            Self::Trimf(p) | Self::Gbellmf(p) => p,
            Self::Trapmf(p)
            | Self::Gauss2mf(p)
            | Self::Dsigmf(p)
            | Self::Psigmf(p)
            | Self::Pimf(p) => p,
            Self::Gaussmf(p) | Self::Sigmf(p) | Self::Smf(p) | Self::Zmf(p) => p,
        }
    }
}

/// A named membership function of an input variable (`MFk='name':'type',[params]`).
#[derive(Debug, Clone, PartialEq)]
pub struct Term<R> {
    /// The MF's name (MATLAB resolves rules by index; names may repeat).
    pub name: String,
    /// Its shape and parameters.
    pub mf: MembershipFn<R>,
}

/// An input variable: a name, a range and its membership functions.
#[derive(Debug, Clone, PartialEq)]
pub struct InputVariable<R> {
    /// The variable's name.
    pub name: String,
    /// `[min, max]`; informative only: inputs are not clamped to it (MATLAB semantics).
    pub range: [R; 2],
    /// The membership functions, indexed from 1 by the rules.
    pub terms: Vec<Term<R>>,
}

/// A Sugeno output membership function: the rule output z_r.
#[derive(Debug, Clone, PartialEq)]
pub enum Consequent<R> {
    /// `constant [c]`: z = c.
    Constant(R),
    /// `linear [p1 … pn r]`: z = Σ p_i x_i + r (the constant term last, as MATLAB).
    Linear(Vec<R>),
}

/// A named output membership function.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputTerm<R> {
    /// The MF's name.
    pub name: String,
    /// Its consequent function.
    pub consequent: Consequent<R>,
}

/// An output variable: a name, a range (its midpoint is MATLAB's no-fire value) and its MFs.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputVariable<R> {
    /// The variable's name.
    pub name: String,
    /// `[min, max]`.
    pub range: [R; 2],
    /// The output MFs, indexed from 1 by the rules.
    pub terms: Vec<OutputTerm<R>>,
}

/// How a rule combines its antecedents (the `: 1` or `: 2` of a rule line).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Connection {
    /// 1: AND, with the system's [`AndMethod`].
    And,
    /// 2: OR, with the system's [`OrMethod`].
    Or,
}

/// One rule: `a1 a2 …, c1 c2 … (weight) : connection`.
#[derive(Debug, Clone, PartialEq)]
pub struct Rule<R> {
    /// One code per input: k > 0 MF k, k < 0 NOT MF |k|, 0 don't care.
    pub antecedent: Vec<i32>,
    /// One code per output: k > 0 output MF k, 0 no output (z = 0, weight kept).
    pub consequent: Vec<i32>,
    /// Rule weight, ≥ 0.
    pub weight: R,
    /// AND or OR.
    pub connection: Connection,
}

/// `AndMethod`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AndMethod {
    /// `prod`: the product of the antecedent degrees.
    Prod,
    /// `min`: the minimum.
    Min,
}

/// `OrMethod`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OrMethod {
    /// `max`.
    Max,
    /// `probor`: a + b − ab.
    Probor,
}

/// `DefuzzMethod` of a Sugeno system.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Defuzz {
    /// `wtaver`: Σ w_r z_r / Σ w_r.
    WtAver,
    /// `wtsum`: Σ w_r z_r.
    WtSum,
}

/// A Takagi–Sugeno fuzzy inference system (MATLAB `Type='sugeno'`).
#[derive(Debug, Clone, PartialEq)]
pub struct Fis<R> {
    /// `Name`.
    pub name: String,
    /// `AndMethod`.
    pub and_method: AndMethod,
    /// `OrMethod`.
    pub or_method: OrMethod,
    /// `ImpMethod` as written (it does not change a Sugeno result).
    pub imp_method: String,
    /// `AggMethod` as written (it does not change a Sugeno result).
    pub agg_method: String,
    /// `DefuzzMethod`.
    pub defuzz: Defuzz,
    /// The inputs, in order.
    pub inputs: Vec<InputVariable<R>>,
    /// The outputs, in order.
    pub outputs: Vec<OutputVariable<R>>,
    /// The rules, in order.
    pub rules: Vec<Rule<R>>,
}
