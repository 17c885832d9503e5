//! `swarmsim.Campaign`: a campaign file's runs stepped from Python, each into its
//! directory under the campaign's `runs/` with the `run.json` that `swarmsim sweep`
//! writes, so that `sweep merge`, `sweep plot` and `sweep` itself read them as theirs.

use std::path::PathBuf;
use std::sync::{Mutex, MutexGuard};

use pyo3::exceptions::{PyKeyError, PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use swarmsim_core::campaign::{
    CampaignError, CampaignPlan, CampaignRun, OpenCampaign, load_campaign, merge_results,
    open_campaign, plan_campaign,
};

use crate::errors::{ScenarioError, scenario_error, without_panic};
use crate::json_value::to_python;
use crate::py_simulation::PySimulation;
use crate::python_world::python_plugins;

/// A campaign error as the Python exception of its cause.
fn campaign_error(error: CampaignError) -> PyErr {
    match error {
        CampaignError::File(e) => scenario_error(&e),
        e @ CampaignError::Point { .. } => ScenarioError::new_err(e.to_string()),
        CampaignError::Argument(m) => PyValueError::new_err(m),
        CampaignError::Io(m) => PyOSError::new_err(m.replace("--force", "force=True")),
    }
}

/// A campaign opened for its runs: planned (every design point validated), its
/// directory locked against sweeps until ``close()`` (or the end of a ``with`` block),
/// its manifest written. Step each pending run with ``simulation(run)``, then
/// ``merge()`` writes ``results.csv`` as ``swarmsim sweep merge`` does.
#[pyclass(module = "swarmsim", name = "Campaign", frozen)]
pub struct PyCampaign {
    plan: CampaignPlan,
    out: PathBuf,
    open: Mutex<Option<OpenCampaign>>,
}

/// One run of a [`PyCampaign`].
#[pyclass(module = "swarmsim", name = "CampaignRun", frozen)]
pub struct PyCampaignRun {
    run: CampaignRun,
    values: Vec<(String, toml::Value)>,
}

impl PyCampaign {
    /// The open campaign, or an error once it was closed.
    fn opened(&self) -> PyResult<MutexGuard<'_, Option<OpenCampaign>>> {
        let guard = self.open.lock().unwrap_or_else(|p| p.into_inner());
        if guard.is_none() {
            return Err(PyRuntimeError::new_err(format!(
                "the campaign in {} is closed; open a new swarmsim.Campaign to run more",
                self.out.display()
            )));
        }
        Ok(guard)
    }

    /// Every run of the design (in index order), with its axis values.
    fn all_runs(&self) -> PyResult<Vec<PyCampaignRun>> {
        let guard = self.opened()?;
        let open = guard.as_ref().expect("checked by opened()");
        Ok(open
            .selected
            .iter()
            .map(|spec| PyCampaignRun {
                run: CampaignRun::of(&self.plan, spec, &open.runs),
                values: self
                    .plan
                    .campaign
                    .axes
                    .iter()
                    .map(|a| a.key.clone())
                    .zip(self.plan.points[spec.point].values.iter().cloned())
                    .collect(),
            })
            .collect())
    }
}

#[pymethods]
impl PyCampaign {
    /// Opens the campaign file `campaign` into the directory `out`, as ``swarmsim sweep
    /// CAMPAIGN --out OUT`` does before its first run: every design point is checked,
    /// a directory holding another campaign is refused (unless `force`), and a sweep
    /// already running there is refused, naming its PID.
    #[new]
    #[pyo3(signature = (campaign, out, force=false))]
    fn new(py: Python<'_>, campaign: PathBuf, out: PathBuf, force: bool) -> PyResult<Self> {
        without_panic(|| {
            py.detach(|| {
                let loaded = load_campaign(&campaign).map_err(campaign_error)?;
                let plan =
                    plan_campaign(loaded, &python_plugins(), false).map_err(campaign_error)?;
                let open = open_campaign(&plan, &out, None, force).map_err(campaign_error)?;
                Ok(Self {
                    plan,
                    out,
                    open: Mutex::new(Some(open)),
                })
            })
        })
    }

    /// The campaign directory.
    #[getter]
    fn directory(&self) -> PathBuf {
        self.out.clone()
    }

    /// Every run of the design, in index order.
    #[getter]
    fn runs(&self) -> PyResult<Vec<PyCampaignRun>> {
        self.all_runs()
    }

    /// The runs not complete now (no ``run.json`` saying completed with this run's
    /// scenario, or no summary), in index order: a run recorded as failed is pending
    /// again, as ``swarmsim sweep`` redoes it.
    fn pending(&self) -> PyResult<Vec<PyCampaignRun>> {
        Ok(self
            .all_runs()?
            .into_iter()
            .filter(|r| !r.run.is_complete())
            .collect())
    }

