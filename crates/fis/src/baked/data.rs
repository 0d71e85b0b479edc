//! [`BakedData`]: the owned arrays of a baked map, built from an [`Evaluator`].

use alloc::vec::Vec;

use fuzzymap_real::Real;

use super::general::invalid;
use super::{
    BakedConsequent, BakedDenseMf, BakedFis, BakedGrid, BakedMap, FastPath, GridInput, GridPiece,
    KernelLine, OneKernel, PieceEdge, TwoKernel,
};
use crate::compiled::{Active, CompiledGrid, Edge};
use crate::error::{FisError, Result};
use crate::evaluator::Evaluator;
use crate::kernel::{Kernel, Line, One, Two};
use crate::model::{AndMethod, Connection, Consequent, Defuzz, Fis, MembershipFn, OrMethod};

/// The arrays of a [`KernelLine`].
#[derive(Debug, Clone)]
struct LineData<R> {
    slots: u8,
    breaks: Vec<R>,
    p: Vec<R>,
    k: Vec<R>,
    off: Vec<u32>,
    mf: Vec<u8>,
    exact: Vec<bool>,
    abc: Vec<[R; 3]>,
}

/// The arrays of a [`FastPath`].
#[derive(Debug, Clone)]
enum FastData<R> {
    None,
    Grid {
        inputs: Vec<GridInput>,
        breaks: Vec<R>,
        pieces: Vec<GridPiece<R>>,
        dense: Vec<BakedDenseMf<R>>,
        table: Vec<R>,
        width: u32,
    },
    One(LineData<R>, Vec<[R; 2]>, bool),
    Two(LineData<R>, LineData<R>, Vec<[R; 3]>, bool),
}

/// The owned arrays of a baked map (the host side: `fuzzymap export` prints them as Rust
/// `static`s; tests evaluate them in place through [`BakedData::map`]).
///
/// # Example
/// ```
/// use fuzzymap_fis::{read_fis, BakedData, Evaluator, NoFirePolicy};
/// let text = "[System]\nType='sugeno'\nNumInputs=1\nNumOutputs=1\nNumRules=2\n\
///     [Input1]\nRange=[0 1]\nNumMFs=2\nMF1='lo':'trimf',[-1 0 1]\nMF2='hi':'trimf',[0 1 2]\n\
///     [Output1]\nRange=[0 1]\nNumMFs=2\nMF1='a':'constant',[0]\nMF2='b':'constant',[1]\n\
///     [Rules]\n1, 1 (1) : 1\n2, 2 (1) : 1\n";
/// let (fis, _) = read_fis(text)?;
/// let ev = Evaluator::new(fis)?;
/// let data = BakedData::from_evaluator(&ev)?;
/// let (x, p) = ([0.3], NoFirePolicy::Midpoint);
/// assert_eq!(data.map().eval1(&x, p)?.to_bits(), ev.eval1(&x, p)?.to_bits());
/// # Ok::<(), fuzzymap_fis::FisError>(())
/// ```
#[derive(Debug, Clone)]
pub struct BakedData<R> {
    and_method: AndMethod,
    or_method: OrMethod,
    defuzz: Defuzz,
    mf_start: Vec<u16>,
    mfs: Vec<MembershipFn<R>>,
    term_start: Vec<u16>,
    terms: Vec<BakedConsequent>,
    coefs: Vec<R>,
    midpoints: Vec<R>,
    antecedents: Vec<i16>,
    consequents: Vec<i16>,
    weights: Vec<R>,
    connections: Vec<Connection>,
    fast: FastData<R>,
}

fn too_large(_: core::num::TryFromIntError) -> FisError {
    invalid("the system is too large to bake (an index overflows)")
}

fn u16_of(n: usize) -> Result<u16> {
    u16::try_from(n).map_err(too_large)
}

fn u32_of(n: usize) -> Result<u32> {
    u32::try_from(n).map_err(too_large)
}

