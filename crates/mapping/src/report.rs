//! The mapping report: error tables (Tables 3–5 analogue), evaluation cost and stability
//! margins (§4) of a map set, as text and as `mapping.json`.

use core::fmt::Write as _;
use std::collections::BTreeMap;

use fuzzymap_arm::{Arm, Vec2};
use serde_json::{json, Map, Value};

use crate::cost::{map_cost, MapCost};
use crate::domain::Domain;
use crate::element::{Matrix, SetupKind};
use crate::error::Result;
use crate::ids::ElementId;
use crate::mapset::{ElementMap, MapSet, TrainedSetup};
use crate::metrics::{element_errors, matrix_errors, ErrorStats, ExactGrid};
use crate::stability::{margin_along, setup_margins, Margin};

/// Reference errors for the tables: for a setup name, the reference's name (`"Table 3"`) and
/// its errors of elements 11, 12, 21, 22.
pub type ReferenceErrors<'a> = &'a dyn Fn(&str) -> Option<(&'static str, [f64; 4])>;

/// The rows of a structured setup's rebuilt Jᵀ and B J⁻¹ errors.
fn rebuilt_rows(t: &mut String, s: &SetupReport) {
    for (m, errs) in &s.rebuilt {
        let _ = writeln!(t, "  rebuilt {m}:");
        for (name, e) in errs {
            let _ = writeln!(
                t,
                "  {:<6} {:<39} {:>11.4e} {:>11.4e} {:>8.3}% {:>8.3}%",
                name,
                "",
                e.max_abs_error,
                e.rms_error,
                100.0 * e.max_rel_error,
                100.0 * e.rms_rel_error
            );
        }
    }
}

/// A map's layout for the tables: inputs, MFs per input, MF and output types.
fn layout(map: &ElementMap) -> (String, String, String, String) {
    let l = map.layout();
    let mfs: Vec<String> = l.mfs.iter().map(ToString::to_string).collect();
    (
        l.inputs.join("+"),
        format!("[{}]", mfs.join(" ")),
        l.input_mf.unwrap_or("-").to_string(),
        l.output.unwrap_or("-").to_string(),
    )
}

/// The report of one setup.
#[derive(Debug, Clone)]
pub struct SetupReport {
    /// The setup's name.
    pub name: String,
    /// What it maps.
    pub kind: SetupKind,
    /// Per element map: its error over the evaluation grid.
    pub errors: BTreeMap<ElementId, ErrorStats>,
    /// Structured setups: the errors of the rebuilt Jᵀ and B J⁻¹, per element `11` … `22`.
    pub rebuilt: Vec<(Matrix, BTreeMap<ElementId, ErrorStats>)>,
    /// Per element map: its evaluation cost.
    pub cost: BTreeMap<ElementId, MapCost>,
    /// The stability margins over the evaluation grid (Ψ2 for Jᵀ, Ψ1 for B J⁻¹).
    pub margins: Vec<Margin>,
    /// The margins along the caller's positions (empty when none were given).
    pub trajectory_margins: Vec<Margin>,
    /// Layout per element: (inputs, MFs, MF type, output type).
    layout: BTreeMap<ElementId, (String, String, String, String)>,
    order: Vec<ElementId>,
}

impl SetupReport {
    /// The setup's total evaluation cost (all its maps).
    pub fn total_cost(&self) -> MapCost {
        self.cost.values().fold(MapCost::default(), |a, &b| a + b)
    }

    /// True when every margin is > 0.
    pub fn holds(&self) -> bool {
        self.margins
            .iter()
            .chain(&self.trajectory_margins)
            .all(Margin::holds)
    }
}

/// The report of a whole map set.
#[derive(Debug, Clone)]
pub struct MappingReport {
    /// One report per setup, in the map set's order.
    pub setups: Vec<SetupReport>,
    /// The evaluation grid's points, [angle, radius].
    pub eval_points: [usize; 2],
    /// The domain, for the text.
    pub domain: Domain,
}

impl MappingReport {
    /// Computes errors, costs and margins of every setup of `maps` on the domain's dense
    /// evaluation grid, and along `trajectory` (end-effector positions, m) when given.
    ///
    /// # Errors
    /// [`MappingError::Arm`](crate::MappingError::Arm), [`MappingError::Fis`](crate::MappingError::Fis),
    /// [`MappingError::SingularExact`](crate::MappingError::SingularExact).
    pub fn compute(
        arm: &Arm<f64>,
        domain: &Domain,
        maps: &MapSet,
        trajectory: Option<&[Vec2<f64>]>,
    ) -> Result<Self> {
        let grid = ExactGrid::eval(arm, domain)?;
        let cost_points = domain.train_grid();
        let mut setups = Vec::new();
        for s in &maps.setups {
            setups.push(setup_report(
                arm,
                domain,
                s,
                &grid,
                &cost_points,
                trajectory,
            )?);
        }
        Ok(MappingReport {
            setups,
            eval_points: domain.eval_points,
            domain: domain.clone(),
        })
    }

    /// The report of setup `name`.
    pub fn setup(&self, name: &str) -> Option<&SetupReport> {
        self.setups.iter().find(|s| s.name == name)
    }

    /// True when the precondition holds for every setup.
    pub fn holds(&self) -> bool {
        self.setups.iter().all(SetupReport::holds)
    }

    /// `mapping.json`: `{"<setup>": {"<element>": {"max_abs_error", "rms_error",
    /// "max_rel_error", "rms_rel_error"}}, …, "stability": {"<setup>": {"psi2_min_eig" (Jᵀ) /
    /// "psi1_min_eig" (B J⁻¹), "psiN_worst": [angle, radius], "worst": [angle, radius] (of
    /// the smallest margin), "holds", and "trajectory": {the same along the positions given}}}}`.
    /// Angles in rad, radii in m.
    pub fn to_json(&self) -> Value {
        let mut top = Map::new();
        let mut stab = Map::new();
        for s in &self.setups {
            let mut elems = Map::new();
            for id in &s.order {
                if let Some(e) = s.errors.get(id) {
                    elems.insert(id.name().to_string(), stats_json(e));
                }
            }
            top.insert(s.name.clone(), Value::Object(elems));
            let mut m = margins_json(&s.margins);
            if let (Value::Object(o), false) = (&mut m, s.trajectory_margins.is_empty()) {
                o.insert("trajectory".into(), margins_json(&s.trajectory_margins));
            }
            stab.insert(s.name.clone(), m);
        }
        top.insert("stability".into(), Value::Object(stab));
        Value::Object(top)
    }

    /// Details beyond `mapping.json`: the rebuilt structured matrices' errors, costs, the
    /// trajectory margins and the grid used.
    pub fn details_json(&self) -> Value {
        let mut top = Map::new();
        for s in &self.setups {
            let mut o = Map::new();
            let cost: Map<String, Value> = s
                .cost
                .iter()
                .map(|(k, c)| (k.name().to_string(), cost_json(c)))
                .collect();
            o.insert("cost".into(), Value::Object(cost));
            o.insert("total_cost".into(), cost_json(&s.total_cost()));
            for (m, errs) in &s.rebuilt {
                let e: Map<String, Value> = errs
                    .iter()
                    .map(|(k, v)| (k.name().to_string(), stats_json(v)))
                    .collect();
                o.insert(format!("rebuilt_{}", m.as_str()), Value::Object(e));
            }
            if !s.trajectory_margins.is_empty() {
                o.insert("trajectory".into(), margins_json(&s.trajectory_margins));
            }
            top.insert(s.name.clone(), Value::Object(o));
        }
        let d = &self.domain;
        top.insert(
            "eval_grid".into(),
            json!({
                "angle_rad": d.angle, "radius_m": d.radius,
                "points": self.eval_points, "bounds_included": true,
            }),
        );
        Value::Object(top)
    }

    /// The error tables, with reference numbers beside: `reference(setup)` gives the name of
    /// the reference table and its errors of elements 11, 12, 21, 22 (the paper's Tables 3–5
    /// are `fuzzymap_experiment`'s data; pass `&|_| None` for none).
    pub fn error_tables(&self, reference: ReferenceErrors<'_>) -> String {
        let mut t = String::new();
        let [na, nr] = self.eval_points;
        let _ = writeln!(
            t,
            "Mapping errors over the domain ({na} x {nr} grid, angle {:.0}-{:.0} deg, radius {}-{} m, edges included)",
            self.domain.angle[0].to_degrees(),
            self.domain.angle[1].to_degrees(),
            self.domain.radius[0],
            self.domain.radius[1]
        );
        for s in &self.setups {
            let refs = reference(&s.name);
            let paper = refs.map_or(String::new(), |(p, _)| format!(" (paper {p})"));
            let c = s.total_cost();
            let _ = writeln!(
                t,
                "\n{}{paper}: {} maps, {} rules, {} params, {} flops + {} div + {} transc per evaluation of all maps",
                s.name,
                s.errors.len(),
                c.rules,
                c.params,
                c.flops,
                c.divisions,
                c.transcendentals
            );
            let _ = writeln!(
                t,
                "  {:<6} {:<13} {:<6} {:<8} {:<9} {:>11} {:>11} {:>9} {:>9} {:>7}",
                "elem",
                "inputs",
                "MFs",
                "MF",
                "output",
                "max_abs",
                "rms",
                "max_rel",
                "rms_rel",
                "paper"
            );
            for name in &s.order {
                let (Some(e), Some(l)) = (s.errors.get(name), s.layout.get(name)) else {
                    continue;
                };
                let p = refs
                    .zip(name.element())
                    .filter(|_| s.kind != SetupKind::Structured)
                    .map_or("-".to_string(), |((_, e), el)| {
                        format!("{:.3}", e[el.index()])
                    });
                let _ = writeln!(
                    t,
                    "  {:<6} {:<13} {:<6} {:<8} {:<9} {:>11.4e} {:>11.4e} {:>8.3}% {:>8.3}% {:>7}",
                    name,
                    l.0,
                    l.1,
                    l.2,
                    l.3,
                    e.max_abs_error,
                    e.rms_error,
                    100.0 * e.max_rel_error,
                    100.0 * e.rms_rel_error,
                    p
                );
            }
            rebuilt_rows(&mut t, s);
        }
        t
    }

    /// The stability table: the smallest eigenvalue of sym(I + Ψ) and where it is smallest.
    pub fn stability_table(&self) -> String {
        let mut t = String::new();
        let _ = writeln!(
            t,
            "Stability preconditions (section 4): min eig of sym(I + Psi) must be > 0"
        );
        for s in &self.setups {
            for (what, ms) in [
                ("domain", &s.margins),
                ("trajectory", &s.trajectory_margins),
            ] {
                for m in ms {
                    let _ = writeln!(
                        t,
                        "  {:<15} {:<4} {:<10} min eig {:>9.5} at angle {:>6.2} deg, radius {:.4} m  {}",
                        s.name,
                        m.matrix.psi(),
                        what,
                        m.min_eig,
                        m.worst.0.to_degrees(),
                        m.worst.1,
                        if m.holds() { "ok" } else { "VIOLATED" }
                    );
                }
            }
        }
        t
    }
}

fn setup_report(
    arm: &Arm<f64>,
    domain: &Domain,
    s: &TrainedSetup,
    grid: &ExactGrid,
    cost_points: &[(f64, f64)],
    trajectory: Option<&[Vec2<f64>]>,
) -> Result<SetupReport> {
    let errors = element_errors(s, grid)?;
    let mut rebuilt = Vec::new();
    if s.kind == SetupKind::Structured {
        for &m in s.kind.matrices() {
            if let Some(e) = matrix_errors(s, m, grid)? {
                rebuilt.push((m, e));
            }
        }
    }
    let mut cost = BTreeMap::new();
    let mut lay = BTreeMap::new();
    for map in &s.maps {
        cost.insert(map.element, map_cost(&s.name, map, cost_points)?);
        lay.insert(map.element, layout(map));
    }
    let margins = setup_margins(s, grid)?;
    let mut trajectory_margins = Vec::new();
    if let Some(positions) = trajectory {
        for &m in s.kind.matrices() {
            if let Some(mg) = margin_along(s, m, arm, domain, positions)? {
                trajectory_margins.push(mg);
            }
        }
    }
    Ok(SetupReport {
        name: s.name.clone(),
        kind: s.kind,
        errors,
        rebuilt,
        cost,
        margins,
        trajectory_margins,
        layout: lay,
        order: s.maps.iter().map(|m| m.element).collect(),
    })
}

/// A float as JSON (non-finite values become `null`, which JSON cannot hold otherwise).
fn num(v: f64) -> Value {
    serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number)
}

