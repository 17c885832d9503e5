"""What each robot senses (`contacts`), the obstacle geometry (`obstacles`), and float32
input."""

import numpy as np
import pytest
import swarmsim

from conftest import scenario

ROBOTS_AND_SHAPES = """
name = "accessors"

[simulation]
dt = 0.01
duration = 2.0

[robot]
radius = 0.1
sensing_range = 0.5

[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
avoid_robots = true

[[robots]]
position = [0.0, 0.0]

[[robots]]
position = [0.5, 0.0]

[[robots]]
position = [5.0, 5.0]

[[obstacles]]
shape = "box"
center = [0.25, 0.6]
size = [0.6, 0.2]
rotation_deg = 30.0

[[obstacles]]
shape = "polygon"
vertices = [[-1.0, -1.0], [-0.6, -1.0], [-0.8, -0.7]]

[[obstacles]]
shape = "segment"
from = [3.0, -2.0]
to = [4.0, -2.0]
thickness = 0.1
"""


def test_contacts_hold_every_sensed_obstacle_and_robot():
    sim = swarmsim.Simulation(ROBOTS_AND_SHAPES)
    c = sim.contacts
    assert c["offsets"].shape == (4,) and c["offsets"][0] == 0 and c["offsets"][-1] == len(c["robot"])
    rows = lambda i: slice(c["offsets"][i], c["offsets"][i + 1])
    # Robots 0 and 1 sense each other (0.3 m rim to rim) and the box; robot 2 nothing.
    mine = rows(0)
    assert list(zip(c["source"][mine], c["is_robot"][mine])) == [(0, False), (1, True)]
    assert c["gap"][mine][1] == pytest.approx(0.5 - 0.2, abs=1e-15)
    # The collision vector of a robot points from the other's rim to this centre.
    np.testing.assert_allclose(c["collision_vector"][mine][1], [-0.4, 0.0], atol=1e-15)
    assert list(c["source"][rows(1)]) == [0, 0] and list(c["is_robot"][rows(1)]) == [False, True]
    assert c["offsets"][3] == c["offsets"][2], "robot 2 senses nothing"
    # Obstacle rows agree with the closest obstacle of `percepts`.
    p = sim.percepts
    radius = sim.parameters["radius"]
    for i in range(2):
        obstacle = [k for k in range(c["offsets"][i], c["offsets"][i + 1]) if not c["is_robot"][k]]
        closest = min(obstacle, key=lambda k: c["gap"][k])
        assert c["gap"][closest] == p["gap"][i] and c["source"][closest] == p["obstacle"][i]
        np.testing.assert_array_equal(c["collision_vector"][closest], p["collision_vector"][i])
        assert np.linalg.norm(c["collision_vector"][closest]) - radius == pytest.approx(c["gap"][closest], abs=1e-12)
    assert c["robot"].dtype == np.int64 and c["is_robot"].dtype == np.bool_
    assert c["collision_vector"].shape == (len(c["robot"]), 2)


def test_obstacles_give_each_shape_and_its_contact_polygon():
    sim = swarmsim.Simulation(ROBOTS_AND_SHAPES)
    box, polygon, segment = sim.obstacles
    assert box["kind"] == "box" and box["index"] == 0
    angle = np.deg2rad(30.0)
    assert box["center"] == (0.25, 0.6) and box["rotation"] == pytest.approx(angle, abs=1e-15)
    assert box["half_extents"] == (0.3, 0.1)
    c, s = np.cos(angle), np.sin(angle)
    corners = np.array([[-0.3, -0.1], [0.3, -0.1], [0.3, 0.1], [-0.3, 0.1]]) @ np.array([[c, s], [-s, c]])
    np.testing.assert_allclose(box["contact_polygon"], corners + [0.25, 0.6], atol=1e-15, rtol=0)
    assert polygon["kind"] == "polygon"
    np.testing.assert_allclose(polygon["vertices"], [[-1.0, -1.0], [-0.6, -1.0], [-0.8, -0.7]], atol=1e-15, rtol=0)
    np.testing.assert_array_equal(polygon["contact_polygon"], polygon["vertices"])
    assert segment["kind"] == "segment" and segment["contact_polygon"] is None
    assert segment["half_length"] == pytest.approx(0.5) and segment["radius"] == 0.05
    np.testing.assert_allclose(segment["center"], [3.5, -2.0])


