//! The experiment's `[robustness]` sweep (issue 12, item 4): `fuzzymap sweep`'s runner on the
//! maps `reproduce` trained, its files written under `DIR/robustness/`, its data for the
//! report's robustness section.

use anyhow::Result;
use fuzzymap_experiment::{Experiment, PAPER_SOURCE};
use fuzzymap_mapping::MapSet;
use fuzzymap_report::RobustnessData;

use crate::commands::sweep::{self, Rendered, Setup};

/// The sweep's files and the report's view of them.
#[derive(Debug)]
pub(super) struct Robustness {
    /// `sweep.csv`, `sweep.json` as `fuzzymap sweep` writes them.
    pub(super) files: Rendered,
    /// The report's section data.
    pub(super) data: RobustnessData,
}

/// Runs `setup`'s `[robustness]` sweep with the trained `maps`; `None` without the table.
///
/// # Errors
/// A sweep whose files cannot be rendered (a failed run is a row, not an error).
pub(super) fn run(setup: &Experiment, maps: &MapSet) -> Result<Option<Robustness>> {
    let Some(r) = &setup.robustness else {
        return Ok(None);
    };
    let sweep_setup = Setup {
        text: r.text.clone(),
        source: setup.source.clone(),
        base: r.base.as_deref(),
        controllers: r.controllers.clone(),
        maps: r
            .controllers
            .iter()
            .filter(|c| c.has_maps())
            .map(|c| (c.key(), maps.clone()))
            .collect(),
    };
    let files = sweep::sweep(&sweep_setup, &r.vary, r.runs, r.seed, None).render()?;
    let experiment = if setup.source == PAPER_SOURCE {
        String::new()
    } else {
        format!(" --experiment {}", setup.source)
    };
    let keys: Vec<&str> = r.controllers.iter().map(|c| c.key()).collect();
    let data = RobustnessData {
        description: r.description(),
        vary: r
            .vary
            .iter()
            .map(|v| v.text.clone())
            .chain(r.vary.iter().flat_map(|v| v.follower_texts()))
            .collect(),
        runs: r.runs,
        seed: r.seed,
        files: "`robustness/sweep.csv` (one row per run and controller: the samples and every \
                metric of summary.json) and `robustness/sweep.json` (statistics per \
                controller), as `fuzzymap sweep` writes them"
            .into(),
        larger_sweep: format!(
            "fuzzymap sweep --robustness{experiment} --runs {} --seed {} --controllers {} \
             --out DIR",
            r.runs.saturating_mul(10),
            r.seed,
            keys.join(",")
        ),
        sweep: files.data.clone(),
    };
    Ok(Some(Robustness { files, data }))
}
