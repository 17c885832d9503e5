//! Which robots a figure singles out: a `--robots` list, or a default that prefers the
//! robots something happened to.

use super::plot_error::PlotError;
use super::run_record::RunRecord;

/// Most robots the default selection picks; more lines make the time plots unreadable.
pub const DEFAULT_SELECTION_SIZE: usize = 8;

/// Parses `"0,3,5-9"` into sorted, distinct robot ids, each below `robots`.
pub fn parse_robot_list(list: &str, robots: usize) -> Result<Vec<u32>, PlotError> {
    let mut ids = Vec::new();
    for item in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let id = |text: &str| {
            text.trim()
                .parse::<u32>()
                .map_err(|_| PlotError::Selection(format!("`{text}` is not a robot id")))
        };
        let (first, last) = match item.split_once('-') {
            Some((a, b)) => (id(a)?, id(b)?),
            None => (id(item)?, id(item)?),
        };
        if first > last {
            return Err(PlotError::Selection(format!("range `{item}` is empty")));
        }
        if last as usize >= robots {
            return Err(PlotError::Selection(format!(
                "robot {last} does not exist: the run has robots 0..={}",
                robots.saturating_sub(1)
            )));
        }
        ids.extend(first..=last);
    }
    if ids.is_empty() {
        return Err(PlotError::Selection("the list names no robot".to_string()));
    }
    ids.sort_unstable();
    ids.dedup();
    Ok(ids)
}

/// Up to [`DEFAULT_SELECTION_SIZE`] robots: trapped ones first, then those that
/// collided, then the lowest ids; returned sorted.
pub fn default_selection(record: &RunRecord) -> Vec<u32> {
    let robots = record.robots() as u32;
    let mut ids: Vec<u32> = Vec::new();
    let candidates = record
        .summary
        .trapped
        .robots
        .iter()
        .map(|t| t.robot)
        .chain(record.collisions.iter().map(|c| c.robot))
        .chain(0..robots);
    for id in candidates {
        if ids.len() == DEFAULT_SELECTION_SIZE {
            break;
        }
        if id < robots && !ids.contains(&id) {
            ids.push(id);
        }
    }
    ids.sort_unstable();
    ids
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_and_ranges_are_merged_sorted_and_distinct() {
        assert_eq!(parse_robot_list("5-7, 0,6", 10).unwrap(), vec![0, 5, 6, 7]);
    }

    #[test]
    fn ids_beyond_the_run_and_bad_items_are_errors() {
        assert!(parse_robot_list("3", 3).is_err());
        assert!(parse_robot_list("1-x", 3).is_err());
        assert!(parse_robot_list("2-1", 3).is_err());
        assert!(parse_robot_list(" , ", 3).is_err());
    }
}
