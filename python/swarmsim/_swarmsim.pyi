"""Type stubs of the swarmsim extension module."""

import os
import pathlib
from typing import Any, Mapping, Optional, TypedDict, Union

import numpy as np
import numpy.typing as npt

__version__: str

Scenario = Union[str, "os.PathLike[str]"]
"""A scenario file's path, or the scenario's TOML text."""

OverrideValue = Union[bool, int, float, str, list[Any], dict[str, Any]]

class ScenarioError(ValueError):
    """A scenario that cannot be run. The message is the command line's text:
    ``file:line:column: `key` = value: reason`` (``<string>`` for TOML text)."""

class Percepts(TypedDict):
    """The closest sensed obstacle of each robot, as in trajectory.csv."""

    gap: npt.NDArray[np.float64]
    """(N,) rim-to-boundary gap (m); NaN when nothing is sensed."""
    collision_vector: npt.NDArray[np.float64]
    """(N, 2) vector from the closest boundary point to the centre (m); NaN when none."""
    obstacle: npt.NDArray[np.int64]
    """(N,) obstacle index in scenario order; -1 when none."""

class Contacts(TypedDict):
    """Everything each robot senses, one row per contact, robot by robot (in id order),
    each robot's contacts ordered by source (obstacles first, then robots)."""

    robot: npt.NDArray[np.int64]
    """(M,) the sensing robot's id."""
    source: npt.NDArray[np.int64]
    """(M,) what is sensed: an obstacle index (``is_robot`` false) or a robot id."""
    is_robot: npt.NDArray[np.bool_]
    """(M,) whether the contact is another robot (sensed when ``avoid_robots``)."""
    gap: npt.NDArray[np.float64]
    """(M,) rim-to-boundary gap (m), <= 0 in contact."""
    collision_vector: npt.NDArray[np.float64]
    """(M, 2) the paper's ``d = q - q_P``, from the sensed boundary point to the centre (m)."""
    offsets: npt.NDArray[np.int64]
    """(N + 1,) robot i's rows are ``offsets[i]:offsets[i + 1]``."""

class ObstacleGeometry(TypedDict, total=False):
    """One obstacle's shape and placement; the shape's keys depend on ``kind``."""

    index: int
    """Index in ``percepts``, ``contacts`` and events.csv."""
    kind: str
    """``circle``, ``ellipse``, ``superellipse``, ``box``, ``segment`` or ``polygon``."""
    center: tuple[float, float]
    """World position of the shape's centre (m)."""
    rotation: float
    """Counter-clockwise rotation (rad)."""
    radius: float
    """circle; segment (its thickness radius)."""
    semi_axes: tuple[float, float]
    """ellipse, superellipse."""
    exponent: float
    """superellipse."""
    half_extents: tuple[float, float]
    """box."""
    half_length: float
    """segment."""
    vertices: npt.NDArray[np.float64]
    """polygon: (K, 2) world vertices, counter-clockwise."""
    contact_polygon: Optional[npt.NDArray[np.float64]]
    """(K, 2) world vertices, counter-clockwise, of the convex polygon the contact
    engine uses (a box's corners, a polygon's vertices, the circumscribed polygon of an
    ellipse or superellipse); None for a circle or a segment, held exactly."""

class Collisions(TypedDict):
    """Collisions counted so far from the engine's contacts."""

    robot_obstacle: int
    robot_robot: int
    payload_obstacle: int
    robot_payload: int

class CollisionEvent(TypedDict):
    """One collision start, with the columns of events.csv."""

    t: float
    kind: str
    robot: int
    other: int
    x: float
    y: float
    depth: float

class Parameters(TypedDict):
    """Scenario values a Python controller needs."""

    dt: float
    k: float
    k_r: float
    p: float
    v_des: tuple[float, float]
    mass: float
    radius: float
    sensing_range: float

def run(
    scenario: Scenario,
    out: Optional[Union[str, "os.PathLike[str]"]] = None,
    overrides: Optional[Mapping[str, OverrideValue]] = None,
    threads: Optional[int] = None,
    force: bool = False,
) -> dict[str, Any]:
    """Runs `scenario` to its end and returns the contents of summary.json.

    With `out`, writes the run directory as ``swarmsim run --out OUT`` does
    (trajectory.csv, events.csv, summary.json, scenario.toml), refusing a non-empty
    directory unless `force`. Without it nothing is written. `overrides` sets dotted
    keys (``{"controller.p": 0.3, "obstacles[1].center": [2.0, 0.0]}``) in the scenario
    text before it is validated. The GIL is released while the run goes.

    Raises ScenarioError for a bad scenario, OSError when the output cannot be written,
    RuntimeError when the run stops (a non-finite state); with `out`, the records written
    until then are kept in ``OUT.incomplete`` (as ``swarmsim run`` keeps them), and the
    message says where.
    """

