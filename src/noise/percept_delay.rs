//! Latency: the controller acts on percepts `k` steps old.

use bevy_ecs::prelude::{Component, Query};
use swarmsim_api::{Percept, for_each_robot};

/// The last `k` percepts of a robot with latency `k > 0`, oldest at `next`.
///
/// Only robots with latency carry it, so a run without latency allocates nothing and
/// does no work. Before `k` percepts have been taken, the line holds copies of the
/// first one (a sensor that has reported once holds that report). It lives on the
/// robot's entity, so a saved world carries it.
#[derive(Component, Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PerceptDelay {
    latency: usize,
    line: Vec<Percept>,
    next: usize,
}

impl PerceptDelay {
    /// An empty delay line of `latency` steps (`latency > 0`).
    pub fn new(latency: usize) -> Self {
        debug_assert!(latency > 0);
        Self {
            latency,
            line: Vec::new(),
            next: 0,
        }
    }

    /// Stores `percept` and replaces it with the one taken `latency` steps ago.
    pub fn delay(&mut self, percept: &mut Percept) {
        if self.line.is_empty() {
            self.line = vec![percept.clone(); self.latency];
        }
        // Swapping keeps every buffer's allocation: no allocation after the first steps.
        std::mem::swap(percept, &mut self.line[self.next]);
        self.next = (self.next + 1) % self.latency;
    }
}

/// Delays every robot's percept by its latency. Runs last in the Sense stage, after
/// the noise, so the controller sees a noisy percept `k` steps old.
pub fn delay_percepts(mut robots: Query<(&mut PerceptDelay, &mut Percept)>) {
    for_each_robot!(robots, |(mut delay, mut percept)| {
        delay.delay(&mut percept);
    });
}
