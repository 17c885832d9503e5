//! `swarmsim.Simulation`: a scenario stepped from Python, with its state as numpy arrays.

use bevy_ecs::message::{MessageCursor, Messages};
use bevy_ecs::prelude::{Entity, World};
use numpy::ndarray::{Array1, Array2};
use numpy::{PyArray1, PyArray2, PyReadonlyArray2, PyUntypedArrayMethods};
use std::path::PathBuf;
use std::sync::{Mutex, MutexGuard, TryLockError};
use std::time::Instant;

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use swarmsim_api::{
    CollisionStarted, DVec2, DesiredVelocity, Kinematics, KinematicsModel, Percept, RobotDisk,
    RobotModel, SimClock, step_time,
};
use swarmsim_core::campaign::CampaignRun;
use swarmsim_core::control::PaperControl;
use swarmsim_core::goals::{assign_goals, goal_of, has_arrived};
use swarmsim_core::record::EventLog;
use swarmsim_core::scenario::Scenario;
use swarmsim_core::scenario::numeric_limits::{
    MAX_COORDINATE, MAX_FORCE, MAX_SPEED, readable_number,
};
use swarmsim_core::sim::{Simulation, SimulationOptions};

use crate::errors::{sim_error, stopped_error, without_panic};
use crate::external_control::{EXTERNAL, ExternalForces};
use crate::json_value::to_python;
use crate::observation_layout::{Frame, ObservationLayout, beams_observed, in_world_axes};
use crate::obstacle_geometry::{ContactPolygons, obstacles_list};
use crate::python_planner::PlannedVelocities;
use crate::python_world::{headings_of, hold_wheel_speeds, python_plugins, robots_by_id};
use crate::robot_groups::RobotGroupTable;
use crate::run_recording::{RunRecording, SIGINT};
use crate::scenario_input::load;
use crate::thread_count::pool_with;

/// The scenario values a Python controller needs.
#[derive(Clone, Copy, Debug)]
struct ControllerValues {
    dt: f64,
    k: f64,
    k_r: f64,
    p: f64,
    v_des: DVec2,
    mass: f64,
    radius: f64,
    sensing_range: f64,
}

/// A simulation of one scenario, stepped from Python.
///
/// Frozen, with its state behind a lock: a call that releases the GIL (``step``) holds
/// the lock, and a call from another thread meanwhile gets a clear error naming the
/// object instead of PyO3's bare "Already borrowed".
#[pyclass(module = "swarmsim", name = "Simulation", frozen)]
pub struct PySimulation {
    state: Mutex<SimState>,
}

/// The state of one [`PySimulation`].
struct SimState {
    sim: Simulation,
    /// Robot entities by robot id.
    entities: Vec<Entity>,
    cursor: MessageCursor<CollisionStarted>,
    events: Vec<CollisionStarted>,
    external: bool,
    values: ControllerValues,
    /// Each robot's desired velocity as the scenario set it, by id, given back when a
    /// Python plan is cleared (robots with goals get theirs from the goal stage).
    scenario_v_des: Vec<DVec2>,
    /// The scenario's robot group names, by group index (`[robot]`'s first).
    group_names: Vec<String>,
    /// Each robot's group index, by id; -1 for a robot a plugin added.
    group_of: Vec<i64>,
    /// The run directory being written (`out=`), if any.
    recording: Option<RunRecording>,
    /// The obstacles' contact polygons, once `obstacles` has been read.
    contact_polygons: Option<ContactPolygons>,
}

impl Drop for SimState {
    /// A run directory not finished is kept as `<out>.incomplete` without a summary, as
    /// for a run that failed: nothing unfinished poses as a result.
    fn drop(&mut self) {
        if let Some(mut recording) = self.recording.take() {
            let reason =
                "the swarmsim.Simulation writing it was released before finish() was called";
            if let Some(kept) = recording.abandon(&mut self.sim, reason) {
                note(&format!("{reason}; {kept}"));
            }
        }
    }
}

impl PySimulation {
    /// A simulation of campaign run `run` (whose `scenario` the campaign validated),
    /// with `threads` worker threads, writing the run's directory under the campaign's
    /// `runs/` as it steps.
    pub fn campaign_run(
        py: Python<'_>,
        scenario: &Scenario,
        run: &CampaignRun,
        threads: Option<usize>,
    ) -> PyResult<Self> {
        let threads = pool_with(threads)?;
        let state =
            py.detach(|| without_panic(|| SimState::build_campaign_run(scenario, run, threads)))?;
        Ok(Self {
            state: Mutex::new(state),
        })
    }

