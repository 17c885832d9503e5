//! Turns rapier's contact events into collisions: pairs whose manifold reaches
//! distance <= 0, counted once when the contact starts.

use std::collections::BTreeMap;

use bevy_ecs::prelude::Resource;
use rapier2d_f64::prelude::{ColliderHandle, CollisionEvent};
use swarmsim_api::ContactThresholds;

use super::collider_owner::ColliderOwner;
use super::contact_events::{ContactSample, DeepestPoint};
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
    /// Each collider's owner by collider index, with the handle it is for; rebuilt from
    /// the engine whenever its collider count changes (colliders are only ever added).
    #[serde(skip)]
    owners: Vec<Option<(ColliderHandle, ColliderOwner)>>,
    /// How many colliders the engine held when `owners` was built.
    #[serde(skip)]
    owned_colliders: usize,
    /// This step's engine pairs that can start or continue a collision, sorted by owners
    /// (kept to reuse its buffer).
    #[serde(skip)]
    close: Vec<ClosePair>,
    /// Scratch space for sorting `close`.
    #[serde(skip)]
    sorting: CloseSort,
}

/// Buffers for sorting close pairs in linear time (kept to reuse them).
#[derive(Default)]
struct CloseSort {
    sorted: Vec<ClosePair>,
    starts: Vec<u32>,
    /// The next free slot of each robot's pairs while they are placed.
    next: Vec<u32>,
}

impl CloseSort {
    /// Sorts `pairs` by rank. Nearly every pair has a robot as its lower owner, so those
    /// are placed by a counting sort on that robot's id and each robot's few pairs then
    /// ordered among themselves; a comparison sort of tens of thousands of pairs a step
    /// would cost more than finding them. The others (a payload and an obstacle) follow,
    /// sorted by comparison.
    fn sort(&mut self, pairs: &mut Vec<ClosePair>) {
        let Some(&first) = pairs.first() else {
            return;
        };
        let robot_of = |c: &ClosePair| match c.owners.0 {
            ColliderOwner::Robot(id) => Some(id as usize),
            ColliderOwner::Payload(_) | ColliderOwner::Obstacle(_) => None,
        };
        let robots = pairs
            .iter()
            .filter_map(robot_of)
            .max()
            .map_or(0, |id| id + 1);
        self.starts.clear();
        self.starts.resize(robots + 1, 0);
        let mut others = 0;
        for pair in pairs.iter() {
            match robot_of(pair) {
                Some(id) => self.starts[id + 1] += 1,
                None => others += 1,
            }
        }
        for id in 0..robots {
            self.starts[id + 1] += self.starts[id];
        }
        let placed = self.starts[robots] as usize;
        self.sorted.clear();
        // Every slot is written below; `first` only fills them until then.
        self.sorted.resize(placed + others, first);
        self.next.clone_from(&self.starts);
        let mut other = placed;
        for pair in pairs.iter() {
            let slot = match robot_of(pair) {
                Some(id) => {
                    let slot = self.next[id] as usize;
                    self.next[id] += 1;
                    slot
                }
                None => {
                    other += 1;
                    other - 1
                }
            };
            self.sorted[slot] = *pair;
        }
        for id in 0..robots {
            let (from, to) = (self.starts[id] as usize, self.starts[id + 1] as usize);
            self.sorted[from..to].sort_unstable_by_key(|c| c.rank);
        }
        self.sorted[placed..].sort_unstable_by_key(|c| c.rank);
        std::mem::swap(pairs, &mut self.sorted);
    }
}

/// An engine pair within the release distance, or pushed by the solver: the only pairs
/// whose state a step can change, besides touching pairs that let go.
#[derive(Clone, Copy, Debug)]
struct ClosePair {
    /// The owners, lower first, as one number ordered as the pair of owners is.
    rank: u128,
    owners: (ColliderOwner, ColliderOwner),
    a: ColliderHandle,
    b: ColliderHandle,
    deepest: DeepestPoint,
}

impl ClosePair {
    /// The rank of a pair of owners, lower first: one number ordered as the pair is.
    fn rank_of((lower, upper): (ColliderOwner, ColliderOwner)) -> u128 {
        (u128::from(lower.rank()) << 64) | u128::from(upper.rank())
    }

    /// Whether this is the engine pair of colliders `a` and `b`.
    fn is_of(&self, pair: &NearPair) -> bool {
        (self.a, self.b) == (pair.a, pair.b) || (self.a, self.b) == (pair.b, pair.a)
    }
}

impl CollisionDetector {
    /// A detector with the given thresholds.
    pub fn new(thresholds: ContactThresholds) -> Self {
        Self {
            thresholds,
            near: BTreeMap::new(),
            proximity_events: 0,
            owners: Vec::new(),
            owned_colliders: 0,
            close: Vec::new(),
            sorting: CloseSort::default(),
        }
    }

    /// Who owns collider `handle`, from the table when it is current.
    fn owner_of(&self, physics: &PhysicsWorld, handle: ColliderHandle) -> Option<ColliderOwner> {
        match self.owners.get(handle.into_raw_parts().0 as usize) {
            Some(Some((known, owner))) if *known == handle => Some(*owner),
            _ => physics.owner(handle),
        }
    }

