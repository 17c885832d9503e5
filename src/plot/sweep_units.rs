//! Units of the quantities a campaign figure puts on its axes, so a `--check` value is
//! drawn where its unit belongs (along x, or on the metric's axis) or refused.

/// A physical unit, or the controller's shape parameter `p` (dimensionless, but only
/// comparable with other values of `p`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unit {
    /// Metres.
    Metre,
    /// Seconds.
    Second,
    /// Metres per second.
    MetrePerSecond,
    /// Per second (the velocity gain `k`).
    PerSecond,
    /// The repulsion gain `k_R`.
    RepulsionGain,
    /// The potential's shape parameter `p`.
    ShapeParameter,
    /// A count (collisions, robots, steps).
    Count,
}

impl std::fmt::Display for Unit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Metre => "m",
            Self::Second => "s",
            Self::MetrePerSecond => "m/s",
            Self::PerSecond => "1/s",
            Self::RepulsionGain => "k_R units",
            Self::ShapeParameter => "the shape parameter p",
            Self::Count => "a count",
        })
    }
}

/// The unit of a `swarmsim check --json` quantity.
pub fn check_unit(key: &str) -> Option<Unit> {
    Some(match key {
        "p" | "p_max_theorem" | "p_max_geometric" => Unit::ShapeParameter,
        "k" => Unit::PerSecond,
        "k_r" => Unit::RepulsionGain,
        "v_des" | "headon_v0" => Unit::MetrePerSecond,
        "dt" => Unit::Second,
        "sensing_range"
        | "robot_radius"
        | "delta_e"
        | "delta_e_as_printed_eq5"
        | "min_obstacle_gap"
        | "gap_tolerance"
        | "delta_s_theorem"
        | "delta_s_geometric"
        | "headon_min_gap"
        | "headon_error_estimate" => Unit::Metre,
        _ => return None,
    })
}

/// The unit of a campaign axis, from its scenario key.
pub fn axis_unit(key: &str) -> Option<Unit> {
    let last = key.rsplit('.').next().unwrap_or(key);
    Some(match (key, last) {
        ("controller.p", _) => Unit::ShapeParameter,
        ("controller.k", _) => Unit::PerSecond,
        ("controller.k_r", _) => Unit::RepulsionGain,
        (_, "v_des") => Unit::MetrePerSecond,
        (_, "duration" | "dt") => Unit::Second,
        (_, "count") => Unit::Count,
        (_, "radius" | "sensing_range" | "min_spacing" | "spacing" | "half_width") => Unit::Metre,
        _ => return None,
    })
}

/// The unit of a `results.csv` metric column (a `summary.json` key).
pub fn metric_unit(column: &str) -> Option<Unit> {
    Some(match column {
        "min_gap" | "min_robot_gap" | "max_collider_deviation" | "trapped.threshold_m" => {
            Unit::Metre
        }
        "sim_time" | "wall_time_s" | "dt" | "trapped.window_s" => Unit::Second,
        "final_velocity_error_max" => Unit::MetrePerSecond,
        "robots" | "obstacles" | "steps" | "switches" | "converged" | "trapped.count" => {
            Unit::Count
        }
        c if c.starts_with("collisions.") || c.starts_with("analytic_collisions.") => Unit::Count,
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delta_e_goes_with_gaps_and_p_max_with_p() {
        assert_eq!(check_unit("delta_e"), metric_unit("min_gap"));
        assert_eq!(check_unit("p_max_geometric"), axis_unit("controller.p"));
        assert_ne!(check_unit("delta_e"), axis_unit("controller.p"));
        assert_eq!(axis_unit("spawn.0.count"), Some(Unit::Count));
        assert_eq!(metric_unit("collisions.robot_obstacle"), Some(Unit::Count));
        assert_eq!(metric_unit("goal_seek.arrive"), None);
    }
}