    /// The state, or an error when another thread's call holds it.
    fn lock(&self) -> PyResult<MutexGuard<'_, SimState>> {
        match self.state.try_lock() {
            Ok(state) => Ok(state),
            // A panic is caught inside every call, so a poisoned lock holds a whole state.
            Err(TryLockError::Poisoned(poisoned)) => Ok(poisoned.into_inner()),
            Err(TryLockError::WouldBlock) => Err(PyRuntimeError::new_err(
                "this swarmsim.Simulation is in use by another thread (a call such as step() \
                 is running with the GIL released); use one Simulation per thread, or wait \
                 for that call to return",
            )),
        }
    }
}

impl SimState {
    fn world(&self) -> &World {
        self.sim.world()
    }

    fn step_count(&self) -> u64 {
        self.world().resource::<SimClock>().step
    }

    /// One value per robot, in id order.
    fn per_robot<T>(&self, f: impl Fn(&World, Entity) -> T) -> Vec<T> {
        let world = self.world();
        self.entities.iter().map(|&e| f(world, e)).collect()
    }

    /// An `(N, 2)` array of one vector per robot.
    fn vectors<'py>(
        &self,
        py: Python<'py>,
        f: impl Fn(&World, Entity) -> DVec2,
    ) -> Bound<'py, PyArray2<f64>> {
        let flat: Vec<f64> = self
            .per_robot(f)
            .into_iter()
            .flat_map(|v| [v.x, v.y])
            .collect();
        let array =
            Array2::from_shape_vec((self.entities.len(), 2), flat).expect("two numbers per robot");
        PyArray2::from_owned_array(py, array)
    }

    /// Makes the percepts describe the current state: the next step's `Sense` stage runs
    /// now (noise and delay included, as the controllers will read them), and that step
    /// then skips it, so the records stay those of `swarmsim run`.
    fn ensure_sensed(&mut self, py: Python<'_>) -> PyResult<()> {
        let sim = &mut self.sim;
        py.detach(|| without_panic(|| sim.sense_ahead().map_err(sim_error)))
    }

    fn build(scenario: &Scenario) -> Result<Self, swarmsim_core::sim::SimError> {
        let sim = Simulation::new(scenario, &python_plugins(), SimulationOptions::default())?;
        Ok(Self::around(sim, scenario, None))
    }

    /// A simulation that writes the run directory `out` as it steps.
    fn build_recording(
        scenario: &Scenario,
        out: PathBuf,
        force: bool,
        threads: usize,
    ) -> PyResult<Self> {
        let (recording, sim) =
            RunRecording::open(scenario, &python_plugins(), out, force, Some(threads))?;
        Ok(Self::around(sim, scenario, Some(recording)))
    }

    /// A simulation of campaign run `run`, writing its directory as `swarmsim sweep`
    /// would.
    fn build_campaign_run(
        scenario: &Scenario,
        run: &CampaignRun,
        threads: usize,
    ) -> PyResult<Self> {
        let (recording, sim) =
            RunRecording::open_campaign_run(scenario, &python_plugins(), run, Some(threads))?;
        Ok(Self::around(sim, scenario, Some(recording)))
    }

    /// The state around a built simulation.
    fn around(mut sim: Simulation, scenario: &Scenario, recording: Option<RunRecording>) -> Self {
        let entities = robots_by_id(sim.world_mut());
        let world = sim.world();
        let c = scenario.controller;
        let scenario_v_des = entities
            .iter()
            .map(|&e| world.get::<DesiredVelocity>(e).map_or(c.v_des, |v| v.0))
            .collect();
        let groups = RobotGroupTable::of(world, &entities);
        Self {
            recording,
            contact_polygons: None,
            scenario_v_des,
            group_names: groups.names,
            group_of: groups.group_of,
            external: world.get_resource::<ExternalForces>().is_some(),
            entities,
            cursor: MessageCursor::default(),
            events: Vec::new(),
            values: ControllerValues {
                dt: scenario.dt,
                k: c.k,
                k_r: c.k_r,
                p: c.p,
                v_des: c.v_des,
                mass: scenario.robot_mass,
                radius: scenario.robot_radius,
                sensing_range: scenario.sensing_range,
            },
            sim,
        }
    }

    /// Steps `n` times, keeping every collision that starts. A run writing a directory
    /// stops where `swarmsim run` would (a stage asked it to: every goal reached), and
    /// adds the time spent to its summary's `wall_time_s`; returns the steps run.
    fn run_steps(&mut self, n: u64) -> PyResult<u64> {
        // Only a run directory's summary reports the stepping time.
        let start = self.recording.is_some().then(Instant::now);
        let mut done = 0;
        while done < n {
            if self.recording.is_some() && self.sim.ended() {
                break;
            }
            // The run loop's own step (no checkpoint is due: none are written from here).
            if let Err(failure) = self.sim.advance(|| 0.0) {
                return Err(self.stopped(failure));
            }
            done += 1;
            // Messages live for two steps: read them after every one.
            let messages = self.sim.world().resource::<Messages<CollisionStarted>>();
            self.events.extend(self.cursor.read(messages).copied());
        }
        if let Some(start) = start {
            self.sim.add_wall_time(start.elapsed().as_secs_f64());
        }
        Ok(done)
    }

    /// The error of a step that failed; a run directory being written is kept as
    /// `<out>.incomplete` without a summary, as `swarmsim run` keeps it, and the message
    /// says where.
    fn stopped(&mut self, failure: swarmsim_core::sim::SimError) -> PyErr {
        match self.recording.as_mut() {
            Some(recording) if recording.is_open() => {
                match recording.abandon(&mut self.sim, &failure.to_string()) {
                    Some(kept) => stopped_error(failure, &kept),
                    None => sim_error(failure),
                }
            }
            _ => sim_error(failure),
        }
    }

    /// An error when the run directory being written has been finished (or given up):
    /// the simulation behind it has observed its final state.
    fn check_open(&self, call: &str) -> PyResult<()> {
        match &self.recording {
            Some(recording) if !recording.is_open() => Err(recording.closed_error(call)),
            _ => Ok(()),
        }
    }
}

