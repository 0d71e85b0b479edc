//! Sets of fuzzy maps: trained here or loaded from a directory of MATLAB `.fis` files.
//!
//! Directory layout (what `fuzzymap train --out DIR` writes and `fuzzymap stability --maps DIR`
//! reads): `DIR/<setup>/<element>.fis`, with `<setup>` starting with `jt` (elements `11 12 21 22`
//! of Jᵀ), `bjinv` (of B J⁻¹) or `structured` (`kt21 kt22 bk11 bk12 bk21 bk22`).

use std::path::{Path, PathBuf};

use fuzzymap_arm::{rotation_neg, Mat2};
use fuzzymap_fis::{read_fis_file, write_fis, Consequent, Evaluator, Fis, NoFirePolicy};

use crate::config::InputVar;
use crate::element::{Matrix, SetupKind};
use crate::error::{MappingError, Result};
use crate::ids::{ElementId, Factor};

/// One element's fuzzy map: a one-output Sugeno system and what its inputs are.
#[derive(Debug, Clone)]
pub struct ElementMap {
    /// The element it maps (its file is `<element>.fis`).
    pub element: ElementId,
    /// The map's inputs, angle (rad) first, radius (m) second.
    pub inputs: Vec<InputVar>,
    evaluator: Evaluator<f64>,
}

/// A map's layout, as the tables print it (each output formats it its own way).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MapLayout<'a> {
    /// The input names, angle first.
    pub inputs: Vec<&'a str>,
    /// The number of MFs of each input.
    pub mfs: Vec<usize>,
    /// The MATLAB type name of the first input's first MF (`None` without inputs or MFs).
    pub input_mf: Option<&'static str>,
    /// The first output's consequent type, `"constant"` or `"linear"` (`None` without terms).
    pub output: Option<&'static str>,
}

/// The result of evaluating a map at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapValue {
    /// The map's output.
    pub value: f64,
    /// `false` when no rule fired and MATLAB's no-fire value (the output range's midpoint)
    /// was returned.
    pub fired: bool,
}

impl ElementMap {
    /// Wraps a system; checks it has one output and one input per entry of `inputs`.
    ///
    /// # Errors
    /// [`MappingError::Fis`] when the system is invalid or its shape does not match.
    pub fn new(
        setup: &str,
        element: ElementId,
        inputs: Vec<InputVar>,
        fis: Fis<f64>,
    ) -> Result<Self> {
        let err = |source| MappingError::Fis {
            setup: setup.to_string(),
            element: element.name().to_string(),
            source,
        };
        if fis.inputs.len() != inputs.len() {
            return Err(err(fuzzymap_fis::FisError::InputCount {
                expected: inputs.len(),
                found: fis.inputs.len(),
            }));
        }
        if fis.outputs.len() != 1 {
            return Err(err(fuzzymap_fis::FisError::OutputCount {
                expected: 1,
                found: fis.outputs.len(),
            }));
        }
        let evaluator = Evaluator::new(fis).map_err(err)?;
        Ok(ElementMap {
            element,
            inputs,
            evaluator,
        })
    }

    /// The map's layout: inputs, MFs per input, input MF type and output type.
    pub fn layout(&self) -> MapLayout<'_> {
        let fis = self.fis();
        MapLayout {
            inputs: self.inputs.iter().map(|v| v.as_str()).collect(),
            mfs: fis.inputs.iter().map(|v| v.terms.len()).collect(),
            input_mf: fis
                .inputs
                .first()
                .and_then(|v| v.terms.first())
                .map(|t| t.mf.type_name()),
            output: fis
                .outputs
                .first()
                .and_then(|o| o.terms.first())
                .map(|t| match t.consequent {
                    Consequent::Constant(_) => "constant",
                    Consequent::Linear(_) => "linear",
                }),
        }
    }

    /// The Sugeno system.
    pub fn fis(&self) -> &Fis<f64> {
        self.evaluator.fis()
    }

    /// The evaluator (compiled where the system allows it).
    pub fn evaluator(&self) -> &Evaluator<f64> {
        &self.evaluator
    }

    /// The map at (angle, rad; radius, m), with MATLAB's no-fire policy (midpoint).
    ///
    /// # Errors
    /// [`fuzzymap_fis::FisError`] from the evaluator (not expected for a validated system).
    pub fn eval(
        &self,
        angle: f64,
        radius: f64,
    ) -> core::result::Result<MapValue, fuzzymap_fis::FisError> {
        let mut x = [0.0; 2];
        for (slot, v) in x.iter_mut().zip(&self.inputs) {
            *slot = match v {
                InputVar::Angle => angle,
                InputVar::Radius => radius,
            };
        }
        let mut y = [0.0];
        let firing =
            self.evaluator
                .evaluate(&x[..self.inputs.len()], &mut y, NoFirePolicy::Midpoint)?;
        Ok(MapValue {
            value: y[0],
            fired: firing.fired,
        })
    }
}

