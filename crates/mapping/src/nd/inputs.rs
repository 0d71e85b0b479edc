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
pub use fuzzymap_control::nd::NdInput as MapInput;

/// Reads an input name (`q2`, `x`, `phi`, `rho`, `theta`) for an arm of `joints` joints and
/// `task`.
///
/// # Errors
/// [`MappingError::Config`] naming the key `inputs` and what is accepted.
pub fn parse_input(name: &str, joints: usize, task: NdTask) -> Result<MapInput> {
    let bad = || MappingError::Config {
        key: "inputs".into(),
        value: name.to_string(),
        expected: "q1 … qN (a joint of the arm), a task coordinate (x, y, z or x, y, phi), \
                   rho or theta",
    };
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
            ] {
                assert_eq!(parse_input(&input_name(input, task), 3, task), Ok(input));
            }
        }
        assert!(parse_input("q4", 3, NdTask::Planar).is_err());
        assert!(parse_input("q0", 3, NdTask::Planar).is_err());
        assert!(parse_input("z", 3, NdTask::Planar).is_err());
        assert!(parse_input("phi", 3, NdTask::Position).is_err());
    }

    #[test]
    fn cylindrical_values() {
        let p = [3.0_f64, 4.0, 1.0];
        let q = [0.1_f64, 0.2, 0.3];
        assert!((MapInput::Radius.value(&q, &p) - 5.0).abs() < 1e-15);
        assert!((MapInput::Angle.value(&q, &p) - 4.0_f64.atan2(3.0)).abs() < 1e-15);
        assert!((MapInput::Joint(1).value(&q, &p) - 0.2).abs() < 1e-15);
    }
}
