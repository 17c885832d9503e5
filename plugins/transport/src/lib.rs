//! Collective transport: robots fixed to a rigid payload regulate its velocity without
//! communication, and carry it past obstacles with the paper's obstacle term.
//!
//! Each robot applies the force `u_i = -kp e_i - ki integral(e_i) dt - m k_R phi'(delta*) e_d*`
//! with `e_i = v_i - v_des` from its own measured velocity (Farivarnejad & Berman, ACC
//! 2018, plus the paper's repulsion), saturated at `max_force`. The payload is an engine
//! body with its own mass and inertia, held by fixed or revolute joints; its viscous drag
//! is applied by the environment and is unknown to the robots. Each robot senses
//! obstacles from its own disk and its share of the payload rim. `README.md` beside this
//! crate documents the keys, the model, the sensing design and the measured results.

mod assembly_sensor;
mod attachment_layout;
mod clearance;
mod config;
mod measure_transport;
mod payload_drag;
mod payload_frame;
mod payload_geometry;
mod payload_writer;
mod pi_controller;
mod rim_search;
mod transport_control;
mod transport_metrics;
mod transport_robot;
mod transport_summary;

use bevy_ecs::prelude::{Entity, IntoScheduleConfigs};
use glam::DVec2;
use swarmsim_api::{
    ActuateSystems, ContactThresholds, DesiredVelocity, JointKind, Kinematics, Obstacles,
    PaperTerms, Payload, PayloadForce, PayloadJoint, PayloadShape, PayloadState, Plugin,
    PluginConfigError, PluginContext, PluginError, Robot, RobotModel, RobotSpawn, ScenarioInfo,
    StepSystems,
};

pub use assembly_sensor::{AssemblyContact, SensedBody, SensingCoverage, sense_assembly};
pub use attachment_layout::AttachmentLayout;
pub use clearance::{payload_clearance, robot_clearance};
pub use config::{ControllerKind, PayloadConfig, TransportConfig};
pub use measure_transport::{MeasuredPayload, count_transport_collisions, measure_transport};
pub use payload_drag::{PayloadDrag, apply_payload_drag};
pub use payload_frame::PayloadFrame;
pub use payload_geometry::PayloadGeometry;
pub use payload_writer::{PayloadRow, PayloadWriter};
pub use pi_controller::{PiController, saturate};
pub use rim_search::{RimBlocks, RimHit};
pub use transport_control::{TransportControl, TransportPayload, control_transport_robots};
pub use transport_metrics::{SETTLING_BAND, TransportMetrics};
pub use transport_robot::{PiIntegral, TransportForce, TransportRobot};
pub use transport_summary::{
    SUMMARY_SECTION, TransportSetup, transport_section, transport_summary_keys,
    write_transport_summary,
};

/// Rim sample spacing as a fraction of the sensing range: 5 mm for the paper's 0.5 m.
///
/// The sampled gap exceeds the true one by at most `h^2 / (8 rho)`: 3 um for a 0.1 m
/// radius of curvature, far below the gaps the obstacle term keeps.
pub const RIM_SPACING_PER_RANGE: f64 = 0.01;

/// The `[plugins.transport]` plugin.
#[derive(Debug, Default, Clone, Copy)]
pub struct TransportPlugin;

impl TransportPlugin {
    /// The plugin.
    pub fn new() -> Self {
        Self
    }
}

/// Most rim samples a payload may have: sensing scans them every step, and their count
/// grows with the payload's perimeter over the sample spacing.
pub const MAX_RIM_SAMPLES: f64 = 100_000.0;

/// Rejects a payload too large for its rim to be sampled at the sensing resolution.
fn check_rim_size(
    config: &TransportConfig,
    scenario: &ScenarioInfo,
) -> Result<(), PluginConfigError> {
    let spacing = RIM_SPACING_PER_RANGE * scenario.sensing_range;
    let shape = config.payload.shape;
    let perimeter_bound = std::f64::consts::TAU * PayloadGeometry(shape).bounding_radius();
    let samples = perimeter_bound / spacing;
    // Written so that a NaN count fails too.
    if samples <= MAX_RIM_SAMPLES {
        return Ok(());
    }
    let key = match shape {
        PayloadShape::Disk { .. } => "payload.radius",
        PayloadShape::Rectangle { .. } => "payload.size",
        PayloadShape::Ellipse { .. } => "payload.semi_axes",
    };
    Err(PluginConfigError::new(
        key,
        format!(
            "the payload is too large: its rim, sampled every {spacing} m (1% of the sensing range), would need {samples:.3e} samples, more than the {MAX_RIM_SAMPLES} allowed (a bounding radius of at most {:.4} m here)",
            MAX_RIM_SAMPLES * spacing / std::f64::consts::TAU
        ),
    ))
}

