//! The plain data a report is drawn from. `fuzzymap reproduce` fills it from the mapping and
//! simulation results; tests fill it with synthetic numbers.

use fuzzymap_sim::WindowMetrics;
use serde::Serialize;

use crate::context::{ControllerRole, PaperTracking, ReportContext};

/// Everything the report shows. Every field is plain data (SI units), so the report does not
/// depend on how the numbers were produced.
#[derive(Debug, Clone, Default, Serialize)]
pub struct ReportData {
    /// The report's title (one line).
    pub title: String,
    /// The experiment the report describes: domain, trajectory facts, plant and sensors, map
    /// setups. Every caption and finding is computed from it.
    pub context: ReportContext,
    /// The experiment settings used, as `(key, value)` pairs in display order.
    pub experiment_settings: Vec<(String, String)>,
    /// One entry per simulated controller, in display order (pd, mbt, fmt_*, full).
    pub controllers: Vec<ControllerRun>,
    /// One mapping-error table per map setup (jt, jt_2d, bjinv_accurate, bjinv_lowcost, …).
    pub maps: Vec<MapTable>,
    /// Section-4 stability margins, one row per map setup.
    pub stability: Vec<StabilityRow>,
    /// Fig. 4: the exact elements of Jᵀ and B·J⁻¹ over the mapping domain.
    pub exact_surfaces: Vec<Surface>,
    /// Figs. 8–9: the mapped elements of each map setup beside the exact ones.
    pub mapped_surfaces: Vec<MapSurfaces>,
    /// Fig. 5: the desired trajectory, the mapping domain and the arm at a few instants.
    pub trajectory: TrajectoryFigure,
    /// The computational-load section (filled by `fuzzymap bench` results, if any).
    pub load: Option<LoadTable>,
    /// The controllers measured on embedded cores (`fuzzymap reproduce --embedded FILE`,
    /// read from the xtask's `embedded.json`), shown in the load section, if given.
    pub embedded_load: Option<crate::embedded::EmbeddedLoad>,
    /// Free-form remarks appended to the "differences from the paper" section.
    pub notes: Vec<String>,
    /// The Monte-Carlo robustness sweep of the experiment's `[robustness]` table, if run.
    pub robustness: Option<crate::robustness::RobustnessData>,
}

/// One closed-loop run of one controller (Sect. 6.1).
#[derive(Debug, Clone, Default, Serialize)]
pub struct ControllerRun {
    /// Machine name, as on the command line: `pd`, `mbt`, `fmt_lowcost`, `fmt_accurate`,
    /// `fmt_structured`, `full` (directory names, anchors).
    pub name: String,
    /// What the controller is, for the comparisons (PD against PD+MBT, the fuzzy family
    /// against PD+MBT, …).
    pub role: ControllerRole,
    /// Human label for tables, e.g. `PD+FMT (low cost)`.
    pub label: String,
    /// Short label for legends, e.g. `FMT low cost`.
    pub short_label: String,
    /// Very short label for bar charts, e.g. `FMT-lc`.
    pub tag: String,
    /// The paper's §6.1 numbers for this controller, if it reports any (reference data).
    pub paper: Option<PaperTracking>,
    /// The logged time series (full length; the figures downsample it).
    pub series: TimeSeries,
    /// Metrics over the whole run (the simulator's, as in `summary.json`).
    pub whole: WindowMetrics,
    /// Metrics without the 0.5 s after each jump of the desired trajectory.
    pub excl: WindowMetrics,
    /// Metrics over the whole run of the same controller on the ideal plant (every `[plant]`
    /// key at its default: the plant is the controllers' model), when the experiment's plant
    /// is not the ideal one; the tracking section then shows both beside the paper's.
    pub ideal: Option<WindowMetrics>,
}

/// The time series of one run, one sample per control period. All vectors have the length of
/// `t`.
#[derive(Debug, Clone, Default, Serialize)]
pub struct TimeSeries {
    /// Sample time t_k (s).
    pub t: Vec<f64>,
    /// Position error e_k = ‖p_d(t_k) − p(t_k)‖ (m).
    pub e: Vec<f64>,
    /// End-effector x (m).
    pub x: Vec<f64>,
    /// End-effector y (m).
    pub y: Vec<f64>,
    /// Desired x_d of Eq. 19 (m).
    pub xd: Vec<f64>,
    /// Desired y_d of Eq. 19 (m).
    pub yd: Vec<f64>,
    /// Joint torque τ1 held over [t_k, t_k + Ts) (N m).
    pub tau1: Vec<f64>,
    /// Joint torque τ2 held over [t_k, t_k + Ts) (N m).
    pub tau2: Vec<f64>,
}

/// The mapping-error table of one map setup (Tables 3–5 of the paper).
#[derive(Debug, Clone, Default, Serialize)]
pub struct MapTable {
    /// Setup name: `jt`, `jt_2d`, `bjinv_accurate`, `bjinv_lowcost`, `structured`, …
    pub setup: String,
    /// Human title, e.g. `Jᵀ, angle only, 3 trimf, constant (Table 3)`.
    pub title: String,
    /// The paper's table this setup reproduces, e.g. `Table 3` (reference data), if any.
    pub paper_table: Option<String>,
    /// One row per mapped element.
    pub rows: Vec<MapRow>,
}

