//! The mapping experiment as data: the domain and the named setups (paper §5, §6.2, Tables 3–5).
//!
//! [`MappingConfig`] is plain typed configuration: the `[mapping]` section of an experiment
//! file is read by `fuzzymap-experiment`, which merges it onto [`MappingConfig::default`] (the
//! paper's values) and calls [`MappingConfig::validate`]: an error names the key, the value and
//! what was expected.

use core::fmt;
use std::collections::BTreeMap;

pub use fuzzymap_anfis::{MfType, OutputType};

use crate::element::SetupKind;
use crate::error::{MappingError, Result};
use crate::ids::ElementId;

/// A map input. Map inputs are always in this order: angle (rad) first, radius (m) second.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum InputVar {
    /// The end effector's polar angle θ = atan2(y, x), rad.
    Angle,
    /// The end effector's radius r = ‖p‖, m.
    Radius,
}

impl InputVar {
    /// `"angle"` or `"radius"` (also the input's name in written `.fis` files).
    pub fn as_str(self) -> &'static str {
        match self {
            InputVar::Angle => "angle",
            InputVar::Radius => "radius",
        }
    }
}

impl fmt::Display for InputVar {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// How a map is trained (spec/fuzzy-semantics.md §4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Algorithm {
    /// Command-line `anfis`: one call of `epochs` epochs, step size adapted.
    Anfis,
    /// MATLAB's ANFIS Editor, as the paper used it: each GUI epoch is a separate two-epoch
    /// `anfis` call, so the step size never adapts.
    Editor,
}

/// Settings of one element that differ from its setup's.
///
/// | Name | Default | Unit | Meaning |
/// |---|---|---|---|
/// | `mfs` | the setup's | – | MFs per input |
/// | `mf_type` | the setup's | – | input MF shape |
/// | `output_type` | the setup's | – | output MF kind |
/// | `epochs` | the setup's | – | training epochs |
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ElementOverride {
    /// MFs per input.
    pub mfs: Option<Vec<usize>>,
    /// Input MF shape.
    pub mf_type: Option<MfType>,
    /// Output MF kind.
    pub output_type: Option<OutputType>,
    /// Training epochs.
    pub epochs: Option<usize>,
}

/// One named setup: how each element of a matrix (or of the structured factors) is mapped.
///
/// | Name | Unit | Meaning |
/// |---|---|---|
/// | `inputs` | – | map inputs, `["angle"]`, `["radius"]` or `["angle", "radius"]` (that order) |
/// | `mfs` | – | MFs per input (one entry per input, ≥ 2) |
/// | `mf_type` | – | `gbellmf`, `gaussmf`, `trimf`, `trapmf` |
/// | `output_type` | – | `constant` or `linear` |
/// | `algorithm` | – | `editor` (the paper) or `anfis` |
/// | `epochs` | – | training epochs (GUI epochs in `editor` mode) |
/// | `step_size` | – | initial step size (the Euclidean length of a premise step) |
/// | `elements` | – | per-element [`ElementOverride`]s, keyed `"11"`, `"12"`, … or `"kt21"`, … |
///
/// The defaults of each setup are in [`MappingConfig::default`].
#[derive(Debug, Clone, PartialEq)]
pub struct SetupConfig {
    /// Map inputs, angle first.
    pub inputs: Vec<InputVar>,
    /// MFs per input.
    pub mfs: Vec<usize>,
    /// Input MF shape.
    pub mf_type: MfType,
    /// Output MF kind.
    pub output_type: OutputType,
    /// Training algorithm.
    pub algorithm: Algorithm,
    /// Training epochs.
    pub epochs: usize,
    /// Initial step size.
    pub step_size: f64,
    /// Per-element overrides.
    pub elements: BTreeMap<String, ElementOverride>,
}

/// The settings of one element after its override is applied.
#[derive(Debug, Clone, PartialEq)]
pub struct ElementSettings {
    /// Map inputs, angle first.
    pub inputs: Vec<InputVar>,
    /// MFs per input.
    pub mfs: Vec<usize>,
    /// Input MF shape.
    pub mf_type: MfType,
    /// Output MF kind.
    pub output_type: OutputType,
    /// Training algorithm.
    pub algorithm: Algorithm,
    /// Training epochs.
    pub epochs: usize,
    /// Initial step size.
    pub step_size: f64,
}

impl SetupConfig {
    /// The settings of `element` (its override applied on the setup's values).
    pub fn element(&self, element: ElementId) -> ElementSettings {
        let o = self.elements.get(element.name());
        ElementSettings {
            inputs: self.inputs.clone(),
            mfs: o
                .and_then(|o| o.mfs.clone())
                .unwrap_or_else(|| self.mfs.clone()),
            mf_type: o.and_then(|o| o.mf_type).unwrap_or(self.mf_type),
            output_type: o.and_then(|o| o.output_type).unwrap_or(self.output_type),
            algorithm: self.algorithm,
            epochs: o.and_then(|o| o.epochs).unwrap_or(self.epochs),
            step_size: self.step_size,
        }
    }

