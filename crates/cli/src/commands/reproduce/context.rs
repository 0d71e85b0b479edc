//! What the report must know about the experiment besides its results, filled in one place
//! from the experiment that ran: the mapping domain, the trajectory's facts (computed from the
//! simulator's trajectory), the plant and sensors, the map setups, and each controller's role,
//! labels and the paper's reference numbers.

use fuzzymap_arm::ArmParams;
use fuzzymap_experiment::{map_reference, paper_map_error, ControllerId, Experiment};
use fuzzymap_mapping::{MapSet, Matrix};
use fuzzymap_report::{
    ControllerRole, DomainFacts, GainFacts, Jump, MapMatrices, MapTable, PaperTracking, PlantFacts,
    ReportContext, SetupFacts, TrajectoryFacts,
};
use fuzzymap_sim::{InitialState, Simulator, Trajectory, VelocitySource};

/// A controller as the report shows it: its role here, its labels and the paper's numbers
/// from the experiment's one controller table (`fuzzymap_experiment::CONTROLLERS`).
#[derive(Debug, Clone)]
pub(super) struct ControllerFacts {
    pub(super) role: ControllerRole,
    pub(super) label: &'static str,
    pub(super) short_label: &'static str,
    pub(super) tag: &'static str,
    pub(super) paper: Option<PaperTracking>,
}

/// The report's facts about controller `id`.
pub(super) fn controller(id: ControllerId) -> ControllerFacts {
    use ControllerRole::{FullModel, Fuzzy, ModelBased, Other, Pd};
    let role = match id {
        ControllerId::Pd => Pd,
        ControllerId::Mbt => ModelBased,
        ControllerId::FmtLowcost | ControllerId::FmtAccurate | ControllerId::FmtStructured => Fuzzy,
        ControllerId::Full => FullModel,
        _ => Other,
    };
    let info = id.info();
    ControllerFacts {
        role,
        label: info.label,
        short_label: info.short_label,
        tag: info.bar_label,
        paper: info.paper.map(|p| PaperTracking {
            label: p.label.into(),
            rms_error_m: p.rms_error_m,
            variance_m2: p.variance_m2,
        }),
    }
}

/// The paper's table and per-element errors, where it has them.
pub(super) fn annotate_maps(tables: &mut [MapTable]) {
    for t in tables {
        t.paper_table = map_reference(&t.setup).map(|(table, _)| table.to_owned());
        for r in &mut t.rows {
            r.paper_error = paper_map_error(&t.setup, &r.element);
        }
    }
}

fn norm(v: [f64; 2]) -> f64 {
    v[0].hypot(v[1])
}

fn trajectory_facts(exp: &Experiment) -> TrajectoryFacts {
    let t: &dyn Trajectory = &*exp.trajectory;
    let c = exp.sim.config();
    let starts_at_rest = match c.initial {
        InitialState::RestAtReference => true,
        InitialState::Given(s) => s.qd == [0.0, 0.0],
    };
    const EPS: f64 = 1e-9;
    let jumps = t
        .jump_times()
        .into_iter()
        .map(|tj| {
            let (a, b) = (t.reference(tj - EPS), t.reference(tj + EPS));
            Jump {
                t_s: tj,
                position_m: norm([b.p[0] - a.p[0], b.p[1] - a.p[1]]),
                velocity_m_s: norm([b.v[0] - a.v[0], b.v[1] - a.v[1]]),
            }
        })
        .collect();
    TrajectoryFacts {
        kind: t.kind(),
        description: exp.trajectory_description.clone(),
        starts_at_rest,
        start_speed_m_s: norm(t.reference(0.0).v),
        jumps,
        exclude_after_jump_s: c.exclude_after_jump_s,
    }
}

/// `v` with at most 6 decimals, trailing zeros dropped (12.540000000000001 → 12.54).
fn short(v: f64) -> String {
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_owned()
}

