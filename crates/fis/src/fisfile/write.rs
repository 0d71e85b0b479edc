//! The `.fis` writer: MATLAB's key order, `Version=2.0`, integer rule codes, numbers that
//! read back bit for bit.

use core::fmt::Write;
use std::string::String;

use crate::model::{AndMethod, Connection, Consequent, Defuzz, Fis, OrMethod};

/// The shortest decimal text that parses back to exactly `v` (Rust's shortest round-trip
/// algorithm; exponent notation for very large or small magnitudes).
pub(super) fn number(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        return "0".into();
    }
    if (1e-5..1e16).contains(&a) {
        std::format!("{v}")
    } else {
        std::format!("{v:e}")
    }
}

fn list(out: &mut String, values: &[f64]) {
    out.push('[');
    for (i, v) in values.iter().enumerate() {
        if i > 0 {
            out.push(' ');
        }
        out.push_str(&number(*v));
    }
    out.push(']');
}

/// A name as a quoted value (line breaks become spaces: a `.fis` value is one line).
fn name(s: &str) -> String {
    s.replace(['\n', '\r'], " ")
}

/// Writes `fis` as MATLAB `.fis` text (see [`crate::write_fis`]).
pub(super) fn write(fis: &Fis<f64>) -> String {
    let mut o = String::new();
    let and = match fis.and_method {
        AndMethod::Prod => "prod",
        AndMethod::Min => "min",
    };
    let or = match fis.or_method {
        OrMethod::Max => "max",
        OrMethod::Probor => "probor",
    };
    let defuzz = match fis.defuzz {
        Defuzz::WtAver => "wtaver",
        Defuzz::WtSum => "wtsum",
    };
    // Writing to a String cannot fail.
    let _ = write!(
        o,
        "[System]\nName='{}'\nType='sugeno'\nVersion=2.0\nNumInputs={}\nNumOutputs={}\n\
         NumRules={}\nAndMethod='{and}'\nOrMethod='{or}'\nImpMethod='{}'\nAggMethod='{}'\n\
         DefuzzMethod='{defuzz}'\n",
        name(&fis.name),
        fis.inputs.len(),
        fis.outputs.len(),
        fis.rules.len(),
        name(&fis.imp_method),
        name(&fis.agg_method),
    );
    for (i, v) in fis.inputs.iter().enumerate() {
        let _ = write!(o, "\n[Input{}]\nName='{}'\nRange=", i + 1, name(&v.name));
        list(&mut o, &v.range);
        let _ = writeln!(o, "\nNumMFs={}", v.terms.len());
        for (j, t) in v.terms.iter().enumerate() {
            let _ = write!(o, "MF{}='{}':'{}',", j + 1, name(&t.name), t.mf.type_name());
            list(&mut o, t.mf.params());
            o.push('\n');
        }
    }
    for (k, v) in fis.outputs.iter().enumerate() {
        let _ = write!(o, "\n[Output{}]\nName='{}'\nRange=", k + 1, name(&v.name));
        list(&mut o, &v.range);
        let _ = writeln!(o, "\nNumMFs={}", v.terms.len());
        for (j, t) in v.terms.iter().enumerate() {
            let (ty, p) = match &t.consequent {
                Consequent::Constant(c) => ("constant", core::slice::from_ref(c)),
                Consequent::Linear(p) => ("linear", p.as_slice()),
            };
            let _ = write!(o, "MF{}='{}':'{ty}',", j + 1, name(&t.name));
            list(&mut o, p);
            o.push('\n');
        }
    }
    o.push_str("\n[Rules]\n");
    for r in &fis.rules {
        let codes = |c: &[i32]| {
            c.iter()
                .map(|k| std::format!("{k}"))
                .collect::<std::vec::Vec<_>>()
                .join(" ")
        };
        let conn = match r.connection {
            Connection::And => 1,
            Connection::Or => 2,
        };
        let _ = writeln!(
            o,
            "{}, {} ({}) : {conn}",
            codes(&r.antecedent),
            codes(&r.consequent),
            number(r.weight)
        );
    }
    o
}