/// The maps of one setup.
#[derive(Debug, Clone)]
pub struct TrainedSetup {
    /// The setup's name (`jt`, `bjinv_lowcost`, …; the directory name when loaded).
    pub name: String,
    /// What it maps.
    pub kind: SetupKind,
    /// One map per element, in [`SetupKind::elements`] order.
    pub maps: Vec<ElementMap>,
}

impl TrainedSetup {
    /// The map of `element`.
    pub fn element_map(&self, element: ElementId) -> Option<&ElementMap> {
        self.maps.iter().find(|m| m.element == element)
    }

    /// The map of the element named `name` (`11`, `kt21`: a file stem, as a caller reading
    /// names from outside has it).
    pub fn map(&self, name: &str) -> Option<&ElementMap> {
        self.element_map(self.kind.element_named(name)?)
    }

    fn eval_element(&self, element: ElementId, angle: f64, radius: f64) -> Result<MapValue> {
        let map = self
            .element_map(element)
            .ok_or_else(|| MappingError::MissingMap {
                path: format!("{}/{element}.fis", self.name),
                setup: self.name.clone(),
                element: element.name().to_string(),
            })?;
        map.eval(angle, radius).map_err(|source| MappingError::Fis {
            setup: self.name.clone(),
            element: element.name().to_string(),
            source,
        })
    }

    /// The mapped matrix `m` at (angle, rad; radius, m) and whether every map fired, or
    /// `None` when this setup does not provide `m`.
    ///
    /// A structured setup rebuilds Jᵀ = [[0, r], [kt21, kt22]] R(−θ) and
    /// B J⁻¹ = [[bk11, bk12], [bk21, bk22]] R(−θ) with R(−θ) = [[cos θ, sin θ], [−sin θ, cos θ]]
    /// (spec/experiment.md "Structure").
    ///
    /// # Errors
    /// [`MappingError::Fis`], [`MappingError::MissingMap`].
    pub fn mapped(&self, m: Matrix, angle: f64, radius: f64) -> Result<Option<(Mat2<f64>, bool)>> {
        if !self.kind.matrices().contains(&m) {
            return Ok(None);
        }
        let mut fired = true;
        let mut get = |element: ElementId| -> Result<f64> {
            let v = self.eval_element(element, angle, radius)?;
            fired &= v.fired;
            Ok(v.value)
        };
        let out = if self.kind == SetupKind::Structured {
            let (s, c) = angle.sin_cos();
            let mut f = |f: Factor| get(ElementId::Factor(f));
            let left = match m {
                Matrix::Jt => Mat2::new(0.0, radius, f(Factor::Kt21)?, f(Factor::Kt22)?),
                Matrix::BJinv => Mat2::new(
                    f(Factor::Bk11)?,
                    f(Factor::Bk12)?,
                    f(Factor::Bk21)?,
                    f(Factor::Bk22)?,
                ),
            };
            left * rotation_neg(c, s)
        } else {
            let [a, b, c, d] = ElementId::MATRIX;
            Mat2::new(get(a)?, get(b)?, get(c)?, get(d)?)
        };
        Ok(Some((out, fired)))
    }

    /// Loads a setup from `dir` (`dir/<element>.fis` for every element of `kind`).
    ///
    /// Inputs are recognised by name (`angle`/`theta`, `radius`/`r`, case-insensitive);
    /// otherwise a one-input Jᵀ or B J⁻¹ map takes the angle, a two-input map (angle, radius)
    /// and a structured map the radius.
    ///
    /// # Errors
    /// [`MappingError::MissingMap`], [`MappingError::Fis`] (unreadable or invalid file),
    /// [`MappingError::MapInputs`].
    pub fn load_dir(dir: &Path, name: &str, kind: SetupKind) -> Result<Self> {
        let mut maps = Vec::new();
        for &element in kind.elements() {
            let path = dir.join(format!("{element}.fis"));
            if !path.is_file() {
                return Err(MappingError::MissingMap {
                    path: path.display().to_string(),
                    setup: name.to_string(),
                    element: element.name().to_string(),
                });
            }
            let (fis, _warnings) = read_fis_file(&path).map_err(|source| MappingError::Fis {
                setup: name.to_string(),
                element: element.name().to_string(),
                source,
            })?;
            let inputs = infer_inputs(&path, kind, &fis)?;
            maps.push(ElementMap::new(name, element, inputs, fis)?);
        }
        Ok(TrainedSetup {
            name: name.to_string(),
            kind,
            maps,
        })
    }