#[pymethods]
impl PySimulation {
    /// Builds a simulation of `scenario` (a path or TOML text), with `overrides`
    /// (dotted keys such as ``{"controller.p": 0.3}``) set before validation and
    /// `threads` worker threads (the pool is sized once per process). With `out`, it
    /// writes that run directory as it steps, as ``swarmsim run --out OUT`` does
    /// (refusing a non-empty one unless `force`); ``finish()`` ends the run.
    #[new]
    #[pyo3(signature = (scenario, overrides=None, threads=None, out=None, force=false))]
    fn new(
        py: Python<'_>,
        scenario: &Bound<'_, PyAny>,
        overrides: Option<&Bound<'_, PyDict>>,
        threads: Option<usize>,
        out: Option<PathBuf>,
        force: bool,
    ) -> PyResult<Self> {
        without_panic(|| {
            let scenario = load(scenario, overrides)?;
            let threads = pool_with(threads)?;
            let state = py.detach(|| {
                without_panic(|| match out {
                    None => SimState::build(&scenario).map_err(sim_error),
                    Some(out) => SimState::build_recording(&scenario, out, force, threads),
                })
            })?;
            Ok(Self {
                state: Mutex::new(state),
            })
        })
    }

    /// Advances `n` steps (default 1) with the GIL released and returns the steps run.
    /// Forces set with `set_forces` are held for all `n` steps. Signals are checked
    /// between steps, so Ctrl-C raises `KeyboardInterrupt` with the state at a step
    /// boundary. A run writing a directory stops early where ``swarmsim run`` does
    /// (every goal reached, when the scenario stops there): fewer than `n` steps.
    #[pyo3(signature = (n=1))]
    fn step(&self, py: Python<'_>, n: u64) -> PyResult<u64> {
        let mut this = self.lock()?;
        this.check_open("step()")?;
        let done = this.step_count();
        let total = this.sim.steps();
        if n > total - done.min(total) {
            return Err(PyValueError::new_err(format!(
                "cannot step {n} times: the scenario lasts {total} steps and {done} have run \
                 (override `simulation.duration` for a longer run)"
            )));
        }
        let state = &mut *this;
        let mut ran = 0;
        for _ in 0..n {
            py.check_signals()?;
            let stepped = py.detach(|| without_panic(|| state.run_steps(1)))?;
            ran += stepped;
            if stepped == 0 {
                break;
            }
        }
        Ok(ran)
    }

