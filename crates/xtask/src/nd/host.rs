//! The host's side of the n-joint firmware: the laws in f32 on the URDF chain, PD+FMT with the
//! maps baked exactly as the generated statics are (`BakedData::from_fis(fis.cast::<f32>())`,
//! what `fuzzymap_fis::export::rust_map_set` writes), and the generated slot tables.

use core::fmt::Write as _;

use anyhow::{Context, Result};
use fuzzymap_control::nd::{self, MappedGravity, NdFmtMaps, NdGravityMap, NdInput, NdSlot};
use fuzzymap_control::{Controller, Gains};
use fuzzymap_fis::export::{rust_map_set, Provenance, SetupMaps};
use fuzzymap_fis::{BakedData, BakedMap, MAX_GRID_INPUTS};
use fuzzymap_manipulator::TaskChain;
use fuzzymap_mapping::nd::{NdElementMap, NdElementValue, NdMapSet, NdMatrix};

use super::{codegen, NdLaw, NdSample};

/// The f32 laws of one experiment.
#[derive(Debug, Clone)]
pub struct HostLaws<const N: usize> {
    /// The URDF chain in f32 with the experiment's task.
    pub arm: TaskChain<f32, N, N>,
    /// PD gains.
    pub pd: Gains<f32>,
    /// PD+MBT gains.
    pub mbt: Gains<f32>,
    /// Full-law gains.
    pub full: Gains<f32>,
    /// PD+FMT gains.
    pub fmt: Gains<f32>,
    /// Gravity does work: exact g in PD+MBT and the full law, mapped g in PD+FMT.
    pub gravity: bool,
}

/// The baked f32 maps, one per element (`None` for a constant), and the setups they are
/// written in (elements grouped by their inputs).
#[derive(Debug)]
pub struct Baked {
    data: Vec<Option<BakedData<f32>>>,
    /// Per element: (setup index, static name) of a map.
    names: Vec<Option<(usize, String)>>,
    /// Per setup: the inputs of its maps.
    setups: Vec<Vec<NdInput>>,
}

/// The Jᵀ-like and B J⁻¹-like matrices of a set (structured: Kᵀ, B K⁻¹).
fn matrices(maps: &NdMapSet) -> (NdMatrix, NdMatrix) {
    match maps.rotation {
        Some(_) => (NdMatrix::Kt, NdMatrix::BK),
        None => (NdMatrix::Jt, NdMatrix::BJinv),
    }
}

impl Baked {
    /// Bakes every map of `maps` in f32.
    pub fn new(maps: &NdMapSet) -> Result<Self> {
        let mut data = Vec::new();
        let mut names = Vec::new();
        let mut setups: Vec<Vec<NdInput>> = Vec::new();
        for e in &maps.elements {
            match &e.value {
                NdElementValue::Constant(_) => {
                    data.push(None);
                    names.push(None);
                }
                NdElementValue::Map(ev) => {
                    data.push(Some(
                        BakedData::from_fis(ev.fis().cast::<f32>())
                            .with_context(|| format!("baking {}", e.element))?,
                    ));
                    let k = match setups.iter().position(|s| *s == e.inputs) {
                        Some(k) => k,
                        None => {
                            setups.push(e.inputs.clone());
                            setups.len() - 1
                        }
                    };
                    names.push(Some((k, e.element.to_string().to_ascii_uppercase())));
                }
            }
        }
        Ok(Baked {
            data,
            names,
            setups,
        })
    }

    /// How many maps and constants, and their setups' inputs, in words.
    pub fn describe(&self, maps: &NdMapSet) -> String {
        let m = self.data.iter().filter(|d| d.is_some()).count();
        let inputs: Vec<String> = self.setups.iter().map(|s| format!("{s:?}")).collect();
        format!(
            "{} maps (inputs {}) and {} constants, {}",
            m,
            inputs.join(", "),
            self.data.len() - m,
            if maps.rotation.is_some() {
                "structured (the rotation by q1 exact)"
            } else {
                "plain"
            }
        )
    }