/// The attachment layout of a configuration in a scenario.
fn layout(
    config: &TransportConfig,
    scenario: &ScenarioInfo,
) -> Result<AttachmentLayout, PluginConfigError> {
    check_rim_size(config, scenario)?;
    AttachmentLayout::new(
        &PayloadGeometry(config.payload.shape),
        &config.payload.attach_angles,
        scenario.robot_radius,
        RIM_SPACING_PER_RANGE * scenario.sensing_range,
    )
}

/// Rejects a payload that starts overlapping or touching an obstacle, or a scenario
/// robot that starts touching the payload.
fn check_start(
    ctx: &mut PluginContext<'_>,
    geometry: &PayloadGeometry,
    rim: &RimBlocks,
    frame: &PayloadFrame,
) -> Result<(), PluginConfigError> {
    let world = &mut *ctx.world;
    let field = world.resource::<Obstacles>().0.clone();
    // The engine's collider may sit up to the release distance outside the true shape.
    let touch = ctx.scenario.contact_thresholds.release + ContactThresholds::TOUCH;
    if let Some(gap) = payload_clearance(&*field, geometry, rim, frame, touch) {
        return Err(PluginConfigError::new(
            "payload.center",
            format!(
                "the payload at {:?} starts touching or overlapping an obstacle (gap {gap:.6} m, must exceed {touch} m)",
                frame.position
            ),
        ));
    }
    let radius = world.resource::<RobotModel>().radius;
    let own = &ctx.own_robots;
    for (robot, kinematics) in world.query::<(&Robot, &Kinematics)>().iter(world) {
        if own.contains(&robot.id) {
            continue;
        }
        let local = frame.to_local(kinematics.position);
        let rim_gap = rim
            .samples()
            .iter()
            .map(|p| (*p - local).length())
            .fold(f64::INFINITY, f64::min)
            - radius;
        if geometry.contains(local) || rim_gap <= 0.0 {
            return Err(PluginConfigError::new(
                "payload.center",
                format!(
                    "robot {} at {:?} starts touching or inside the payload",
                    robot.id, kinematics.position
                ),
            ));
        }
    }
    Ok(())
}

