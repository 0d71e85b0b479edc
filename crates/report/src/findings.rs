//! The "how this compares with the paper" paragraphs, computed from the data.

use crate::data::{ControllerRun, ReportData};
use crate::paper::{paper_map_error, paper_tracking};

fn find<'a>(runs: &'a [ControllerRun], name: &str) -> Option<&'a ControllerRun> {
    runs.iter().find(|r| r.name == name)
}

/// Which of fuzzymap's error measures the paper's Tables 3–5 are closer to, as a sentence.
fn closest_error_kind(data: &ReportData) -> String {
    let (mut d_rms, mut d_max, mut n) = (0.0, 0.0, 0_u32);
    for t in &data.maps {
        for r in &t.rows {
            if let Some(p) = paper_map_error(&t.setup, &r.element) {
                d_rms += ((r.rms_error - p) / p).abs();
                d_max += ((r.max_abs_error - p) / p).abs();
                n += 1;
            }
        }
    }
    if n == 0 {
        return String::new();
    }
    let (d_rms, d_max) = (d_rms / f64::from(n), d_max / f64::from(n));
    let (kind, d) = if d_rms <= d_max {
        ("RMS", d_rms)
    } else {
        ("maximum absolute", d_max)
    };
    format!(
        " Over the {n} elements with a paper value, the paper's numbers are closer to \
         fuzzymap's {kind} errors (mean relative difference {:.0} %, against {:.0} % for the \
         other measure).",
        100.0 * d,
        100.0 * d_rms.max(d_max)
    )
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
                "The complete model-based law (`full`, not in the paper) gives {:.3} mm: the \
                 terms Eq. 10 leaves out (Coriolis, friction, J̇) cost PD+MBT {:.3} mm of RMS \
                 error in this simulation, far more than any fuzzy map changes it, which is why \
                 PD+FMT stays close to PD+MBT, as the paper found.",
                rms(full),
                rms(mbt) - rms(full)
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
             fuzzymap simulates a plant identical to the controllers' model (Eq. 4–7 with \
             Table 1's viscous friction, which no controller but `full` compensates) and \
             sensors without noise, delay or quantisation (each of these is an experiment \
             option). The numbers are not expected to match to the digit; the \
             ordering is.",
            ratios.join(", ")
        ));
    }
    let transient = runs
        .iter()
        .filter(|r| r.excl.rms_error_m > 0.0)
        .max_by(|a, b| {
            let ra = a.whole.rms_error_m / a.excl.rms_error_m;
            let rb = b.whole.rms_error_m / b.excl.rms_error_m;
            ra.total_cmp(&rb)
        });
    let detail = transient.map_or_else(String::new, |r| {
        format!(
            " They matter most for {}: RMS {:.3} mm over the whole run, {:.3} mm without them \
             (max {:.3} mm against {:.3} mm).",
            r.label,
            rms(r),
            r.excl.rms_error_m * 1e3,
            r.whole.max_error_m * 1e3,
            r.excl.max_error_m * 1e3
        )
    });
    out.push(format!(
        "Eq. 19 as printed starts with the arm at rest while |ṗ_d(0)| = 0.256 m/s, and jumps \
         at t = 10 s (1.36 mm in position, 0.096 m/s in velocity); the \"w/o jumps\" columns \
         leave out the 0.5 s after each.{detail}"
    ));
    out.push(format!(
        "The paper's \"calculated error\" of Tables 3–5 is not defined; fuzzymap reports the \
         maximum absolute and the RMS error of each element over a checking grid of the whole \
         domain, and the maximum relative to the element's range. The ANFIS Editor the paper \
         used reports a root-mean-square error.{}",
        closest_error_kind(data)
    ));
    if let Some(l) = &data.load {
        let fastest = |pat: &str| {
            l.rows
                .iter()
                .filter(|r| r.controller.contains(pat))
                .min_by(|a, b| a.ns_per_step.total_cmp(&b.ns_per_step))
        };
        if let (Some(m), Some(f)) = (fastest("MBT"), fastest("FMT")) {
            out.push(format!(
                "Computational load (§6.2): on this machine one {} step takes {:.0} ns and the \
                 cheapest fuzzy step ({}) {:.0} ns ({:.1}×). The paper's claim that the maps \
                 reduce the load assumes a processor on which the model's trigonometry and \
                 matrix algebra are expensive; the operation counts in the load table show \
                 what each step needs on any processor.",
                m.controller,
                m.ns_per_step,
                f.controller,
                f.ns_per_step,
                f.ns_per_step / m.ns_per_step
            ));
        }
    }
    out.extend(data.notes.iter().cloned());
    out
}
