//! Running a sweep: the nominal run and the varied runs of every controller, in parallel over
//! runs (rayon), with an indicatif bar (ETA) on stderr.

use std::collections::BTreeMap;
use std::path::Path;
use std::time::Instant;

use anyhow::{bail, Result};
use fuzzymap_experiment::{
    self as experiment, sample_text, sweep_overrides, ControllerId, Override, Vary,
};
use fuzzymap_mapping::MapSet;
use fuzzymap_sim::References;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use super::table::{flat_metrics, Row};

/// The experiment a sweep varies and the maps its FMT controllers use.
#[derive(Debug)]
pub(crate) struct Setup<'a> {
    /// The experiment file's text (or the embedded paper experiment).
    pub(crate) text: String,
    /// Its name in messages and sweep.json.
    pub(crate) source: String,
    /// Where relative file names in it resolve.
    pub(crate) base: Option<&'a Path>,
    /// The controllers.
    pub(crate) controllers: Vec<ControllerId>,
    /// The maps of each controller, trained once on the unvaried experiment.
    pub(crate) maps: BTreeMap<&'static str, MapSet>,
}

/// The sections whose keys change what the fuzzy maps are trained on.
const MAP_SECTIONS: [&str; 2] = ["arm.", "mapping."];

/// Refuses to vary a key the maps are trained from while an FMT controller is swept: the maps
/// are trained once (retraining per run would cost more than the run itself many times over).
pub(super) fn check_map_keys(vary: &[Vary], controllers: &[ControllerId]) -> Result<()> {
    let fmt: Vec<&str> = controllers
        .iter()
        .filter(|c| c.has_maps())
        .map(|c| c.key())
        .collect();
    if let (Some(v), false) = (
        vary.iter()
            .find(|v| MAP_SECTIONS.iter().any(|s| v.key.starts_with(s))),
        fmt.is_empty(),
    ) {
        bail!(
            "--vary {}: [arm] and [mapping] are what the fuzzy maps of {} are trained on, and a \
             sweep trains them once, on the unvaried experiment; vary the plant instead \
             (plant.mass_scale, plant.inertia_scale, plant.friction_scale, plant.coulomb_nm, …: \
             the robot differs from the model the maps were trained on), or leave the FMT \
             controllers out",
            v.text,
            fmt.join(", ")
        );
    }
    Ok(())
}

impl Setup<'_> {
    /// Trains the maps each controller needs once.
    pub(super) fn train(&mut self) -> Result<()> {
        let exp = experiment::parse(&self.text, &self.source, self.base)?;
        for &c in &self.controllers {
            if c.has_maps() && !self.maps.contains_key(c.key()) {
                let maps = experiment::maps_for(&exp, c, None, &())?;
                self.maps.insert(c.key(), maps);
            }
        }
        Ok(())
    }

    /// The unvaried experiment's trajectory, sampled and checked; `None` when it does not load
    /// or its trajectory fails the check (the nominal rows say why).
    pub(super) fn shared_references(&self) -> Option<References> {
        let exp = experiment::parse(&self.text, &self.source, self.base).ok()?;
        exp.sim.references(&*exp.trajectory).ok()
    }

    /// One run: the experiment with `ovr`, every controller on it. `shared`: the unvaried
    /// experiment's sampled trajectory ([`Setup::shared_references`]); a run that varies no key
    /// the trajectory depends on ([`experiment::trajectory_unvaried`]) neither checks
    /// ([`experiment::parse_varied`]) nor samples it again (issue 12: ~7 % of a run).
    fn run(&self, run: Option<usize>, ovr: &[Override], shared: Option<&References>) -> Vec<Row> {
        let samples: Vec<String> = ovr.iter().map(|o| sample_text(&o.value)).collect();
        let row = |c: ControllerId, status: &str, metrics: Vec<String>, reason: String| Row {
            run,
            controller: c.key().to_owned(),
            status: status.to_owned(),
            samples: samples.clone(),
            metrics,
            reason,
        };
        let shared = shared.filter(|_| experiment::trajectory_unvaried(ovr));
        let parsed = if shared.is_some() {
            experiment::parse_varied(&self.text, &self.source, self.base, ovr)
        } else {
            experiment::parse_with_overrides(&self.text, &self.source, self.base, ovr)
        };
        let exp = match parsed {
            Ok(e) => e,
            Err(e) => {
                let reason = e.to_string();
                return self
                    .controllers
                    .iter()
                    .map(|&c| row(c, "invalid", Vec::new(), reason.clone()))
                    .collect();
            }
        };
        let ok = if run.is_some() { "ok" } else { "nominal" };
        self.controllers
            .iter()
            .map(|&c| match self.simulate(&exp, c, shared) {
                Ok(m) => row(c, ok, m, String::new()),
                Err(e) => row(c, "failed", Vec::new(), format!("{e:#}")),
            })
            .collect()
    }

    fn simulate(
        &self,
        exp: &experiment::Experiment,
        c: ControllerId,
        shared: Option<&References>,
    ) -> Result<Vec<String>> {
        let empty = MapSet::default();
        let maps = self.maps.get(c.key()).unwrap_or(&empty);
        let mut ctl = experiment::controller(exp, c, maps)?;
        let out = match shared {
            Some(r) => exp.sim.run_on(&mut *ctl, r, &mut ())?,
            None => exp.sim.run(&mut *ctl, &*exp.trajectory, &mut ())?,
        };
        Ok(flat_metrics(&out.metrics)?
            .into_iter()
            .map(|(_, v)| format!("{v}"))
            .collect())
    }

    /// The nominal rows (the unvaried experiment), one per controller.
    pub(super) fn nominal(&self) -> Vec<Row> {
        self.run(None, &[], None)
    }

    /// The rows of `runs` in run order, each run's controllers in the given order; `shared`
    /// as for `run`.
    pub(super) fn sweep(
        &self,
        vary: &[Vary],
        seed: u64,
        runs: &[usize],
        shared: Option<&References>,
    ) -> Vec<Row> {
        let bar = ProgressBar::new(runs.len() as u64);
        if let Ok(s) = ProgressStyle::with_template(
            "{elapsed_precise} [{bar:30}] {pos}/{len} runs, {per_sec}, ETA {eta}",
        ) {
            bar.set_style(s.progress_chars("=> "));
        }
        let start = Instant::now();
        let rows: Vec<Vec<Row>> = runs
            .par_iter()
            .map(|&r| {
                let rows = self.run(Some(r), &sweep_overrides(vary, seed, r), shared);
                bar.inc(1);
                rows
            })
            .collect();
        bar.finish_and_clear();
        crate::stdio::errln!(
            "{} runs × {} controllers in {:.2} s on {} threads",
            runs.len(),
            self.controllers.len(),
            start.elapsed().as_secs_f64(),
            rayon::current_num_threads()
        );
        rows.into_iter().flatten().collect()
    }
}
