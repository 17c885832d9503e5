"""swarmsim from Python: run scenarios, step simulations with numpy state, and drive
robots from Python controllers.

- ``swarmsim.run(scenario, out=None, overrides=None)`` runs a scenario to its end and
  returns the contents of ``summary.json`` as a dict.
- ``swarmsim.Simulation(scenario, overrides=None, threads=None, out=None)`` steps a
  scenario from Python; positions, velocities, percepts, sensed contacts and obstacle
  geometry are numpy arrays. With ``out`` it writes the run directory ``swarmsim run``
  writes, ended by ``finish()`` or a ``with`` block.
- A scenario with a ``[plugins.external]`` table takes its forces from
  ``Simulation.set_forces`` instead of the paper's controller;
  ``Simulation.paper_obstacle_force()`` gives the paper's obstacle term to keep.
- ``swarmsim.Campaign(campaign, out)`` steps a campaign file's runs from Python
  (``pending()``, ``simulation(run)``) into the directory ``swarmsim sweep`` writes, so
  ``sweep merge`` and ``sweep plot`` read runs whose controller is in Python.
- ``swarmsim.pettingzoo_env.NavigationEnv``: a PettingZoo ``ParallelEnv`` over any
  scenario, one agent per robot (the ``learning`` extra).
- ``swarmsim.BatchedEnv(scenario, num_envs, ...)``: ``num_envs`` worlds stepped together
  in Rust with numpy arrays of shape ``(num_envs, n_agents, dim)``, and
  ``swarmsim.vector_env.NavigationVectorEnv``, its Gymnasium ``VectorEnv``.
- ``swarmsim.TRAJECTORY_DTYPES`` and ``swarmsim.EVENT_DTYPES``: the records' column types,
  for reading a CSV record with the types its Parquet twin has.
"""

from ._swarmsim import BatchedEnv, Campaign, CampaignRun, ScenarioError, Simulation, __version__, run
from .record_dtypes import EVENT_DTYPES, TRAJECTORY_DTYPES

__all__ = [
    "BatchedEnv",
    "Campaign",
    "CampaignRun",
    "EVENT_DTYPES",
    "ScenarioError",
    "Simulation",
    "TRAJECTORY_DTYPES",
    "run",
    "__version__",
]
