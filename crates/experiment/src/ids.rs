//! Typed names of the experiment: controllers and map setups, each with one table that every
//! user reads (STYLE.md convention 16); matrix elements and structured factors are
//! `fuzzymap_mapping`'s [`Element`](crate::Element) and [`Factor`](crate::Factor), re-exported.
//! Strings appear only at the edges: [`ControllerId::key`] on the command line and in JSON,
//! [`ControllerInfo::label`] in reports.

use core::fmt;
use core::str::FromStr;

use crate::paper::{PaperMapErrors, PaperTracking, PAPER_MAP_ERRORS, PAPER_TRACKING};

/// A controller of the experiment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[non_exhaustive]
pub enum ControllerId {
    /// PD in the operational space (Eq. 8, Table 2 PD gains).
    Pd,
    /// PD+MBT (Eq. 10), shared subexpressions (the careful engineer's version).
    Mbt,
    /// PD+MBT as the paper writes Eq. 10 (J, J⁻¹, B and their products); load measurement only.
    MbtPaper,
    /// PD+FMT (Eq. 11), Jᵀ of Table 3 and the low-cost B J⁻¹ of Table 5.
    FmtLowcost,
    /// PD+FMT (Eq. 11), Jᵀ of Table 3 and the accurate B J⁻¹ of Table 4.
    FmtAccurate,
    /// PD+FMT with the six radius-only structured maps.
    FmtStructured,
    /// The complete operational-space model-based law (J̇, C, F included).
    Full,
}

/// One row of the controller table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControllerInfo {
    /// The controller.
    pub id: ControllerId,
    /// Command-line value and JSON key (`fmt_lowcost`).
    pub key: &'static str,
    /// Label of tables and legends (`PD+FMT (low cost)`).
    pub label: &'static str,
    /// Short label of legends (`FMT low cost`).
    pub short_label: &'static str,
    /// Very short label of bar charts (`FMT-lc`).
    pub bar_label: &'static str,
    /// Label in the load table, which tells the two PD+MBT forms apart (`PD+MBT (careful)`).
    pub load_label: &'static str,
    /// The map setups it needs, `[Jᵀ, B J⁻¹]` or `[structured]`; empty for model-based laws.
    pub setups: &'static [SetupId],
    /// Simulated by `reproduce` and `simulate` (all but the paper-form PD+MBT, whose closed
    /// loop is PD+MBT's up to rounding).
    pub simulated: bool,
    /// The paper's §6.1 result for it (the single PD+FMT result for both paper mappings).
    pub paper: Option<PaperTracking>,
}

/// The controllers, in report order.
pub const CONTROLLERS: [ControllerInfo; 7] = [
    ControllerInfo {
        id: ControllerId::Pd,
        key: "pd",
        label: "PD",
        short_label: "PD",
        bar_label: "PD",
        load_label: "PD",
        setups: &[],
        simulated: true,
        paper: Some(PAPER_TRACKING[0]),
    },
    ControllerInfo {
        id: ControllerId::Mbt,
        key: "mbt",
        label: "PD+MBT",
        short_label: "PD+MBT",
        bar_label: "MBT",
        load_label: "PD+MBT (careful)",
        setups: &[],
        simulated: true,
        paper: Some(PAPER_TRACKING[1]),
    },
    ControllerInfo {
        id: ControllerId::MbtPaper,
        key: "mbt_paper",
        label: "PD+MBT (as the paper)",
        short_label: "PD+MBT paper",
        bar_label: "MBT-p",
        load_label: "PD+MBT (as the paper)",
        setups: &[],
        simulated: false,
        paper: None,
    },
    ControllerInfo {
        id: ControllerId::FmtLowcost,
        key: "fmt_lowcost",
        label: "PD+FMT (low cost)",
        short_label: "FMT low cost",
        bar_label: "FMT-lc",
        load_label: "PD+FMT low cost",
        setups: &[SetupId::Jt, SetupId::BjinvLowcost],
        simulated: true,
        paper: Some(PAPER_TRACKING[2]),
    },
    ControllerInfo {
        id: ControllerId::FmtAccurate,
        key: "fmt_accurate",
        label: "PD+FMT (accurate)",
        short_label: "FMT accurate",
        bar_label: "FMT-acc",
        load_label: "PD+FMT accurate",
        setups: &[SetupId::Jt, SetupId::BjinvAccurate],
        simulated: true,
        paper: Some(PAPER_TRACKING[2]),
    },
    ControllerInfo {
        id: ControllerId::FmtStructured,
        key: "fmt_structured",
        label: "PD+FMT (structured)",
        short_label: "FMT structured",
        bar_label: "FMT-str",
        load_label: "PD+FMT structured",
        setups: &[SetupId::Structured],
        simulated: true,
        paper: None,
    },
    ControllerInfo {
        id: ControllerId::Full,
        key: "full",
        label: "full model",
        short_label: "full model",
        bar_label: "full",
        load_label: "full model",
        setups: &[],
        simulated: true,
        paper: None,
    },
];

