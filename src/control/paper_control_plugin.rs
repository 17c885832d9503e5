//! The control stage's set-up: the law `[controller] law` chooses in Control (the
//! paper's by default), the actuator limits in Actuate whatever the law.

use bevy_ecs::prelude::{IntoScheduleConfigs, Res, ResMut};
use swarmsim_api::{
    ActuateSystems, Plugin, PluginContext, PluginError, StepSystems, SummaryExtras,
};

use super::cbf::Cbf;
use super::cbf_systems::{CbfControl, accumulate_cbf};
use super::control_systems::{
    GroupControl, PaperControl, accumulate_group_control, accumulate_paper_control,
    saturate_forces, saturate_group_forces,
};
use super::kinematics_setup::install_kinematics;
use super::orca::Orca;
use super::orca_polygons::OrcaPolygons;
use super::orca_systems::{OrcaControl, accumulate_orca};
use super::program_counts::ProgramCounts;
use super::social_force::SocialForce;
use super::social_force_systems::{SocialForceControl, accumulate_social_force};
use super::velocity_gain::VelocityGain;
use crate::model::{core_stage_identity, refuse_stage_keys};
use crate::scenario::{ControllerLaw, Scenario};

/// The law `[controller] law` names, from each robot's percept: the paper's
/// `u = -k (v - v_des) - k_R phi'(delta*) e_d*` ([`accumulate_paper_control`]), the
/// social force ([`accumulate_social_force`]), ORCA ([`accumulate_orca`]) or the
/// safety-barrier QP ([`accumulate_cbf`]), in
/// [`StepSystems::Control`]; and the `[controller]` force and speed limits
/// ([`saturate_forces`], in [`ActuateSystems::Limit`]) for every law.
///
/// Installs [`PaperControl`] always (its limits serve every law), [`SocialForceControl`]
/// under the social force, [`OrcaControl`] (with [`OrcaPolygons`]) or [`CbfControl`] and [`ProgramCounts`] under
/// ORCA or the barrier law. At the end
/// of the run `summary.json` gets `law` (the law's name) and the `controller` section:
/// the robot-steps `solved` by a law's per-robot program and those `infeasible` (null
/// under the paper's law and the social force, which solve none).
///
/// With `[robot] kinematics` other than the double integrator, every robot gets the
/// [`KinematicsModel`](swarmsim_api::KinematicsModel) component (and a differential
/// drive its [`DriveState`](swarmsim_api::DriveState)), and the drive turns its force
/// into its body force after the limits (see `kinematics_setup.rs`).
#[derive(Debug, Default, Clone, Copy)]
pub struct PaperControlPlugin;

impl Plugin for PaperControlPlugin {
    core_stage_identity!(
        "paper_controller",
        "the control law [controller] law chooses (the paper's by default, social_force, orca or cbf), actuator limits (core stage, always built)",
    );

    fn summary_keys(&self) -> Vec<String> {
        ["controller.solved", "controller.infeasible"]
            .map(String::from)
            .to_vec()
    }

