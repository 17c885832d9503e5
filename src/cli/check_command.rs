//! `swarmsim check`: the paper's guarantees evaluated for a scenario.

use std::fmt::Write as _;

use crate::scenario::{ScenarioOverrides, load_scenario};
use crate::theory::{ArenaCheck, CheckReport};

/// Arguments of `swarmsim check`.
#[derive(clap::Args, Debug, Clone)]
pub struct CheckArgs {
    /// The scenario file.
    pub scenario: std::path::PathBuf,
    /// Print the report as JSON (stable keys) instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Entry speed for the head-on clearance (m/s) [default: the largest initial robot
    /// speed in the scenario, or |v_des| if larger].
    #[arg(long, value_name = "SPEED")]
    pub v0: Option<f64>,
    /// Exit non-zero when any precondition of the guarantees fails.
    #[arg(long)]
    pub strict: bool,
}

/// Runs `swarmsim check`; `plugins` are those `run` would build the scenario with.
pub fn check_command(
    args: &CheckArgs,
    plugins: &[Box<dyn swarmsim_api::Plugin>],
) -> Result<(), String> {
    if let Some(v0) = args.v0
        && !(v0.is_finite() && v0 >= 0.0)
    {
        return Err(format!(
            "--v0 must be a finite speed of at least 0, got {v0}"
        ));
    }
    let scenario =
        load_scenario(&args.scenario, ScenarioOverrides::default()).map_err(|e| e.to_string())?;
    // The plugin tables are checked by building the world, exactly as `run` does.
    crate::sim::Simulation::new(&scenario, plugins, crate::sim::SimulationOptions::default())
        .map_err(|e| e.to_string())?;
    let report = CheckReport::for_scenario(&scenario, args.v0);
    if args.json {
        let json = serde_json::to_string_pretty(&report).map_err(|e| e.to_string())?;
        super::write_stdout(&(json + "\n"))?;
    } else {
        super::write_stdout(&check_table(&report))?;
    }
    if args.strict && !report.preconditions_failed.is_empty() {
        return Err(format!(
            "--strict: preconditions failed: {}",
            report.preconditions_failed.join(", ")
        ));
    }
    Ok(())
}

fn meters(value: Option<f64>) -> String {
    value.map_or("none".to_string(), |v| format!("{v:.6} m"))
}

fn bound(value: Option<f64>) -> String {
    value.map_or("no bound".to_string(), |v| format!("{v:.6}"))
}

/// A length the scenario's own values make (`r + l`, `2 (r + l)`), rounded to 1e-12 m
/// and printed short: `0.0525`, not the `0.052500000000000005` of its f64 sum.
fn sum_length(value: f64) -> f64 {
    format!("{value:.12}").parse().unwrap_or(value)
}

fn yes_no(ok: bool) -> &'static str {
    if ok { "yes" } else { "NO" }
}

/// The human-readable table: one row per quantity, naming the equation it comes from,
/// then the sensed obstacle pairs, the arena and the warnings.
pub fn check_table(report: &CheckReport) -> String {
    let rows = quantity_rows(report);
    let mut out = String::new();
    let _ = writeln!(
        out,
        "swarmsim check: {} ({} law; k = {}, k_R = {}, p = {}, dc = {} m, r = {} m, |v_des| = {} m/s)",
        report.scenario,
        report.force_law,
        report.k,
        report.k_r,
        report.p,
        report.sensing_range,
        report.robot_radius,
        report.v_des
    );
    if let Some(l) = report.look_ahead {
        let _ = writeln!(
            out,
            "differential drive: the controllers steer the hand point l = {l} m ahead; every bound below is of the disk of radius r + l = {} m around it, which contains the body",
            sum_length(report.safety_radius)
        );
    }
    if !report.law.is_paper() {
        let _ = writeln!(
            out,
            "law: this scenario runs [controller] law = \"{}\"; the quantities below are of the paper's law",
            report.law.name()
        );
    }
    let widths = rows
        .iter()
        .fold((8, 5), |(a, b), r| (a.max(r.0.len()), b.max(r.1.len())));
    let _ = writeln!(
        out,
        "{:<w0$}  {:<w1$}  from",
        "quantity",
        "value",
        w0 = widths.0,
        w1 = widths.1
    );
    for (name, value, source) in &rows {
        let _ = writeln!(
            out,
            "{name:<w0$}  {value:<w1$}  {source}",
            w0 = widths.0,
            w1 = widths.1
        );
    }
    write_obstacle_pairs(&mut out, report);
    if let Some(groups) = &report.groups {
        write_groups(&mut out, groups);
    }
    if let Some(arena) = &report.arena {
        write_arena(&mut out, arena);
    }
    write_warnings(&mut out, report);
    out
}