    /// Ends the run directory given as `out`, as ``swarmsim run`` ends a run: the final
    /// state is observed (the last trajectory rows), ``summary.json`` is written (with
    /// the run's warnings and ``[expect]`` outcomes) and the directory moves from its
    /// staging place to `out`; returns the summary as a dict. Before the scenario's end
    /// (and before every goal is reached, where the scenario stops there) the run is
    /// ``"interrupted"`` and goes to ``<out>.interrupted``, as a stopped command-line run.
    /// The simulation steps no further afterwards.
    fn finish<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.finish_with(py, None)
    }

    /// Where the run directory went once finished (`out`, or ``<out>.interrupted``);
    /// ``None`` before, and for a simulation that writes none.
    #[getter]
    fn run_directory(&self) -> PyResult<Option<PathBuf>> {
        let this = self.lock()?;
        Ok(this.recording.as_ref().and_then(RunRecording::finished_in))
    }

    fn __enter__(slf: Py<Self>) -> Py<Self> {
        slf
    }

    /// Leaving a ``with`` block finishes the run directory: normally with ``finish()``;
    /// on ``KeyboardInterrupt`` as an interrupted run (``interrupted_by`` is SIGINT, as
    /// for Ctrl-C on the command line); on any other exception the records are closed
    /// and kept as ``<out>.incomplete`` with ``incomplete.txt`` naming the exception and
    /// no summary. The exception propagates.
    #[pyo3(signature = (exc_type=None, exc=None, traceback=None))]
    fn __exit__(
        &self,
        py: Python<'_>,
        exc_type: Option<&Bound<'_, PyAny>>,
        exc: Option<&Bound<'_, PyAny>>,
        traceback: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<bool> {
        let _ = traceback;
        let Some(exc_type) = exc_type.filter(|t| !t.is_none()) else {
            if self
                .lock()?
                .recording
                .as_ref()
                .is_some_and(RunRecording::is_open)
            {
                self.finish_with(py, None)?;
            }
            return Ok(false);
        };
        let interrupt = py.get_type::<pyo3::exceptions::PyKeyboardInterrupt>();
        if exc_type.is(&interrupt) {
            if self
                .lock()?
                .recording
                .as_ref()
                .is_some_and(RunRecording::is_open)
            {
                self.finish_with(py, Some(SIGINT))?;
            }
            return Ok(false);
        }
        let mut guard = self.lock()?;
        let this = &mut *guard;
        if let Some(recording) = this.recording.as_mut() {
            let name = exc_type
                .getattr("__name__")
                .map_or_else(|_| "an exception".to_string(), |n| n.to_string());
            let text = exc.map(|e| e.to_string()).unwrap_or_default();
            let reason = format!("the Python code stepping the run raised {name}: {text}");
            if let Some(kept) = recording.abandon(&mut this.sim, &reason) {
                note(&format!("{reason}; {kept}"));
            }
        }
        Ok(false)
    }

    /// Simulation time (s).
    #[getter]
    fn time(&self) -> PyResult<f64> {
        let this = self.lock()?;
        Ok(step_time(this.step_count(), this.values.dt))
    }

    /// Steps run so far.
    #[getter]
    fn steps(&self) -> PyResult<u64> {
        let this = self.lock()?;
        Ok(this.step_count())
    }

    /// Steps in the scenario's whole duration.
    #[getter]
    fn total_steps(&self) -> PyResult<u64> {
        let this = self.lock()?;
        Ok(this.sim.steps())
    }

    /// Time step (s).
    #[getter]
    fn dt(&self) -> PyResult<f64> {
        let this = self.lock()?;
        Ok(this.values.dt)
    }

    /// Number of robots.
    #[getter]
    fn robots(&self) -> PyResult<usize> {
        let this = self.lock()?;
        Ok(this.entities.len())
    }

    /// Robot centres (m), shape (N, 2), float64, row i for robot i.
    #[getter]
    fn positions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let this = self.lock()?;
        Ok(this.vectors(py, |w, e| kinematics(w, e).position))
    }

    /// Each robot's radius (m), shape (N,), float64: its group's (robots of several
    /// sizes each have their own).
    #[getter]
    fn radii<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let this = self.lock()?;
        let radii: Array1<f64> = this
            .per_robot(|w, e| {
                w.get::<RobotDisk>(e)
                    .map_or(this.values.radius, |d| d.radius)
            })
            .into();
        Ok(PyArray1::from_owned_array(py, radii))
    }

    /// The scenario's robot group names, by group index; ``group_ids`` indexes it.
    #[getter]
    fn groups(&self) -> PyResult<Vec<String>> {
        Ok(self.lock()?.group_names.clone())
    }

    /// Each robot's group index into ``groups``, shape (N,), int64; -1 for a robot a
    /// plugin added.
    #[getter]
    fn group_ids<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<i64>>> {
        let this = self.lock()?;
        Ok(PyArray1::from_owned_array(
            py,
            Array1::from(this.group_of.clone()),
        ))
    }

    /// Robot velocities (m/s), shape (N, 2), float64.
    #[getter]
    fn velocities<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let this = self.lock()?;
        Ok(this.vectors(py, |w, e| kinematics(w, e).velocity))
    }

    /// The closest sensed obstacle of each robot in the current state: ``gap`` (N,)
    /// (m, NaN when none is sensed), ``collision_vector`` (N, 2) (NaN when none) and
    /// ``obstacle`` (N,) int64 (-1 when none).
    #[getter]
    fn percepts<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let mut this = self.lock()?;
        this.ensure_sensed(py)?;
        let closest = this.per_robot(|w, e| {
            percept(w, e).closest_obstacle().map(|c| {
                let index = match c.source {
                    swarmsim_api::ContactSource::Obstacle(i) => i64::from(i),
                    swarmsim_api::ContactSource::Robot(_) => -1,
                };
                (c.gap, c.collision_vector, index)
            })
        });
        let gap: Array1<f64> = closest
            .iter()
            .map(|c| c.map_or(f64::NAN, |c| c.0))
            .collect();
        let obstacle: Array1<i64> = closest.iter().map(|c| c.map_or(-1, |c| c.2)).collect();
        let vector = this.vectors(py, |w, e| {
            percept(w, e)
                .closest_obstacle()
                .map_or(DVec2::NAN, |c| c.collision_vector)
        });
        let dict = PyDict::new(py);
        dict.set_item("gap", PyArray1::from_owned_array(py, gap))?;
        dict.set_item("collision_vector", vector)?;
        dict.set_item("obstacle", PyArray1::from_owned_array(py, obstacle))?;
        Ok(dict)
    }

    /// The paper's repulsive term as a force (N) for each robot in the current state,
    /// ``-m k_R phi'(delta*) e_d*`` for the closest sensed contact (zero when nothing is
    /// sensed); shape (N, 2).
    fn paper_obstacle_force<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let mut this = self.lock()?;
        this.ensure_sensed(py)?;
        let controller = this.world().resource::<PaperControl>().controller;
        let mass = this.world().resource::<RobotModel>().mass;
        Ok(this.vectors(py, |w, e| mass * controller.repulsion(percept(w, e))))
    }

    /// The paper's repulsive term as an acceleration (m/s^2), ``-k_R phi'(delta*) e_d*``,
    /// shape (N, 2): ``mass * (-k * (v - v_des) + a)`` is the built-in law's force with
    /// the same rounding, so a Python controller written this way steps the built-in
    /// trajectories bit for bit.
    fn paper_obstacle_acceleration<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let mut this = self.lock()?;
        this.ensure_sensed(py)?;
        let controller = this.world().resource::<PaperControl>().controller;
        Ok(this.vectors(py, |w, e| controller.repulsion(percept(w, e))))
    }

    /// Every robot's observation in the current state, as the learning environments
    /// build it (one definition, `observation_layout.rs`), shape (N, dim): own velocity,
    /// goal vector, ``k_obstacles`` obstacle slots, ``k_robots`` neighbour slots within
    /// ``robot_range`` (default ``2 radius + sensing_range``) and, with ``rays``, the ray
    /// sensor's beam ranges; in the world's axes, or with ``frame="robot"`` in each
    /// differential-drive robot's (a holonomic robot's are the world's).
    #[pyo3(signature = (k_obstacles=1, k_robots=4, robot_range=None, rays=false, frame="world"))]
    fn observations<'py>(
        &self,
        py: Python<'py>,
        k_obstacles: usize,
        k_robots: usize,
        robot_range: Option<f64>,
        rays: bool,
        frame: &str,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let frame = Frame::parse(frame)?;
        let mut this = self.lock()?;
        this.ensure_sensed(py)?;
        let v = this.values;
        let robot_range = robot_range.unwrap_or(2.0 * v.radius + v.sensing_range);
        if !(robot_range.is_finite() && robot_range >= 0.0) {
            return Err(PyValueError::new_err(format!(
                "robot_range must be a finite number >= 0 (m); got {robot_range}"
            )));
        }
        let rays = beams_observed(this.world(), rays)?;
        let layout = ObservationLayout {
            k_obstacles,
            k_robots,
            rays,
            robot_range,
            frame,
        };
        let (n, dim) = (this.entities.len(), layout.dim());
        let mut out = vec![0.0; n * dim];
        layout.write(this.world(), &this.entities, &mut out);
        let array = Array2::from_shape_vec((n, dim), out).expect("dim numbers per robot");
        Ok(PyArray2::from_owned_array(py, array))
    }

    /// ``vectors`` (N, 2), each given in its robot's axes (``frame="robot"`` of the
    /// observations), in the world's: turned by a differential-drive robot's heading,
    /// unchanged for a holonomic robot.
    fn in_world_axes<'py>(
        &self,
        py: Python<'py>,
        vectors: &Bound<'_, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let this = self.lock()?;
        let n = this.entities.len();
        let given = finite_vectors(vectors, n, "vectors", (f64::MAX, ""))?;
        let headings = headings_of(this.world(), &this.entities);
        let turned: Vec<f64> = in_world_axes(&given, &headings)
            .into_iter()
            .flat_map(|w| [w.x, w.y])
            .collect();
        let array = Array2::from_shape_vec((n, 2), turned).expect("two numbers per robot");
        Ok(PyArray2::from_owned_array(py, array))
    }

    /// Each robot's largest wheel speed (m/s), shape (N,); NaN for a robot that is not
    /// a differential drive.
    #[getter]
    fn max_wheel_speeds<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let this = self.lock()?;
        let speeds: Vec<f64> = this
            .entities
            .iter()
            .map(|&e| match this.world().get::<KinematicsModel>(e) {
                Some(KinematicsModel::DifferentialDrive(d)) => {
                    d.max_wheel_speed.unwrap_or(f64::NAN)
                }
                _ => f64::NAN,
            })
            .collect();
        Ok(PyArray1::from_vec(py, speeds))
    }

    /// Sets every robot's left and right wheel speeds (m/s) from the next step on, a
    /// finite float64 array of shape (N, 2) in place of the hand-point command; the wheel
    /// limits still apply. Every robot must be a differential drive.
    fn set_wheel_speeds(&self, speeds: &Bound<'_, PyAny>) -> PyResult<()> {
        let mut guard = self.lock()?;
        let this = &mut *guard;
        let n = this.entities.len();
        let values = finite_vectors(speeds, n, "wheel speeds", (MAX_SPEED, "m/s"))?;
        for (id, &e) in this.entities.iter().enumerate() {
            let model = this
                .world()
                .get::<KinematicsModel>(e)
                .copied()
                .unwrap_or_default();
            if !model.has_heading() {
                return Err(PyValueError::new_err(format!(
                    "set_wheel_speeds needs every robot to be a differential drive; robot {id} is a {}",
                    model.name()
                )));
            }
        }
        hold_wheel_speeds(this.sim.world_mut(), &this.entities, values);
        Ok(())
    }

    /// Everything each robot senses in the current state, one row per sensed contact
    /// (obstacles, and other robots where the scenario has robots sense each other),
    /// with the paper's collision vector: ``robot``, ``source`` (obstacle index or robot
    /// id), ``is_robot``, ``gap``, ``collision_vector`` (M, 2), and ``offsets`` (N + 1,):
    /// robot i's rows are ``offsets[i]:offsets[i + 1]``.
    #[getter]
    fn contacts<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let mut this = self.lock()?;
        this.ensure_sensed(py)?;
        crate::sensed_contacts::contacts_dict(py, this.world(), &this.entities)
    }

    /// Every obstacle's geometry in index order (the indices of ``percepts`` and
    /// ``contacts``): kind, center, rotation, the shape's parameters and the contact
    /// polygon the engine uses.
    #[getter]
    fn obstacles<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let mut guard = self.lock()?;
        let this = &mut *guard;
        let scenario = this.sim.world().resource::<Scenario>();
        let polygons = this
            .contact_polygons
            .get_or_insert_with(|| py.detach(|| ContactPolygons::of(scenario)));
        obstacles_list(py, scenario, polygons)
    }

    /// Sets the force (N) each robot applies from the next step on, a float64 array of
    /// shape (N, 2). Needs ``[plugins.external]`` in the scenario. Actuator limits
    /// (``max_force``, ``max_speed``) still apply.
    fn set_forces(&self, forces: &Bound<'_, PyAny>) -> PyResult<()> {
        let mut this = self.lock()?;
        let n = this.entities.len();
        if !this.external {
            return Err(PyRuntimeError::new_err(format!(
                "set_forces needs `[plugins.{EXTERNAL}]` in the scenario; without it the paper's controller sets the forces"
            )));
        }
        let values = finite_vectors(forces, n, "forces", (MAX_FORCE, "N"))?;
        this.sim.world_mut().resource_mut::<ExternalForces>().0 = values;
        Ok(())
    }

    /// Each robot's goal (m), shape (N, 2), float64; NaN rows for robots without one.
    #[getter]
    fn goals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let this = self.lock()?;
        Ok(this.vectors(py, |w, e| goal_of(w, e).unwrap_or(DVec2::NAN)))
    }

    /// Each robot's desired velocity (m/s) as the controller last read it (from its
    /// goal, the scenario's ``v_des`` or ``set_desired_velocities``), shape (N, 2).
    #[getter]
    fn desired_velocities<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let this = self.lock()?;
        Ok(this.vectors(py, |w, e| {
            w.get::<DesiredVelocity>(e).map_or(DVec2::NAN, |v| v.0)
        }))
    }

    /// Whether each robot has reached its goal, shape (N,), bool.
    #[getter]
    fn arrived<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<bool>>> {
        let this = self.lock()?;
        let arrived: Array1<bool> = this.per_robot(has_arrived).into_iter().collect();
        Ok(PyArray1::from_owned_array(py, arrived))
    }

    /// Gives every robot one new goal (m), a finite float64 array of shape (N, 2), from
    /// where it is now: waypoints and earlier arrivals are dropped. Needs ``[goals]`` in
    /// the scenario (``v0`` and the radii).
    fn set_goals(&self, goals: &Bound<'_, PyAny>) -> PyResult<()> {
        let mut this = self.lock()?;
        let goals = finite_vectors(goals, this.entities.len(), "goals", (MAX_COORDINATE, "m"))?;
        assign_goals(this.sim.world_mut(), &goals).map_err(PyValueError::new_err)
    }

    /// Sets each robot's desired velocity (m/s) from the next step on, a finite float64
    /// array of shape (N, 2), or ``None`` to hand it back to the scenario (goals or
    /// ``v_des``). The paper's law regulates to it; it overrides goals while set.
    fn set_desired_velocities(&self, velocities: &Bound<'_, PyAny>) -> PyResult<()> {
        let mut guard = self.lock()?;
        let this = &mut *guard;
        let values = if velocities.is_none() {
            None
        } else {
            Some(finite_vectors(
                velocities,
                this.entities.len(),
                "desired velocities",
                (MAX_SPEED, "m/s"),
            )?)
        };
        let world = this.sim.world_mut();
        if values.is_none() {
            for (&entity, &v) in this.entities.iter().zip(&this.scenario_v_des) {
                if goal_of(world, entity).is_none() {
                    world.entity_mut(entity).insert(DesiredVelocity(v));
                }
            }
        }
        world.resource_mut::<PlannedVelocities>().0 = values;
        Ok(())
    }

    /// Collisions counted so far (robot_obstacle, robot_robot, payload_obstacle,
    /// robot_payload), from the engine's contacts.
    #[getter]
    fn collisions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let this = self.lock()?;
        let log = this.world().resource::<EventLog>();
        let dict = PyDict::new(py);
        dict.set_item("robot_obstacle", log.robot_obstacle)?;
        dict.set_item("robot_robot", log.robot_robot)?;
        dict.set_item("payload_obstacle", log.payload_obstacle)?;
        dict.set_item("robot_payload", log.robot_payload)?;
        Ok(dict)
    }

    /// Collisions that started since the last call, as dicts with the columns of
    /// events.csv: t, kind, robot, other, x, y, depth.
    fn events<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let mut this = self.lock()?;
        let list = PyList::empty(py);
        for e in this.events.drain(..) {
            let row = PyDict::new(py);
            row.set_item("t", e.time)?;
            row.set_item("kind", e.kind.name())?;
            row.set_item("robot", e.robot)?;
            row.set_item("other", e.other)?;
            row.set_item("x", e.point.x)?;
            row.set_item("y", e.point.y)?;
            row.set_item("depth", e.depth)?;
            list.append(row)?;
        }
        Ok(list)
    }

    /// The summary of the state reached so far, with the keys of summary.json
    /// (``wall_time_s`` is 0: only ``swarmsim.run`` times a run); ``status`` is
    /// ``"running"`` until the last step has run.
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let mut this = self.lock()?;
        let summary = without_panic(|| Ok(this.sim.summary()))?;
        to_python(py, &summary)
    }

    /// Scenario values a controller needs: dt, k, k_r, p, v_des, mass, radius,
    /// sensing_range.
    #[getter]
    fn parameters<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let this = self.lock()?;
        let v = this.values;
        let dict = PyDict::new(py);
        dict.set_item("dt", v.dt)?;
        dict.set_item("k", v.k)?;
        dict.set_item("k_r", v.k_r)?;
        dict.set_item("p", v.p)?;
        dict.set_item("v_des", (v.v_des.x, v.v_des.y))?;
        dict.set_item("mass", v.mass)?;
        dict.set_item("radius", v.radius)?;
        dict.set_item("sensing_range", v.sensing_range)?;
        Ok(dict)
    }

    fn __repr__(&self) -> String {
        match self.lock() {
            Ok(this) => format!(
                "Simulation(robots={}, steps={}/{}, time={})",
                this.entities.len(),
                this.step_count(),
                this.sim.steps(),
                step_time(this.step_count(), this.values.dt)
            ),
            Err(_) => "Simulation(in use by another thread)".to_string(),
        }
    }
}