    fn build(&self, config: toml::Value, ctx: &mut PluginContext<'_>) -> Result<(), PluginError> {
        refuse_stage_keys(&config)?;
        let scenario = ctx.world.resource::<Scenario>();
        let c = scenario.controller;
        let control = PaperControl::shared(scenario);
        let law = c.law;
        let social_force = SocialForce {
            params: c.social_force,
        };
        // Robots of several groups read their group's gains; one group keeps the shared
        // resource alone, without a per-robot look-up. So do groups that differ only in
        // radius, sensing or kinematics: each has the shared gains, limits and mass, so
        // the shared path computes the same bits without reading a group per robot.
        let groups = scenario.heterogeneous().then(|| {
            GroupControl(
                scenario
                    .groups
                    .iter()
                    .map(|g| PaperControl::of_group(g, c.force_law))
                    .collect(),
            )
        });
        let mass_bits = scenario.robot_mass.to_bits();
        let groups = groups.filter(|g| {
            g.0.iter().any(|group| !same_bits(group, &control))
                || scenario
                    .groups
                    .iter()
                    .any(|g| g.body.mass.to_bits() != mass_bits)
        });
        let mixed = groups.is_some();
        ctx.world.insert_resource(control);
        if let Some(groups) = groups {
            ctx.world.insert_resource(groups);
        }
        match law {
            ControllerLaw::Paper if mixed => {
                ctx.step
                    .add_systems(accumulate_group_control.in_set(StepSystems::Control));
            }
            ControllerLaw::Paper => {
                ctx.step
                    .add_systems(accumulate_paper_control.in_set(StepSystems::Control));
            }
            ControllerLaw::SocialForce => {
                ctx.world.insert_resource(SocialForceControl(social_force));
                ctx.step
                    .add_systems(accumulate_social_force.in_set(StepSystems::Control));
            }
            ControllerLaw::Orca => {
                let scenario = ctx.world.resource::<Scenario>();
                let (radius, sensing_range) =
                    (scenario.robot_model().radius, scenario.sensing_range);
                let polygons = OrcaPolygons::new(
                    scenario.obstacles.obstacles().len(),
                    scenario.simulation.collider_tolerance,
                );
                ctx.world.insert_resource(polygons);
                ctx.world.insert_resource(OrcaControl {
                    orca: Orca {
                        params: c.orca,
                        radius,
                        sensing_range,
                    },
                    tracking_time: c.orca.tracking_time,
                });
                ctx.world.insert_resource(ProgramCounts::default());
                ctx.snapshot()
                    .resource::<ProgramCounts>("controller.program_counts");
                ctx.step
                    .add_systems(accumulate_orca.in_set(StepSystems::Control));
            }
            ControllerLaw::Cbf => {
                let radius = ctx.world.resource::<Scenario>().robot_model().radius;
                ctx.world.insert_resource(CbfControl(Cbf {
                    params: c.cbf,
                    radius,
                    k: c.k,
                }));
                ctx.world.insert_resource(ProgramCounts::default());
                ctx.snapshot()
                    .resource::<ProgramCounts>("controller.program_counts");
                ctx.step
                    .add_systems(accumulate_cbf.in_set(StepSystems::Control));
            }
        }
        // The gain the velocity form reads this law's force with (`velocity_gain.rs`).
        let gain = match law {
            ControllerLaw::Paper | ControllerLaw::Cbf => VelocityGain::RobotK,
            ControllerLaw::SocialForce => VelocityGain::Rate(1.0 / c.social_force.tau),
            ControllerLaw::Orca => {
                let dt = ctx.world.resource::<Scenario>().dt;
                VelocityGain::Rate(1.0 / c.orca.tracking_time.unwrap_or(dt))
            }
        };
        ctx.world.insert_resource(gain);
        ctx.world.insert_resource(LawName(law.name()));
        ctx.finish.add_systems(finish_law_summary);
        if mixed {
            ctx.step
                .add_systems(saturate_group_forces.in_set(ActuateSystems::Limit));
        } else {
            ctx.step
                .add_systems(saturate_forces.in_set(ActuateSystems::Limit));
        }
        install_kinematics(ctx);
        Ok(())
    }
}

/// Whether two controls hold the same values, bit for bit (so `-0.0` differs from
/// `0.0`): the shared path may then stand in for a group's without changing a result.
fn same_bits(a: &PaperControl, b: &PaperControl) -> bool {
    let bits = |c: &PaperControl| {
        let limit = |l: Option<f64>| l.map(f64::to_bits);
        let f = c.controller.field;
        (
            [c.controller.k, c.controller.k_r, f.p, f.sensing_range].map(f64::to_bits),
            f.law,
            limit(c.limits.max_force),
            limit(c.limits.max_speed),
        )
    };
    bits(a) == bits(b)
}

/// The name of the law that ran, for the summary.
#[derive(bevy_ecs::prelude::Resource, Clone, Copy, Debug)]
struct LawName(&'static str);

/// Writes `law` and the `controller` section (null counts under a law without a
/// per-robot program).
fn finish_law_summary(
    law: Res<LawName>,
    counts: Option<Res<ProgramCounts>>,
    mut extras: ResMut<SummaryExtras>,
) {
    extras
        .0
        .insert("law".to_string(), serde_json::Value::from(law.0));
    // Every law writes the section, so that its keys exist whatever the law (as
    // `summary_keys` declares them); a law without a program leaves them null.
    let section = match counts {
        Some(c) => serde_json::json!({ "solved": c.solved, "infeasible": c.infeasible }),
        None => serde_json::json!({ "solved": null, "infeasible": null }),
    };
    extras.0.insert("controller".to_string(), section);
}
