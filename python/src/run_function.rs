//! `swarmsim.run`: one scenario, start to finish, like `swarmsim run`.

use std::path::PathBuf;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use swarmsim_core::default_plugins;
use swarmsim_core::run::{OpenDirectory, OutputTarget, RunOptions, run_scenario};
use swarmsim_core::scenario::check_scenario_expectations;

use crate::errors::{run_error, scenario_error, without_panic};
use crate::external_control::EXTERNAL;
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
    if scenario.plugins.contains_key(EXTERNAL) {
        return Err(PyValueError::new_err(format!(
            "{}: `[plugins.{EXTERNAL}]` takes its forces from Python as the run goes, which run() cannot give; \
             step it with swarmsim.Simulation and set_forces instead",
            scenario.path.display()
        )));
    }
    let threads = Some(pool_with(threads)?);
    let plugins = default_plugins();
    // As `swarmsim run` does: an [expect] key no summary has fails before anything runs.
    check_scenario_expectations(&scenario, &plugins).map_err(|e| scenario_error(&e))?;
    // A target holding the scenario file is refused, as on the command line; TOML text
    // has no file.
    let scenario_file = scenario.path.is_file().then(|| scenario.path.clone());
    let summary = py.detach(|| {
        without_panic(|| {
            // Messages on stderr only for a run that writes a directory, as the command
            // line does.
            let options = RunOptions {
                threads,
                announce: out.is_some(),
                records: true,
                ..RunOptions::default()
            };
            let target = match &out {
                None => OutputTarget::Memory,
                Some(dir) => OutputTarget::Directory {
                    open: OpenDirectory::Create {
                        target: dir.clone(),
                        force,
                        inputs: scenario_file.clone().into_iter().collect(),
                    },
                    finish: None,
                },
            };
            run_scenario(&scenario, &plugins, options, target)
                .map(|finished| finished.summary)
                .map_err(run_error)
        })
    })?;
    to_python(py, &summary)
}
