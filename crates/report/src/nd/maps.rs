//! PD+FMT's map tables of an n-joint report: what one controller step of the maps costs with
//! and without the dependence analysis, and §4's margins over the box and along the path.

use crate::tables::Table;

/// One line of the cost table.
///
/// | Field | Meaning |
/// |---|---|
/// | `label` | which set (`this set`, `every element from all inputs`) |
/// | `maps` | element maps evaluated (constants aside) |
/// | `rules`, `params` | summed over the maps |
/// | `flops`, `divisions` | counted per controller step (inputs, maps, rotation) |
#[derive(Debug, Clone, Default, PartialEq)]
pub struct NdCostRow {
    /// Which set.
    pub label: String,
    /// Maps evaluated.
    pub maps: usize,
    /// Rules.
    pub rules: usize,
    /// Parameters.
    pub params: usize,
    /// Additions and multiplications per step.
    pub flops: u64,
    /// Divisions per step.
    pub divisions: u64,
}

/// One line of the margin table: λ_min(sym(I + Ψ)) of a mapped matrix.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct NdMarginRow {
    /// `Ψ2 (Jᵀ)` or `Ψ1 (B J⁻¹)`.
    pub term: String,
    /// Over the box's checking grid.
    pub domain: f64,
    /// Along the path (NaN if not checked).
    pub trajectory: f64,
}

/// PD+FMT's map tables (empty without PD+FMT).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct NdMapTables {
    /// Cost per step.
    pub cost: Vec<NdCostRow>,
    /// §4 margins.
    pub margins: Vec<NdMarginRow>,
}

/// The tables to show (none when there are no rows).
pub(super) fn tables(t: &NdMapTables) -> Vec<Table> {
    let mut out = Vec::new();
    if !t.cost.is_empty() {
        out.push(Table {
            id: "tab-map-cost".into(),
            caption: "PD+FMT's maps: one controller step (inputs, maps, rotation by q1), counted \
                      on the Counted scalar, against the same set with every element mapped \
                      from all the configured inputs (no dropped inputs, no constants, no joint \
                      sums). The second line's rules and parameters are exact; its flops and \
                      divisions are those of the untrained, evenly spaced systems and depend on \
                      how many rules fire."
                .into(),
            header: ["set", "maps", "rules", "parameters", "flops", "divisions"]
                .map(String::from)
                .to_vec(),
            rows: t
                .cost
                .iter()
                .map(|r| {
                    vec![
                        r.label.clone(),
                        r.maps.to_string(),
                        r.rules.to_string(),
                        r.params.to_string(),
                        r.flops.to_string(),
                        r.divisions.to_string(),
                    ]
                })
                .collect(),
        });
    }
    if !t.margins.is_empty() {
        let f = |v: f64| {
            if v.is_finite() {
                format!("{v:.4}")
            } else {
                "—".into()
            }
        };
        out.push(Table {
            id: "tab-map-margins".into(),
            caption: "§4's precondition Ψ > −I: the smallest eigenvalue of sym(I + Ψ) over the \
                      training box's checking grid and along the path; it must stay above 0."
                .into(),
            header: ["term", "margin, box", "margin, path", "holds"]
                .map(String::from)
                .to_vec(),
            rows: t
                .margins
                .iter()
                .map(|m| {
                    let holds = m.domain > 0.0 && (m.trajectory.is_nan() || m.trajectory > 0.0);
                    vec![
                        m.term.clone(),
                        f(m.domain),
                        f(m.trajectory),
                        if holds { "yes" } else { "NO" }.to_owned(),
                    ]
                })
                .collect(),
        });
    }
    out
}
