//! `[simulation]`: the time step, the run's length in steps, substeps, contact-polygon
//! tolerance and the trap window.

use crate::scenario::scenario_error::ScenarioError;
use crate::scenario::schema::SimulationSection;

use super::checker::Checker;

/// More steps than any run could finish; a larger count means a mistyped `dt` or
/// `duration`.
const MAX_STEPS: f64 = 1e12;

/// The `[simulation]` values the rest of the loader needs, checked.
pub(super) struct SimulationTiming {
    /// Time step (s).
    pub(super) dt: f64,
    /// Steps of the whole run.
    pub(super) steps: u64,
    /// Largest distance of a contact polygon from its true shape (m).
    pub(super) collider_tolerance: f64,
}

impl Checker<'_> {
    /// Checks every `[simulation]` key.
    pub(super) fn simulation(
        &self,
        sim: &SimulationSection,
    ) -> Result<SimulationTiming, ScenarioError> {
        let dt = self.positive("simulation.dt", sim.dt)?;
        let duration = self.positive("simulation.duration", sim.duration)?;
        if sim.record_every == 0 {
            return Err(self.error("simulation.record_every", 0, "must be at least 1"));
        }
        let collider_tolerance =
            self.length("simulation.collider_tolerance", sim.collider_tolerance)?;
        if collider_tolerance > 1e-3 {
            return Err(self.error(
                "simulation.collider_tolerance",
                collider_tolerance,
                "must be at most 0.001 m: contact polygons may not stand further than 1 mm from the true shape",
            ));
        }
        if sim.substeps == 0 || sim.substeps > 64 {
            return Err(self.error(
                "simulation.substeps",
                sim.substeps,
                "must be between 1 and 64",
            ));
        }
        self.positive("simulation.trap_time", sim.trap_time)?;
        if let Some(s) = sim.trap_speed {
            self.positive("simulation.trap_speed", s)?;
        }
        Ok(SimulationTiming {
            dt,
            steps: self.step_count(dt, duration)?,
            collider_tolerance,
        })
    }

    /// The number of steps of `dt` in `duration`: at least one, at most [`MAX_STEPS`].
    fn step_count(&self, dt: f64, duration: f64) -> Result<u64, ScenarioError> {
        if dt > duration {
            return Err(self.error(
                "simulation.dt",
                dt,
                &format!("is longer than the whole run (`simulation.duration` = {duration:?} s): the run would have no step"),
            ));
        }
        let steps = (duration / dt).round();
        if steps < 1.0 {
            return Err(self.error(
                "simulation.duration",
                duration,
                "is shorter than one time step",
            ));
        }
        if steps > MAX_STEPS {
            return Err(self.error(
                "simulation.duration",
                duration,
                &format!(
                    "needs {steps:e} steps of dt = {dt:?} s; at most {MAX_STEPS:e} are allowed"
                ),
            ));
        }
        Ok(steps as u64)
    }
}
