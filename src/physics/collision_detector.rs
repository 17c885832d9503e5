//! Turns rapier's contact events into collisions: pairs whose manifold reaches
//! distance <= 0, counted once when the contact starts.

use std::collections::BTreeMap;

use bevy_ecs::prelude::Resource;
use rapier2d_f64::prelude::{ColliderHandle, CollisionEvent};

use super::physics_world::{ColliderOwner, ContactSample, PhysicsWorld};

/// A pair the engine reports as near (inside the prediction distance).
#[derive(Clone, Copy, Debug)]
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
/// tracked pair's deepest manifold point goes from distance > 0 to distance <= 0.
#[derive(Resource, Default)]
pub struct CollisionDetector {
    near: BTreeMap<(ColliderOwner, ColliderOwner), NearPair>,
}

impl CollisionDetector {
    /// Applies this step's events, then returns the collisions that started, in owner
    /// order (deterministic).
    pub fn update(&mut self, physics: &PhysicsWorld, events: &[CollisionEvent]) -> Vec<CollisionStart> {
        for event in events {
            let (a, b) = (event.collider1(), event.collider2());
            let (Some(oa), Some(ob)) = (physics.owner(a), physics.owner(b)) else {
                continue;
            };
            let key = if oa <= ob { (oa, ob) } else { (ob, oa) };
            if event.started() {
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
            let contact = physics.deepest_contact(pair.a, pair.b);
            let touching = contact.is_some_and(|c| c.depth >= 0.0);
            if touching && !pair.touching {
                started.push(CollisionStart {
                    owners: *owners,
                    contact: contact.expect("touching implies a contact"),
                });
            }
            pair.touching = touching;
        }
        started
    }

    /// Pairs currently inside the prediction distance.
    pub fn near_pairs(&self) -> usize {
        self.near.len()
    }
}
