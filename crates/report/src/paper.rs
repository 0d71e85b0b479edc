//! The paper's published numbers (measured on a real robot), for comparison.

/// The paper's §6.1 tracking result of one controller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperTracking {
    /// The paper's name of the controller.
    pub label: &'static str,
    /// "Quadratic error", read as the RMS of the position error (m).
    pub rms_error_m: f64,
    /// Variance of the position error (m²).
    pub variance_m2: f64,
}

/// §6.1 and Fig. 10: PD 6.01 mm / 15.05e-6 m², PD+MBT 3.77 mm / 3.48e-6 m², PD+FMT 3.85 mm /
/// 3.40e-6 m².
pub const PAPER_TRACKING: [PaperTracking; 3] = [
    PaperTracking {
        label: "PD",
        rms_error_m: 6.01e-3,
        variance_m2: 15.05e-6,
    },
    PaperTracking {
        label: "PD+MBT",
        rms_error_m: 3.77e-3,
        variance_m2: 3.48e-6,
    },
    PaperTracking {
        label: "PD+FMT",
        rms_error_m: 3.85e-3,
        variance_m2: 3.40e-6,
    },
];

/// The paper's tracking numbers for a controller name of `fuzzymap simulate`: `pd`, `mbt`, and
/// the paper's single PD+FMT result for `fmt_lowcost` and `fmt_accurate` (the paper reports one
/// PD+FMT run and says both mappings performed alike). `None` for controllers the paper lacks.
pub fn paper_tracking(controller: &str) -> Option<PaperTracking> {
    match controller {
        "pd" => Some(PAPER_TRACKING[0]),
        "mbt" => Some(PAPER_TRACKING[1]),
        "fmt_lowcost" | "fmt_accurate" => Some(PAPER_TRACKING[2]),
        _ => None,
    }
}

/// Tables 3–5, "calculated error" of elements 11, 12, 21, 22 (the paper does not define the
/// error; its unit is the element's).
pub fn paper_map_errors(setup: &str) -> Option<(&'static str, [f64; 4])> {
    match setup {
        "jt" => Some(("Table 3", [0.040, 0.040, 0.024, 0.046])),
        "bjinv_accurate" => Some(("Table 4", [0.098, 0.070, 0.050, 0.066])),
        "bjinv_lowcost" => Some(("Table 5", [0.563, 0.575, 0.424, 0.646])),
        _ => None,
    }
}

/// The paper's error for one element (`11`, `12`, `21`, `22`) of one setup, if it gives one.
pub fn paper_map_error(setup: &str, element: &str) -> Option<f64> {
    let (_, errs) = paper_map_errors(setup)?;
    let i = match element.trim_start_matches(|c: char| !c.is_ascii_digit()) {
        "11" => 0,
        "12" => 1,
        "21" => 2,
        "22" => 3,
        _ => return None,
    };
    Some(errs[i])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lookups() {
        assert!(paper_tracking("pd").is_some());
        assert!(paper_tracking("full").is_none());
        assert_eq!(paper_map_error("bjinv_lowcost", "22"), Some(0.646));
        assert_eq!(paper_map_error("jt", "BJ21"), Some(0.024));
        assert_eq!(paper_map_error("structured", "11"), None);
    }
}