/// `(quantity, value, source)` for every bound and check the report holds.
fn quantity_rows(report: &CheckReport) -> Vec<(String, String, String)> {
    let mut rows: Vec<(String, String, String)> = Vec::new();
    let mut row =
        |name: &str, value: String, source: &str| rows.push((name.into(), value, source.into()));
    row(
        "delta_e",
        meters(Some(report.delta_e)),
        "Eq. (5) corrected: k|v_des| = -k_R phi'(delta_e) (ERRATA 2)",
    );
    row(
        "delta_e as printed",
        meters(Some(report.delta_e_as_printed_eq5)),
        "Eq. (5) as printed (dc missing from the ratio)",
    );
    let pair = report
        .min_obstacle_gap_pair
        .map_or(String::new(), |[a, b]| format!(", obstacles {a}-{b}"));
    row(
        "min obstacle gap",
        meters(report.min_obstacle_gap),
        &format!(
            "Assumption 2.4 (tolerance {:e} m{pair})",
            report.gap_tolerance
        ),
    );
    row(
        "Assumption 2.4 holds",
        yes_no(report.assumption_2_4).into(),
        &if report.look_ahead.is_some() {
            format!(
                "min obstacle gap > 2 (r + l) = {} m",
                sum_length(2.0 * report.safety_radius)
            )
        } else {
            format!(
                "min obstacle gap > 2r = {} m",
                sum_length(2.0 * report.robot_radius)
            )
        },
    );
    row(
        "p max (theorem)",
        bound(report.p_max_theorem),
        &format!(
            "Eq. (49) at delta_s = {} = {} m, {} law",
            if report.look_ahead.is_some() {
                "r + l"
            } else {
                "r"
            },
            sum_length(report.delta_s_theorem),
            report.force_law
        ),
    );
    row(
        "p below theorem bound",
        yes_no(report.p_ok_theorem).into(),
        &format!("p = {}", report.p),
    );
    row(
        "p max (geometric)",
        bound(report.p_max_geometric),
        &format!(
            "Eq. (49) at delta_s = g/2 - r = {} (ERRATA 3)",
            meters(report.delta_s_geometric)
        ),
    );
    row(
        "p below geometric bound",
        yes_no(report.p_ok).into(),
        &format!(
            "p = {}, {} pair(s) sensed together",
            report.p,
            report.obstacle_pairs.len()
        ),
    );
    row(
        "head-on v0",
        format!("{:.6} m/s", report.headon_v0),
        "entry speed at the sensing boundary",
    );
    row(
        "head-on min gap",
        if report.headon_collides {
            "COLLIDES".into()
        } else {
            meters(Some(report.headon_min_gap))
        },
        &format!(
            "Eq. (26) integrated, Dormand-Prince, error ~{:.1e} m (ERRATA 4)",
            report.headon_error_estimate
        ),
    );
    row(
        "max repulsive force",
        report
            .max_repulsive_force
            .map_or("unbounded".into(), |f| format!("{f:.6} N")),
        "Eq. (39): m k_R |phi'(head-on min gap)|",
    );
    if let Some(s) = report.stiffness {
        row(
            "local period",
            format!("{:.6} s", s.period),
            &format!(
                "2 pi / sqrt(k_R phi''), dt = {} s is {:.4} of it",
                report.dt, s.dt_fraction
            ),
        );
    }
    if let Some(n) = &report.noise {
        let e = n.range_error;
        row(
            "range error bound",
            format!("{:.6} m", e.total()),
            &format!(
                "3 sigma noise {:.4} + 3 sigma bias {:.4} + beam spacing {:.4} + latency travel {:.4} m",
                e.noise_3_sigma, e.bias_3_sigma, e.ray_spacing, e.latency_travel
            ),
        );
        row(
            "head-on min gap under it",
            if n.headon_under_error.collides {
                "COLLIDES".into()
            } else {
                meters(Some(n.headon_under_error.min_gap))
            },
            "Eq. (26) with every gap reported that much too large",
        );
    }
    rows
}

