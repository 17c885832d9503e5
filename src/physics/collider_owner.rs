//! Who a collider belongs to, as its `user_data` records it, the collision groups of
//! each kind of owner, and the contact material every collider shares.

use rapier2d_f64::prelude::{
    CoefficientCombineRule, ColliderBuilder, Group, InteractionGroups, InteractionTestMode,
};

/// What a collider's `user_data` says it belongs to.
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize, serde::Deserialize,
)]
pub enum ColliderOwner {
    /// A robot, by id.
    Robot(u32),
    /// A payload, by id.
    Payload(u32),
    /// An obstacle, by index.
    Obstacle(u32),
}

impl ColliderOwner {
    const OBSTACLE_TAG: u128 = 1 << 64;
    const PAYLOAD_TAG: u128 = 2 << 64;

    pub(super) fn encode(self) -> u128 {
        match self {
            ColliderOwner::Robot(id) => id as u128,
            ColliderOwner::Payload(id) => Self::PAYLOAD_TAG | id as u128,
            ColliderOwner::Obstacle(i) => Self::OBSTACLE_TAG | i as u128,
        }
    }

    /// A number that orders owners as `Ord` does (robots, then payloads, then obstacles,
    /// each by id), for sorting many of them by a plain integer compare.
    pub(super) fn rank(self) -> u64 {
        let (variant, id) = match self {
            ColliderOwner::Robot(id) => (0, id),
            ColliderOwner::Payload(id) => (1, id),
            ColliderOwner::Obstacle(i) => (2, i),
        };
        (variant << 32) | u64::from(id)
    }

    pub(super) fn decode(data: u128) -> Self {
        match data >> 64 {
            1 => ColliderOwner::Obstacle(data as u32),
            2 => ColliderOwner::Payload(data as u32),
            _ => ColliderOwner::Robot(data as u32),
        }
    }
}

/// Collision groups: robots, obstacles, payloads.
pub(super) const ROBOTS: Group = Group::GROUP_1;
pub(super) const OBSTACLES: Group = Group::GROUP_2;
pub(super) const PAYLOADS: Group = Group::GROUP_3;

/// The groups a robot's collider meets: obstacles and payloads and, when robot contacts
/// are on, other robots.
pub(super) fn robot_filter(robot_contacts: bool) -> Group {
    if robot_contacts {
        ROBOTS | OBSTACLES | PAYLOADS
    } else {
        OBSTACLES | PAYLOADS
    }
}

/// `builder` as a frictionless, inelastic collider of `owner`, in group `memberships`,
/// meeting the groups of `filter`. The `Min` rules keep any pair of colliders at zero
/// friction and restitution.
pub(super) fn owned_collider(
    builder: ColliderBuilder,
    owner: ColliderOwner,
    memberships: Group,
    filter: Group,
) -> ColliderBuilder {
    builder
        .friction(0.0)
        .restitution(0.0)
        .friction_combine_rule(CoefficientCombineRule::Min)
        .restitution_combine_rule(CoefficientCombineRule::Min)
        .collision_groups(InteractionGroups::new(
            memberships,
            filter,
            InteractionTestMode::And,
        ))
        .user_data(owner.encode())
}