impl ControllerId {
    /// Every controller, in report order.
    pub const ALL: [ControllerId; 7] = [
        ControllerId::Pd,
        ControllerId::Mbt,
        ControllerId::MbtPaper,
        ControllerId::FmtLowcost,
        ControllerId::FmtAccurate,
        ControllerId::FmtStructured,
        ControllerId::Full,
    ];

    /// The controllers `reproduce` simulates, in report order.
    pub fn simulated() -> impl Iterator<Item = ControllerId> {
        CONTROLLERS.iter().filter(|c| c.simulated).map(|c| c.id)
    }

    /// Its row of [`CONTROLLERS`].
    pub fn info(self) -> &'static ControllerInfo {
        let i = match self {
            ControllerId::Pd => 0,
            ControllerId::Mbt => 1,
            ControllerId::MbtPaper => 2,
            ControllerId::FmtLowcost => 3,
            ControllerId::FmtAccurate => 4,
            ControllerId::FmtStructured => 5,
            ControllerId::Full => 6,
        };
        &CONTROLLERS[i]
    }

    /// Command-line value and JSON key.
    pub fn key(self) -> &'static str {
        self.info().key
    }

    /// True for the PD+FMT laws (they evaluate fuzzy maps).
    pub fn has_maps(self) -> bool {
        !self.info().setups.is_empty()
    }
}

impl fmt::Display for ControllerId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}

impl FromStr for ControllerId {
    type Err = String;
    /// Parses a [`ControllerInfo::key`]; the error lists the accepted keys.
    fn from_str(s: &str) -> Result<Self, String> {
        CONTROLLERS
            .iter()
            .find(|c| c.key == s)
            .map(|c| c.id)
            .ok_or_else(|| {
                let keys: Vec<&str> = CONTROLLERS.iter().map(|c| c.key).collect();
                format!(
                    "unknown controller `{s}`: expected one of {}",
                    keys.join(", ")
                )
            })
    }
}

/// A map setup of `[mapping]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[non_exhaustive]
pub enum SetupId {
    /// Table 3: Jᵀ from the angle alone.
    Jt,
    /// Jᵀ from angle and radius (what the angle-only choice costs).
    Jt2d,
    /// Table 4: accurate B J⁻¹.
    BjinvAccurate,
    /// Table 5: low-cost B J⁻¹.
    BjinvLowcost,
    /// The radius-only structured factors Kᵀ(r), B K⁻¹(r).
    Structured,
}

/// One row of the setup table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SetupInfo {
    /// The setup.
    pub id: SetupId,
    /// Its key in `[mapping]` and its directory name (`bjinv_lowcost`).
    pub key: &'static str,
    /// Label of tables (`B·J⁻¹ low cost (Table 5)`).
    pub label: &'static str,
    /// Label of figure panels (`B·J⁻¹ low cost`; structured panels add the matrix).
    pub panel_label: &'static str,
    /// The paper's Table 3–5 errors, if it has them.
    pub paper: Option<PaperMapErrors>,
}

/// The map setups, in report order.
pub const SETUPS: [SetupInfo; 5] = [
    SetupInfo {
        id: SetupId::Jt,
        key: "jt",
        label: "Jᵀ (Table 3)",
        panel_label: "Jᵀ angle-only",
        paper: Some(PAPER_MAP_ERRORS[0]),
    },
    SetupInfo {
        id: SetupId::Jt2d,
        key: "jt_2d",
        label: "Jᵀ 2-D",
        panel_label: "Jᵀ 2-D",
        paper: None,
    },
    SetupInfo {
        id: SetupId::BjinvAccurate,
        key: "bjinv_accurate",
        label: "B·J⁻¹ accurate (Table 4)",
        panel_label: "B·J⁻¹ accurate",
        paper: Some(PAPER_MAP_ERRORS[1]),
    },
    SetupInfo {
        id: SetupId::BjinvLowcost,
        key: "bjinv_lowcost",
        label: "B·J⁻¹ low cost (Table 5)",
        panel_label: "B·J⁻¹ low cost",
        paper: Some(PAPER_MAP_ERRORS[2]),
    },
    SetupInfo {
        id: SetupId::Structured,
        key: "structured",
        label: "structured",
        panel_label: "structured",
        paper: None,
    },
];

impl SetupId {
    /// Its row of [`SETUPS`].
    pub fn info(self) -> &'static SetupInfo {
        let i = match self {
            SetupId::Jt => 0,
            SetupId::Jt2d => 1,
            SetupId::BjinvAccurate => 2,
            SetupId::BjinvLowcost => 3,
            SetupId::Structured => 4,
        };
        &SETUPS[i]
    }

    /// Its key in `[mapping]` and its directory name.
    pub fn key(self) -> &'static str {
        self.info().key
    }

    /// The setup named `key`, if any.
    pub fn from_key(key: &str) -> Option<SetupId> {
        SETUPS.iter().find(|s| s.key == key).map(|s| s.id)
    }
}

impl fmt::Display for SetupId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}