    /// `gen/nd_maps_<key>.rs`: the maps by `fuzzymap export`'s Rust generator, one module
    /// `m<k>` per input list.
    pub fn to_rust(&self, maps: &NdMapSet, source: &str) -> Result<String> {
        let names: Vec<String> = (0..self.setups.len()).map(|k| format!("m{k}")).collect();
        // The element's name in the generated statics (`kt_12` → static `KT_12_F32`).
        let elements: Vec<String> = maps
            .elements
            .iter()
            .map(|e| e.element.to_string())
            .collect();
        let mut setups: Vec<SetupMaps<'_>> = names
            .iter()
            .map(|n| SetupMaps {
                name: n,
                order: "the experiment's elements, row-major",
                maps: Vec::new(),
            })
            .collect();
        for ((e, name), element) in maps.elements.iter().zip(&self.names).zip(&elements) {
            if let (NdElementValue::Map(ev), Some((k, _))) = (&e.value, name) {
                setups[*k].maps.push((
                    element.as_str(),
                    ev.fis(),
                    Provenance {
                        source: source.to_string(),
                        setup: Some(names[*k].clone()),
                        inputs: e.inputs.iter().map(|i| format!("{i:?}")).collect(),
                    },
                ));
            }
        }
        rust_map_set(source, &setups).context("generating the baked n-joint maps")
    }

    fn slot_rust(&self, i: usize, e: &NdElementMap) -> String {
        let host = self.slot(i, e);
        let name = self.names[i]
            .as_ref()
            .map(|(k, id)| format!("maps::m{k}::{id}_F32"));
        codegen::slot(&host, name.as_deref())
    }

    /// The slot tables of `gen/nd_<key>.rs`: `FMT_MAPS` and, when g is mapped, `G_SLOTS`.
    pub fn slots_rust<const N: usize>(&self, maps: &NdMapSet) -> Result<String> {
        let (a, b) = matrices(maps);
        let mut s = format!(
            "/// A baked map in flash.\npub type Map = &'static BakedMap<'static, f32>;\n\
             /// PD+FMT's maps (Jᵀ or Kᵀ, B J⁻¹ or B K⁻¹), row-major.\n#[rustfmt::skip]\n\
             pub static FMT_MAPS: NdFmtMaps<Map, {N}, {N}> = NdFmtMaps {{\n",
        );
        for (field, m) in [("jt", a), ("bjinv", b)] {
            let _ = writeln!(s, "    {field}: [");
            let idx: Vec<usize> = (0..maps.elements.len())
                .filter(|&i| maps.elements[i].element.matrix == m)
                .collect();
            anyhow::ensure!(
                idx.len() == N * N,
                "{m:?}: {} elements, expected {}",
                idx.len(),
                N * N
            );
            for row in idx.chunks(N) {
                let cells: Vec<String> = row
                    .iter()
                    .map(|&i| self.slot_rust(i, &maps.elements[i]))
                    .collect();
                let _ = writeln!(s, "        [{}],", cells.join(", "));
            }
            s.push_str("    ],\n");
        }
        let _ = writeln!(
            s,
            "    rotation: {},\n}};",
            codegen::rotation(maps.rotation)
        );
        if maps.maps_gravity() {
            let cells: Vec<String> = (0..maps.elements.len())
                .filter(|&i| maps.elements[i].element.matrix == NdMatrix::Gravity)
                .map(|i| self.slot_rust(i, &maps.elements[i]))
                .collect();
            let _ = writeln!(
                s,
                "/// The mapped g, one slot per joint.\n#[rustfmt::skip]\npub static G_SLOTS: [NdSlot<Map>; {N}] = [{}];",
                cells.join(", ")
            );
        }
        Ok(s)
    }

