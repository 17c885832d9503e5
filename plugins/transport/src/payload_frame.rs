//! The payload's pose: conversion between its local frame and the world.

use glam::DVec2;
use swarmsim_api::PayloadState;

/// Position and rotation of the payload frame in the world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PayloadFrame {
    /// World position of the payload's centre (m).
    pub position: DVec2,
    /// Counter-clockwise rotation (rad).
    pub angle: f64,
}

impl PayloadFrame {
    /// The frame of a payload state.
    pub fn of(state: &PayloadState) -> Self {
        Self {
            position: state.position,
            angle: state.angle,
        }
    }

    /// The world point of the local point `local`.
    pub fn to_world(&self, local: DVec2) -> DVec2 {
        self.position + DVec2::from_angle(self.angle).rotate(local)
    }

    /// The local point of the world point `world`.
    pub fn to_local(&self, world: DVec2) -> DVec2 {
        DVec2::from_angle(-self.angle).rotate(world - self.position)
    }
}
