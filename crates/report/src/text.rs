//! Sentences shared by captions and findings, computed from the data, and the thresholds of
//! the report's verdicts.

use crate::context::TrajectoryFacts;
use crate::data::ControllerRun;

/// Two RMS errors within this relative difference are called "alike".
pub(crate) const ALIKE: f64 = 0.01;
/// Up to this relative difference one is "slightly" better.
pub(crate) const SLIGHTLY: f64 = 0.05;
/// From this relative difference on one is "much" better.
pub(crate) const MUCH: f64 = 0.25;

/// The thresholds of [`compare`], as a sentence.
pub(crate) fn thresholds() -> String {
    format!(
        "Verdicts compare RMS errors: within {:.0} % \"alike\", {:.0}–{:.0} % \"slightly \
         better\", {:.0}–{:.0} % \"better\", beyond {:.0} % \"much better\".",
        ALIKE * 100.0,
        ALIKE * 100.0,
        SLIGHTLY * 100.0,
        SLIGHTLY * 100.0,
        MUCH * 100.0,
        MUCH * 100.0
    )
}

/// How two errors compare.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Verdict {
    /// `a` is smaller by more than [`ALIKE`].
    Better,
    /// Within [`ALIKE`].
    Alike,
    /// `a` is larger by more than [`ALIKE`].
    Worse,
}

/// `a` against `b`: the verdict and a phrase such as "much better than" (relative difference
/// `1 − a/b`, thresholds [`ALIKE`], [`SLIGHTLY`], [`MUCH`]).
pub(crate) fn compare(a: f64, b: f64) -> (Verdict, &'static str) {
    let d = if b > 0.0 { 1.0 - a / b } else { 0.0 };
    let m = d.abs();
    let strength = if m >= MUCH {
        "much "
    } else if m >= SLIGHTLY {
        ""
    } else {
        "slightly "
    };
    match () {
        () if m < ALIKE => (Verdict::Alike, "alike with"),
        () if d > 0.0 => (Verdict::Better, better(strength)),
        () => (Verdict::Worse, worse(strength)),
    }
}

fn better(strength: &str) -> &'static str {
    match strength {
        "much " => "much better than",
        "" => "better than",
        _ => "slightly better than",
    }
}

fn worse(strength: &str) -> &'static str {
    match strength {
        "much " => "much worse than",
        "" => "worse than",
        _ => "slightly worse than",
    }
}

/// `v` in mm with 3 decimals.
pub(crate) fn mm(v_m: f64) -> String {
    format!("{:.3} mm", v_m * 1e3)
}

/// A reference value of the paper in mm, with the paper's 2 decimals.
pub(crate) fn paper_mm(v_m: f64) -> String {
    format!("{:.2} mm", v_m * 1e3)
}

/// `v` with 3 significant digits (`0.102`, `2.34`, `0.00660`), `0` for zero.
pub(crate) fn sig3(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let decimals = (2.0 - v.abs().log10().floor()).max(0.0) as usize;
    format!("{v:.decimals$}")
}

/// A list "a, b and c".
pub(crate) fn and_list(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [a] => a.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

/// `t = 10 s` style times of the jumps, e.g. "t = 10 s" (empty when there is none).
pub(crate) fn jump_times(t: &TrajectoryFacts) -> String {
    let times: Vec<String> = t.jumps.iter().map(|j| format!("{} s", j.t_s)).collect();
    if times.is_empty() {
        String::new()
    } else {
        format!("t = {}", and_list(&times))
    }
}

/// What the "w/o jumps" metrics leave out, e.g. "[0, 0.5) s and (10, 10.5) s".
pub(crate) fn windows_left_out(t: &TrajectoryFacts) -> String {
    let w = t.exclude_after_jump_s;
    let mut parts = vec![format!("[0, {w}) s after the start")];
    parts.extend(
        t.jumps
            .iter()
            .map(|j| format!("({}, {}) s", j.t_s, j.t_s + w)),
    );
    and_list(&parts)
}

/// The transients of the trajectory as a sentence (start from rest with |ṗ_d(0)| > 0, jumps);
/// empty when it has none. Names Eq. 19 only when it is Eq. 19.
pub(crate) fn transients(t: &TrajectoryFacts) -> String {
    let name = if t.kind.is_papers() {
        "Eq. 19 as printed".to_owned()
    } else {
        format!("The trajectory ({})", t.description)
    };
    let mut parts = Vec::new();
    if t.starts_with_velocity_error() {
        parts.push(format!(
            "starts with the arm at rest while |ṗ_d(0)| = {:.3} m/s",
            t.start_speed_m_s
        ));
    }
    for j in &t.jumps {
        parts.push(format!(
            "jumps at t = {} s ({:.2} mm in position, {:.3} m/s in velocity)",
            j.t_s,
            j.position_m * 1e3,
            j.velocity_m_s
        ));
    }
    if parts.is_empty() {
        String::new()
    } else {
        format!("{name} {}.", and_list(&parts))
    }
}

/// The runs with the given role.
pub(crate) fn with_role(
    runs: &[ControllerRun],
    role: crate::context::ControllerRole,
) -> impl Iterator<Item = &ControllerRun> {
    runs.iter().filter(move |r| r.role == role)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::Jump;
    use fuzzymap_sim::TrajectoryKind;

    #[test]
    fn three_significant_digits() {
        assert_eq!(sig3(0.1019), "0.102");
        assert_eq!(sig3(0.0066), "0.00660");
        assert_eq!(sig3(2.3418), "2.34");
        assert_eq!(sig3(0.0), "0");
    }

    #[test]
    fn verdicts_follow_the_thresholds() {
        assert_eq!(compare(2.0, 4.0), (Verdict::Better, "much better than"));
        assert_eq!(compare(0.9, 1.0), (Verdict::Better, "better than"));
        assert_eq!(
            compare(0.98, 1.0),
            (Verdict::Better, "slightly better than")
        );
        assert_eq!(compare(1.005, 1.0), (Verdict::Alike, "alike with"));
        assert_eq!(compare(1.5, 1.0), (Verdict::Worse, "much worse than"));
    }

    #[test]
    fn transients_name_eq19_only_for_eq19() {
        let mut t = TrajectoryFacts {
            kind: TrajectoryKind::Eq19,
            description: "Eq. 19 as printed".into(),
            starts_at_rest: true,
            start_speed_m_s: 0.256,
            jumps: vec![Jump {
                t_s: 10.0,
                position_m: 1.36e-3,
                velocity_m_s: 0.096,
            }],
            exclude_after_jump_s: 0.5,
        };
        let s = transients(&t);
        assert!(s.starts_with("Eq. 19") && s.contains("0.256 m/s") && s.contains("1.36 mm"));
        t.kind = TrajectoryKind::Circle;
        t.description = "circle".into();
        t.jumps.clear();
        let s = transients(&t);
        assert!(!s.contains("Eq. 19") && !s.contains("jumps"), "{s}");
        t.starts_at_rest = false;
        assert_eq!(transients(&t), "");
        assert_eq!(windows_left_out(&t), "[0, 0.5) s after the start");
    }
}