class Simulation:
    """A scenario stepped from Python.

    Positions, velocities and percepts are numpy arrays with one row per robot, in robot
    id order. With ``[plugins.external]`` in the scenario, the forces come from
    `set_forces` instead of the paper's controller. Arrays passed in may be float32:
    they are widened to float64 exactly; other dtypes are refused.

    With `out`, it writes a run directory as it steps, through the run path of
    ``swarmsim run``; ``finish()`` (or leaving a ``with`` block) ends it.
    """

    def __init__(
        self,
        scenario: Scenario,
        overrides: Optional[Mapping[str, OverrideValue]] = None,
        threads: Optional[int] = None,
        out: Optional[Union[str, "os.PathLike[str]"]] = None,
        force: bool = False,
    ) -> None:
        """Builds the simulation. `threads` sizes the worker pool, once per process.

        With `out`, the run directory is opened as ``swarmsim run --out OUT`` opens it
        (staged beside OUT and locked, a non-empty OUT refused unless `force`) and the
        records are written as the simulation steps; `finish` writes summary.json and
        moves the directory to OUT. No checkpoints are written.

        Raises ScenarioError for a bad scenario (an ``[expect]`` key no summary has
        included, before anything is written), ValueError for a thread count the pool
        cannot have, OSError for a directory that cannot be used.
        """
    def step(self, n: int = 1) -> int:
        """Advances `n` steps with the GIL released and returns the steps run; forces
        set by `set_forces` hold for all of them. With `out`, a run stops where
        ``swarmsim run`` stops (every goal reached, with ``[goals] stop_when_arrived``):
        fewer than `n` steps, then 0. Raises ValueError past the scenario's duration,
        RuntimeError when the state becomes non-finite (with `out`, the records are
        then kept in ``<out>.incomplete`` and the message says so) or after `finish`."""
    def finish(self) -> dict[str, Any]:
        """Ends the run directory given as `out` and returns its summary.json: the final
        state is observed, the summary (warnings and ``[expect]`` outcomes included)
        written, the directory moved to `out`. Before the end (neither the duration nor
        a stop reached) the run is ``"interrupted"`` and goes to ``<out>.interrupted``.
        Raises RuntimeError without `out`, or when already finished."""
    @property
    def run_directory(self) -> Optional[pathlib.Path]:
        """Where the finished run directory went (`out` or ``<out>.interrupted``);
        None before `finish`, or without `out`."""
    def __enter__(self) -> "Simulation": ...
    def __exit__(self, exc_type: Any, exc: Any, traceback: Any) -> bool:
        """Finishes the run directory: as `finish` without an exception, as an
        interrupted run (``interrupted_by`` SIGINT) on KeyboardInterrupt; on any other
        exception the records are kept in ``<out>.incomplete`` with incomplete.txt
        naming it, and no summary. A Simulation released unfinished is kept the same
        way. Never suppresses the exception."""
    @property
    def time(self) -> float:
        """Simulation time (s)."""
    @property
    def steps(self) -> int:
        """Steps run so far."""
    @property
    def total_steps(self) -> int:
        """Steps in the scenario's whole duration."""
    @property
    def dt(self) -> float:
        """Time step (s)."""
    @property
    def robots(self) -> int:
        """Number of robots N."""
    @property
    def positions(self) -> npt.NDArray[np.float64]:
        """Robot centres (m), a new (N, 2) float64 array."""
    @property
    def velocities(self) -> npt.NDArray[np.float64]:
        """Robot velocities (m/s), a new (N, 2) float64 array."""
    @property
    def radii(self) -> npt.NDArray[np.float64]:
        """Each robot's radius (m), a new (N,) float64 array."""
    @property
    def groups(self) -> list[str]:
        """The scenario's robot group names, by group index (``[robot]``'s first)."""
    @property
    def group_ids(self) -> npt.NDArray[np.int64]:
        """Each robot's index into ``groups``, a new (N,) int64 array; -1 for a robot a
        plugin added."""
    @property
    def percepts(self) -> Percepts:
        """What each robot senses in the current state: its closest obstacle."""
    def paper_obstacle_force(self) -> npt.NDArray[np.float64]:
        """The paper's repulsive term ``-m k_R phi'(delta*) e_d*`` (N) for the closest
        sensed contact of each robot in the current state, (N, 2); zero rows where
        nothing is sensed."""
    def observations(
        self,
        k_obstacles: int = 1,
        k_robots: int = 4,
        robot_range: Optional[float] = None,
        rays: bool = False,
        frame: str = "world",
    ) -> npt.NDArray[np.float64]:
        """Every robot's observation in the current state, as the learning environments
        build it, (N, 4 + 3 k_obstacles + 5 k_robots [+ beams]); in the world's axes, or
        with ``frame="robot"`` in each differential-drive robot's."""
    def in_world_axes(self, vectors: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """(N, 2) vectors given in each robot's axes, in the world's (turned by a
        differential-drive robot's heading; unchanged for a holonomic robot)."""
    @property
    def max_wheel_speeds(self) -> npt.NDArray[np.float64]:
        """Each robot's largest wheel speed (m/s), (N,); NaN for a holonomic robot."""
    def set_wheel_speeds(self, speeds: npt.ArrayLike) -> None:
        """Left and right wheel speeds (m/s), (N, 2), from the next step on; every robot
        must be a differential drive."""
    def paper_obstacle_acceleration(self) -> npt.NDArray[np.float64]:
        """The paper's repulsive term as an acceleration ``-k_R phi'(delta*) e_d*``
        (m/s^2), (N, 2): ``mass * (-k * (v - v_des) + a)`` rounds as the built-in law,
        so it reproduces the built-in records bit for bit."""
    @property
    def contacts(self) -> Contacts:
        """Everything each robot senses in the current state (obstacles, and robots
        when they sense each other), with the collision vectors."""
    @property
    def obstacles(self) -> list[ObstacleGeometry]:
        """Every obstacle's geometry, in index order (listed, generated fields, arena
        walls)."""
    def set_forces(self, forces: npt.NDArray[np.float64]) -> None:
        """Sets the force (N) of every robot from the next step on: a float64 array of
        shape (N, 2), finite. Needs ``[plugins.external]``; actuator limits still apply.

        Raises ValueError naming the expected shape for a wrong shape or dtype,
        RuntimeError without ``[plugins.external]``.
        """
    @property
    def goals(self) -> npt.NDArray[np.float64]:
        """Each robot's goal (m), a new (N, 2) float64 array; NaN rows for robots
        without one."""
    @property
    def desired_velocities(self) -> npt.NDArray[np.float64]:
        """Each robot's desired velocity (m/s) as the controller last read it (its
        goal's, the scenario's ``v_des`` or the one set from Python), (N, 2)."""
    @property
    def arrived(self) -> npt.NDArray[np.bool_]:
        """Whether each robot has reached its goal, a new (N,) bool array."""
    def set_goals(self, goals: npt.NDArray[np.float64]) -> None:
        """Gives every robot one new goal (m), a finite (N, 2) float64 array, from
        where it is now (waypoints and earlier arrivals are dropped). Needs
        ``[goals]`` in the scenario; raises ValueError otherwise, or for a wrong shape.
        """
    def set_desired_velocities(
        self, velocities: npt.NDArray[np.float64] | None
    ) -> None:
        """Sets each robot's desired velocity (m/s) from the next step on, a finite
        (N, 2) float64 array, overriding goals and ``v_des`` while set; ``None`` hands
        it back to the scenario. The paper's law regulates to it."""
    @property
    def collisions(self) -> Collisions:
        """Collisions counted so far."""
    def events(self) -> list[CollisionEvent]:
        """Collisions that started since the last call."""
    def summary(self) -> dict[str, Any]:
        """The summary of the state reached so far, with summary.json's keys."""
    @property
    def parameters(self) -> Parameters:
        """Scenario values a controller needs."""

class BatchedEnv:
    """``num_envs`` navigation environments over one scenario, one agent per robot,
    stepped together in Rust on the worker pool with the GIL released. Observations,
    rewards, terminations and truncation are ``NavigationEnv``'s; finished worlds reset
    on the next step (Gymnasium's next-step autoreset), with seed ``previous + num_envs``."""

    DEFAULT_REWARD_WEIGHTS: dict[str, float]
    """The reward terms and their default weights."""

    def __init__(
        self,
        scenario: Scenario,
        num_envs: int,
        *,
        action: str = "desired_velocity",
        k_obstacles: int = 1,
        k_robots: int = 4,
        rays: bool = False,
        robot_range: Optional[float] = None,
        frame: str = "world",
        frame_skip: int = 10,
        max_steps: Optional[int] = None,
        action_bound: Optional[float] = None,
        reward_weights: Optional[Mapping[str, float]] = None,
        overrides: Optional[Mapping[str, OverrideValue]] = None,
        threads: Optional[int] = None,
    ) -> None:
        """``action``: ``"desired_velocity"`` (m/s), ``"force"`` (N) or
        ``"wheel_speeds"`` (m/s, differential drives only). ``frame``: ``"world"`` or
        ``"robot"`` (axes along a differential-drive robot's heading; a holonomic robot's
        are the world's), for observation vectors and vector actions."""
    def reset(
        self, seed: Union[None, int, list[int]] = None
    ) -> tuple[npt.NDArray[np.float64], dict[str, npt.NDArray[Any]]]:
        """Starts every world: observations (num_envs, n_agents, observation_dim) and
        infos ``active`` (num_envs, n_agents) and ``seeds`` (num_envs,). World ``i`` gets
        ``seed + i`` (the scenario's seed when None), or ``seed[i]`` for a list."""
    def step(
        self, actions: npt.NDArray[np.floating[Any]]
    ) -> tuple[
        npt.NDArray[np.float64],
        npt.NDArray[np.float64],
        npt.NDArray[np.bool_],
        npt.NDArray[np.bool_],
        dict[str, npt.NDArray[Any]],
    ]:
        """One step of every world with actions (num_envs, n_agents, 2): observations,
        rewards (num_envs, n_agents), terminations (arrived) and truncations, and infos
        ``active``, ``autoreset`` (num_envs,) and ``seeds``."""
    def state(self) -> npt.NDArray[np.float64]:
        """Every robot's ``x, y, vx, vy``, shape (num_envs, n_agents, 4)."""
    @property
    def num_envs(self) -> int: ...
    @property
    def n_agents(self) -> int: ...
    @property
    def radii(self) -> npt.NDArray[np.float64]:
        """Each agent's radius (m), a new (n_agents,) float64 array by robot id; the same
        in every world."""
    @property
    def groups(self) -> list[str]:
        """The scenario's robot group names, by group index (``[robot]``'s first)."""
    @property
    def group_ids(self) -> npt.NDArray[np.int64]:
        """Each agent's index into ``groups``, a new (n_agents,) int64 array by robot id;
        the same in every world."""
    @property
    def observation_dim(self) -> int:
        """``4 + 3 k_obstacles + 5 k_robots``, plus one per beam with ``rays``."""
    @property
    def rays(self) -> int:
        """Beam ranges per observation (0 without ``rays``)."""
    @property
    def k_obstacles(self) -> int: ...
    @property
    def k_robots(self) -> int: ...
    @property
    def robot_range(self) -> float: ...
    @property
    def action_bound(self) -> float: ...
    @property
    def action(self) -> str: ...
    @property
    def frame(self) -> str: ...
    @property
    def max_steps(self) -> int: ...
    @property
    def frame_skip(self) -> int: ...
    @property
    def threads(self) -> int: ...
    @property
    def reward_weights(self) -> dict[str, float]: ...

PathLike = Union[str, "os.PathLike[str]"]

class CampaignRun:
    """One run of a `Campaign`: its id (its directory's name under ``runs/``), design
    entry, seed, axis values and resolved scenario."""

    @property
    def id(self) -> str: ...
    @property
    def index(self) -> int: ...
    @property
    def replicate(self) -> int: ...
    @property
    def seed(self) -> int: ...
    @property
    def values(self) -> dict[str, Any]:
        """The axis values of the run's design point, by axis key."""
    @property
    def scenario(self) -> str:
        """The resolved scenario text (axis values and seed applied)."""
    @property
    def directory(self) -> pathlib.Path: ...
    @property
    def complete(self) -> bool:
        """Whether run.json says completed with this scenario, now."""

class Campaign:
    """A campaign file's runs stepped from Python into the layout ``swarmsim sweep``
    writes (``campaign.json``, ``runs/<id>/`` with ``run.json``), so that ``sweep merge``,
    ``sweep plot`` and ``sweep`` itself read them. The directory is locked against
    sweeps until `close` or the end of a ``with`` block.

    Raises ScenarioError for a bad campaign or design point (before any run), OSError
    for a directory in use by a sweep or holding another campaign (unless `force`)."""

    def __init__(self, campaign: PathLike, out: PathLike, force: bool = False) -> None: ...
    @property
    def directory(self) -> pathlib.Path: ...
    @property
    def runs(self) -> list[CampaignRun]:
        """Every run of the design, in index order."""
    def pending(self) -> list[CampaignRun]:
        """The runs not complete now; a failed run is pending again."""
    def simulation(self, run: Union[CampaignRun, str], threads: Optional[int] = None) -> Simulation:
        """A Simulation writing the run's directory. ``finish()`` at the scenario's end
        completes the run; ending it earlier, an exception in a ``with`` block or
        releasing it unfinished records the run as failed in run.json."""
    def merge(self) -> dict[str, Any]:
        """Writes results.csv as ``swarmsim sweep merge``; returns path, rows, failed,
        missing, stale, duplicates and whole."""
    def close(self) -> None: ...
    def __enter__(self) -> "Campaign": ...
    def __exit__(self, *exc: object) -> bool: ...
