//! Figs. 8 and 9: each mapped element beside its error, grouped by element so that the setups
//! mapping the same element sit next to each other, on colour scales shared per element.

use crate::context::MapMatrices;
use crate::data::{MapSurfaces, ReportData, Surface};
use crate::error::{ReportError, Result};
use crate::figures::Figure;
use crate::plot::{heatmap, Scale};
use crate::text::{and_list, sig3};

/// Errors smaller than this (in the element's unit) are floating-point rounding, drawn as 0.
pub(crate) const ROUNDING: f64 = 1e-12;

fn range(zs: &[&[f64]]) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in zs.iter().flat_map(|z| z.iter()).filter(|v| v.is_finite()) {
        lo = lo.min(*v);
        hi = hi.max(*v);
    }
    if lo > hi {
        (0.0, 1.0)
    } else {
        (lo, hi)
    }
}

/// Mapped minus exact, with rounding noise set to zero.
fn error(id: &str, mapped: &Surface, exact: &Surface, label: &str) -> Result<Vec<f64>> {
    if exact.z.len() != mapped.z.len() {
        return Err(ReportError::BadData {
            what: format!("{id}: {label} {}", mapped.title),
            message: "mapped and exact grids differ".into(),
        });
    }
    Ok(mapped
        .z
        .iter()
        .zip(&exact.z)
        .map(|(a, b)| {
            let e = a - b;
            if e.abs() < ROUNDING {
                0.0
            } else {
                e
            }
        })
        .collect())
}

/// An error panel whose largest error is below this fraction of its element's largest gets a
/// scale of its own (on the shared one it would look blank).
pub(crate) const OWN_SCALE_BELOW: f64 = 0.1;

/// The largest finite |e| of `err`.
fn max_abs(err: &[f64]) -> f64 {
    err.iter()
        .filter(|v| v.is_finite())
        .fold(0.0_f64, |m, v| m.max(v.abs()))
}

/// The colour range of one error panel: the element's shared ±`shared`, or ±`own` where
/// `own` < [`OWN_SCALE_BELOW`] · `shared` (and not zero). Returns the range and whether it
/// is the panel's own.
fn error_range(own: f64, shared: f64) -> ((f64, f64), bool) {
    if own > 0.0 && own < OWN_SCALE_BELOW * shared {
        ((-own, own), true)
    } else if shared > 0.0 {
        ((-shared, shared), false)
    } else {
        ((-ROUNDING, ROUNDING), false)
    }
}

/// The panels of one element, and the titles of its error panels drawn on a scale of their
/// own.
#[derive(Debug, Default)]
struct ElementPanels {
    svgs: Vec<String>,
    own_scale: Vec<String>,
    shared: Option<(String, f64)>,
}

/// The panels of one element: for each setup, (mapped, error); the mapped panels on one
/// scale, the error panels on one scale symmetric about 0 unless their errors are too small
/// for it ([`error_range`]).
fn element_panels(id: &str, setups: &[&MapSurfaces], k: usize) -> Result<ElementPanels> {
    let pairs: Vec<(&MapSurfaces, &Surface, &Surface)> = setups
        .iter()
        .filter_map(|m| m.elements.get(k).map(|(a, b)| (*m, a, b)))
        .collect();
    let errors = pairs
        .iter()
        .map(|(m, a, b)| error(id, a, b, &m.label))
        .collect::<Result<Vec<_>>>()?;
    let mut zs: Vec<&[f64]> = pairs.iter().map(|(_, a, _)| a.z.as_slice()).collect();
    zs.extend(pairs.first().map(|(_, _, b)| b.z.as_slice()));
    let values = range(&zs);
    let emax = errors.iter().map(|e| max_abs(e)).fold(0.0_f64, f64::max);
    let mut out = ElementPanels::default();
    for ((m, mapped, _), err) in pairs.iter().zip(errors) {
        let shown = Surface {
            title: format!("{} {}", m.label, mapped.title),
            ..(*mapped).clone()
        };
        out.svgs
            .push(heatmap(id, &shown, Scale::Sequential, values, "")?);
        let own = max_abs(&err);
        let (erange, is_own) = error_range(own, emax);
        let note = if own > 0.0 {
            String::new()
        } else {
            format!("|error| < {ROUNDING:.0e}: 0")
        };
        let scale = if is_own { ", own scale" } else { "" };
        let name = format!("{} {}", m.label, mapped.title);
        let e = Surface {
            title: format!("{name} error, max {}{scale}", sig3(own)),
            z: err,
            ..(*mapped).clone()
        };
        if is_own {
            out.own_scale.push(format!("{name} (±{})", sig3(own)));
        } else if out.shared.is_none() && emax > 0.0 {
            out.shared = Some((mapped.title.clone(), emax));
        }
        out.svgs
            .push(heatmap(id, &e, Scale::Diverging, erange, &note)?);
    }
    Ok(out)
}