    /// Writes `dir/<element>.fis` for every map, each atomically (temporary file + rename).
    ///
    /// # Errors
    /// [`MappingError::Io`].
    pub fn write_dir(&self, dir: &Path) -> Result<()> {
        std::fs::create_dir_all(dir).map_err(|e| MappingError::io(dir, &e))?;
        for m in &self.maps {
            write_atomic(&dir.join(format!("{}.fis", m.element)), &write_fis(m.fis()))?;
        }
        Ok(())
    }
}

fn infer_inputs(path: &Path, kind: SetupKind, fis: &Fis<f64>) -> Result<Vec<InputVar>> {
    let by_name: Option<Vec<InputVar>> = fis
        .inputs
        .iter()
        .map(|v| match v.name.trim().to_ascii_lowercase().as_str() {
            "angle" | "theta" => Some(InputVar::Angle),
            "radius" | "r" => Some(InputVar::Radius),
            _ => None,
        })
        .collect();
    let fallback = match (kind, fis.inputs.len()) {
        (SetupKind::Structured, 1) => Some(vec![InputVar::Radius]),
        (SetupKind::Jt | SetupKind::BJinv, 1) => Some(vec![InputVar::Angle]),
        (SetupKind::Jt | SetupKind::BJinv, 2) => Some(vec![InputVar::Angle, InputVar::Radius]),
        _ => None,
    };
    let ok = |v: &Vec<InputVar>| {
        v.windows(2).all(|w| w[0] < w[1])
            && (kind != SetupKind::Structured || v.as_slice() == [InputVar::Radius])
    };
    match (by_name.filter(ok), fallback) {
        (Some(v), _) | (None, Some(v)) => Ok(v),
        (None, None) => Err(MappingError::MapInputs {
            path: path.display().to_string(),
            found: fis.inputs.len(),
            expected: if kind == SetupKind::Structured {
                "1 (radius)"
            } else {
                "1 (angle) or 2 (angle, radius)"
            },
            setup_kind: match kind {
                SetupKind::Jt => "Jᵀ",
                SetupKind::BJinv => "B J⁻¹",
                SetupKind::Structured => "structured",
            },
        }),
    }
}

/// Writes `contents` to `path` atomically (fuzzymap-output's temporary file, fsync, rename).
fn write_atomic(path: &Path, contents: &str) -> Result<()> {
    fuzzymap_output::write_atomic(path, contents.as_bytes()).map_err(|e| MappingError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    })
}

/// A set of setups' maps.
#[derive(Debug, Clone, Default)]
pub struct MapSet {
    /// The setups, in training (or directory-name) order.
    pub setups: Vec<TrainedSetup>,
}

impl MapSet {
    /// The setup called `name`.
    pub fn setup(&self, name: &str) -> Option<&TrainedSetup> {
        self.setups.iter().find(|s| s.name == name)
    }

    /// Writes `dir/<setup>/<element>.fis` for every setup.
    ///
    /// # Errors
    /// [`MappingError::Io`].
    pub fn write_dir(&self, dir: &Path) -> Result<()> {
        for s in &self.setups {
            s.write_dir(&dir.join(&s.name))?;
        }
        Ok(())
    }

    /// Every map as a `.fis` text with its path relative to a map directory,
    /// `<setup>/<element>.fis` (the layout [`MapSet::write_dir`] writes and
    /// [`MapSet::load_dir`] reads), for writers that stage their outputs.
    pub fn fis_files(&self) -> Vec<(PathBuf, String)> {
        self.setups
            .iter()
            .flat_map(|s| {
                s.maps.iter().map(|m| {
                    let rel = Path::new(&s.name).join(format!("{}.fis", m.element));
                    (rel, write_fis(m.fis()))
                })
            })
            .collect()
    }

    /// Loads every recognised setup directory of `dir` (`jt*`, `bjinv*`, `structured*`, in
    /// name order); other entries are ignored.
    ///
    /// # Errors
    /// [`MappingError::Io`], [`MappingError::NoMaps`] when nothing is recognised, and
    /// [`TrainedSetup::load_dir`]'s errors.
    pub fn load_dir(dir: &Path) -> Result<Self> {
        let entries = std::fs::read_dir(dir).map_err(|e| MappingError::io(dir, &e))?;
        let mut dirs: Vec<(String, PathBuf)> = Vec::new();
        for entry in entries {
            let entry = entry.map_err(|e| MappingError::io(dir, &e))?;
            let path = entry.path();
            if path.is_dir() {
                dirs.push((entry.file_name().to_string_lossy().into_owned(), path));
            }
        }
        dirs.sort();
        let mut setups = Vec::new();
        for (name, path) in dirs {
            if let Some(kind) = SetupKind::from_setup_name(&name) {
                setups.push(TrainedSetup::load_dir(&path, &name, kind)?);
            }
        }
        if setups.is_empty() {
            return Err(MappingError::NoMaps {
                path: dir.display().to_string(),
            });
        }
        Ok(MapSet { setups })
    }
}
