//! The generated scenario of `swarmsim bench`: a jittered robot grid inside a Poisson-disk
//! field of mixed obstacles, or a crowd of robots in contact reach of each other, written
//! in the scenario format and loaded like any file.

use std::path::Path;

use super::loader::{ScenarioOverrides, parse_scenario};
use super::scenario_error::ScenarioError;
use super::validated_scenario::Scenario;

/// How tightly the robots are packed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum BenchDensity {
    /// Robots about 1 m apart: few robots within sensing range of each other.
    Sparse,
    /// Robots about 0.5 m apart: every robot senses its grid neighbours.
    Dense,
    /// Robots on a grid 0.201 m apart (1 mm rim to rim), moving at random, without robot
    /// avoidance and without obstacles: every robot is within contact reach of its
    /// neighbours, and the engine steps every contact.
    Crowd,
}

impl BenchDensity {
    /// The robot grid pitch the region is sized for (m).
    pub fn robot_pitch(self) -> f64 {
        match self {
            BenchDensity::Sparse => 1.0,
            BenchDensity::Dense => 0.5,
            BenchDensity::Crowd => BenchScenarioParams::CROWD_PITCH,
        }
    }

    /// The name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            BenchDensity::Sparse => "sparse",
            BenchDensity::Dense => "dense",
            BenchDensity::Crowd => "crowd",
        }
    }
}

/// What to generate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BenchScenarioParams {
    /// Robots.
    pub robots: usize,
    /// Obstacles; `None` takes one per 11.56 m² (a 3.4 m square) of robot area.
    pub obstacles: Option<usize>,
    /// Robot packing.
    pub density: BenchDensity,
    /// Steps the scenario lasts.
    pub steps: u64,
    /// Enclose the swarm and the field in a box arena.
    pub arena: bool,
    /// Sense obstacles with a ray sensor of this many beams (random phase per robot)
    /// instead of the exact sensor.
    pub rays: Option<u32>,
    /// Turn every noise source on, at [`BenchScenarioParams::NOISE`] (with the ray
    /// sensor, without the exact sensor's detection probability and range bias).
    pub noise: bool,
}

impl BenchScenarioParams {
    /// Area of the obstacle field per obstacle in the default layout (m²).
    pub const AREA_PER_OBSTACLE: f64 = 3.4 * 3.4;

    /// Grid pitch of the crowd (m): robots of radius 0.1 m start 1 mm apart, inside the
    /// engine's contact prediction distance.
    pub const CROWD_PITCH: f64 = 0.201;

    /// Largest speed of the crowd's random initial velocities (m/s).
    pub const CROWD_RANDOM_SPEED: f64 = 0.2;

    /// The obstacle count: the requested one, or the default for the robot area (none
    /// for the crowd).
    pub fn obstacle_count(&self) -> usize {
        self.obstacles.unwrap_or_else(|| {
            if self.density == BenchDensity::Crowd {
                return 0;
            }
            let pitch = self.density.robot_pitch();
            (self.robots as f64 * pitch * pitch / Self::AREA_PER_OBSTACLE).round() as usize
        })
    }

    /// The scenario file text.
    ///
    /// The square region holds the robots' grid area plus room for the obstacles, whose
    /// gaps (0.3 m) exceed the robot diameter (0.2 m). Robots start at rest; they regulate
    /// to `v_des = (0.1, 0)` m/s, sense obstacles and each other (`avoid_robots`), and
    /// collide with both (`robot_contacts`). Only the summary and events are recorded.
    pub fn toml(&self) -> String {
        if self.density == BenchDensity::Crowd {
            return self.crowd_toml();
        }
        let pitch = self.density.robot_pitch();
        let obstacles = self.obstacle_count();
        // The grid shrinks its pitch until enough points are clear of obstacles; 15% more
        // area than the robots need keeps that to one or two tries.
        let robot_area = self.robots.max(1) as f64 * pitch * pitch;
        let obstacle_area = obstacles as f64 * 1.3;
        let side = ((1.15 * robot_area + obstacle_area).sqrt() * 1000.0).ceil() / 1000.0;
        let inside = if self.arena {
            ", inside a box arena"
        } else {
            ""
        };
        let mut text = self.head(
            &format!("bench-{}-{}", self.robots, self.density.name()),
            &format!(
                "{} robots on a jittered grid among {obstacles} Poisson-disk obstacles{inside}",
                self.robots
            ),
            true,
        );
        text += &self.grid_spawn(side, 0.5 * pitch, &format!("jitter = {}", 0.05 * pitch));
        text += &self.field_and_arena(side, obstacles);
        text
    }