/// The caption's sentence on the error panels' scales, from the scales drawn.
fn scales_sentence(panels: &[ElementPanels], unit: &str) -> String {
    let shared: Vec<String> = panels
        .iter()
        .filter_map(|p| p.shared.as_ref())
        .map(|(t, v)| format!("±{} {unit} for {t}", sig3(*v)))
        .collect();
    let own: Vec<String> = panels
        .iter()
        .flat_map(|p| p.own_scale.iter().cloned())
        .collect();
    let mut s = format!(
        "The error panels of one element share one scale symmetric about 0, so their \
         colours compare directly ({})",
        and_list(&shared)
    );
    if own.is_empty() {
        s.push('.');
    } else {
        s.push_str(&format!(
            "; a panel whose largest error is below {} of its element's largest has a scale \
             of its own, marked \"own scale\" in its title, so that it does not look blank: \
             {}.",
            sig3(OWN_SCALE_BELOW),
            and_list(&own)
        ));
    }
    s
}

/// How the panels are sampled, against the error tables' grid.
fn grid_sentence(data: &ReportData, setups: &[&MapSurfaces]) -> String {
    let grid = setups
        .iter()
        .flat_map(|m| m.elements.first())
        .map(|(a, _)| [a.angle_deg.len(), a.radius_m.len()])
        .next()
        .unwrap_or([0, 0]);
    let check = data.context.domain.check_grid;
    if grid == check {
        format!(
            "sampled on the same {} × {} grid as the error tables, so each error panel's \
             maximum is the table's",
            grid[0], grid[1]
        )
    } else {
        format!(
            "sampled on a {} × {} grid, coarser than the tables' {} × {}: the tables' maxima \
             can be larger than the panels show",
            grid[0], grid[1], check[0], check[1]
        )
    }
}

/// Each setup's label with its inputs, MFs and rules, from the experiment.
fn setup_descriptions(data: &ReportData, setups: &[&MapSurfaces]) -> Vec<String> {
    setups
        .iter()
        .map(|m| {
            let facts = data.context.setups.iter().find(|s| s.name == m.setup);
            match facts {
                Some(f) if !f.description.is_empty() => format!("{}: {}", m.label, f.description),
                _ => m.label.clone(),
            }
        })
        .collect()
}

fn figure(data: &ReportData, matrix: &str, setups: &[&MapSurfaces]) -> Result<Figure> {
    let (id, title, paper) = if matrix == "jt" {
        (
            "fig8",
            "Fig. 8 — Mapped elements of Jᵀ and their errors",
            "The paper's Fig. 8 shows the mapped surfaces only.",
        )
    } else {
        (
            "fig9",
            "Fig. 9 — Mapped elements of B·J⁻¹ and their errors",
            "The paper's Fig. 9 shows the accurate and low-cost surfaces only.",
        )
    };
    let n = setups.iter().map(|m| m.elements.len()).max().unwrap_or(0);
    let panels = (0..n)
        .map(|k| element_panels(id, setups, k))
        .collect::<Result<Vec<_>>>()?;
    let unit = setups
        .iter()
        .flat_map(|m| m.elements.first())
        .map(|(a, _)| a.unit.clone())
        .next()
        .unwrap_or_default();
    let scales = scales_sentence(&panels, &unit);
    let svgs: Vec<String> = panels.into_iter().flat_map(|p| p.svgs).collect();
    // Every setup has every element here, so each element's block has the same size.
    let block = if svgs.len() == 2 * n * setups.len() {
        2 * setups.len()
    } else {
        0
    };
    let same = grid_sentence(data, setups);
    let described = setup_descriptions(data, setups);
    let structured = data
        .context
        .setups
        .iter()
        .any(|s| s.matrices == MapMatrices::Both && setups.iter().any(|m| m.setup == s.name));
    let structured = if structured {
        " A structured setup's panels show the matrix rebuilt from its factors."
    } else {
        ""
    };
    Ok(Figure {
        id: id.into(),
        title: title.into(),
        caption: format!(
            "Per element, for each map setup ({}): the mapped element (left of each pair) and \
             its error, mapped minus exact (right; blue negative, red positive), {same}. The \
             mapped panels of one element share one colour scale (the range of the exact \
             element and of every map of it, as in Fig. 4's panel when no map leaves that \
             range). {scales} Errors below {ROUNDING:.0e} in magnitude are floating-point \
             rounding and drawn as 0.{structured} {paper}",
            and_list(&described)
        ),
        svgs,
        group: 2,
        block,
    })
}

/// Fig. 8 (Jᵀ) and Fig. 9 (B·J⁻¹), where there are mapped surfaces.
pub(super) fn fig8_9(data: &ReportData) -> Result<Vec<Figure>> {
    let mut out = Vec::new();
    for matrix in ["jt", "bjinv"] {
        let setups: Vec<&MapSurfaces> = data
            .mapped_surfaces
            .iter()
            .filter(|m| m.matrix == matrix)
            .collect();
        if !setups.is_empty() {
            out.push(figure(data, matrix, &setups)?);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_errors_get_their_own_scale() {
        // Structured Jᵀ 21 (4.2e-4 m) beside the angle-only map (0.10 m): its own scale.
        assert_eq!(error_range(4.2e-4, 0.1), ((-4.2e-4, 4.2e-4), true));
        // A tenth or more of the largest: the shared scale.
        assert_eq!(error_range(0.02, 0.1), ((-0.1, 0.1), false));
        assert_eq!(error_range(0.1, 0.1), ((-0.1, 0.1), false));
        // Nothing but rounding: a tiny shared scale, drawn white.
        assert_eq!(error_range(0.0, 0.0), ((-ROUNDING, ROUNDING), false));
    }
}