impl<R: Real> BakedData<R> {
    /// Validates `fis` and bakes it with the path [`Evaluator::new`] picks.
    ///
    /// # Errors
    /// [`Fis::validate`]'s errors; [`FisError::InvalidBaked`] when an index does not fit.
    pub fn from_fis(fis: Fis<R>) -> Result<Self> {
        Self::from_evaluator(&Evaluator::new(fis)?)
    }

    /// Bakes `ev` with its path (compiled or general).
    ///
    /// # Errors
    /// [`FisError::InvalidBaked`] when an index does not fit its type.
    pub fn from_evaluator(ev: &Evaluator<R>) -> Result<Self> {
        let mut data = Self::general(ev.fis())?;
        if let Evaluator::Compiled(c) = ev {
            data.fast = fast(c)?;
        }
        Ok(data)
    }

    fn general(fis: &Fis<R>) -> Result<Self> {
        let mut mf_start = Vec::with_capacity(fis.inputs.len() + 1);
        let mut mfs = Vec::new();
        mf_start.push(0);
        for v in &fis.inputs {
            mfs.extend(v.terms.iter().map(|t| t.mf.clone()));
            mf_start.push(u16_of(mfs.len())?);
        }
        let (mut term_start, mut terms, mut coefs) = (alloc::vec![0u16], Vec::new(), Vec::new());
        for o in &fis.outputs {
            for t in &o.terms {
                let at = u32_of(coefs.len())?;
                match &t.consequent {
                    Consequent::Constant(c) => {
                        terms.push(BakedConsequent::Constant(at));
                        coefs.push(*c);
                    }
                    Consequent::Linear(p) => {
                        terms.push(BakedConsequent::Linear(at));
                        coefs.extend_from_slice(p);
                    }
                }
            }
            term_start.push(u16_of(terms.len())?);
        }
        let code = |c: &i32| i16::try_from(*c).map_err(too_large);
        let mut antecedents = Vec::new();
        let mut consequents = Vec::new();
        for r in &fis.rules {
            for c in &r.antecedent {
                antecedents.push(code(c)?);
            }
            for c in &r.consequent {
                consequents.push(code(c)?);
            }
        }
        Ok(Self {
            and_method: fis.and_method,
            or_method: fis.or_method,
            defuzz: fis.defuzz,
            mf_start,
            mfs,
            term_start,
            terms,
            coefs,
            midpoints: (0..fis.outputs.len())
                .map(|k| fis.output_midpoint(k))
                .collect(),
            antecedents,
            consequents,
            weights: fis.rules.iter().map(|r| r.weight).collect(),
            connections: fis.rules.iter().map(|r| r.connection).collect(),
            fast: FastData::None,
        })
    }

    /// The baked map, borrowing these arrays.
    pub fn map(&self) -> BakedMap<'_, R> {
        let fis = BakedFis {
            and_method: self.and_method,
            or_method: self.or_method,
            defuzz: self.defuzz,
            mf_start: &self.mf_start,
            mfs: &self.mfs,
            term_start: &self.term_start,
            terms: &self.terms,
            coefs: &self.coefs,
            midpoints: &self.midpoints,
            antecedents: &self.antecedents,
            consequents: &self.consequents,
            weights: &self.weights,
            connections: &self.connections,
        };
        let fast = match &self.fast {
            FastData::None => FastPath::None,
            FastData::Grid {
                inputs,
                breaks,
                pieces,
                dense,
                table,
                width,
            } => FastPath::Grid(BakedGrid {
                inputs,
                breaks,
                pieces,
                dense,
                table,
                width: *width,
            }),
            FastData::One(line, z, linear) => FastPath::One(OneKernel {
                line: line.view(),
                z,
                linear: *linear,
            }),
            FastData::Two(l0, l1, z, linear) => FastPath::Two(TwoKernel {
                l0: l0.view(),
                l1: l1.view(),
                z,
                linear: *linear,
            }),
        };
        BakedMap { fis, fast }
    }
}