/// The obstacle pairs sensed together, with their own bound on `p`.
/// One row per robot group: its own bounds and whether they all hold.
fn write_groups(out: &mut String, groups: &[crate::theory::GroupCheck]) {
    let _ = writeln!(
        out,
        "groups (each group's own bounds; the rows above are [robot] and [controller]'s):"
    );
    for g in groups {
        let _ = writeln!(
            out,
            "  {}: r = {} m{}, dc = {} m, k = {}, k_R = {}, p = {}; delta_e = {}, p bound (geometric) = {}, p ok = {}, head-on clearance = {}; holds: {}{}",
            g.name,
            g.radius,
            g.look_ahead.map_or(String::new(), |l| format!(
                " (differential drive, l = {l} m: bounds at r + l = {} m)",
                sum_length(g.safety_radius)
            )),
            g.sensing_range,
            g.k,
            g.k_r,
            g.p,
            meters(Some(g.delta_e)),
            bound(g.p_max_geometric),
            yes_no(g.p_ok),
            if g.headon_collides {
                "collides".to_string()
            } else {
                meters(Some(g.headon_min_gap))
            },
            yes_no(g.holds),
            if g.preconditions_failed.is_empty() {
                String::new()
            } else {
                format!(" (failed: {})", g.preconditions_failed.join(", "))
            }
        );
    }
}

fn write_obstacle_pairs(out: &mut String, report: &CheckReport) {
    if !report.obstacle_pairs.is_empty() {
        let _ = writeln!(out, "\nobstacle pairs sensed together (gap <= 2 (r + dc)):");
        for b in &report.obstacle_pairs {
            let _ = writeln!(
                out,
                "  {}-{}: g = {:.6} m ({:?}), delta_s = {:.6} m, p max = {}, p ok: {}",
                b.a,
                b.b,
                b.gap,
                b.method,
                b.delta_s,
                bound(b.p_max),
                yes_no(b.p_ok)
            );
        }
    }
}

/// The arena's facing walls and its corners.
fn write_arena(out: &mut String, arena: &ArenaCheck) {
    let _ = writeln!(
        out,
        "\narena walls facing each other (Theorem 5.1 at g/2 - r):"
    );
    for f in &arena.facing_walls {
        let _ = writeln!(
            out,
            "  {}-{}: g = {:.6} m, delta_s = {:.6} m, p max = {}, p ok: {}",
            f.walls[0],
            f.walls[1],
            f.gap,
            f.delta_s,
            bound(f.p_max),
            yes_no(f.p_ok)
        );
    }
    let _ = writeln!(
        out,
        "arena corners (walls touch: Assumption 2.4 and Theorem 5.1 do not apply):"
    );
    for c in &arena.corners {
        let rest = match (c.rest_gap, c.rest_position) {
            (Some(gap), Some([x, y])) => format!(
                "v_des points into it: rest on the bisector at gap {gap:.6} m to both walls, centre [{x:.6}, {y:.6}]"
            ),
            _ => "v_des does not point into it: no rest point there".to_string(),
        };
        let _ = writeln!(
            out,
            "  {} [{}, {}] (walls {}-{}, {} deg): {rest}",
            c.corner, c.position[0], c.position[1], c.walls[0], c.walls[1], c.interior_angle_deg
        );
    }
}

/// The warnings and any failed preconditions.
fn write_warnings(out: &mut String, report: &CheckReport) {
    if report.warnings.is_empty() {
        let _ = writeln!(out, "\nno warnings");
    } else {
        let _ = writeln!(out, "\nwarnings:");
        for w in &report.warnings {
            let _ = writeln!(out, "  - {}", w.message);
        }
    }
    if !report.preconditions_failed.is_empty() {
        let _ = writeln!(
            out,
            "preconditions failed: {}",
            report.preconditions_failed.join(", ")
        );
    }
}
