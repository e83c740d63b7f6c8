"""The simulated B-LEARN cell in PyBullet (the only package that imports pybullet).

>>> from cell.sim import SimCell, run_episode
>>> with SimCell(seed=0) as sim:
...     ep = run_episode(sim, "approach-ungrasp", "object-still")
>>> ep.labels["behavior"], ep.window.shape
('failure', (15, 6))
"""
from .episodes import Episode, run_episode
from .faults import FAULT_KINDS, PROVOKE_KINDS, Provocation
from .scene import SimCell

__all__ = ["SimCell", "run_episode", "Episode", "Provocation", "PROVOKE_KINDS", "FAULT_KINDS"]
