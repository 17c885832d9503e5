//! Imperfect robots: noise on sensing, odometry and actuation, and latency, every draw
//! a pure function of the scenario seed, a named stream, the robot, the step and an
//! index.

mod actuation_noise;
mod noise_plugin;
mod percept_delay;
mod percept_noise;
mod velocity_bias;

pub use crate::model::NoiseStreams;
pub use crate::model::{MIN_MEASURED_RANGE, RangeError, contact_key};
pub use crate::model::{NoiseParams, NoiseTable, SensorModel};
pub use crate::model::{RobotNoise, normal_vector};
pub use actuation_noise::perturb_forces;
pub use noise_plugin::NoisePlugin;
pub use percept_delay::{PerceptDelay, delay_percepts};
pub use percept_noise::{PerceptNoiseScope, perturb_percepts};
pub use velocity_bias::VelocityBias;
