//! `Simulation.contacts`: everything each robot senses (obstacles and, where robots sense
//! each other, robots), with the paper's collision vectors, as flat numpy arrays.

use bevy_ecs::prelude::{Entity, World};
use numpy::ndarray::{Array1, Array2};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use swarmsim_api::{ContactSource, Percept};

/// The contacts in the percepts of `robots` (entities in id order) as a dict of arrays,
/// one row per contact, robot by robot, each robot's in its percept's order (by source):
/// ``robot`` (M,) int64, ``source`` (M,) int64 (an obstacle index or a robot id),
/// ``is_robot`` (M,) bool, ``gap`` (M,) float64, ``collision_vector`` (M, 2) float64,
/// and ``offsets`` (N + 1,) int64: robot i's rows are ``offsets[i]:offsets[i + 1]``.
pub fn contacts_dict<'py>(
    py: Python<'py>,
    world: &World,
    robots: &[Entity],
) -> PyResult<Bound<'py, PyDict>> {
    let mut offsets = Vec::with_capacity(robots.len() + 1);
    offsets.push(0i64);
    let (mut robot, mut source, mut is_robot, mut gap, mut vector) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (id, &entity) in robots.iter().enumerate() {
        let percept = world.get::<Percept>(entity).expect("robots have a Percept");
        for contact in &percept.contacts {
            robot.push(id as i64);
            let (index, other_robot) = match contact.source {
                ContactSource::Obstacle(i) => (i, false),
                ContactSource::Robot(r) => (r, true),
            };
            source.push(i64::from(index));
            is_robot.push(other_robot);
            gap.push(contact.gap);
            vector.extend([contact.collision_vector.x, contact.collision_vector.y]);
        }
        offsets.push(robot.len() as i64);
    }
    let rows = robot.len();
    let dict = PyDict::new(py);
    dict.set_item("robot", PyArray1::from_vec(py, robot))?;
    dict.set_item("source", PyArray1::from_vec(py, source))?;
    dict.set_item("is_robot", PyArray1::from_vec(py, is_robot))?;
    dict.set_item("gap", PyArray1::from_owned_array(py, Array1::from(gap)))?;
    let vector = Array2::from_shape_vec((rows, 2), vector).expect("two numbers per contact");
    dict.set_item("collision_vector", PyArray2::from_owned_array(py, vector))?;
    dict.set_item("offsets", PyArray1::from_vec(py, offsets))?;
    Ok(dict)
}
