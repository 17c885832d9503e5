//! Integration tests: one binary, so bevy, rapier and plotters link once. Each module
//! runs scenarios through the real simulator or the `swarmsim` binary.

mod common;
mod figure_checks;

mod bad_input;
mod collider_containment;
mod collision_detection;
mod determinism;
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
mod swarm_golden;
mod theory_check_cli;
mod theory_clearance;
mod theory_convergence;
mod theory_saddle;
mod theory_trap;
mod transport_cli;
mod transport_control;
mod transport_through_obstacles;
