"""The simulated B-LEARN cell in PyBullet (the only package that imports pybullet).

>>> from cell.sim import SimCell
>>> from cell.sim.training import run_episode
>>> with SimCell(seed=0) as sim:
...     ep = run_episode(sim, "approach-ungrasp", "object-still")
>>> ep.labels["behavior"], ep.window.shape
('failure', (15, 6))
"""
from .scene import CHANNELS, FAULT_KINDS, SimCell

__all__ = ["SimCell", "CHANNELS", "FAULT_KINDS"]
