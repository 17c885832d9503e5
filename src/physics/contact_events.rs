//! What the engine reports about contacts: the collision events of a step, and the
//! deepest point of a pair's manifolds.

use std::sync::Mutex;

use glam::DVec2;
use rapier2d_f64::prelude::*;

use super::collider_owner::ColliderOwner;
use super::physics_world::PhysicsWorld;

/// Collision events collected during a step (the handler must be `Sync`).
#[derive(Default)]
pub(super) struct EventCollector(pub(super) Mutex<Vec<CollisionEvent>>);

impl EventHandler for EventCollector {
    fn handle_collision_event(
        &self,
        _bodies: &RigidBodySet,
        _colliders: &ColliderSet,
        event: CollisionEvent,
        _pair: Option<&ContactPair>,
    ) {
        self.0.lock().expect("event lock").push(event);
    }

    fn handle_contact_force_event(
        &self,
        _dt: Real,
        _bodies: &RigidBodySet,
        _colliders: &ColliderSet,
        _pair: &ContactPair,
        _magnitude: Real,
    ) {
    }

    fn handle_soft_body_tear_event(&self, _soft_bodies: &SoftBodySet, _event: &SoftBodyTearEvent) {}
}

/// A contact found in a manifold: the world point, the penetration depth, and whether
/// the solver pushed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactSample {
    /// World contact point on the first collider (m).
    pub point: DVec2,
    /// Penetration depth, `-dist` of the deepest manifold point (m); `>= 0` is contact.
    pub depth: f64,
    /// Largest normal impulse the solver applied at any manifold point this step (N s).
    pub impulse: f64,
}

impl PhysicsWorld {
    /// Who owns collider `handle`.
    pub fn owner(&self, handle: ColliderHandle) -> Option<ColliderOwner> {
        self.colliders
            .get(handle)
            .map(|c| ColliderOwner::decode(c.user_data))
    }

    /// The deepest point of the current contact manifolds between two colliders, if the
    /// pair has any manifold point.
    pub fn deepest_contact(&self, a: ColliderHandle, b: ColliderHandle) -> Option<ContactSample> {
        self.deepest_point(a, b).map(|p| self.contact_sample(p))
    }

    /// The deepest manifold point of two colliders, left in the first collider's frame:
    /// the collision detector checks every tracked pair each step, but needs the world
    /// point only of a collision that starts.
    pub(super) fn deepest_point(
        &self,
        a: ColliderHandle,
        b: ColliderHandle,
    ) -> Option<DeepestPoint> {
        deepest_of(self.narrow_phase.contact_pair(a, b)?)
    }

    /// Every contact pair of the engine (its two colliders) with its deepest manifold
    /// point, in the engine's storage order: one pass over the pairs reads them in the
    /// order they lie in memory, where looking each up by its colliders walks the contact
    /// graph.
    pub(super) fn contact_pairs_deepest(
        &self,
    ) -> impl Iterator<Item = (ColliderHandle, ColliderHandle, Option<DeepestPoint>)> + '_ {
        self.narrow_phase
            .contact_pairs()
            .map(|pair| (pair.collider1, pair.collider2, deepest_of(pair)))
    }

    /// Who owns every collider, by collider index (colliders are never removed, so the
    /// indices run from 0 without gaps).
    pub(super) fn collider_owners(&self) -> Vec<(ColliderHandle, ColliderOwner)> {
        self.colliders
            .iter()
            .map(|(handle, collider)| (handle, ColliderOwner::decode(collider.user_data)))
            .collect()
    }

    /// How many colliders the engine holds.
    pub(super) fn collider_count(&self) -> usize {
        self.colliders.len()
    }

    /// The contact of `point`, in world coordinates.
    pub(super) fn contact_sample(&self, point: DeepestPoint) -> ContactSample {
        ContactSample {
            point: self.colliders[point.collider1].position() * point.local_point,
            depth: point.depth,
            impulse: point.impulse,
        }
    }
}

/// The deepest manifold point of `pair`, with the largest normal impulse of any of its
/// points; `None` when it has no manifold point.
fn deepest_of(pair: &ContactPair) -> Option<DeepestPoint> {
    let mut best: Option<DeepestPoint> = None;
    let mut impulse: f64 = 0.0;
    for manifold in pair.manifolds() {
        for point in &manifold.points {
            impulse = impulse.max(point.data.impulse);
            let depth = -point.dist;
            if best.is_none_or(|b| depth > b.depth) {
                best = Some(DeepestPoint {
                    collider1: pair.collider1,
                    local_point: point.local_p1,
                    depth,
                    impulse: 0.0,
                });
            }
        }
    }
    best.map(|b| DeepestPoint { impulse, ..b })
}

/// The deepest manifold point of a pair, in the frame of the pair's first collider.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct DeepestPoint {
    pub(super) collider1: ColliderHandle,
    pub(super) local_point: DVec2,
    /// Penetration depth, as [`ContactSample::depth`] (m).
    pub(super) depth: f64,
    /// Largest normal impulse, as [`ContactSample::impulse`] (N s).
    pub(super) impulse: f64,
}
