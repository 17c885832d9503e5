//! Integration tests: one binary, so bevy, rapier and plotters link once. Each module
//! runs scenarios through the real simulator or the `swarmsim` binary.

mod campaign_fixture;
mod common;
mod figure_checks;

mod arena_geometry;
mod arena_scenarios;
mod bad_input;
mod campaign_design;
mod campaign_errors;
mod campaign_slurm;
mod campaign_sweep;
mod collider_containment;
mod collision_detection;
mod determinism;
mod expect_cli;
mod expect_junit;
mod expect_shipped_scenarios;
mod expect_summary_keys;
mod flocking_cli;
mod flocking_noise;
mod flocking_open_arena;
mod flocking_split_rejoin;
mod flocking_through_obstacles;
mod geometry_closest_point;
mod paper_scenarios;
mod parquet_output;
mod plot_outputs;
mod precision;
mod reference_integrator;
mod reliability;
mod replay_browser;
mod scale_bench_cli;
mod scale_determinism;
mod scale_obstacle_field;
mod spawn_generators;
mod theory_check_cli;
mod theory_clearance;
mod theory_convergence;
mod theory_saddle;
mod theory_trap;
mod transport_cli;
mod transport_control;
mod transport_through_obstacles;