impl PySimulation {
    /// [`PySimulation::finish`], with the signal that ended the run, if one did.
    fn finish_with<'py>(
        &self,
        py: Python<'py>,
        signal: Option<i32>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let mut guard = self.lock()?;
        let this = &mut *guard;
        let Some(recording) = this.recording.as_mut() else {
            return Err(PyRuntimeError::new_err(
                "finish() ends a run directory, and this Simulation writes none: give it out=DIR",
            ));
        };
        let sim = &mut this.sim;
        let (summary, _) = py.detach(|| without_panic(|| recording.finish(sim, signal)))?;
        to_python(py, &summary)
    }
}

/// A line on stderr that cannot fail: at interpreter exit stderr may be gone, and
/// `eprintln!` would panic inside a drop.
fn note(line: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stderr(), "{line}");
}

fn kinematics(world: &World, entity: Entity) -> Kinematics {
    *world
        .get::<Kinematics>(entity)
        .expect("robots have Kinematics")
}

fn percept(world: &World, entity: Entity) -> &Percept {
    world.get::<Percept>(entity).expect("robots have a Percept")
}

/// `dtype int64 and shape (3,)` for an array, the type name for anything else.
/// A float64 array of shape (n, 2) as one vector per robot, each component finite and at
/// most `bound.0` (in `bound.1` units) in magnitude; `what` names it in the error.
fn finite_vectors(
    value: &Bound<'_, PyAny>,
    n: usize,
    what: &str,
    bound: (f64, &str),
) -> PyResult<Vec<DVec2>> {
    let expected = || format!("{what} must be a float64 numpy array of shape ({n}, 2)");
    // float32 arrays are widened to float64 (exactly); other dtypes are refused.
    let widened;
    let value = match value.extract::<PyReadonlyArray2<'_, f32>>() {
        Ok(narrow) => {
            widened = PyArray2::from_owned_array(value.py(), narrow.as_array().mapv(f64::from))
                .into_any();
            &widened
        }
        Err(_) => value,
    };
    let array: PyReadonlyArray2<'_, f64> = value.extract().map_err(|_| {
        let got = describe_array(value);
        PyValueError::new_err(format!("{}; got {got}", expected()))
    })?;
    if array.shape() != [n, 2] {
        return Err(PyValueError::new_err(format!(
            "{}; got shape {:?}",
            expected(),
            array.shape()
        )));
    }
    let mut values = Vec::with_capacity(n);
    for (i, row) in array.as_array().rows().into_iter().enumerate() {
        let v = DVec2::new(row[0], row[1]);
        // NaN fails the comparison too.
        if !(v.x.abs() <= bound.0 && v.y.abs() <= bound.0) {
            return Err(PyValueError::new_err(format!(
                "{what} must be finite, each component at most {} {} in magnitude; robot {i} has [{}, {}]",
                readable_number(bound.0),
                bound.1,
                readable_number(v.x),
                readable_number(v.y)
            )));
        }
        values.push(v);
    }
    Ok(values)
}

fn describe_array(value: &Bound<'_, PyAny>) -> String {
    match (value.getattr("dtype"), value.getattr("shape")) {
        (Ok(dtype), Ok(shape)) => format!("dtype {dtype} and shape {shape}"),
        _ => value
            .get_type()
            .name()
            .map_or_else(|_| "an object".to_string(), |n| format!("a {n}")),
    }
}