/// One mapped element of one setup.
#[derive(Debug, Clone, Default, Serialize)]
pub struct MapRow {
    /// Element name as in the paper, `11`, `12`, `21`, `22` (or e.g. `K11` for structured maps).
    pub element: String,
    /// Input variables, e.g. `angle` or `angle and radius`.
    pub inputs: String,
    /// Number of MFs per input, e.g. `3` or `[3 2]`.
    pub mfs: String,
    /// Input MF type (`trimf`, `gbellmf`, …).
    pub input_mf: String,
    /// Output MF type (`constant`, `linear`).
    pub output_mf: String,
    /// Maximum absolute error on the checking grid (element's unit: m for Jᵀ, kg m for B·J⁻¹).
    pub max_abs_error: f64,
    /// RMS error on the checking grid (element's unit).
    pub rms_error: f64,
    /// Maximum absolute error relative to the element's range over the domain (fraction).
    pub max_rel_error: f64,
    /// The paper's "calculated error" of this element (reference data), if it gives one.
    pub paper_error: Option<f64>,
}

/// The section-4 preconditions of one map setup: the smallest eigenvalue of the symmetric part
/// of I + Ψ must stay above zero.
#[derive(Debug, Clone, Default, Serialize)]
pub struct StabilityRow {
    /// Setup name (as in [`MapTable::setup`]).
    pub setup: String,
    /// Which term, e.g. `Ψ2 (Jᵀ)` or `Ψ1 (B·J⁻¹)`.
    pub term: String,
    /// Smallest eigenvalue of sym(I + Ψ) over the whole domain (dimensionless).
    pub margin_domain: f64,
    /// Where over the domain it is smallest, e.g. `θ = 12.0°, r = 0.295 m`.
    pub worst_domain: String,
    /// Smallest eigenvalue of sym(I + Ψ) along the desired trajectory, if computed.
    pub margin_trajectory: Option<f64>,
    /// Where along the trajectory it is smallest, e.g. `t = 3.2 s`.
    pub worst_trajectory: String,
}

/// A scalar field over the mapping domain (angle × radius), sampled on a grid.
#[derive(Debug, Clone, Default, Serialize)]
pub struct Surface {
    /// Title of the panel, e.g. `Jᵀ 11`.
    pub title: String,
    /// Unit of the values, e.g. `m` or `kg m`.
    pub unit: String,
    /// Grid angles θ (degrees), increasing.
    pub angle_deg: Vec<f64>,
    /// Grid radii r (m), increasing.
    pub radius_m: Vec<f64>,
    /// Values, row-major by radius: `z[i_r * angle_deg.len() + i_θ]`.
    pub z: Vec<f64>,
}

/// The mapped elements of one map setup, each beside its exact counterpart.
#[derive(Debug, Clone, Default, Serialize)]
pub struct MapSurfaces {
    /// Setup name (as in [`MapTable::setup`]).
    pub setup: String,
    /// Which matrix the surfaces are elements of: `jt` (shown in Fig. 8) or `bjinv` (Fig. 9).
    /// A structured setup provides both, as two entries.
    pub matrix: String,
    /// Human label, e.g. `B·J⁻¹ low cost`.
    pub label: String,
    /// `(mapped, exact)` per element, on the same grid.
    pub elements: Vec<(Surface, Surface)>,
}

/// The data of Fig. 5.
#[derive(Debug, Clone, Default, Serialize)]
pub struct TrajectoryFigure {
    /// The desired path p_d(t) as (x, y) points (m), in time order.
    pub desired: Vec<(f64, f64)>,
    /// The mapping domain: angle range (degrees) and radius range (m).
    pub domain_angle_deg: (f64, f64),
    /// The mapping domain's radius range (m).
    pub domain_radius_m: (f64, f64),
    /// The arm drawn at a few instants.
    pub poses: Vec<ArmPose>,
}

/// The arm at one instant: base at the origin, elbow, tip (m).
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct ArmPose {
    /// Time (s).
    pub t: f64,
    /// Elbow position (m).
    pub elbow: (f64, f64),
    /// End-effector position (m).
    pub tip: (f64, f64),
}

/// The computational load of each controller step, as measured by `fuzzymap bench` (hook for
/// the load section; the report renders whatever rows it is given).
#[derive(Debug, Clone, Default, Serialize)]
pub struct LoadTable {
    /// How the numbers were measured (command, machine, build profile).
    pub method: String,
    /// One row per controller.
    pub rows: Vec<LoadRow>,
}

/// The load of one controller step.
#[derive(Debug, Clone, Default, Serialize)]
pub struct LoadRow {
    /// Controller label.
    pub controller: String,
    /// Median time per step (ns).
    pub ns_per_step: f64,
    /// Floating-point operations per step, if counted (`Counted` scalar).
    pub flops: Option<u64>,
    /// Free remark, e.g. `vs PD+MBT: 0.62×`.
    pub remark: String,
}
