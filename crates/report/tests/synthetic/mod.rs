//! Synthetic report data: the paper's geometry and trajectory (Eq. 19) with made-up errors, so
//! the report can be drawn without training or simulating anything.

use fuzzymap_report::{
    ArmPose, ControllerRole, ControllerRun, DomainFacts, GainFacts, Jump, MapMatrices, MapRow,
    MapSurfaces, MapTable, PaperTracking, PlantFacts, ReportContext, ReportData, SetupFacts,
    StabilityRow, Surface, TimeSeries, TrajectoryFacts, TrajectoryFigure,
};
use fuzzymap_sim::{TrajectoryKind, WindowMetrics};

/// Made-up "paper" numbers (RMS m, variance m²), distinct from the real ones so that a test
/// finding them in the report shows they came from the data.
pub(crate) const PAPER_PD: (f64, f64) = (6.54e-3, 15.43e-6);
pub(crate) const PAPER_MBT: (f64, f64) = (3.21e-3, 3.87e-6);
pub(crate) const PAPER_FMT: (f64, f64) = (3.33e-3, 3.65e-6);

fn paper(label: &str, (rms, var): (f64, f64)) -> Option<PaperTracking> {
    Some(PaperTracking {
        label: label.into(),
        rms_error_m: rms,
        variance_m2: var,
    })
}

const L1: f64 = 0.25;
const L2: f64 = 0.25;
const H: f64 = 0.78425;
const A1: f64 = 3.1673756;
const A2: f64 = 0.841142;
const B22: f64 = 1.341142;

/// Joint angles of the elbow-up solution at polar (θ rad, r m).
fn ik(theta: f64, r: f64) -> (f64, f64) {
    let c2 = ((r * r - L1 * L1 - L2 * L2) / (2.0 * L1 * L2)).clamp(-1.0, 1.0);
    let q2 = c2.acos();
    (theta - (L2 * q2.sin()).atan2(L1 + L2 * c2), q2)
}

/// Jᵀ and B·J⁻¹ at polar (θ rad, r m), row-major.
fn terms(theta: f64, r: f64) -> ([f64; 4], [f64; 4]) {
    let (q1, q2) = ik(theta, r);
    let (s1, c1, s12, c12) = (q1.sin(), q1.cos(), (q1 + q2).sin(), (q1 + q2).cos());
    let j = [-L1 * s1 - L2 * s12, -L2 * s12, L1 * c1 + L2 * c12, L2 * c12];
    let det = j[0] * j[3] - j[1] * j[2];
    let ji = [j[3] / det, -j[1] / det, -j[2] / det, j[0] / det];
    let c2 = q2.cos();
    let b = [A1 + 2.0 * H * c2, A2 + H * c2, A2 + H * c2, B22];
    let bji = [
        b[0] * ji[0] + b[1] * ji[2],
        b[0] * ji[1] + b[1] * ji[3],
        b[2] * ji[0] + b[3] * ji[2],
        b[2] * ji[1] + b[3] * ji[3],
    ];
    ([j[0], j[2], j[1], j[3]], bji)
}

fn grid() -> (Vec<f64>, Vec<f64>) {
    let a = (0..=30).map(|i| 3.0 * f64::from(i)).collect();
    let r = (0..=20).map(|i| 0.295 + 0.01 * f64::from(i)).collect();
    (a, r)
}

fn surface(title: &str, unit: &str, f: impl Fn(f64, f64) -> f64) -> Surface {
    let (angle_deg, radius_m) = grid();
    let z = radius_m
        .iter()
        .flat_map(|&r| angle_deg.iter().map(move |&a: &f64| (a.to_radians(), r)))
        .map(|(a, r)| f(a, r))
        .collect();
    Surface {
        title: title.into(),
        unit: unit.into(),
        angle_deg,
        radius_m,
        z,
    }
}

const NAMES: [&str; 4] = ["11", "12", "21", "22"];

fn exact(k: usize, jt: bool) -> Surface {
    let (m, unit) = if jt {
        ("Jᵀ", "m")
    } else {
        ("B·J⁻¹", "kg m")
    };
    surface(&format!("{m} {}", NAMES[k]), unit, move |a, r| {
        let (j, b) = terms(a, r);
        if jt {
            j[k]
        } else {
            b[k]
        }
    })
}

