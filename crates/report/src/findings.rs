//! The "how this compares with the paper" paragraphs, computed from the data.

use crate::data::{ControllerRun, ReportData};
use crate::paper::paper_tracking;

fn find<'a>(runs: &'a [ControllerRun], name: &str) -> Option<&'a ControllerRun> {
    runs.iter().find(|r| r.name == name)
}

/// The comparison with the paper, one paragraph per item: the ordering of the controllers as
/// simulated, the gap to the paper's numbers and why, then the caller's notes.
pub(crate) fn findings(data: &ReportData) -> Vec<String> {
    let runs = &data.controllers;
    let mut out = Vec::new();
    let rms = |r: &ControllerRun| r.whole.rms_error_m * 1e3;
    if let (Some(pd), Some(mbt)) = (find(runs, "pd"), find(runs, "mbt")) {
        let verdict = if mbt.whole.rms_error_m < pd.whole.rms_error_m {
            "as in the paper"
        } else {
            "UNLIKE the paper"
        };
        out.push(format!(
            "Ordering: PD+MBT tracks with an RMS error of {:.3} mm against PD's {:.3} mm \
             ({:.0} % less), {verdict} (3.77 mm against 6.01 mm, 37 % less).",
            rms(mbt),
            rms(pd),
            100.0 * (1.0 - mbt.whole.rms_error_m / pd.whole.rms_error_m)
        ));
        for fmt in runs.iter().filter(|r| r.name.starts_with("fmt")) {
            out.push(format!(
                "{} gives {:.3} mm, {:+.1} % from PD+MBT (the paper: PD+FMT 3.85 mm, +2.1 %).",
                fmt.label,
                rms(fmt),
                100.0 * (fmt.whole.rms_error_m / mbt.whole.rms_error_m - 1.0)
            ));
        }
        if let Some(full) = find(runs, "full") {
            out.push(format!(
                "The complete model-based law (`full`, not in the paper) gives {:.3} mm: what \
                 the paper's simplification of Eq. 10 (no Coriolis, friction or J̇ terms) costs.",
                rms(full)
            ));
        }
    }
    let ratios: Vec<String> = runs
        .iter()
        .filter_map(|r| {
            paper_tracking(&r.name)
                .map(|p| format!("{} {:.2}×", r.label, r.whole.rms_error_m / p.rms_error_m))
        })
        .collect();
    if !ratios.is_empty() {
        out.push(format!(
            "Simulated RMS error relative to the paper's: {}. The paper measured a real robot \
             with harmonic drives whose friction is significant and was not compensated (§6); \
             fuzzymap simulates the ideal model of Eq. 4–7 with the viscous friction of \
             Table 1 known to the plant only, and sensors without noise, delay or \
             quantisation (all available as experiment options). The numbers are not \
             expected to match to the digit; the ordering is.",
            ratios.join(", ")
        ));
    }
    out.push(
        "Eq. 19 as printed starts with the arm at rest while |ṗ_d(0)| = 0.256 m/s, and jumps \
         at t = 10 s (1.36 mm in position, 0.096 m/s in velocity). These transients set the \
         maximum error; the \"w/o jumps\" columns leave out the 0.5 s after each."
            .into(),
    );
    out.push(
        "The paper's \"calculated error\" of Tables 3–5 is not defined; fuzzymap reports the \
         maximum absolute and the RMS error of each element on a checking grid offset from the \
         training grid, and the maximum relative to the element's range."
            .into(),
    );
    out.extend(data.notes.iter().cloned());
    out
}
