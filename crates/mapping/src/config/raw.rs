//! The serde shapes of the `[mapping]` TOML table: every key optional, merged onto the
//! paper's values, then validated.

use std::collections::BTreeMap;

use serde::Deserialize;

use super::{
    Algorithm, DomainConfig, ElementOverride, InputVar, MappingConfig, MfShape, OutputShape,
    SetupConfig,
};
use crate::error::{MappingError, Result};

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SetupToml {
    inputs: Option<Vec<InputVar>>,
    mfs: Option<Vec<usize>>,
    mf_type: Option<MfShape>,
    output_type: Option<OutputShape>,
    algorithm: Option<Algorithm>,
    epochs: Option<usize>,
    step_size: Option<f64>,
    elements: Option<BTreeMap<String, ElementOverride>>,
}

impl SetupToml {
    fn apply(self, s: &mut SetupConfig) {
        if let Some(v) = self.inputs {
            s.inputs = v;
        }
        if let Some(v) = self.mfs {
            s.mfs = v;
        }
        if let Some(v) = self.mf_type {
            s.mf_type = v;
        }
        if let Some(v) = self.output_type {
            s.output_type = v;
        }
        if let Some(v) = self.algorithm {
            s.algorithm = v;
        }
        if let Some(v) = self.epochs {
            s.epochs = v;
        }
        if let Some(v) = self.step_size {
            s.step_size = v;
        }
        if let Some(v) = self.elements {
            // An `elements` table replaces the default overrides as a whole.
            s.elements = v;
        }
    }
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct MappingToml {
    domain: Option<DomainConfig>,
    jt: Option<SetupToml>,
    jt_2d: Option<SetupToml>,
    bjinv_accurate: Option<SetupToml>,
    bjinv_lowcost: Option<SetupToml>,
    structured: Option<SetupToml>,
}

impl TryFrom<MappingToml> for MappingConfig {
    type Error = MappingError;
    fn try_from(t: MappingToml) -> Result<Self> {
        let mut c = MappingConfig::default();
        if let Some(d) = t.domain {
            c.domain = d;
        }
        for (patch, s) in [
            (t.jt, &mut c.jt),
            (t.jt_2d, &mut c.jt_2d),
            (t.bjinv_accurate, &mut c.bjinv_accurate),
            (t.bjinv_lowcost, &mut c.bjinv_lowcost),
            (t.structured, &mut c.structured),
        ] {
            if let Some(p) = patch {
                p.apply(s);
            }
        }
        c.validate()?;
        Ok(c)
    }
}
