//! The "how this compares with the paper" paragraphs, computed from the data: every number,
//! ordering and verdict is derived from `ReportData`, the paper's numbers are reference data
//! labelled as the paper's.

use crate::context::{ControllerRole, PlantFacts};
use crate::data::{ControllerRun, ReportData};
use crate::text::{
    and_list, compare, mm, paper_mm, thresholds, transients, windows_left_out, with_role,
};

/// Which of fuzzymap's error measures the paper's Tables 3–5 are closer to, as a sentence.
fn closest_error_kind(data: &ReportData) -> String {
    let (mut d_rms, mut d_max, mut n) = (0.0, 0.0, 0_u32);
    for r in data.maps.iter().flat_map(|t| &t.rows) {
        if let Some(p) = r.paper_error.filter(|p| *p > 0.0) {
            d_rms += ((r.rms_error - p) / p).abs();
            d_max += ((r.max_abs_error - p) / p).abs();
            n += 1;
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

/// "37 % less" or "20 % more": `a` against `b`.
fn less_or_more(a: f64, b: f64) -> String {
    let d = 100.0 * (1.0 - a / b);
    if d >= 0.0 {
        format!("{d:.0} % less")
    } else {
        format!("{:.0} % more", -d)
    }
}

/// PD against PD+MBT, here and in the paper.
fn ordering(pd: &ControllerRun, mbt: &ControllerRun) -> String {
    let (a, b) = (mbt.whole.rms_error_m, pd.whole.rms_error_m);
    let (verdict, phrase) = compare(a, b);
    let here = format!(
        "Ordering: {} tracks with an RMS error of {} against {}'s {} ({}): {} tracks \
         {phrase} {}",
        mbt.label,
        mm(a),
        pd.label,
        mm(b),
        less_or_more(a, b),
        mbt.label,
        pd.label
    );
    match (&mbt.paper, &pd.paper) {
        (Some(pm), Some(pp)) => {
            let (pv, pphrase) = compare(pm.rms_error_m, pp.rms_error_m);
            let agree = if pv == verdict {
                "as in the paper"
            } else {
                "UNLIKE the paper"
            };
            format!(
                "{here}, {agree}: the paper measured {} {} against {} {} ({}, {} {pphrase} \
                 {}).",
                pm.label,
                paper_mm(pm.rms_error_m),
                pp.label,
                paper_mm(pp.rms_error_m),
                less_or_more(pm.rms_error_m, pp.rms_error_m),
                pm.label,
                pp.label
            )
        }
        _ => format!("{here} (the paper gives no numbers to compare)."),
    }
}

/// Each PD+FMT run against PD+MBT, here and in the paper.
fn fuzzy_vs_model(runs: &[ControllerRun], mbt: &ControllerRun) -> Vec<String> {
    let base = mbt.whole.rms_error_m;
    with_role(runs, ControllerRole::Fuzzy)
        .map(|f| {
            let (_, phrase) = compare(f.whole.rms_error_m, base);
            let paper = match (&f.paper, &mbt.paper) {
                (Some(pf), Some(pm)) => {
                    let (_, pphrase) = compare(pf.rms_error_m, pm.rms_error_m);
                    format!(
                        "; the paper: {} {}, {:+.1} % from its {} ({pphrase} it)",
                        pf.label,
                        paper_mm(pf.rms_error_m),
                        100.0 * (pf.rms_error_m / pm.rms_error_m - 1.0),
                        pm.label
                    )
                }
                _ => " (no paper counterpart)".to_owned(),
            };
            format!(
                "{} gives {}, {:+.1} % from {}: {phrase} {}{paper}.",
                f.label,
                mm(f.whole.rms_error_m),
                100.0 * (f.whole.rms_error_m / base - 1.0),
                mbt.label,
                mbt.label
            )
        })
        .collect()
}

/// What the terms Eq. 10 leaves out cost, against what the fuzzy maps change.
fn full_model(data: &ReportData, mbt: &ControllerRun) -> Option<String> {
    let runs = &data.controllers;
    let full = with_role(runs, ControllerRole::FullModel).next()?;
    let (gm, gf) = (
        data.context.gains_of(&mbt.name),
        data.context.gains_of(&full.name),
    );
    if gm.is_none() || gm != gf {
        let g = |v: Option<(f64, f64)>| {
            v.map_or_else(
                || "unknown".to_owned(),
                |(kp, kd)| format!("kp = {kp}, kd = {kd}"),
            )
        };
        return Some(format!(
            "The complete model-based law ({}, not in the paper) gives {} against {}'s {}, \
             but with other gains ({} against {}), so the difference is not only the terms \
             Eq. 10 leaves out.",
            full.label,
            mm(full.whole.rms_error_m),
            mbt.label,
            mm(mbt.whole.rms_error_m),
            g(gf),
            g(gm)
        ));
    }
    let cost = mbt.whole.rms_error_m - full.whole.rms_error_m;
    let fuzzy = with_role(runs, ControllerRole::Fuzzy)
        .map(|f| (f.whole.rms_error_m - mbt.whole.rms_error_m).abs())
        .fold(None, |m: Option<f64>, d| Some(m.map_or(d, |m| m.max(d))));
    let against = fuzzy.map_or_else(String::new, |d| {
        let cmp = if cost.abs() > d { "more" } else { "less" };
        format!(
            "; that is {cmp} than any fuzzy map changes PD+MBT's error (at most {})",
            mm(d)
        )
    });
    Some(format!(
        "The complete model-based law ({}, not in the paper) gives {}: the terms Eq. 10 leaves \
         out (Coriolis, friction, J̇) change {}'s RMS error by {} in this simulation{against}.",
        full.label,
        mm(full.whole.rms_error_m),
        mbt.label,
        mm(cost)
    ))
}

/// The plant and sensors, as the data say.
fn plant_sentence(p: &PlantFacts) -> String {
    let model = if p.model_differences.is_empty() {
        "a plant identical to the controllers' model (Eq. 4–7 with Table 1's viscous friction, \
         which only the complete law compensates)"
            .to_owned()
    } else {
        format!(
            "a plant that differs from the controllers' model: {}",
            and_list(&p.model_differences)
        )
    };
    let sensors = if p.sensor_nonidealities.is_empty() {
        "with exact measurements (no noise, delay or quantisation)".to_owned()
    } else {
        format!(
            "whose measurements and torques have {}",
            and_list(&p.sensor_nonidealities)
        )
    };
    format!("fuzzymap simulates {model}, {sensors}")
}

/// The simulated errors against the paper's, and why they differ.
fn against_paper(data: &ReportData) -> Option<String> {
    let ratios: Vec<(String, f64)> = data
        .controllers
        .iter()
        .filter_map(|r| {
            let p = r.paper.as_ref().filter(|p| p.rms_error_m > 0.0)?;
            Some((r.label.clone(), r.whole.rms_error_m / p.rms_error_m))
        })
        .collect();
    if ratios.is_empty() {
        return None;
    }
    let side = if ratios.iter().all(|(_, q)| *q < 1.0) {
        "All are lower than the paper's."
    } else if ratios.iter().all(|(_, q)| *q > 1.0) {
        "All are higher than the paper's."
    } else {
        "Some are lower, some higher than the paper's."
    };
    let list: Vec<String> = ratios.iter().map(|(l, q)| format!("{l} {q:.2}×")).collect();
    Some(format!(
        "Simulated RMS error relative to the paper's: {}. {side} The paper measured a real \
         robot with harmonic drives whose friction is significant and was not compensated \
         (§6); {}. The numbers are not expected to match to the digit; the ordering is \
         compared above.",
        list.join(", "),
        plant_sentence(&data.context.plant)
    ))
}

/// The start and jump transients and what leaving them out changes.
fn transient_sentence(data: &ReportData) -> String {
    let t = &data.context.trajectory;
    let most = data
        .controllers
        .iter()
        .filter(|r| r.excl.rms_error_m > 0.0)
        .max_by(|a, b| {
            let ra = a.whole.rms_error_m / a.excl.rms_error_m;
            let rb = b.whole.rms_error_m / b.excl.rms_error_m;
            ra.total_cmp(&rb)
        });
    let detail = most.map_or_else(String::new, |r| {
        format!(
            " They matter most for {}: RMS {} over the whole run, {} without them (max {} \
             against {}).",
            r.label,
            mm(r.whole.rms_error_m),
            mm(r.excl.rms_error_m),
            mm(r.whole.max_error_m),
            mm(r.excl.max_error_m)
        )
    });
    let what = transients(t);
    let what = if what.is_empty() {
        "The trajectory has no start transient and no jump;".to_owned()
    } else {
        what.trim_end_matches('.').to_owned() + ";"
    };
    format!(
        "{what} the \"w/o jumps\" columns leave out {}.{detail}",
        windows_left_out(t)
    )
}

/// The largest torques, when they happen, and whether the transients cause them.
pub(crate) fn torque_peaks(data: &ReportData) -> Option<String> {
    let t = &data.context.trajectory;
    let w = t.exclude_after_jump_s;
    // Where a time falls: 0 the start transient, k the window after jump k, None elsewhere.
    let window = |time: f64| -> Option<usize> {
        if time < w && t.starts_with_velocity_error() {
            Some(0)
        } else {
            t.jumps
                .iter()
                .position(|j| time >= j.t_s && time < j.t_s + w)
                .map(|k| k + 1)
        }
    };
    let describe = |win: Option<usize>| match win {
        Some(0) => "the start from rest".to_owned(),
        Some(k) => t
            .jumps
            .get(k - 1)
            .map_or_else(String::new, |j| format!("the jump at {} s", j.t_s)),
        None => "neither the start nor a jump".to_owned(),
    };
    let peaks: Vec<(&ControllerRun, f64, f64)> = data
        .controllers
        .iter()
        .filter_map(|r| {
            let s = &r.series;
            let (k, tau) = s
                .tau1
                .iter()
                .zip(&s.tau2)
                .map(|(a, b)| a.abs().max(b.abs()))
                .enumerate()
                .max_by(|a, b| a.1.total_cmp(&b.1))?;
            Some((r, tau, *s.t.get(k)?))
        })
        .collect();
    let first = peaks.first()?;
    let same = peaks.iter().all(|p| window(p.2) == window(first.2));
    let parts: Vec<String> = peaks
        .iter()
        .map(|(r, tau, time)| {
            let quiet = r.excl.peak_torque_nm[0].max(r.excl.peak_torque_nm[1]);
            let at = if same {
                format!("t = {time:.3} s")
            } else {
                format!("t = {time:.3} s, {}", describe(window(*time)))
            };
            format!(
                "{} {tau:.0} N m at {at} ({quiet:.0} N m without the transients)",
                r.short_label
            )
        })
        .collect();
    let all = match (same, window(first.2)) {
        (true, Some(k)) => format!(" Every peak falls in {}.", describe(Some(k))),
        (true, None) => " No peak falls in the start or jump transients.".to_owned(),
        (false, _) => String::new(),
    };
    Some(format!(
        "Peak joint torque max(|τ1|, |τ2|): {}.{all}",
        parts.join("; ")
    ))
}

/// The computational-load comparison, if measured.
fn load(data: &ReportData) -> Option<String> {
    let l = data.load.as_ref()?;
    let fastest = |pat: &str| {
        l.rows
            .iter()
            .filter(|r| r.controller.contains(pat))
            .min_by(|a, b| a.ns_per_step.total_cmp(&b.ns_per_step))
    };
    let (m, f) = (fastest("MBT")?, fastest("FMT")?);
    let ratio = f.ns_per_step / m.ns_per_step;
    let verdict = if ratio < 1.0 {
        "the maps reduce the load here, as the paper claims"
    } else {
        "the maps do not reduce the load here, unlike the paper's claim (which assumes a \
         processor on which the model's trigonometry and matrix algebra are expensive)"
    };
    Some(format!(
        "Computational load (§6.2): on this machine one {} step takes {:.0} ns and the \
         cheapest fuzzy step ({}) {:.0} ns ({ratio:.1}×): {verdict}. The operation counts in \
         the load table show what each step needs on any processor.",
        m.controller, m.ns_per_step, f.controller, f.ns_per_step
    ))
}

/// The measured embedded comparison (`embedded.json`), if given: per core, the cheapest PD+FMT
/// against careful PD+MBT and PD+MBT as the paper writes it.
fn embedded_load(data: &ReportData) -> Option<String> {
    use crate::embedded::EmbeddedRole as Role;
    let e = data.embedded_load.as_ref()?;
    let parts: Vec<String> = e
        .cores
        .iter()
        .filter_map(|c| {
            let f = c
                .rows
                .iter()
                .filter(|r| r.role == Role::Fuzzy)
                .min_by(|a, b| a.cycles_mean.total_cmp(&b.cycles_mean))?;
            let careful = c.row(Role::CarefulModelBased)?;
            let paper = c.row(Role::PaperModelBased)?;
            let cheaper = f.cycles_mean < careful.cycles_mean && f.cycles_mean < paper.cycles_mean;
            Some(format!(
                "on {} the cheapest PD+FMT ({}) takes {:.2}× the mean cycles of careful PD+MBT \
                 and {:.2}× those of PD+MBT as the paper writes it, so the paper's claim {} \
                 there",
                c.key,
                f.controller,
                f.cycles_mean / careful.cycles_mean,
                f.cycles_mean / paper.cycles_mean,
                if cheaper { "holds" } else { "does not hold" }
            ))
        })
        .collect();
    (!parts.is_empty()).then(|| {
        format!(
            "Computational load on embedded cores (measured in an emulator, `{}`): {}.",
            e.source,
            parts.join("; ")
        )
    })
}

/// The comparison with the paper, one paragraph per item: the ordering of the controllers as
/// simulated, the gap to the paper's numbers and why, then the caller's notes.
pub(crate) fn findings(data: &ReportData) -> Vec<String> {
    let runs = &data.controllers;
    let mut out = Vec::new();
    let pd = with_role(runs, ControllerRole::Pd).next();
    let mbt = with_role(runs, ControllerRole::ModelBased).next();
    if let (Some(pd), Some(mbt)) = (pd, mbt) {
        out.push(ordering(pd, mbt));
    }
    if let Some(mbt) = mbt {
        out.extend(fuzzy_vs_model(runs, mbt));
        out.extend(full_model(data, mbt));
    }
    if !runs.is_empty() {
        out.push(thresholds());
    }
    out.extend(against_paper(data));
    out.extend(crate::ideal::plant_vs_ideal(data));
    if !runs.is_empty() {
        out.push(transient_sentence(data));
    }
    out.extend(torque_peaks(data));
    out.push(format!(
        "The paper's \"calculated error\" of Tables 3–5 is not defined; fuzzymap reports the \
         maximum absolute and the RMS error of each element over a {} × {} checking grid of \
         the whole domain, and the maximum relative to the element's range. The ANFIS Editor \
         the paper used reports a root-mean-square error.{}",
        data.context.domain.check_grid[0],
        data.context.domain.check_grid[1],
        closest_error_kind(data)
    ));
    out.extend(load(data));
    out.extend(embedded_load(data));
    out.extend(data.notes.iter().cloned());
    out
}