/// Eq. 19 as printed.
fn desired(t: f64) -> (f64, f64) {
    let pi = core::f64::consts::PI;
    let (s, swap) = if t <= 10.0 {
        (t, false)
    } else {
        (t - 10.0, true)
    };
    let rho = 0.39 + 0.08 * (pi * s).sin();
    let phi = 0.039 * pi * s + pi / 18.0;
    if swap {
        (rho * phi.sin(), rho * phi.cos())
    } else {
        (rho * phi.cos(), rho * phi.sin())
    }
}

fn metrics(e: &[f64], tau1: &[f64], tau2: &[f64]) -> WindowMetrics {
    let n = e.len() as f64;
    let mean = e.iter().sum::<f64>() / n;
    let rms = |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
    let peak = |v: &[f64]| v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    WindowMetrics {
        rms_error_m: rms(e),
        variance_m2: e.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n,
        max_error_m: peak(e),
        rms_torque_nm: [rms(tau1), rms(tau2)],
        peak_torque_nm: [peak(tau1), peak(tau2)],
        mean_error_m: mean,
        samples: e.len(),
        ..WindowMetrics::default()
    }
}

/// A synthetic run: errors and torques scale with `gain`.
pub(crate) fn run(name: &str, role: ControllerRole, label: &str, gain: f64) -> ControllerRun {
    let t: Vec<f64> = (0..=20000).map(|k| f64::from(k) * 1e-3).collect();
    let (mut s, mut keep) = (TimeSeries::default(), Vec::new());
    for &tk in &t {
        let (xd, yd) = desired(tk);
        let since = if tk > 10.0 { tk - 10.0 } else { tk };
        let e = gain * (1e-3 + 2e-3 * (-since / 0.1).exp() + 5e-4 * (7.0 * tk).sin().abs());
        s.xd.push(xd);
        s.yd.push(yd);
        s.x.push(xd - e * 0.6);
        s.y.push(yd - e * 0.8);
        s.e.push(e);
        s.tau1.push(40.0 * (3.1 * tk).sin() * gain.sqrt());
        s.tau2.push(15.0 * (3.1 * tk + 1.0).cos());
        keep.push(!(tk < 0.5 || (tk > 10.0 && tk < 10.5)));
    }
    s.t = t;
    let pick = |v: &[f64]| -> Vec<f64> {
        v.iter()
            .zip(&keep)
            .filter(|(_, k)| **k)
            .map(|(x, _)| *x)
            .collect()
    };
    let whole = metrics(&s.e, &s.tau1, &s.tau2);
    let excl = metrics(&pick(&s.e), &pick(&s.tau1), &pick(&s.tau2));
    let p = match role {
        ControllerRole::Pd => paper("PD", PAPER_PD),
        ControllerRole::ModelBased => paper("PD+MBT", PAPER_MBT),
        ControllerRole::Fuzzy => paper("PD+FMT", PAPER_FMT),
        _ => None,
    };
    ControllerRun {
        name: name.into(),
        role,
        label: label.into(),
        short_label: label.replace("PD+FMT (", "FMT ").replace(')', ""),
        tag: name.into(),
        paper: p,
        series: s,
        whole,
        excl,
        ideal: None,
    }
}

fn map_setup(setup: &str, label: &str, jt: bool, err: f64) -> (MapTable, MapSurfaces) {
    let mut rows = Vec::new();
    let mut elements = Vec::new();
    for (k, name) in NAMES.iter().enumerate() {
        let ex = exact(k, jt);
        let mut mapped = ex.clone();
        for (i, z) in mapped.z.iter_mut().enumerate() {
            *z += err * ((i as f64) * 0.37).sin();
        }
        mapped.title = (*name).into();
        rows.push(MapRow {
            element: (*name).into(),
            inputs: if jt { "angle" } else { "angle and radius" }.into(),
            mfs: if jt { "3" } else { "[3 3]" }.into(),
            input_mf: "trimf".into(),
            output_mf: "constant".into(),
            max_abs_error: err,
            rms_error: err / 2.0,
            max_rel_error: err / 3.0,
            paper_error: (setup != "structured").then_some(0.011 * (k + 1) as f64 + 0.6),
        });
        elements.push((mapped, ex));
    }
    let table = MapTable {
        setup: setup.into(),
        title: label.into(),
        paper_table: Some("Table 9".into()),
        rows,
    };
    let surf = MapSurfaces {
        setup: setup.into(),
        matrix: if jt { "jt" } else { "bjinv" }.into(),
        label: label.into(),
        elements,
    };
    (table, surf)
}