    /// The crowd's scenario file text.
    ///
    /// A square grid exactly [`Self::CROWD_PITCH`] apart: the region is the grid's own
    /// extent (plus a micrometre against rounding), so the generator's first spacing is the
    /// minimum one and every lattice point is taken. Robots start with random velocities
    /// up to [`Self::CROWD_RANDOM_SPEED`] and regulate to `v_des` without avoiding each
    /// other, so contacts start and end all the time. The other requested options (an
    /// arena, rays, noise) apply as in the other layouts; obstacles would take the grid's
    /// places, so the crowd has none (the bench rejects a count).
    fn crowd_toml(&self) -> String {
        let pitch = Self::CROWD_PITCH;
        let columns = (self.robots.max(1) as f64).sqrt().ceil();
        let side = pitch * (columns - 1.0) + 1e-6;
        let obstacles = self.obstacle_count();
        let mut text = self.head(
            &format!("bench-{}-crowd", self.robots),
            &format!(
                "{} robots on a grid {pitch} m apart, moving at random, colliding without avoidance",
                self.robots
            ),
            false,
        );
        text += &self.grid_spawn(
            side,
            pitch,
            &format!("random_speed = {}", Self::CROWD_RANDOM_SPEED),
        );
        text += &self.field_and_arena(side, obstacles);
        text
    }

    /// The scenario text every layout shares, up to its `[[spawn]]`: the name, the
    /// description, steps of 0.01 s, robots of radius 0.1 m that collide with each other,
    /// the paper's controller (avoiding other robots when `avoid_robots`), and only the
    /// summary and events recorded.
    fn head(&self, name: &str, description: &str, avoid_robots: bool) -> String {
        let dt = 0.01;
        let duration = self.steps.max(1) as f64 * dt;
        format!(
            r#"name = "{name}"
description = "Generated by swarmsim bench: {description}."

[simulation]
dt = {dt}
duration = {duration}
seed = 1
record_every = 100
robot_contacts = true

[robot]
radius = 0.1
mass = 1.0
sensing_range = 0.5
{sensor_and_noise}
[controller]
k = 1.0
k_r = 0.05
p = 0.32
v_des = [0.1, 0.0]
avoid_robots = {avoid_robots}

[output]
trajectory = false
"#,
            sensor_and_noise = self.sensor_and_noise(),
        )
    }

    /// The `[[spawn]]` of every robot on a grid over the square region of side `side`,
    /// `spacing` apart at least, with the layout's own last key `extra`.
    fn grid_spawn(&self, side: f64, spacing: f64, extra: &str) -> String {
        format!(
            r#"
[[spawn]]
kind = "grid"
count = {robots}
min = [0.0, 0.0]
max = [{side}, {side}]
min_spacing = {spacing}
{extra}
"#,
            robots = self.robots,
        )
    }

    /// The `[[obstacle_field]]` of `obstacles` obstacles over the square region of side
    /// `side`, and the `[arena]` around it when asked.
    fn field_and_arena(&self, side: f64, obstacles: usize) -> String {
        let mut text = String::new();
        if obstacles > 0 {
            text += &format!(
                r#"
[[obstacle_field]]
min = [0.0, 0.0]
max = [{side}, {side}]
count = {obstacles}
min_gap = 0.3
shapes = ["circle", "ellipse", "superellipse"]
size = [0.3, 0.7]
aspect = [0.5, 1.0]
exponent = [2.5, 5.0]
"#
            );
        }
        if self.arena {
            // Walls 0.4 m outside the region: the outermost robots sense them (gap 0.3 m
            // < dc) from the first step.
            text += &format!(
                r#"
[arena]
kind = "box"
min = [{low}, {low}]
max = [{high}, {high}]
wall_thickness = 0.5
"#,
                low = -Self::ARENA_MARGIN,
                high = side + Self::ARENA_MARGIN,
            );
        }
        text
    }

    /// The `[robot.noise]` of `noise = true`: moderate values of every source the ray
    /// sensor and the exact sensor share, and latency.
    pub const NOISE: &'static str = "range_sigma = 0.005\nrange_sigma_rel = 0.01\nbearing_sigma_deg = 1.0\nvelocity_sigma = 0.002\nvelocity_bias_sigma = 0.001\nvelocity_bias_walk = 0.0005\nforce_factor_sigma = 0.05\nforce_bias_sigma = 0.002\nlatency_steps = 2\n";

    /// The exact sensor's own noise keys added under `noise = true`.
    pub const EXACT_SENSOR_NOISE: &'static str =
        "detection_probability = 0.95\nrange_bias_sigma = 0.002\n";

    /// The `[robot]` sensor keys and the `[robot.noise]` table of the request.
    fn sensor_and_noise(&self) -> String {
        let mut text = String::new();
        if let Some(beams) = self.rays {
            text += &format!("sensor = \"rays\"\nrays = {beams}\nray_phase = \"random\"\n");
        }
        if self.noise {
            text += "\n[robot.noise]\n";
            text += Self::NOISE;
            if self.rays.is_none() {
                text += Self::EXACT_SENSOR_NOISE;
            }
        }
        text
    }

    /// Distance from the region of robots and obstacles to the arena walls (m).
    pub const ARENA_MARGIN: f64 = 0.4;

    /// The scenario, generated and validated.
    pub fn scenario(&self) -> Result<Scenario, ScenarioError> {
        parse_scenario(
            Path::new("bench.toml"),
            self.toml(),
            ScenarioOverrides::default(),
        )
    }
}
