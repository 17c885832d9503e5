//! A ring of proximity sensors: per sector, the noisy distance to the nearest robot or
//! obstacle surface, like the eight infrared sensors of an e-puck.

use std::f64::consts::TAU;

use swarmsim_api::bevy_ecs::prelude::*;
use swarmsim_api::config_checks::{Expected, check_keys, number_or, positive, table};
use swarmsim_api::rand_distr::{Distribution, Normal};
use swarmsim_api::{
    DVec2, Kinematics, NeighborGrid, Obstacles, Plugin, PluginConfigError, PluginContext,
    PluginError, Robot, RobotModel, SenseSystems, bevy_ecs, for_each_robot, for_every_robot_entity,
    robot_rng, serde, toml,
};

/// The sensor model, shared by every robot.
#[derive(Resource, Clone, Copy, Debug, PartialEq)]
pub struct ProximityRing {
    /// Sectors of equal angle; sector `i` spans `[i, i + 1) * 2 pi / sectors` (world frame).
    pub sectors: usize,
    /// Farthest rim-to-surface distance detected (m); a sector with nothing reads this.
    pub range: f64,
    /// Standard deviation of the Gaussian noise on a detection (m).
    pub noise_sd: f64,
}

/// One robot's readings this step: rim-to-surface distance per sector (m), noisy, within
/// `[0, range]`.
#[derive(Component, Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(crate = "swarmsim_api::serde")]
pub struct ProximityReadings(pub Vec<f64>);

/// One robot's noise stream.
#[derive(Component, Clone, Debug, serde::Serialize, serde::Deserialize)]
#[serde(crate = "swarmsim_api::serde")]
pub struct RingNoise(pub swarmsim_api::rand_chacha::ChaCha8Rng);

impl ProximityRing {
    /// The name of the random stream the noise is drawn from (one sub-stream per robot).
    pub const NOISE_STREAM: &'static str = "examples.proximity_ring";

    /// The sector that sees the direction `offset`.
    pub fn sector(&self, offset: DVec2) -> usize {
        let angle = offset.y.atan2(offset.x).rem_euclid(TAU);
        ((angle / TAU * self.sectors as f64) as usize).min(self.sectors - 1)
    }

    /// The unit vector through the middle of sector `i`.
    pub fn direction(&self, i: usize) -> DVec2 {
        DVec2::from_angle((i as f64 + 0.5) * TAU / self.sectors as f64)
    }
}

/// Fills every robot's [`ProximityReadings`]: other robots from the neighbour grid,
/// obstacles from their exact closest points, then noise on each detection. Runs in
/// [`SenseSystems::Measure`], after the grid is built.
pub fn sense_proximity(
    ring: Res<ProximityRing>,
    model: Res<RobotModel>,
    grid: Res<NeighborGrid>,
    obstacles: Res<Obstacles>,
    mut robots: Query<(&Robot, &Kinematics, &mut ProximityReadings, &mut RingNoise)>,
) {
    let (ring, r) = (*ring, model.radius);
    let (grid, field) = (&*grid, &*obstacles.0);
    let noise = Normal::new(0.0, ring.noise_sd).expect("a finite, non-negative sd");
    for_each_robot!(robots, |(robot, k, mut readings, mut rng)| {
        let q = k.position;
        let readings = &mut readings.0;
        readings.clear();
        readings.resize(ring.sectors, ring.range);
        let mut detect = |offset: DVec2, gap: f64| {
            let s = ring.sector(offset);
            readings[s] = readings[s].min(gap.max(0.0));
        };
        grid.for_each_within(q, ring.range + 2.0 * r, |other| {
            let offset = grid.position(other) - q;
            if other != robot.id && offset.length() - 2.0 * r < ring.range {
                detect(offset, offset.length() - 2.0 * r);
            }
        });
        field.for_each_near(q, r + ring.range, &mut |_, point, distance| {
            if distance - r < ring.range {
                detect(point - q, distance - r);
            }
        });
        for reading in readings.iter_mut().filter(|g| **g < ring.range) {
            *reading = (*reading + noise.sample(&mut rng.0)).clamp(0.0, ring.range);
        }
    });
}

/// `[plugins.proximity_ring]`: `sectors` (default 8), `range` (m, default 0.5),
/// `noise_sd` (m, default 0).
#[derive(Debug, Default, Clone, Copy)]
pub struct ProximityRingPlugin;

impl Plugin for ProximityRingPlugin {
    fn name(&self) -> &'static str {
        "proximity_ring"
    }

    fn summary(&self) -> &'static str {
        "a ring of noisy proximity sensors (robots and obstacles), e-puck style"
    }

    fn example_config(&self) -> &'static str {
        "[plugins.proximity_ring]\nsectors = 8       # equal sectors around the robot\nrange = 0.5       # m, rim to surface\nnoise_sd = 0.01   # m, Gaussian, on each detection\n"
    }

    fn build(&self, config: toml::Value, ctx: &mut PluginContext<'_>) -> Result<(), PluginError> {
        let keys = [
            ("sectors", Expected::Number),
            ("range", Expected::Number),
            ("noise_sd", Expected::Number),
        ];
        let t = table("", &config)?;
        check_keys("", t, &keys)?;
        let sectors = number_or(t, "sectors", 8.0);
        if sectors.fract() != 0.0 || !(1.0..=64.0).contains(&sectors) {
            let message = format!("{sectors} is not allowed: must be a whole number from 1 to 64");
            return Err(PluginConfigError::new("sectors", message).into());
        }
        let noise_sd = number_or(t, "noise_sd", 0.0);
        if !(noise_sd.is_finite() && noise_sd >= 0.0) {
            let message = format!("{noise_sd} is not allowed: must be finite, zero or more");
            return Err(PluginConfigError::new("noise_sd", message).into());
        }
        let ring = ProximityRing {
            sectors: sectors as usize,
            range: positive("range", number_or(t, "range", 0.5))?,
            noise_sd,
        };
        let world = &mut *ctx.world;
        let radius = world.resource::<RobotModel>().radius;
        world
            .resource_mut::<NeighborGrid>()
            .request_reach(ring.range + 2.0 * radius);
        world.insert_resource(ring);
        let seed = ctx.scenario.seed;
        for_every_robot_entity(world, |id, mut robot| {
            let rng = robot_rng(seed, ProximityRing::NOISE_STREAM, id);
            robot.insert((ProximityReadings::default(), RingNoise(rng)));
        });
        // Each robot's noise stream carries over a checkpoint, so the draws after a resume
        // are the ones the uninterrupted run makes.
        let mut snapshot = ctx.snapshot();
        snapshot.component::<ProximityReadings>("examples.proximity_readings");
        snapshot.component::<RingNoise>("examples.ring_noise");
        ctx.step
            .add_systems(sense_proximity.in_set(SenseSystems::Measure));
        Ok(())
    }
}