    fn validate(&self, kind: SetupKind, key: &str) -> Result<()> {
        let bad = |k: &str, value: String, expected: &'static str| MappingError::Config {
            key: format!("{key}.{k}"),
            value,
            expected,
        };
        let dbg = |v: &dyn fmt::Debug| format!("{v:?}");
        let sorted = self.inputs.windows(2).all(|w| w[0] < w[1]);
        if self.inputs.is_empty() || !sorted {
            return Err(bad(
                "inputs",
                dbg(&self.inputs),
                "[\"angle\"], [\"radius\"] or [\"angle\", \"radius\"]",
            ));
        }
        if kind == SetupKind::Structured && self.inputs != [InputVar::Radius] {
            return Err(bad(
                "inputs",
                dbg(&self.inputs),
                "[\"radius\"] (the structured factors depend on the radius alone)",
            ));
        }
        if self.epochs == 0 {
            return Err(bad("epochs", "0".into(), "at least 1"));
        }
        if !(self.step_size.is_finite() && self.step_size > 0.0) {
            return Err(bad(
                "step_size",
                self.step_size.to_string(),
                "a finite number > 0",
            ));
        }
        for name in self.elements.keys() {
            if kind.element_named(name).is_none() {
                return Err(bad("elements", name.clone(), kind.element_names_text()));
            }
        }
        for &name in kind.elements() {
            let s = self.element(name);
            if s.mfs.len() != s.inputs.len() || s.mfs.iter().any(|&n| n < 2) {
                return Err(bad(
                    &format!("elements.{name}.mfs"),
                    dbg(&s.mfs),
                    "one count ≥ 2 per input",
                ));
            }
            if s.epochs == 0 {
                return Err(bad(
                    &format!("elements.{name}.epochs"),
                    "0".into(),
                    "at least 1",
                ));
            }
        }
        Ok(())
    }
}

/// Which inverse-kinematics branch the domain lives on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ElbowChoice {
    /// q2 > 0 (the paper's).
    #[default]
    Positive,
    /// q2 < 0.
    Negative,
}

/// The mapping domain and its grids (paper §5, Fig. 3: first quadrant, 295–495 mm).
///
/// | Name | Default | Unit | Meaning |
/// |---|---|---|---|
/// | `angle_min_deg`, `angle_max_deg` | 0, 90 | ° | angle range |
/// | `radius_min_m`, `radius_max_m` | 0.295, 0.495 | m | radius range |
/// | `elbow` | `positive` | – | IK branch (q2 > 0) |
/// | `train_points` | [19, 11] | – | training grid, angle × radius, bounds included |
/// | `radius_points_1d` | 41 | – | training points of one-input radius maps (structured) |
/// | `eval_points` | [91, 51] | – | dense grid (bounds included) for errors and margins |
///
/// The checking data given to ANFIS is the training grid offset by half a step (its cell
/// centres). Errors and stability margins are taken on the dense `eval_points` grid, which
/// covers the whole domain including its edges.
#[derive(Debug, Clone, PartialEq)]
pub struct DomainConfig {
    /// Smallest angle, °.
    pub angle_min_deg: f64,
    /// Largest angle, °.
    pub angle_max_deg: f64,
    /// Smallest radius, m.
    pub radius_min_m: f64,
    /// Largest radius, m.
    pub radius_max_m: f64,
    /// IK branch.
    pub elbow: ElbowChoice,
    /// Training grid points, [angle, radius].
    pub train_points: [usize; 2],
    /// Training points of one-input radius maps.
    pub radius_points_1d: usize,
    /// Evaluation grid points, [angle, radius].
    pub eval_points: [usize; 2],
}

impl Default for DomainConfig {
    fn default() -> Self {
        DomainConfig {
            angle_min_deg: 0.0,
            angle_max_deg: 90.0,
            radius_min_m: 0.295,
            radius_max_m: 0.495,
            elbow: ElbowChoice::Positive,
            train_points: [19, 11],
            radius_points_1d: 41,
            eval_points: [91, 51],
        }
    }
}

impl DomainConfig {
    fn validate(&self) -> Result<()> {
        let bad = |k: &str, value: String, expected: &'static str| MappingError::Config {
            key: format!("domain.{k}"),
            value,
            expected,
        };
        let (a0, a1) = (self.angle_min_deg, self.angle_max_deg);
        if !(a0.is_finite() && a1.is_finite() && a0 < a1 && a1 - a0 <= 360.0) {
            return Err(bad(
                "angle_max_deg",
                format!("[{a0}, {a1}]"),
                "finite angles with angle_min_deg < angle_max_deg ≤ angle_min_deg + 360",
            ));
        }
        let (r0, r1) = (self.radius_min_m, self.radius_max_m);
        if !(r0.is_finite() && r1.is_finite() && r0 > 0.0 && r0 < r1) {
            return Err(bad(
                "radius_max_m",
                format!("[{r0}, {r1}]"),
                "finite radii with 0 < radius_min_m < radius_max_m",
            ));
        }
        for (k, v) in [
            ("train_points", self.train_points),
            ("eval_points", self.eval_points),
        ] {
            if v.iter().any(|&n| n < 2) {
                return Err(bad(k, format!("{v:?}"), "two counts ≥ 2"));
            }
        }
        if self.radius_points_1d < 2 {
            return Err(bad(
                "radius_points_1d",
                self.radius_points_1d.to_string(),
                "at least 2",
            ));
        }
        Ok(())
    }
}

