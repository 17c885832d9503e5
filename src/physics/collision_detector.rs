//! Turns rapier's contact events into collisions: pairs whose manifold reaches
//! distance <= 0, counted once when the contact starts.

use std::collections::BTreeMap;

use bevy_ecs::prelude::Resource;
use rapier2d_f64::prelude::{ColliderHandle, CollisionEvent};
use swarmsim_api::ContactThresholds;

use super::collider_owner::ColliderOwner;
use super::contact_events::ContactSample;
use super::physics_world::PhysicsWorld;

/// A pair the engine reports as near (inside the prediction distance).
#[derive(Clone, Copy, Debug, serde::Serialize, serde::Deserialize)]
struct NearPair {
    a: ColliderHandle,
    b: ColliderHandle,
    touching: bool,
}

/// A collision that began: who, where, how deep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CollisionStart {
    /// The pair, lower owner first.
    pub owners: (ColliderOwner, ColliderOwner),
    /// The deepest manifold point.
    pub contact: ContactSample,
}

/// Tracks near pairs between `Started` and `Stopped` events, and checks their manifolds
/// each step.
///
/// rapier raises `Started` as soon as two colliders come within the prediction distance
/// (0.02 m by default); that is a near-miss, not a collision. A collision starts when a
/// tracked pair touches: its deepest manifold point reaches distance <= 0 (within
/// [`ContactThresholds::TOUCH`]), or the solver applies a normal impulse. The second
/// case is rapier's speculative contact: it stops a body that would penetrate within the
/// step a hair short of the surface (5e-7 m seen for a 0.5 m/s impact), so the
/// distance alone never reaches zero, yet the contact force is real; a near-miss gets
/// no impulse. The collision lasts until the pair separates by more than the release
/// distance with no impulse.
#[derive(Resource, serde::Serialize, serde::Deserialize)]
pub struct CollisionDetector {
    thresholds: ContactThresholds,
    near: BTreeMap<(ColliderOwner, ColliderOwner), NearPair>,
    proximity_events: u64,
}

impl CollisionDetector {
    /// A detector with the given thresholds.
    pub fn new(thresholds: ContactThresholds) -> Self {
        Self {
            thresholds,
            near: BTreeMap::new(),
            proximity_events: 0,
        }
    }

    /// Applies this step's events, then returns the collisions that started, in owner
    /// order (deterministic).
    pub fn update(
        &mut self,
        physics: &PhysicsWorld,
        events: &[CollisionEvent],
    ) -> Vec<CollisionStart> {
        // A robot leaves the engine only far from every collider, so its pairs are over;
        // forget any still tracked, since the engine drops them with the disabled body.
        let released = physics.released_robots();
        if !released.is_empty() {
            self.near.retain(|(a, b), _| {
                let gone = |o: &ColliderOwner| matches!(o, ColliderOwner::Robot(id) if released.binary_search(id).is_ok());
                !gone(a) && !gone(b)
            });
        }
        for event in events {
            let (a, b) = (event.collider1(), event.collider2());
            let (Some(oa), Some(ob)) = (physics.owner(a), physics.owner(b)) else {
                continue;
            };
            let key = if oa <= ob { (oa, ob) } else { (ob, oa) };
            if event.started() {
                self.proximity_events += 1;
                self.near.entry(key).or_insert(NearPair {
                    a,
                    b,
                    touching: false,
                });
            } else {
                self.near.remove(&key);
            }
        }
        let mut started = Vec::new();
        for (owners, pair) in &mut self.near {
            let deepest = physics.deepest_point(pair.a, pair.b);
            let distance = deepest.map_or(f64::INFINITY, |c| -c.depth);
            let pushed = deepest.is_some_and(|c| c.impulse > 0.0);
            if !pair.touching && (distance <= ContactThresholds::TOUCH || pushed) {
                pair.touching = true;
                let deepest = deepest.expect("a finite distance comes from a contact");
                let mut contact = physics.contact_sample(deepest);
                contact.depth = contact.depth.max(0.0);
                started.push(CollisionStart {
                    owners: *owners,
                    contact,
                });
            } else if pair.touching && distance > self.thresholds.release && !pushed {
                pair.touching = false;
            }
        }
        started
    }

    /// How many times the engine reported a pair coming within its prediction distance:
    /// every collision starts as one, most are near-misses.
    pub fn proximity_events(&self) -> u64 {
        self.proximity_events
    }

    /// Pairs currently inside the prediction distance.
    pub fn near_pairs(&self) -> usize {
        self.near.len()
    }
}
