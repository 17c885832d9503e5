//! The `Control`-stage system of the social force.

use bevy_ecs::prelude::{Query, Res, Resource};
use swarmsim_api::for_each_robot;
use swarmsim_api::{DesiredVelocity, ForceAccumulator, Percept, RobotModel};

use super::social_force::SocialForce;

/// The social force every robot uses.
#[derive(Resource, Clone, Copy, Debug, PartialEq)]
pub struct SocialForceControl(pub SocialForce);

/// Adds `m u` of the social force to every robot's accumulator, toward the robot's
/// [`DesiredVelocity`] (so goals steer it as they steer the paper's law).
pub fn accumulate_social_force(
    control: Res<SocialForceControl>,
    model: Res<RobotModel>,
    mut robots: Query<(&Percept, &DesiredVelocity, &mut ForceAccumulator)>,
) {
    let law = control.0;
    let mass = model.mass;
    for_each_robot!(robots, |(percept, v_des, mut force)| {
        force.add_acceleration(mass, law.acceleration(percept, v_des.0));
    });
}