/// The whole mapping experiment: the domain and the five named setups.
///
/// | Setup | Paper | Inputs | MFs | MF type | Output | Maps |
/// |---|---|---|---|---|---|---|
/// | `jt` | Table 3 | angle | 3 | trimf | constant | Jᵀ 11 12 21 22 |
/// | `jt_2d` | – | angle, radius | [3 2] | trimf | constant | Jᵀ (what the angle-only choice costs) |
/// | `bjinv_accurate` | Table 4 | angle, radius | [3 3] | gbellmf | linear | B J⁻¹ |
/// | `bjinv_lowcost` | Table 5 | angle, radius | [3 2] (11), [2 2] | trimf | constant | B J⁻¹ |
/// | `structured` | – | radius | 4 | trimf | linear | kt21 kt22 bk11 bk12 bk21 bk22 |
///
/// All train with command-line `anfis` (hybrid learning, adaptive step size from 0.01) for
/// 300 epochs, keeping the checking-best system. The paper used the ANFIS
/// Editor (`algorithm = "editor"`): its fixed step of 0.01 stalls once a step of that length
/// no longer lowers the error, which leaves the low-cost B J⁻¹ maps 2.5–6 times less accurate
/// (maximum error) here; the accurate ones end about as accurate either way.
/// The structured setup uses 4 trimf with linear outputs: with the compiled evaluator a trimf
/// map evaluates 2 rules whatever the number of MFs, and 4 MFs bring every factor within
/// 1.5 % of its range (3 gbellmf reach the same accuracy at 1.5× the flops plus exponentials).
#[derive(Debug, Clone, PartialEq)]
pub struct MappingConfig {
    /// The domain and its grids.
    pub domain: DomainConfig,
    /// Table 3: Jᵀ from the angle alone.
    pub jt: SetupConfig,
    /// Jᵀ from angle and radius.
    pub jt_2d: SetupConfig,
    /// Table 4: accurate B J⁻¹.
    pub bjinv_accurate: SetupConfig,
    /// Table 5: low-cost B J⁻¹.
    pub bjinv_lowcost: SetupConfig,
    /// One-input radius maps of the structured factors Kᵀ(r) and B K⁻¹(r).
    pub structured: SetupConfig,
}

/// Training epochs of every default setup (all five train in well under a second).
pub(crate) const DEFAULT_EPOCHS: usize = 300;

const EPOCHS: usize = DEFAULT_EPOCHS;

fn setup(
    inputs: &[InputVar],
    mfs: &[usize],
    mf_type: MfType,
    output_type: OutputType,
    epochs: usize,
) -> SetupConfig {
    SetupConfig {
        inputs: inputs.to_vec(),
        mfs: mfs.to_vec(),
        mf_type,
        output_type,
        algorithm: Algorithm::Anfis,
        epochs,
        step_size: 0.01,
        elements: BTreeMap::new(),
    }
}

impl Default for MappingConfig {
    fn default() -> Self {
        use InputVar::{Angle, Radius};
        use MfType::{Gbellmf, Trimf};
        use OutputType::{Constant, Linear};
        let mut lowcost = setup(&[Angle, Radius], &[2, 2], Trimf, Constant, EPOCHS);
        lowcost.elements.insert(
            "11".into(),
            ElementOverride {
                mfs: Some(vec![3, 2]),
                ..ElementOverride::default()
            },
        );
        MappingConfig {
            domain: DomainConfig::default(),
            jt: setup(&[Angle], &[3], Trimf, Constant, EPOCHS),
            jt_2d: setup(&[Angle, Radius], &[3, 2], Trimf, Constant, EPOCHS),
            bjinv_accurate: setup(&[Angle, Radius], &[3, 3], Gbellmf, Linear, EPOCHS),
            bjinv_lowcost: lowcost,
            structured: setup(&[Radius], &[4], Trimf, Linear, EPOCHS),
        }
    }
}

impl MappingConfig {
    /// The setups in report order, with their names and kinds.
    pub fn setups(&self) -> [(&'static str, SetupKind, &SetupConfig); 5] {
        [
            ("jt", SetupKind::Jt, &self.jt),
            ("jt_2d", SetupKind::Jt, &self.jt_2d),
            ("bjinv_accurate", SetupKind::BJinv, &self.bjinv_accurate),
            ("bjinv_lowcost", SetupKind::BJinv, &self.bjinv_lowcost),
            ("structured", SetupKind::Structured, &self.structured),
        ]
    }

    /// Checks every value (the experiment loader calls it; call it after editing fields in code).
    ///
    /// # Errors
    /// [`MappingError::Config`] naming the key (`domain.train_points`, `jt.mfs`, …).
    pub fn validate(&self) -> Result<()> {
        self.domain.validate()?;
        for (name, kind, s) in self.setups() {
            s.validate(kind, name)?;
        }
        Ok(())
    }
}
