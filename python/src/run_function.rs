//! `swarmsim.run`: one scenario, start to finish, like `swarmsim run`.

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::PyDict;
use swarmsim_core::cli::{RunError, run_into_directory};
use swarmsim_core::default_plugins;
use swarmsim_core::expect::evaluate_summary;
use swarmsim_core::scenario::check_scenario_expectations;
use swarmsim_core::sim::{Simulation, SimulationOptions};

use crate::errors::{directory_error, scenario_error, sim_error, stopped_error, without_panic};
use crate::json_value::to_python;
use crate::scenario_input::load;
use crate::thread_count::pool_with;

/// Runs `scenario` (a path or TOML text) to its end and returns the contents of
/// summary.json as a dict. With `out`, writes the run directory exactly as
/// ``swarmsim run --out OUT`` does (refusing a non-empty one unless `force`); without
/// it, nothing is written. `overrides` sets dotted keys (``{"controller.p": 0.3}``)
/// before the scenario is validated.
#[pyfunction]
#[pyo3(signature = (scenario, out=None, overrides=None, threads=None, force=false))]
pub fn run<'py>(
    py: Python<'py>,
    scenario: &Bound<'py, PyAny>,
    out: Option<PathBuf>,
    overrides: Option<&Bound<'py, PyDict>>,
    threads: Option<usize>,
    force: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let scenario = without_panic(|| load(scenario, overrides))?;
    let threads = Some(pool_with(threads)?);
    let plugins = default_plugins();
    // As `swarmsim run` does: an [expect] key no summary has fails before anything runs.
    check_scenario_expectations(&scenario, &plugins).map_err(|e| scenario_error(&e))?;
    let summary = py.detach(|| {
        without_panic(|| match &out {
            None => {
                let mut sim = Simulation::new(&scenario, &plugins, SimulationOptions::default())
                    .map_err(sim_error)?;
                let mut summary = sim.run(|_| {}).map_err(sim_error)?;
                // The same warnings and expectations as summary.json of `swarmsim run`.
                summary.warnings = swarmsim_core::theory::run_warnings(&scenario);
                summary.expectations = evaluate_summary(&scenario.expectations, &summary);
                Ok(summary)
            }
            Some(dir) => {
                match run_into_directory(&scenario, &plugins, dir, force, threads, false, || None) {
                    Ok(outcome) => Ok(outcome.summary),
                    Err(RunError::Sim(e)) => Err(sim_error(e)),
                    Err(RunError::Stopped { source, kept }) => Err(stopped_error(source, &kept)),
                    Err(e @ RunError::Directory(_)) => Err(directory_error(&e.to_string())),
                }
            }
        })
    })?;
    to_python(py, &summary)
}