fn stats_json(e: &ErrorStats) -> Value {
    json!({
        "max_abs_error": num(e.max_abs_error),
        "rms_error": num(e.rms_error),
        "max_rel_error": num(e.max_rel_error),
        "rms_rel_error": num(e.rms_rel_error),
    })
}

fn cost_json(c: &MapCost) -> Value {
    json!({
        "rules": c.rules, "params": c.params, "flops": c.flops,
        "divisions": c.divisions, "transcendentals": c.transcendentals,
        "comparisons": c.comparisons,
    })
}

fn margins_json(ms: &[Margin]) -> Value {
    let mut o = Map::new();
    let mut worst: Option<&Margin> = None;
    for m in ms {
        o.insert(format!("{}_min_eig", m.matrix.psi()), num(m.min_eig));
        o.insert(
            format!("{}_worst", m.matrix.psi()),
            json!([num(m.worst.0), num(m.worst.1)]),
        );
        if worst.map_or(true, |w| m.min_eig < w.min_eig) {
            worst = Some(m);
        }
    }
    if let Some(w) = worst {
        o.insert("worst".into(), json!([num(w.worst.0), num(w.worst.1)]));
    }
    o.insert("holds".into(), Value::Bool(ms.iter().all(Margin::holds)));
    Value::Object(o)
}