    /// Gathers into `close`, sorted by owners, every engine pair whose deepest manifold
    /// point is within the release distance or which the solver pushed. Every other pair
    /// is farther than the release distance without a push, as is a pair with no
    /// manifold point: it starts no collision and ends any it was in.
    fn gather_close_pairs(&mut self, physics: &PhysicsWorld) {
        if physics.collider_count() != self.owned_colliders {
            self.owned_colliders = physics.collider_count();
            self.owners.clear();
            for (handle, owner) in physics.collider_owners() {
                let index = handle.into_raw_parts().0 as usize;
                if self.owners.len() <= index {
                    self.owners.resize(index + 1, None);
                }
                self.owners[index] = Some((handle, owner));
            }
        }
        let release = self.thresholds.release;
        let mut close = std::mem::take(&mut self.close);
        close.clear();
        for (a, b, deepest) in physics.contact_pairs_deepest() {
            let Some(deepest) = deepest else {
                continue;
            };
            // Written as the negation of "far and not pushed", so that a NaN is kept and
            // judged below exactly as a looked-up pair would be.
            if -deepest.depth > release && deepest.impulse <= 0.0 {
                continue;
            }
            let (Some(oa), Some(ob)) = (self.owner_of(physics, a), self.owner_of(physics, b))
            else {
                continue;
            };
            let owners = if oa <= ob { (oa, ob) } else { (ob, oa) };
            close.push(ClosePair {
                rank: ClosePair::rank_of(owners),
                owners,
                a,
                b,
                deepest,
            });
        }
        self.sorting.sort(&mut close);
        self.close = close;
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
        self.gather_close_pairs(physics);
        let mut started = Vec::new();
        let mut close = self.close.iter().peekable();
        for (owners, pair) in &mut self.near {
            while close.next_if(|c| c.owners < *owners).is_some() {}
            // Several engine pairs share owners only for an owner with several
            // colliders; the tracked pair is the one of its two colliders.
            let mut deepest = None;
            while let Some(c) = close.next_if(|c| c.owners == *owners) {
                if c.is_of(pair) {
                    deepest = Some(c.deepest);
                }
            }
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

#[cfg(test)]
mod tests {
    use super::*;
    use rapier2d_f64::prelude::ColliderHandle;

    fn pair(lower: ColliderOwner, upper: ColliderOwner, tag: u32) -> ClosePair {
        ClosePair {
            rank: ClosePair::rank_of((lower, upper)),
            owners: (lower, upper),
            a: ColliderHandle::from_raw_parts(tag, 0),
            b: ColliderHandle::from_raw_parts(tag + 1, 0),
            deepest: DeepestPoint {
                collider1: ColliderHandle::from_raw_parts(tag, 0),
                local_point: glam::DVec2::ZERO,
                depth: f64::from(tag),
                impulse: 0.0,
            },
        }
    }

    #[test]
    fn ranks_order_owners_as_their_ord_does() {
        let owners = [
            ColliderOwner::Robot(0),
            ColliderOwner::Robot(7),
            ColliderOwner::Robot(u32::MAX),
            ColliderOwner::Payload(0),
            ColliderOwner::Payload(3),
            ColliderOwner::Obstacle(0),
            ColliderOwner::Obstacle(u32::MAX),
        ];
        for a in owners {
            for b in owners {
                assert_eq!(a.cmp(&b), a.rank().cmp(&b.rank()), "{a:?} {b:?}");
            }
        }
    }

    #[test]
    fn the_counting_sort_orders_pairs_as_a_comparison_sort_does() {
        use ColliderOwner::{Obstacle, Payload, Robot};
        // A fixed shuffle of robot-robot, robot-obstacle, robot-payload and
        // payload-obstacle pairs, several per robot, robots out of order and with gaps.
        let mut pairs = Vec::new();
        let mut tag = 0;
        for i in [9u32, 2, 40, 2, 0, 9, 17, 40, 3] {
            for other in [Robot(i + 5), Obstacle(i % 4), Payload(i % 3), Robot(i + 1)] {
                pairs.push(pair(Robot(i), other, tag));
                tag += 2;
            }
        }
        pairs.push(pair(Payload(2), Obstacle(1), tag));
        pairs.push(pair(Payload(0), Obstacle(5), tag + 2));
        pairs.reverse();
        let mut expected = pairs.clone();
        expected.sort_by_key(|c| (c.rank, c.deepest.depth.to_bits()));
        let mut sorting = CloseSort::default();
        sorting.sort(&mut pairs);
        let ranks = |v: &[ClosePair]| v.iter().map(|c| c.rank).collect::<Vec<_>>();
        assert_eq!(ranks(&pairs), ranks(&expected));
        // Every pair is kept, once.
        let mut tags: Vec<u64> = pairs.iter().map(|c| c.deepest.depth.to_bits()).collect();
        tags.sort_unstable();
        tags.dedup();
        assert_eq!(tags.len(), expected.len());
        let mut empty = Vec::new();
        sorting.sort(&mut empty);
        assert!(empty.is_empty());
    }
}
