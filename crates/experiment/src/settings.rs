//! The settings of an experiment as (name, value) text pairs, for `summary.json` and the
//! report.

use fuzzymap_arm::{ArmParams, RotorModel};
use fuzzymap_mapping::MappingConfig;
use fuzzymap_sim::{InitialState, SimConfig, Simulator, Trajectory, VelocitySource};

use crate::load::ControllerGains;

fn rotor(r: RotorModel) -> &'static str {
    match r {
        RotorModel::Reflected => "rotor inertia reflected on each joint's diagonal (Eq. 4)",
        RotorModel::Complete => "complete rotor model",
    }
}

fn sensor_text(c: &SimConfig) -> String {
    let s = &c.sensor;
    let mut parts = Vec::new();
    if s.delay_samples > 0 {
        parts.push(format!("delay {} samples", s.delay_samples));
    }
    if let Some(n) = s.encoder_counts {
        parts.push(format!("encoder {n} counts/motor rev"));
    }
    if let VelocitySource::FiniteDifference { cutoff_hz } = s.velocity {
        parts.push(match cutoff_hz {
            Some(f) => format!("velocity by differences, low-pass {f} Hz"),
            None => "velocity by differences".into(),
        });
    }
    if let Some(n) = s.noise {
        parts.push(format!(
            "noise σq = {} rad, σq̇ = {} rad/s, seed {}",
            n.q_std_rad, n.qd_std_rad_s, n.seed
        ));
    }
    if let Some(l) = c.torque_limit_nm {
        parts.push(format!("torque limit {} / {} N m", l[0], l[1]));
    }
    if parts.is_empty() {
        "ideal (no delay, quantisation, filter, noise or saturation)".into()
    } else {
        parts.join("; ")
    }
}

fn plant_text(arm: &ArmParams<f64>, sim: &Simulator) -> String {
    let p = sim.plant().arm().params();
    let same = p == arm;
    let c = sim.plant().coulomb([1e9, 1e9]);
    let mut s = if same {
        "the controllers' model".to_string()
    } else {
        format!(
            "scaled: m1 {} kg, i1 {} kg m², μ1 {} N m s/rad; {}",
            p.m1,
            p.i1,
            p.mu1,
            rotor(p.rotor)
        )
    };
    if c[0] > 0.0 || c[1] > 0.0 {
        s.push_str(&format!("; Coulomb friction {} / {} N m", c[0], c[1]));
    }
    let f = sim.plant().friction();
    if f.has_stribeck() {
        s.push_str(&format!(
            "; Stribeck: static friction {} / {} N m, v_s {} / {} rad/s",
            f.static_nm[0],
            f.static_nm[1],
            f.stribeck_velocity_rad_s[0],
            f.stribeck_velocity_rad_s[1]
        ));
    }
    if let Some(t) = sim.plant().actuator().time_constant_s() {
        s.push_str(&format!("; actuator lag {t} s"));
    }
    s
}

/// The settings of an experiment as (name, value) text pairs.
pub(crate) fn settings(
    arm: &ArmParams<f64>,
    g: &ControllerGains,
    sim: &Simulator,
    traj: &dyn Trajectory,
    traj_text: &str,
    duration: f64,
    m: &MappingConfig,
) -> Vec<(String, String)> {
    let c = sim.config();
    let d = &m.domain;
    let start = match c.initial {
        InitialState::RestAtReference => {
            "at rest at the inverse kinematics of p_d(0), elbow q2 > 0".to_string()
        }
        InitialState::Given(s) => format!("q = {:?} rad, q̇ = {:?} rad/s", s.q, s.qd),
    };
    let jumps = traj.jump_times();
    vec![
        (
            "arm".into(),
            format!("Table 1 values as given; {}", rotor(arm.rotor)),
        ),
        ("plant".into(), plant_text(arm, sim)),
        (
            "trajectory".into(),
            format!("{traj_text}, {duration} s; jumps at {jumps:?} s"),
        ),
        (
            "control rate".into(),
            format!("{} Hz, zero-order hold", c.control_rate_hz),
        ),
        (
            "integration".into(),
            format!("classic RK4, {} substeps per period", c.substeps),
        ),
        ("start".into(), start),
        (
            "PD gains".into(),
            format!("kp = {}, kd = {}", g.pd.kp, g.pd.kd),
        ),
        (
            "PD+MBT gains".into(),
            format!("kp = {}, kd = {}", g.mbt.kp, g.mbt.kd),
        ),
        (
            "PD+FMT gains".into(),
            format!("kp = {}, kd = {}", g.fmt.kp, g.fmt.kd),
        ),
        (
            "full-model gains".into(),
            format!("kp = {}, kd = {}", g.full.kp, g.full.kd),
        ),
        (
            "metrics window".into(),
            format!(
                "whole run, and without {} s after the start and each jump",
                c.exclude_after_jump_s
            ),
        ),
        ("error bound".into(), format!("{} m", c.error_bound_m)),
        (
            "mapping domain".into(),
            format!(
                "angle {}–{}°, radius {}–{} m; training grid {:?}, checking grid {:?}",
                d.angle_min_deg,
                d.angle_max_deg,
                d.radius_min_m,
                d.radius_max_m,
                d.train_points,
                d.eval_points
            ),
        ),
        ("sensor".into(), sensor_text(c)),
    ]
}
