//! What robots are asked to do, resolved from the scenario: goals, waypoints, and
//! constant desired velocities per robot.

use glam::DVec2;

pub use super::goal_schema::OnArrival;

/// How goals are sought (`[goals]`, checked, defaults applied).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GoalParams {
    /// Preferred speed `v0` (m/s).
    pub v0: f64,
    /// Distance to the goal inside which the desired speed shrinks linearly (m).
    pub slow_radius: f64,
    /// Distance to the goal within which it is reached (m).
    pub arrival_radius: f64,
    /// What a robot does at its last goal.
    pub on_arrival: OnArrival,
    /// End the run once every robot with a final goal has reached it.
    pub stop_when_arrived: bool,
    /// Window of the stuck test (s).
    pub stuck_window: f64,
    /// Net displacement over the window below which a robot that has not arrived is
    /// stuck (m).
    pub stuck_distance: f64,
}

/// One robot's goals: visited in order, the last one its goal.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotTask {
    /// The waypoints then the goal (at least one point).
    pub points: Vec<DVec2>,
    /// Start over at the first point after the last one, for ever: the robot never
    /// arrives.
    pub looping: bool,
}

impl RobotTask {
    /// The last point.
    pub fn goal(&self) -> DVec2 {
        *self.points.last().expect("a task has at least one point")
    }

    /// Length of the polyline from `start` through every point (m): the shortest path
    /// in free space.
    pub fn straight_length(&self, start: DVec2) -> f64 {
        let mut length = 0.0;
        let mut from = start;
        for &p in &self.points {
            length += (p - from).length();
            from = p;
        }
        length
    }
}

/// Every robot's task and desired velocity, indexed by robot id (the scenario's robots;
/// robots a plugin adds have neither).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NavigationPlan {
    /// Each robot's goals, if it has any; empty when no robot has a goal.
    pub tasks: Vec<Option<RobotTask>>,
    /// Each robot's constant desired velocity, if it replaces `[controller] v_des`; empty
    /// when no robot has its own.
    pub v_des: Vec<Option<DVec2>>,
    /// `[goals]`, present whenever a robot has a goal.
    pub params: Option<GoalParams>,
}

impl NavigationPlan {
    /// Whether any robot has a goal.
    pub fn has_goals(&self) -> bool {
        self.tasks.iter().any(Option::is_some)
    }

    /// Robot `id`'s task.
    pub fn task(&self, id: usize) -> Option<&RobotTask> {
        self.tasks.get(id).and_then(Option::as_ref)
    }

    /// Robot `id`'s constant desired velocity, when it has its own.
    pub fn constant_v_des(&self, id: usize) -> Option<DVec2> {
        self.v_des.get(id).copied().flatten()
    }

    /// The largest desired speed any robot's own velocity or goal asks for (m/s): `v0`
    /// with goals, the largest per-robot `v_des`; zero when neither exists.
    pub fn speed_bound(&self) -> f64 {
        let own = self.v_des.iter().flatten().map(|v| v.length());
        let goals = self.params.filter(|_| self.has_goals()).map(|p| p.v0);
        own.chain(goals).fold(0.0, f64::max)
    }
}
