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

/// `v` rounded to 6 significant digits, trailing zeros dropped (`1.89171`, `13.6301`,
/// `0.02`), as the report prints the plant's differences: the fitted friction of a calibrated
/// file carries 17 digits the settings need not repeat.
fn sig6(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let decimals = (5.0 - v.abs().log10().floor()).max(0.0) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        s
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
            sig6(p.m1),
            sig6(p.i1),
            sig6(p.mu1),
            rotor(p.rotor)
        )
    };
    if c[0] > 0.0 || c[1] > 0.0 {
        s.push_str(&format!(
            "; Coulomb friction {} / {} N m",
            sig6(c[0]),
            sig6(c[1])
        ));
    }
    let f = sim.plant().friction();
    if f.has_stribeck() {
        s.push_str(&format!(
            "; Stribeck: static friction {} / {} N m, v_s {} / {} rad/s",
            sig6(f.static_nm[0]),
            sig6(f.static_nm[1]),
            sig6(f.stribeck_velocity_rad_s[0]),
            sig6(f.stribeck_velocity_rad_s[1])
        ));
    }
    if let Some(t) = sim.plant().actuator().time_constant_s() {
        s.push_str(&format!("; actuator lag {} s", sig6(t)));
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

#[cfg(test)]
mod tests {
    use super::sig6;

    #[test]
    fn six_significant_digits() {
        assert_eq!(sig6(1.891_710_805_873_049_8), "1.89171");
        assert_eq!(sig6(13.630_054_934_811_178), "13.6301");
        assert_eq!(sig6(0.02), "0.02");
        assert_eq!(sig6(11.4), "11.4");
        assert_eq!(sig6(123_456_789.0), "123456789");
        assert_eq!(sig6(0.000_123_456_78), "0.000123457");
        assert_eq!(sig6(0.0), "0");
    }
}
