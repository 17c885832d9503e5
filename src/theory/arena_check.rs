//! What the paper's guarantees say inside a box arena: the facing walls as a pair of
//! obstacles (Theorem 5.1's geometry-aware bound), and the corners, where two walls meet
//! at a concave corner of the free space and the paper's assumptions do not hold.

use glam::DVec2;
use serde::Serialize;

use crate::geometry::{BoxArena, WALL_NAMES};

use super::no_trap_bound::{geometric_delta_s, largest_admissible_p};
use super::theory_params::TheoryParams;
use crate::model::{CheckWarning, WarningKind};

/// One corner of the free space.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CornerCheck {
    /// `bottom-left`, `bottom-right`, `top-right` or `top-left`.
    pub corner: String,
    /// The corner point of the free space (m).
    pub position: [f64; 2],
    /// Obstacle indices of the two walls that meet there.
    pub walls: [u32; 2],
    /// Angle of the free space at the corner (degrees).
    pub interior_angle_deg: f64,
    /// Always false: the walls touch (gap 0 <= 2r, Assumption 2.4) and the free space is
    /// concave there, so neither Theorem 5.1's bound nor its proof applies.
    pub no_trap_bound_applies: bool,
    /// `true` when `v_des` points into the corner: it has a component toward each wall.
    pub v_des_into_corner: bool,
    /// When `v_des` points into the corner: the gap to each wall at which a robot comes
    /// to rest (m), the sliding-mode equilibrium of the closest-wall switching law on the
    /// corner's bisector, `-k_R phi'(delta) = k (v_1 + v_2)` with `v_i` the component of
    /// `v_des` toward wall `i`.
    pub rest_gap: Option<f64>,
    /// The robot centre at rest (m).
    pub rest_position: Option<[f64; 2]>,
}

/// Two walls facing each other across the free space.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FacingWalls {
    /// Obstacle indices of the two walls.
    pub walls: [u32; 2],
    /// Distance between their inner faces (m).
    pub gap: f64,
    /// `g/2 - r`: the gap of a robot midway between them (m).
    pub delta_s: f64,
    /// The largest `p` satisfying Eq. (49) at `delta_s`; null when the walls are too far
    /// apart to be sensed at once (no bound is needed).
    pub p_max: Option<f64>,
    /// The scenario's `p` is below `p_max`.
    pub p_ok: bool,
}

/// Everything `check` says about an arena.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ArenaCheck {
    /// Corners of the free space, counter-clockwise from `min`.
    pub corners: Vec<CornerCheck>,
    /// Bottom and top, left and right.
    pub facing_walls: Vec<FacingWalls>,
}

/// The corner rest point for a robot driven into a 90° corner at `v_des`.
///
/// The law uses only the closer wall. Off the bisector, the farther wall's component of
/// `v_des` carries the robot toward the bisector; so a robot driven into the corner
/// reaches the bisector and slides on it (in discrete time, it chatters across it). On
/// the bisector both gaps equal `delta`, and the Filippov average of the two
/// repulsions, `R (alpha n_1 + (1 - alpha) n_2)` with `R = -k_R phi'(delta)`, balances
/// `k v_des` at rest when `alpha R = k v_1` and `(1 - alpha) R = k v_2`: so
/// `R = k (v_1 + v_2)`, the head-on balance of Eq. (4) at the speed `v_1 + v_2`
/// instead of `|v_des|`. For `v_des` along the bisector, `v_1 + v_2 = sqrt(2) |v_des|`.
pub fn corner_rest_gap(params: &TheoryParams, toward: [f64; 2]) -> Option<f64> {
    let [v1, v2] = toward;
    (v1 > 0.0 && v2 > 0.0).then(|| params.field.equilibrium_gap(params.k, params.k_r, v1 + v2))
}

impl ArenaCheck {
    /// The arena check for `arena`, whose walls are obstacles `first_wall ..
    /// first_wall + 4`, with desired velocity `v_des`; warnings go to `warnings`.
    pub fn of(
        arena: &BoxArena,
        first_wall: u32,
        params: &TheoryParams,
        v_des: DVec2,
        warnings: &mut Vec<CheckWarning>,
    ) -> Self {
        let r = params.radius;
        let p = params.p();
        let corner_names = ["bottom-left", "bottom-right", "top-right", "top-left"];
        // Outward normals of the free space at each wall: the direction toward it.
        let toward_wall = [DVec2::NEG_Y, DVec2::X, DVec2::Y, DVec2::NEG_X];
        let corners: Vec<CornerCheck> = arena
            .corners()
            .iter()
            .zip(corner_names)
            .map(|(&(position, [a, b]), name)| {
                let toward = [v_des.dot(toward_wall[a]), v_des.dot(toward_wall[b])];
                let rest_gap = corner_rest_gap(params, toward);
                let rest_position = rest_gap.map(|gap| {
                    (position - (toward_wall[a] + toward_wall[b]) * (r + gap)).to_array()
                });
                CornerCheck {
                    corner: name.to_string(),
                    position: position.to_array(),
                    walls: [first_wall + a as u32, first_wall + b as u32],
                    interior_angle_deg: 90.0,
                    no_trap_bound_applies: false,
                    v_des_into_corner: rest_gap.is_some(),
                    rest_gap,
                    rest_position,
                }
            })
            .collect();
        let into: Vec<&CornerCheck> = corners.iter().filter(|c| c.v_des_into_corner).collect();
        let rest = into
            .first()
            .and_then(|c| c.rest_gap.map(|g| format!("; v_des points into the {} corner, where a robot comes to rest {g:.4} m from both walls", c.corner)))
            .unwrap_or_default();
        warnings.push(CheckWarning::new(
            WarningKind::ConcaveCorner,
            format!(
                "the arena's walls meet at 4 concave 90-degree corners of the free space (walls {}-{}): they touch, so Assumption 2.4 fails there, and Theorem 5.1's no-trap bound does not apply at a corner{rest}",
                first_wall,
                first_wall + 3
            ),
        ));
        let size = arena.max - arena.min;
        let facing_walls: Vec<FacingWalls> = [([0usize, 2usize], size.y), ([1, 3], size.x)]
            .into_iter()
            .map(|([a, b], gap)| {
                let delta_s = geometric_delta_s(params, gap);
                let p_max = largest_admissible_p(params, delta_s);
                let p_ok = p_max.is_none_or(|max| p < max);
                if !p_ok {
                    warnings.push(CheckWarning::new(
                        WarningKind::NoTrapBound,
                        format!(
                            "p = {p} is not below {:.4}, the largest p for which Eq. (49) holds between the arena's {} and {} walls (g = {gap:.4} m, delta_s = {delta_s:.4} m)",
                            p_max.unwrap_or(0.0),
                            WALL_NAMES[a],
                            WALL_NAMES[b]
                        ),
                    ));
                }
                FacingWalls {
                    walls: [first_wall + a as u32, first_wall + b as u32],
                    gap,
                    delta_s,
                    p_max,
                    p_ok,
                }
            })
            .collect();
        Self {
            corners,
            facing_walls,
        }
    }
}