fn model_differences(model: &ArmParams<f64>, sim: &Simulator) -> Vec<String> {
    let p = sim.plant().arm().params();
    let mut out = Vec::new();
    let mut diff = |name: &str, unit: &str, a: f64, b: f64| {
        if (a - b).abs() > 1e-12 * b.abs().max(1.0) {
            out.push(format!("{name} {} {unit} (model {})", short(a), short(b)));
        }
    };
    for (n, a, b) in [
        ("m1", p.m1, model.m1),
        ("m2", p.m2, model.m2),
        ("m3", p.m3, model.m3),
        ("m4", p.m4, model.m4),
    ] {
        diff(n, "kg", a, b);
    }
    for (n, a, b) in [
        ("i1", p.i1, model.i1),
        ("i2", p.i2, model.i2),
        ("i3", p.i3, model.i3),
        ("i4", p.i4, model.i4),
        ("j1", p.j1, model.j1),
        ("j2", p.j2, model.j2),
    ] {
        diff(n, "kg m²", a, b);
    }
    diff("μ1", "N m s/rad", p.mu1, model.mu1);
    diff("μ2", "N m s/rad", p.mu2, model.mu2);
    if p.rotor != model.rotor {
        out.push(format!(
            "rotor inertia {:?} (model {:?})",
            p.rotor, model.rotor
        ));
    }
    let f = sim.plant().friction();
    let c = f.coulomb_nm;
    if c[0] > 0.0 || c[1] > 0.0 {
        out.push(format!(
            "Coulomb friction {} / {} N m",
            short(c[0]),
            short(c[1])
        ));
    }
    if f.has_stribeck() {
        let (s, v) = (f.static_nm, f.stribeck_velocity_rad_s);
        out.push(format!(
            "static friction {} / {} N m (Stribeck velocity {} / {} rad/s)",
            short(s[0]),
            short(s[1]),
            short(v[0]),
            short(v[1])
        ));
    }
    if let Some(t) = sim.plant().actuator().time_constant_s() {
        out.push(format!("an actuator lag of {} s", short(t)));
    }
    out
}

fn plant_facts(exp: &Experiment) -> PlantFacts {
    let c = exp.sim.config();
    let s = &c.sensor;
    let mut sensor = Vec::new();
    if s.delay_samples > 0 {
        sensor.push(format!("a delay of {} samples", s.delay_samples));
    }
    if let Some(n) = s.encoder_counts {
        sensor.push(format!("encoders of {n} counts per motor revolution"));
    }
    if let VelocitySource::FiniteDifference { cutoff_hz } = s.velocity {
        sensor.push(match cutoff_hz {
            Some(f) => format!("velocities by differences, low-pass {f} Hz"),
            None => "velocities by differences".into(),
        });
    }
    if let Some(n) = s.noise {
        sensor.push(format!(
            "noise σq = {} rad, σq̇ = {} rad/s",
            n.q_std_rad, n.qd_std_rad_s
        ));
    }
    if let Some(l) = c.torque_limit_nm {
        sensor.push(format!("torques saturated at {} / {} N m", l[0], l[1]));
    }
    PlantFacts {
        model_differences: model_differences(&exp.arm, &exp.sim),
        sensor_nonidealities: sensor,
        noise: s.noise.is_some(),
    }
}

fn setup_facts(maps: &MapSet) -> Vec<SetupFacts> {
    maps.setups
        .iter()
        .map(|s| {
            let matrices = match s.kind.matrices() {
                [Matrix::Jt] => MapMatrices::Jt,
                [Matrix::BJinv] => MapMatrices::BJinv,
                _ => MapMatrices::Both,
            };
            let description = s.maps.first().map_or_else(String::new, |m| {
                let l = m.layout();
                let mfs: Vec<String> = l.mfs.iter().map(ToString::to_string).collect();
                let rules: usize = l.mfs.iter().product();
                format!(
                    "{}, [{}] {}, {}, {rules} rules{}",
                    l.inputs.join(" and "),
                    mfs.join(" "),
                    l.input_mf.unwrap_or("—"),
                    l.output.unwrap_or("—"),
                    if s.maps.len() > 1 {
                        format!(" for {}", m.element)
                    } else {
                        String::new()
                    }
                )
            });
            SetupFacts {
                name: s.name.clone(),
                label: super::maps::setup_label(&s.name),
                matrices,
                description,
            }
        })
        .collect()
}

fn gain_facts(exp: &Experiment) -> Vec<GainFacts> {
    let g = &exp.gains;
    ControllerId::simulated()
        .map(|id| {
            let gains = match id {
                ControllerId::Pd => g.pd,
                ControllerId::Mbt | ControllerId::MbtPaper => g.mbt,
                ControllerId::Full => g.full,
                _ => g.fmt,
            };
            GainFacts {
                controller: id.key().into(),
                kp: gains.kp,
                kd: gains.kd,
            }
        })
        .collect()
}

/// The report's context of experiment `exp` with trained `maps`.
pub(super) fn context(exp: &Experiment, maps: &MapSet, duration_s: f64) -> ReportContext {
    let d = &exp.mapping.domain;
    ReportContext {
        domain: DomainFacts {
            angle_deg: (d.angle_min_deg, d.angle_max_deg),
            radius_m: (d.radius_min_m, d.radius_max_m),
            check_grid: d.eval_points,
            reach_m: exp.arm.l1 + exp.arm.l2,
        },
        trajectory: trajectory_facts(exp),
        plant: plant_facts(exp),
        setups: setup_facts(maps),
        duration_s,
        gains: gain_facts(exp),
    }
}
