//! The viscous drag on the payload: applied by the environment, never known to the robots.

use bevy_ecs::prelude::{Component, Query};
use swarmsim_api::{PayloadForce, PayloadState};

/// Viscous drag coefficients of a payload.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct PayloadDrag {
    /// Linear coefficient (N s/m): force `-drag * v`.
    pub linear: f64,
    /// Angular coefficient (N m s): torque `-angular * omega`.
    pub angular: f64,
}

/// Sets each payload's external force to its drag at the current state.
pub fn apply_payload_drag(mut payloads: Query<(&PayloadState, &PayloadDrag, &mut PayloadForce)>) {
    for (state, drag, mut force) in &mut payloads {
        force.force = -drag.linear * state.velocity;
        force.torque = -drag.angular * state.angular_velocity;
    }
}
