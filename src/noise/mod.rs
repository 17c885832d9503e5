//! Imperfect robots: noise on sensing, odometry and actuation, and latency, every draw
//! a pure function of the scenario seed, a named stream, the robot, the step and an
//! index.

mod actuation_noise;
mod noise_params;
mod noise_plugin;
mod noise_streams;
mod percept_delay;
mod percept_noise;
mod range_error;
mod robot_noise;
mod velocity_bias;

pub use actuation_noise::perturb_forces;
pub use noise_params::{NoiseParams, NoiseTable, SensorModel};
pub use noise_plugin::NoisePlugin;
pub use noise_streams::NoiseStreams;
pub use percept_delay::{PerceptDelay, delay_percepts};
pub use percept_noise::{PerceptNoiseScope, perturb_percepts};
pub use range_error::{MIN_MEASURED_RANGE, RangeError, contact_key};
pub use robot_noise::{RobotNoise, normal_vector};
pub use velocity_bias::VelocityBias;