    /// A ``swarmsim.Simulation`` of `run` (a ``CampaignRun`` or its id) writing the
    /// run's directory under ``runs/`` as it steps, replacing what is there. Its end
    /// writes ``summary.json`` and ``run.json``: ``finish()`` at the scenario's end (or
    /// where a stage stops it) completes the run; ``finish()`` before that, an exception
    /// in a ``with`` block or releasing the simulation unfinished records the run as
    /// failed, with the reason in ``run.json``, and the next ``pending()`` lists it.
    #[pyo3(signature = (run, threads=None))]
    fn simulation(
        &self,
        py: Python<'_>,
        run: &Bound<'_, PyAny>,
        threads: Option<usize>,
    ) -> PyResult<PySimulation> {
        let id: String = match run.cast::<PyCampaignRun>() {
            Ok(r) => r.get().run.id.clone(),
            Err(_) => run.extract().map_err(|_| {
                PyValueError::new_err("run must be a swarmsim.CampaignRun or a run id string")
            })?,
        };
        let guard = self.opened()?;
        let open = guard.as_ref().expect("checked by opened()");
        let spec = open
            .selected
            .iter()
            .find(|s| self.plan.run_id(s.index) == id)
            .ok_or_else(|| {
                PyKeyError::new_err(format!(
                    "the campaign in {} has no run {id}",
                    self.out.display()
                ))
            })?;
        let run = CampaignRun::of(&self.plan, spec, &open.runs);
        let scenario = match run.scenario(&self.plan) {
            Ok(scenario) => scenario,
            Err(e) => {
                run.record_failure(&e.to_string())
                    .map_err(PyOSError::new_err)?;
                return Err(scenario_error(&e));
            }
        };
        PySimulation::campaign_run(py, &scenario, &run, threads)
    }

    /// Merges the runs into ``results.csv`` as ``swarmsim sweep merge`` does; returns
    /// what it found: ``path``, ``rows``, ``failed``, ``missing``, ``stale``,
    /// ``duplicates`` and ``whole`` (every run there once, from the design's spec).
    fn merge<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let report = py
            .detach(|| merge_results(&self.out).map_err(|e| e.to_string()))
            .map_err(PyOSError::new_err)?;
        let dict = PyDict::new(py);
        dict.set_item("path", report.path.clone())?;
        dict.set_item("rows", report.rows)?;
        dict.set_item("failed", report.failed)?;
        dict.set_item("missing", report.missing.clone())?;
        dict.set_item("stale", report.stale.clone())?;
        dict.set_item("duplicates", report.duplicates.clone())?;
        dict.set_item("whole", report.is_whole())?;
        Ok(dict)
    }

    /// Releases the campaign directory's lock; the campaign runs no more.
    fn close(&self) {
        self.open.lock().unwrap_or_else(|p| p.into_inner()).take();
    }

    fn __enter__(slf: Py<Self>) -> Py<Self> {
        slf
    }

    /// Leaving a ``with`` block closes the campaign; an exception propagates.
    #[pyo3(signature = (exc_type=None, exc=None, traceback=None))]
    fn __exit__(
        &self,
        exc_type: Option<&Bound<'_, PyAny>>,
        exc: Option<&Bound<'_, PyAny>>,
        traceback: Option<&Bound<'_, PyAny>>,
    ) -> bool {
        let _ = (exc_type, exc, traceback);
        self.close();
        false
    }
}

#[pymethods]
impl PyCampaignRun {
    /// The run id (``r00042``), its directory's name under ``runs/``.
    #[getter]
    fn id(&self) -> String {
        self.run.id.clone()
    }

    /// The run's index in the design.
    #[getter]
    fn index(&self) -> u64 {
        self.run.spec.index
    }

    /// The replicate, from 0.
    #[getter]
    fn replicate(&self) -> u64 {
        self.run.spec.replicate
    }

    /// The run's scenario seed (derived from the campaign seed and the index).
    #[getter]
    fn seed(&self) -> u64 {
        self.run.spec.seed
    }

    /// The axis values of the run's design point, by axis key.
    #[getter]
    fn values<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let dict = PyDict::new(py);
        for (key, value) in &self.values {
            dict.set_item(key, to_python(py, value)?)?;
        }
        Ok(dict)
    }

    /// The run's resolved scenario text (axis values and seed applied).
    #[getter]
    fn scenario(&self) -> String {
        self.run.text.clone()
    }

    /// The directory the run ends up in.
    #[getter]
    fn directory(&self) -> PathBuf {
        self.run.dir.clone()
    }

    /// Whether the run is complete now (``run.json`` says completed with this scenario).
    #[getter]
    fn complete(&self) -> bool {
        self.run.is_complete()
    }

    fn __repr__(&self) -> String {
        format!(
            "CampaignRun(id={:?}, seed={}, values={:?})",
            self.run.id,
            self.run.spec.seed,
            self.values
                .iter()
                .map(|(k, v)| format!("{k}={v}"))
                .collect::<Vec<_>>()
        )
    }
}
