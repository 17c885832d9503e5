//! The `swarmsim` Python package: run scenarios, step simulations with numpy state (and
//! write their run directories as they step), and drive robots from Python controllers
//! through `[plugins.external]`.

mod action_kind;
mod batched_env;
mod env_episode;
mod env_world;
mod errors;
mod external_control;
mod json_value;
mod observation_layout;
mod obstacle_geometry;
mod parallel_envs;
mod py_campaign;
mod py_simulation;
mod python_planner;
mod python_world;
mod reward_terms;
mod robot_groups;
mod run_function;
mod run_recording;
mod scenario_input;
mod sensed_contacts;
mod thread_count;

use pyo3::prelude::*;
use pyo3::types::PyDict;
use swarmsim_core::record::{ColumnarRow, EventRow, TrajectoryRow, pandas_dtypes};

/// `R`'s columns and pandas dtypes, in file order, from the writer's Arrow schema.
fn dtypes<'py, R: ColumnarRow>(py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    for (column, dtype) in pandas_dtypes::<R>() {
        dict.set_item(column, dtype)?;
    }
    Ok(dict)
}

/// The extension module, re-exported by the `swarmsim` package.
#[pymodule]
fn _swarmsim(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("ScenarioError", m.py().get_type::<errors::ScenarioError>())?;
    m.add_class::<py_simulation::PySimulation>()?;
    m.add_class::<batched_env::PyBatchedEnv>()?;
    m.add_class::<py_campaign::PyCampaign>()?;
    m.add_class::<py_campaign::PyCampaignRun>()?;
    m.add_function(wrap_pyfunction!(run_function::run, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("TRAJECTORY_DTYPES", dtypes::<TrajectoryRow>(m.py())?)?;
    m.add("EVENT_DTYPES", dtypes::<EventRow>(m.py())?)?;
    Ok(())
}
