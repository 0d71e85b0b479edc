//! What an n-joint map takes as inputs: any joint angle, any task coordinate, or the
//! cylindrical coordinates of the tool position (issue 14 item 4).

use crate::error::{MappingError, Result};
use crate::nd::model::NdTask;

/// One input of an n-joint map, computed from the measured joint state q and the task
/// position p = FK(q) (which the controller has anyway): `fuzzymap_control::NdInput`, the type
/// the n-joint PD+FMT feeds its maps with.
///
/// | Variant | Name | Unit | Value |
/// |---|---|---|---|
/// | `Joint(k)` | `q1`, `q2`, … | rad | q_{k+1} |
/// | `Task(k)` | `x`, `y`, `z` / `phi` | m / rad | p_{k+1} |
/// | `Radius` | `rho` | m | √(x² + y²) |
/// | `Angle` | `theta` | rad | atan2(y, x) |
/// | `JointSum { first, last }` | `q2+q3+q4` | rad | q_{first+1} + … + q_{last+1} |
pub use fuzzymap_control::nd::NdInput as MapInput;

/// Reads an input name (`q2`, `q2+q3`, `x`, `phi`, `rho`, `theta`) for an arm of `joints`
/// joints and `task`; a sum names consecutive joints in order.
///
/// # Errors
/// [`MappingError::Config`] naming the key `inputs` and what is accepted.
pub fn parse_input(name: &str, joints: usize, task: NdTask) -> Result<MapInput> {
    let bad = || MappingError::Config {
        key: "inputs".into(),
        value: name.to_string(),
        expected: "q1 … qN (a joint of the arm), a sum of consecutive joints (q2+q3), a task \
                   coordinate (x, y, z or x, y, phi, or x, y, z, rx, ry, rz), rho or theta",
    };
    if name.contains('+') {
        let joints: Vec<MapInput> = name
            .split('+')
            .map(|part| parse_input(part.trim(), joints, task))
            .collect::<Result<_>>()
            .map_err(|_| bad())?;
        let index = |i: &MapInput| match i {
            MapInput::Joint(k) => Some(*k),
            _ => None,
        };
        let ks: Vec<usize> = joints.iter().filter_map(index).collect();
        let consecutive = ks.len() == joints.len() && ks.windows(2).all(|w| w[1] == w[0] + 1);
        return match (consecutive, ks.first(), ks.last()) {
            (true, Some(&first), Some(&last)) if last > first => {
                Ok(MapInput::JointSum { first, last })
            }
            _ => Err(bad()),
        };
    }
    if let Some(k) = name.strip_prefix('q') {
        let k: usize = k.parse().map_err(|_| bad())?;
        return (1..=joints)
            .contains(&k)
            .then(|| MapInput::Joint(k - 1))
            .ok_or_else(bad);
    }
    match name {
        "rho" => Ok(MapInput::Radius),
        "theta" => Ok(MapInput::Angle),
        _ => task
            .coordinate_names()
            .iter()
            .position(|&c| c == name)
            .map(MapInput::Task)
            .ok_or_else(bad),
    }
}

/// The input's name for an arm with `task` (`q2`, `x`, `phi`, `rho`, `theta`).
pub fn input_name(input: MapInput, task: NdTask) -> String {
    match input {
        MapInput::Joint(k) => format!("q{}", k + 1),
        MapInput::Task(k) => task
            .coordinate_names()
            .get(k)
            .map_or_else(|| format!("p{}", k + 1), |s| (*s).to_string()),
        MapInput::Radius => "rho".into(),
        MapInput::Angle => "theta".into(),
        MapInput::JointSum { first, last } => (first..=last)
            .map(|k| format!("q{}", k + 1))
            .collect::<Vec<_>>()
            .join("+"),
    }
}

/// True when the input's value changes as joint 1 turns with the other joints held: q1,
/// theta, and the task coordinates x, y, phi and the orientation rx, ry, rz. Structured maps
/// (trained at q1 = 0 and rotated by q1 exactly) cannot take such an input; z and rho are
/// invariant only for a vertical first axis (through the base origin for rho), which
/// `train_nd_set` checks on the model.
pub fn sees_first_joint(input: MapInput, task: NdTask) -> bool {
    match input {
        MapInput::Joint(k) => k == 0,
        MapInput::JointSum { first, .. } => first == 0,
        MapInput::Angle => true,
        MapInput::Radius => false,
        MapInput::Task(k) => task.coordinate_names().get(k) != Some(&"z"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_bad_names_are_refused() {
        for task in [NdTask::Position, NdTask::Planar] {
            for input in [
                MapInput::Joint(0),
                MapInput::Joint(2),
                MapInput::Task(2),
                MapInput::Radius,
                MapInput::Angle,
                MapInput::JointSum { first: 1, last: 2 },
            ] {
                assert_eq!(parse_input(&input_name(input, task), 3, task), Ok(input));
            }
        }
        assert!(parse_input("q4", 3, NdTask::Planar).is_err());
        assert!(parse_input("q0", 3, NdTask::Planar).is_err());
        assert!(parse_input("z", 3, NdTask::Planar).is_err());
        assert!(parse_input("phi", 3, NdTask::Position).is_err());
        assert_eq!(
            parse_input("q1+q2+q3", 3, NdTask::Planar),
            Ok(MapInput::JointSum { first: 0, last: 2 })
        );
        for bad in ["q2+q4", "q3+q2", "q2+", "q2+x", "q2+q2", "q3+q4"] {
            assert!(parse_input(bad, 3, NdTask::Planar).is_err(), "{bad}");
        }
    }

    #[test]
    fn what_sees_the_first_joint() {
        let t = NdTask::Position;
        for (name, sees) in [("q1", true), ("q2", false), ("theta", true), ("rho", false)] {
            assert_eq!(sees_first_joint(parse_input(name, 3, t).unwrap(), t), sees);
        }
        for (name, sees) in [("x", true), ("y", true), ("z", false), ("q1+q2", true)] {
            assert_eq!(sees_first_joint(parse_input(name, 3, t).unwrap(), t), sees);
        }
        assert!(sees_first_joint(MapInput::Task(2), NdTask::Planar));
    }

    #[test]
    fn cylindrical_values() {
        let p = [3.0_f64, 4.0, 1.0];
        let q = [0.1_f64, 0.2, 0.3];
        assert!((MapInput::Radius.value(&q, &p) - 5.0).abs() < 1e-15);
        assert!((MapInput::Angle.value(&q, &p) - 4.0_f64.atan2(3.0)).abs() < 1e-15);
        assert!((MapInput::Joint(1).value(&q, &p) - 0.2).abs() < 1e-15);
        let sum = MapInput::JointSum { first: 1, last: 2 };
        assert!((sum.value(&q, &p) - 0.5).abs() < 1e-15);
    }
}
