//! `Simulation.obstacles`: every obstacle's shape, placement and contact polygon, as
//! Python dicts with numpy arrays.

use numpy::PyArray2;
use numpy::ndarray::Array2;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use swarmsim_api::DVec2;
use swarmsim_core::geometry::{CircumscribedPolygon, Obstacle, Shape};
use swarmsim_core::scenario::Scenario;

/// The contact polygon of every obstacle, in index order: the world vertices,
/// counter-clockwise, of the convex polygon the contact engine uses, `None` for a circle
/// or a segment, which the engine holds exactly. Computed once per simulation: the
/// circumscribed polygons of a large curved field take a while (docs/python.md), and
/// obstacles do not move.
pub struct ContactPolygons(Vec<Option<Vec<DVec2>>>);

impl ContactPolygons {
    /// The polygons of `scenario`'s obstacles, with its collider tolerance.
    pub fn of(scenario: &Scenario) -> Self {
        let tolerance = scenario.simulation.collider_tolerance;
        let polygon = |obstacle: &Obstacle| match &obstacle.shape {
            Shape::Circle(_) | Shape::Capsule(_) => None,
            Shape::Ellipse(_) | Shape::Superellipse(_) => {
                Some(CircumscribedPolygon::around(obstacle, tolerance).vertices)
            }
            Shape::Rectangle(r) => {
                let h = r.half_extents;
                let corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
                Some(world(
                    obstacle,
                    corners.map(|(x, y)| DVec2::new(x * h.x, y * h.y)),
                ))
            }
            Shape::Polygon(p) => Some(world(obstacle, p.vertices().iter().copied())),
        };
        Self(scenario.obstacles.obstacles().iter().map(polygon).collect())
    }
}

/// One dict per obstacle of `scenario`, in index order (the listed obstacles, then each
/// `[[obstacle_field]]`'s, then the arena's walls: the indices of `percepts` and
/// `contacts`): ``kind`` (the scenario's shape name), ``center`` (2,), ``rotation``
/// (rad), the shape's own parameters (``radius``; ``semi_axes`` and ``exponent``;
/// ``half_extents``; ``half_length``; polygon ``vertices`` in the world frame), and
/// ``contact_polygon`` from `polygons` (an array, or ``None``).
pub fn obstacles_list<'py>(
    py: Python<'py>,
    scenario: &Scenario,
    polygons: &ContactPolygons,
) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    let obstacles = scenario.obstacles.obstacles();
    for (index, (obstacle, polygon)) in obstacles.iter().zip(&polygons.0).enumerate() {
        let dict = PyDict::new(py);
        dict.set_item("index", index)?;
        dict.set_item("kind", obstacle.shape.kind())?;
        dict.set_item("center", pair(obstacle.center))?;
        dict.set_item("rotation", obstacle.rotation.to_angle())?;
        match &obstacle.shape {
            Shape::Circle(c) => dict.set_item("radius", c.radius)?,
            Shape::Ellipse(e) => dict.set_item("semi_axes", pair(e.semi_axes))?,
            Shape::Superellipse(e) => {
                dict.set_item("semi_axes", pair(e.semi_axes))?;
                dict.set_item("exponent", e.exponent)?;
            }
            Shape::Rectangle(r) => dict.set_item("half_extents", pair(r.half_extents))?,
            Shape::Capsule(c) => {
                dict.set_item("half_length", c.half_length)?;
                dict.set_item("radius", c.radius)?;
            }
            Shape::Polygon(p) => {
                let vertices = world(obstacle, p.vertices().iter().copied());
                dict.set_item("vertices", points(py, &vertices))?;
            }
        }
        match polygon {
            Some(vertices) => dict.set_item("contact_polygon", points(py, vertices))?,
            None => dict.set_item("contact_polygon", py.None())?,
        }
        list.append(dict)?;
    }
    Ok(list)
}

/// Local points of `obstacle` in the world frame.
fn world(obstacle: &Obstacle, local: impl IntoIterator<Item = DVec2>) -> Vec<DVec2> {
    local.into_iter().map(|p| obstacle.to_world(p)).collect()
}

fn pair(v: DVec2) -> (f64, f64) {
    (v.x, v.y)
}

/// A (K, 2) float64 array of points.
fn points<'py>(py: Python<'py>, points: &[DVec2]) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = points.iter().flat_map(|p| [p.x, p.y]).collect();
    let array = Array2::from_shape_vec((points.len(), 2), flat).expect("two numbers per point");
    PyArray2::from_owned_array(py, array)
}