/// A complete synthetic report.
pub(crate) fn data() -> ReportData {
    let (jt, jt_s) = map_setup("jt", "Jᵀ <angle only>", true, 0.03);
    let (lc, lc_s) = map_setup("bjinv_lowcost", "B·J⁻¹ low cost", false, 0.5);
    let poses = [0.0, 2.5, 7.0, 13.0]
        .iter()
        .map(|&t| {
            let (x, y) = desired(t);
            let (theta, r) = (y.atan2(x), x.hypot(y));
            let (q1, _) = ik(theta, r);
            ArmPose {
                t,
                elbow: (L1 * q1.cos(), L1 * q1.sin()),
                tip: (x, y),
            }
        })
        .collect();
    ReportData {
        title: "fuzzymap — synthetic report & test".into(),
        context: context(),
        experiment_settings: vec![
            ("duration".into(), "20 s".into()),
            ("control rate".into(), "1000 Hz".into()),
        ],
        controllers: vec![
            run("pd", ControllerRole::Pd, "PD", 2.0),
            run("mbt", ControllerRole::ModelBased, "PD+MBT", 1.0),
            run(
                "fmt_lowcost",
                ControllerRole::Fuzzy,
                "PD+FMT (low cost)",
                1.05,
            ),
            run("full", ControllerRole::FullModel, "full model", 0.5),
        ],
        maps: vec![jt, lc],
        stability: vec![StabilityRow {
            setup: "jt".into(),
            term: "Ψ2 (Jᵀ)".into(),
            margin_domain: 0.8,
            worst_domain: "θ = 0°, r = 0.295 m".into(),
            margin_trajectory: Some(0.9),
            worst_trajectory: "t = 3.2 s".into(),
        }],
        exact_surfaces: (0..8).map(|k| exact(k % 4, k < 4)).collect(),
        mapped_surfaces: vec![jt_s, lc_s],
        trajectory: TrajectoryFigure {
            desired: (0..=2000).map(|k| desired(f64::from(k) * 1e-2)).collect(),
            domain_angle_deg: (0.0, 90.0),
            domain_radius_m: (0.295, 0.495),
            poses,
        },
        load: None,
        embedded_load: None,
        notes: vec!["A note with <markup> & \"quotes\".".into()],
        robustness: None,
    }
}

/// The paper's experiment as context: Eq. 19 with its start from rest and jump, ideal plant.
pub(crate) fn context() -> ReportContext {
    ReportContext {
        domain: DomainFacts {
            angle_deg: (0.0, 90.0),
            radius_m: (0.295, 0.495),
            check_grid: [31, 21],
            reach_m: 0.5,
        },
        trajectory: TrajectoryFacts {
            kind: TrajectoryKind::Eq19,
            description: "Eq. 19 as printed".into(),
            starts_at_rest: true,
            start_speed_m_s: 0.2563,
            jumps: vec![Jump {
                t_s: 10.0,
                position_m: 1.357e-3,
                velocity_m_s: 0.0961,
            }],
            exclude_after_jump_s: 0.5,
        },
        plant: PlantFacts::default(),
        setups: vec![
            SetupFacts {
                name: "jt".into(),
                label: "Jᵀ <angle only>".into(),
                matrices: MapMatrices::Jt,
                description: "angle, 3 trimf, constant, 3 rules per element".into(),
            },
            SetupFacts {
                name: "bjinv_lowcost".into(),
                label: "B·J⁻¹ low cost".into(),
                matrices: MapMatrices::BJinv,
                description: "angle and radius, [2 2] trimf, constant".into(),
            },
        ],
        duration_s: 20.0,
        gains: ["pd", "mbt", "fmt_lowcost", "full"]
            .iter()
            .map(|c| GainFacts {
                controller: (*c).into(),
                kp: 100.0,
                kd: 200.0,
            })
            .collect(),
    }
}