    /// Element `i`'s slot on the host (the baked map).
    fn slot(&self, i: usize, e: &NdElementMap) -> NdSlot<BakedMap<'_, f32>> {
        match (&e.value, &self.data[i]) {
            (NdElementValue::Map(_), Some(d)) => {
                let mut inputs = [NdInput::Joint(0); MAX_GRID_INPUTS];
                let count = e.inputs.len().min(MAX_GRID_INPUTS);
                inputs[..count].copy_from_slice(&e.inputs[..count]);
                NdSlot::Map {
                    map: d.map(),
                    inputs,
                    count,
                }
            }
            (NdElementValue::Constant(c), _) => NdSlot::Constant(*c),
            _ => NdSlot::Constant(f64::NAN),
        }
    }

    fn slots_of(&self, maps: &NdMapSet, m: NdMatrix) -> Vec<NdSlot<BakedMap<'_, f32>>> {
        (0..maps.elements.len())
            .filter(|&i| maps.elements[i].element.matrix == m)
            .map(|i| self.slot(i, &maps.elements[i]))
            .collect()
    }

    fn fmt_maps<const N: usize>(
        &self,
        maps: &NdMapSet,
    ) -> Result<NdFmtMaps<BakedMap<'_, f32>, N, N>> {
        let (a, b) = matrices(maps);
        Ok(NdFmtMaps {
            jt: square(self.slots_of(maps, a))?,
            bjinv: square(self.slots_of(maps, b))?,
            rotation: maps.rotation,
        })
    }

    fn gravity_map<const N: usize>(
        &self,
        maps: &NdMapSet,
    ) -> Result<NdGravityMap<BakedMap<'_, f32>, N, f32>> {
        let v = self.slots_of(maps, NdMatrix::Gravity);
        let slots: [NdSlot<_>; N] = v
            .try_into()
            .map_err(|_| anyhow::anyhow!("g: expected {N} slots"))?;
        Ok(NdGravityMap::new(slots)?)
    }
}

fn square<E, const N: usize>(v: Vec<NdSlot<E>>) -> Result<[[NdSlot<E>; N]; N]> {
    anyhow::ensure!(v.len() == N * N, "{} slots, expected {}", v.len(), N * N);
    let mut it = v.into_iter();
    let mut next = || it.next().unwrap_or(NdSlot::Constant(f64::NAN));
    Ok(core::array::from_fn(|_| core::array::from_fn(|_| next())))
}

fn run<C: Controller<f32, N, N>, const N: usize>(
    mut c: C,
    samples: &[NdSample<N>],
) -> Result<Vec<Vec<f32>>> {
    samples
        .iter()
        .enumerate()
        .map(|(k, s)| {
            c.torque(s.t, &s.state, &s.reference)
                .map(|t| t.to_vec())
                .with_context(|| format!("host step {k} (t = {} s)", s.t))
        })
        .collect()
}

impl<const N: usize> HostLaws<N> {
    /// The host's f32 torques of `law` on every sample, N m.
    pub fn torques(
        &self,
        law: NdLaw,
        baked: &Baked,
        maps: &NdMapSet,
        samples: &[NdSample<N>],
    ) -> Result<Vec<Vec<f32>>> {
        let arm = self.arm.clone();
        match (law, self.gravity) {
            (NdLaw::Pd, _) => run(nd::Pd::new(arm, self.pd)?, samples),
            (NdLaw::Mbt, true) => run(nd::PdMbt::with_exact_gravity(arm, self.mbt)?, samples),
            (NdLaw::Mbt, false) => run(nd::PdMbt::new(arm, self.mbt)?, samples),
            (NdLaw::Full, true) => run(nd::FullModel::with_exact_gravity(arm, self.full)?, samples),
            (NdLaw::Full, false) => run(nd::FullModel::new(arm, self.full)?, samples),
            (NdLaw::Fmt, true) => run(
                nd::PdFmt::with_gravity(
                    arm,
                    self.fmt,
                    baked.fmt_maps(maps)?,
                    MappedGravity(baked.gravity_map(maps)?),
                )?,
                samples,
            ),
            (NdLaw::Fmt, false) => run(
                nd::PdFmt::new(arm, self.fmt, baked.fmt_maps(maps)?)?,
                samples,
            ),
        }
    }
}