def test_curved_obstacles_get_the_polygon_around_them():
    sim = swarmsim.Simulation(scenario("paper/fig12_four_convex.toml"))
    kinds = [o["kind"] for o in sim.obstacles]
    assert kinds == ["ellipse", "superellipse", "circle", "ellipse"]
    summary = sim.summary()
    for o in sim.obstacles:
        if o["kind"] == "circle":
            assert o["contact_polygon"] is None and o["radius"] > 0
            continue
        vertices = o["contact_polygon"]
        assert vertices.ndim == 2 and vertices.shape[1] == 2 and len(vertices) >= 16
        # Counter-clockwise, convex, and outside the true shape (it contains it).
        edges = np.roll(vertices, -1, axis=0) - vertices
        turns = edges[:, 0] * np.roll(edges, -1, axis=0)[:, 1] - edges[:, 1] * np.roll(edges, -1, axis=0)[:, 0]
        assert np.all(turns > 0)
        local = (vertices - o["center"]) @ np.array(
            [[np.cos(o["rotation"]), -np.sin(o["rotation"])], [np.sin(o["rotation"]), np.cos(o["rotation"])]]
        )
        a, b = o["semi_axes"]
        n = o.get("exponent", 2.0)
        assert np.all(np.abs(local[:, 0] / a) ** n + np.abs(local[:, 1] / b) ** n >= 1.0)
    assert summary["obstacles"] == 4


def test_arena_walls_are_the_last_four_boxes():
    sim = swarmsim.Simulation(scenario("arena/corner_rest.toml"))
    walls = sim.obstacles[-4:]
    assert [w["kind"] for w in walls] == ["box"] * 4
    assert all(w["contact_polygon"].shape == (4, 2) for w in walls)


def test_float32_arrays_are_widened_exactly():
    text = scenario("paper/fig08_single_ellipse.toml").read_text() + "\n[plugins.external]\n"
    wide = swarmsim.Simulation(text)
    narrow = swarmsim.Simulation(text)
    forces = np.array([[0.01, -0.02]], dtype=np.float32)
    wide.set_forces(forces.astype(np.float64))
    narrow.set_forces(forces)
    wide.step(20)
    narrow.step(20)
    np.testing.assert_array_equal(wide.positions, narrow.positions)
    with pytest.raises(ValueError, match="float64 numpy array of shape"):
        narrow.set_forces(np.zeros((1, 2), dtype=np.float16))


def test_overrides_take_numpy_arrays_and_scalars():
    path = scenario("paper/fig10_six_circles.toml")
    listed = swarmsim.Simulation(path, overrides={"controller.v_des": [0.25, 0.0], "controller.p": 0.3})
    numpy = swarmsim.Simulation(
        path, overrides={"controller.v_des": np.array([0.25, 0.0], dtype=np.float32), "controller.p": np.float32(0.3)}
    )
    assert numpy.parameters["v_des"] == listed.parameters["v_des"] == (0.25, 0.0)
    # float32's 0.3 widened exactly is not 0.3: the value given is the value used.
    assert numpy.parameters["p"] == float(np.float32(0.3))


def test_obstacles_are_fresh_each_read():
    sim = swarmsim.Simulation(scenario("paper/fig12_four_convex.toml"))
    first = sim.obstacles
    first[0]["contact_polygon"][:] = 0.0
    first[0]["center"] = None
    again = sim.obstacles
    assert again[0]["center"] == (0.0, 0.95)
    assert np.all(again[0]["contact_polygon"] != 0.0)


def test_radii_and_groups_give_each_robots_body_and_group():
    sim = swarmsim.Simulation(scenario("swarm/mixed_sizes.toml"))
    assert sim.groups[1:] == ["small", "large"]
    ids = sim.group_ids
    assert ids.dtype == np.int64 and ids.shape == (40,)
    names = [sim.groups[i] for i in ids]
    assert names == ["small"] * 24 + ["large"] * 16
    radii = sim.radii
    assert radii.dtype == np.float64 and radii.shape == (40,)
    assert (radii[:24] == 0.05).all() and (radii[24:] == 0.15).all()
    plain = swarmsim.Simulation(scenario("paper/fig08_single_ellipse.toml"))
    assert plain.groups == ["default"]
    assert (plain.group_ids == 0).all()
    assert (plain.radii == plain.parameters["radius"]).all()