impl Plugin for TransportPlugin {
    fn name(&self) -> &'static str {
        "transport"
    }

    fn summary(&self) -> &'static str {
        "Collective transport: robots jointed to a rigid payload run a decentralized PI velocity law plus the paper's obstacle term; writes payload.csv"
    }

    fn example_config(&self) -> &'static str {
        concat!(
            "[plugins.transport]\n",
            "controller = \"pi\"               # \"p\" | \"pi\"\n",
            "kp = 0.5                        # N s/m, required\n",
            "ki = 0.2                        # N/m, required for pi\n",
            "integral_limit = 1.0            # m, anti-windup clamp of the integral, required for pi\n",
            "v_des = [0.1, 0.0]              # optional; defaults to [controller] v_des\n",
            "# max_force = 0.5               # N, optional saturation of each robot's force\n",
            "\n",
            "[plugins.transport.payload]\n",
            "shape = \"disk\"                  # \"disk\" | \"rectangle\" | \"ellipse\"\n",
            "center = [0.0, 0.0]\n",
            "radius = 0.5                    # disk; rectangle: size = [w, h]; ellipse: semi_axes = [a, b]\n",
            "rotation_deg = 0.0\n",
            "mass = 2.0                      # kg\n",
            "drag = 1.0                      # N s/m, unknown to the robots\n",
            "angular_drag = 0.1              # N m s\n",
            "attach_angles_deg = [0.0, 90.0, 180.0, 270.0]   # robots on the boundary at these polar angles\n",
            "joint = \"fixed\"                 # \"fixed\" | \"revolute\"\n",
        )
    }

    fn extra_robots(
        &self,
        config: &toml::Value,
        scenario: &ScenarioInfo,
    ) -> Result<Vec<RobotSpawn>, PluginConfigError> {
        let config = TransportConfig::from_toml(config)?;
        let layout = layout(&config, scenario)?;
        let frame = PayloadFrame {
            position: config.payload.center,
            angle: config.payload.rotation,
        };
        Ok(layout
            .world_anchors(&frame)
            .into_iter()
            .map(|position| RobotSpawn {
                position,
                velocity: DVec2::ZERO,
                rotation_locked: config.payload.joint == JointKind::Revolute,
            })
            .collect())
    }

    fn summary_keys(&self) -> Vec<String> {
        transport_summary_keys(self.example_config())
    }

    fn build(&self, config: toml::Value, ctx: &mut PluginContext<'_>) -> Result<(), PluginError> {
        let config = TransportConfig::from_toml(&config)?;
        let layout = layout(&config, ctx.scenario)?;
        assert_eq!(
            layout.anchors.len(),
            ctx.own_robots.len(),
            "the core spawns every robot asked for"
        );
        let geometry = PayloadGeometry(config.payload.shape);
        let rim = RimBlocks::new(
            geometry.rim_samples(RIM_SPACING_PER_RANGE * ctx.scenario.sensing_range),
        );
        let frame = PayloadFrame {
            position: config.payload.center,
            angle: config.payload.rotation,
        };
        check_start(ctx, &geometry, &rim, &frame)?;
        let v_des = config.desired_velocity(ctx.scenario.desired_velocity);
        let world = &mut *ctx.world;
        let payload_id = world.query::<&Payload>().iter(world).count() as u32;
        let robots: Vec<(Entity, u32)> = world
            .query::<(Entity, &Robot)>()
            .iter(world)
            .filter(|(_, r)| ctx.own_robots.contains(&r.id))
            .map(|(e, r)| (e, r.id))
            .collect();
        for (entity, id) in &robots {
            let index = ctx
                .own_robots
                .iter()
                .position(|r| r == id)
                .expect("filtered to own robots");
            world.entity_mut(*entity).insert((
                PaperTerms {
                    regulation: false,
                    repulsion: false,
                },
                DesiredVelocity(v_des),
                TransportRobot {
                    anchor: layout.anchors[index],
                    rim_share: RimBlocks::new(layout.rim_shares[index].clone()),
                },
                PiIntegral::default(),
                TransportForce::default(),
            ));
        }
        let joints = ctx
            .own_robots
            .iter()
            .zip(&layout.anchors)
            .map(|(&robot, &anchor)| PayloadJoint {
                robot,
                anchor,
                kind: config.payload.joint,
            })
            .collect();
        world.spawn((
            Payload {
                id: payload_id,
                shape: config.payload.shape,
                mass: config.payload.mass,
                joints,
            },
            PayloadState {
                position: frame.position,
                angle: frame.angle,
                velocity: DVec2::ZERO,
                angular_velocity: 0.0,
            },
            PayloadForce::default(),
            PayloadDrag {
                linear: config.payload.drag,
                angular: config.payload.angular_drag,
            },
            TransportPayload,
        ));
        world.insert_resource(TransportControl {
            controller: PiController::from_config(&config),
            max_force: config.max_force,
            v_des,
            k_r: ctx.scenario.k_r,
            field: ctx.scenario.potential,
            coverage: SensingCoverage::Assembly,
            payload_radius: geometry.bounding_radius(),
        });
        world.insert_resource(MeasuredPayload {
            id: payload_id,
            geometry,
            rim,
            robots: ctx.own_robots.clone(),
            reach: ctx.scenario.sensing_range,
            robot_radius: ctx.scenario.robot_radius,
        });
        world.insert_resource(TransportMetrics::new(v_des));
        world.insert_resource(TransportSetup { config, v_des });
        if let Some(dir) = ctx.output_dir {
            let writer = PayloadWriter::create(dir)?;
            world.insert_resource(writer);
        }
        ctx.step.add_systems(
            (apply_payload_drag, control_transport_robots).in_set(StepSystems::Control),
        );
        ctx.step
            .add_systems(measure_transport.in_set(ActuateSystems::Sample));
        ctx.step
            .add_systems(count_transport_collisions.in_set(StepSystems::Record));
        ctx.finish.add_systems(write_transport_summary);
        Ok(())
    }
}
