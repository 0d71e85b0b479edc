//! The JSON form of a trained n-joint map set's tables (for `mapping.json` of a URDF
//! experiment; NaN and ±∞ become `null`).

use serde_json::{json, Map, Value};

use crate::cost::MapCost;
use crate::nd::mapset::NdElementValue;
use crate::nd::report::NdMargin;
use crate::nd::run::NdTrainedMaps;

fn num(v: f64) -> Value {
    if v.is_finite() {
        json!(v)
    } else {
        Value::Null
    }
}

fn cost(c: &MapCost) -> Value {
    json!({
        "rules": c.rules,
        "params": c.params,
        "flops": c.flops,
        "divisions": c.divisions,
        "transcendentals": c.transcendentals,
        "comparisons": c.comparisons,
    })
}

fn margins(ms: &[NdMargin]) -> Value {
    let mut out = Map::new();
    for m in ms {
        out.insert(
            m.matrix.as_str().to_string(),
            json!({
                "min_eig": num(m.min_eig),
                "worst_q": m.worst_q,
                "points": m.points,
                "holds": m.holds(),
            }),
        );
    }
    Value::Object(out)
}

impl NdTrainedMaps {
    /// `{"elements": {"kt_11": {"inputs": ["q2", "q3"], "constant": null, "rules", "params",
    /// "flops", …}, …}, "errors": {"jt_11": {"max_abs_error", "rms_error", "max_rel_error",
    /// "rms_rel_error", "range", "worst_q"}, …}, "step_cost": {…}, "margins": {"jt": {"min_eig",
    /// "worst_q", "points", "holds"}, "bjinv": {…}}, "trajectory_margins": {…},
    /// "factorisation_residual", "gravity_q1_residual", "check_points"}`.
    pub fn to_json(&self) -> Value {
        let mut elements = Map::new();
        for (e, m) in self.elements.iter().zip(&self.maps.elements) {
            let constant = match m.value {
                NdElementValue::Constant(c) => num(c),
                NdElementValue::Map(_) => Value::Null,
            };
            let mut v = cost(&e.cost);
            if let Value::Object(o) = &mut v {
                o.insert("inputs".into(), json!(e.inputs));
                o.insert("constant".into(), constant);
                o.insert(
                    "depends_on".into(),
                    json!(e
                        .training
                        .depends_on
                        .iter()
                        .map(|j| format!("q{}", j + 1))
                        .collect::<Vec<_>>()),
                );
                o.insert(
                    "sums".into(),
                    json!(e
                        .training
                        .sums
                        .iter()
                        .map(|&(a, b)| (a..=b)
                            .map(|k| format!("q{}", k + 1))
                            .collect::<Vec<_>>()
                            .join("+"))
                        .collect::<Vec<_>>()),
                );
            }
            elements.insert(e.element.to_string(), v);
        }
        let mut errors = Map::new();
        for (el, s) in &self.errors {
            errors.insert(
                el.to_string(),
                json!({
                    "max_abs_error": num(s.max_abs_error),
                    "rms_error": num(s.rms_error),
                    "max_rel_error": num(s.max_rel_error),
                    "rms_rel_error": num(s.rms_rel_error),
                    "range": num(s.range),
                    "worst_q": s.worst_q,
                    "no_fire": s.no_fire,
                }),
            );
        }
        json!({
            "structured": self.maps.rotation.is_some(),
            "elements": elements,
            "errors": errors,
            "step_cost": cost(&self.step_cost),
            "unreduced_step_cost": cost(&self.unreduced_step_cost),
            "margins": margins(&self.margins),
            "trajectory_margins": margins(&self.trajectory_margins),
            "factorisation_residual": self.factorisation_residual.map(num),
            "gravity_q1_residual": self.gravity_q1_residual.map(num),
            "check_points": self.check_points,
        })
    }
}
