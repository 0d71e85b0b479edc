//! The ideal plant: the experiment with every `[plant]` key at its default, i.e. the plant is
//! the controllers' model (Table 1 arm, no friction, no actuator lag, no torque limit, exact
//! sensors). `reproduce` runs it beside a non-ideal plant (issue 12, item 2) so the report can
//! show how much the plant's non-idealities move the numbers towards the paper's.

use fuzzymap_sim::Simulator;

use crate::load::{plant, sensor, setting_error, Experiment};
use crate::raw::RawPlant;
use crate::Result;

impl Experiment {
    /// The simulator of this experiment with the ideal plant: the same loop settings
    /// (`[simulation]`: rate, substeps, duration, error bound, jump windows, initial state)
    /// and every `[plant]` key at its default. The trajectory, gains and maps are unchanged.
    ///
    /// # Errors
    /// Only if the default plant or sensors were refused, which the defaults are not.
    pub fn ideal_simulator(&self) -> Result<Simulator> {
        let raw = RawPlant::default();
        let mut config = *self.sim.config();
        config.torque_limit_nm = raw.torque_limit_nm;
        config.sensor = sensor(&raw)?;
        Simulator::new(config, plant(&self.arm, &raw)?).map_err(setting_error)
    }

    /// Whether the experiment's plant already is the ideal one (every `[plant]` key at its
    /// default or absent, or set to a value equal to the default).
    ///
    /// # Errors
    /// As [`Experiment::ideal_simulator`].
    pub fn plant_is_ideal(&self) -> Result<bool> {
        Ok(self.ideal_simulator()? == self.sim)
    }
}

#[cfg(test)]
mod tests {
    use crate::{load, parse};

    #[test]
    fn the_paper_experiment_has_the_ideal_plant() {
        let e = load(None).expect("embedded experiment");
        assert!(e.plant_is_ideal().expect("ideal"));
    }

    #[test]
    fn friction_or_sensor_keys_make_the_plant_non_ideal_and_reset_to_the_default() {
        for key in [
            "coulomb_nm = [1.0, 0.5]",
            "mass_scale = 1.1",
            "delay_samples = 2",
            "torque_limit_nm = [50.0, 50.0]",
        ] {
            let toml = format!("[plant]\n{key}\n[simulation]\ncontrol_rate_hz = 500.0\n");
            let e = parse(&toml, "test", None).expect("valid");
            assert!(!e.plant_is_ideal().expect("ideal"), "{key}");
            let ideal = e.ideal_simulator().expect("ideal");
            let reference =
                parse("[simulation]\ncontrol_rate_hz = 500.0\n", "test", None).expect("valid");
            assert_eq!(ideal, reference.sim, "{key}");
        }
    }

    #[test]
    fn plant_keys_at_their_defaults_leave_the_plant_ideal() {
        let toml = "[plant]\nmass_scale = 1.0\ncoulomb_nm = [0.0, 0.0]\ndelay_samples = 0\n";
        let e = parse(toml, "test", None).expect("valid");
        assert!(e.plant_is_ideal().expect("ideal"));
    }
}
