//! The few labelled times (A, B, C, ...) at which the trajectory figure draws the robot
//! disk and its sensing circle, and the time figures draw a vertical line.

use super::closest_obstacle_switches::switch_times;
use super::trajectory_table::TrajectoryTable;

/// A labelled recorded time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MarkedTime {
    /// `A`, `B`, ...
    pub label: char,
    /// The frame index.
    pub frame: usize,
    /// Its time (s).
    pub t: f64,
}

/// Switches less than this far apart (s) belong to one switching episode.
const EPISODE_SEPARATION: f64 = 3.0;

/// Most marks that switching episodes may produce before even spacing is used instead.
const MAX_EPISODE_MARKS: usize = 6;

/// The marked times of a figure about `robots`.
///
/// For one robot whose closest obstacle switches, like the paper's Fig. 12-13, the
/// marks are the start and end of each switching episode (a lone switch gives one mark):
/// where chattering begins and ends, or where the robot hands over from one obstacle to
/// the next. Otherwise, `count` times spread evenly over the interval in which any of
/// `robots` senses an obstacle (or over the whole run if none does).
pub fn marked_times(table: &TrajectoryTable, robots: &[u32], count: usize) -> Vec<MarkedTime> {
    if table.frames() == 0 {
        return Vec::new();
    }
    let episode_times = match robots {
        [robot] => episode_bounds(&switch_times(table, *robot as usize)),
        _ => Vec::new(),
    };
    let times = if !episode_times.is_empty() && episode_times.len() <= MAX_EPISODE_MARKS {
        episode_times
    } else {
        evenly_spaced(table, robots, count)
    };
    let mut marks: Vec<MarkedTime> = Vec::new();
    for t in times {
        let frame = table.frame_at(t);
        if marks.last().is_some_and(|m| m.frame == frame) {
            continue;
        }
        marks.push(MarkedTime {
            label: (b'A' + marks.len() as u8) as char,
            frame,
            t: table.times[frame],
        });
    }
    marks
}

/// First and last switch of each episode; one time for an episode of a single switch.
fn episode_bounds(switches: &[f64]) -> Vec<f64> {
    let mut bounds = Vec::new();
    let mut start = None;
    for (i, &t) in switches.iter().enumerate() {
        let first = *start.get_or_insert(t);
        let ends_here = switches
            .get(i + 1)
            .is_none_or(|&next| next - t > EPISODE_SEPARATION);
        if ends_here {
            bounds.push(first);
            if t > first {
                bounds.push(t);
            }
            start = None;
        }
    }
    bounds
}

fn evenly_spaced(table: &TrajectoryTable, robots: &[u32], count: usize) -> Vec<f64> {
    let sensing = |frame: usize| {
        robots
            .iter()
            .any(|&r| table.sample(frame, r as usize).obstacle.is_some())
    };
    let first = (0..table.frames()).find(|&f| sensing(f));
    let last = (0..table.frames()).rev().find(|&f| sensing(f));
    let (t0, t1) = match (first, last) {
        (Some(a), Some(b)) => (table.times[a], table.times[b]),
        _ => (table.times[0], *table.times.last().expect("frames exist")),
    };
    (0..count)
        .map(|i| t0 + (t1 - t0) * (i + 1) as f64 / (count + 1) as f64)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn episodes_are_bounded_by_their_first_and_last_switch() {
        let switches = [10.0, 10.5, 12.0, 14.0, 30.0, 50.0, 51.0];
        assert_eq!(
            episode_bounds(&switches),
            vec![10.0, 14.0, 30.0, 50.0, 51.0]
        );
    }
}