impl<R: Real> LineData<R> {
    fn new<const K: usize>(line: &Line<R, K>) -> Result<Self> {
        let mut d = LineData {
            slots: u8::try_from(K).map_err(too_large)?,
            breaks: line.breaks.clone(),
            p: Vec::new(),
            k: Vec::new(),
            off: Vec::new(),
            mf: Vec::new(),
            exact: Vec::new(),
            abc: line.abc.clone(),
        };
        for seg in &line.segs {
            d.p.extend_from_slice(&seg.p);
            d.k.extend_from_slice(&seg.k);
            for &o in &seg.off {
                d.off.push(u32_of(o)?);
            }
            d.mf.extend_from_slice(&seg.mf);
            d.exact.push(seg.exact);
        }
        Ok(d)
    }

    fn view(&self) -> KernelLine<'_, R> {
        KernelLine {
            slots: self.slots,
            breaks: &self.breaks,
            p: &self.p,
            k: &self.k,
            off: &self.off,
            mf: &self.mf,
            exact: &self.exact,
            abc: &self.abc,
        }
    }
}

fn one<R: Real, const K: usize>(k: &One<R, K>) -> Result<FastData<R>> {
    let z = k.z.iter().flat_map(|seg| seg.iter().copied()).collect();
    Ok(FastData::One(LineData::new(&k.line)?, z, k.linear))
}

fn two<R: Real, const K0: usize, const K1: usize>(k: &Two<R, K0, K1>) -> Result<FastData<R>> {
    Ok(FastData::Two(
        LineData::new(&k.l0)?,
        LineData::new(&k.l1)?,
        k.z.clone(),
        k.linear,
    ))
}

/// The compiled data of `c`: its kernel, or its general grid.
fn fast<R: Real>(c: &CompiledGrid<R>) -> Result<FastData<R>> {
    if let Some(kernel) = &c.kernel {
        return match kernel {
            Kernel::One2(k) => one(k),
            Kernel::One3(k) => one(k),
            Kernel::One4(k) => one(k),
            Kernel::Two22(k) => two(k),
            Kernel::Two23(k) => two(k),
            Kernel::Two32(k) => two(k),
            Kernel::Two33(k) => two(k),
        };
    }
    let (mut inputs, mut breaks, mut pieces, mut dense) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for gi in &c.inputs {
        let stride = u32_of(gi.stride)?;
        match &gi.active {
            Active::Segments {
                breaks: b,
                segments,
            } => {
                let slots = segments.first().map_or(0, |s| s.len);
                inputs.push(GridInput::Segments {
                    at: u32_of(breaks.len())?,
                    breaks: u32_of(b.len())?,
                    piece_at: u32_of(pieces.len())?,
                    slots,
                    stride,
                });
                breaks.extend_from_slice(b);
                for seg in segments {
                    if seg.len != slots {
                        return Err(invalid("segments of unequal length"));
                    }
                    for pc in &seg.piece[..usize::from(seg.len)] {
                        pieces.push(GridPiece {
                            edge: match pc.edge {
                                Edge::Full => PieceEdge::Full,
                                Edge::Rising | Edge::Falling => PieceEdge::Edge,
                            },
                            p: pc.p,
                            s: pc.s,
                            d: pc.d,
                            abc: pc.abc,
                            off: u32_of(pc.off)?,
                        });
                    }
                }
            }
            Active::Bell2 { a, c } => {
                inputs.push(GridInput::Dense {
                    at: u32_of(dense.len())?,
                    len: u32_of(a.len().min(c.len()))?,
                    stride,
                });
                dense.extend(a.iter().zip(c).map(|(&a, &c)| BakedDenseMf::Bell2 { a, c }));
            }
            Active::Dense(mfs) => {
                inputs.push(GridInput::Dense {
                    at: u32_of(dense.len())?,
                    len: u32_of(mfs.len())?,
                    stride,
                });
                dense.extend(mfs.iter().cloned());
            }
        }
    }
    Ok(FastData::Grid {
        inputs,
        breaks,
        pieces,
        dense,
        table: c.table.clone(),
        width: u32_of(c.width)?,
    })
}
