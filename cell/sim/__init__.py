"""The simulated B-LEARN cell in PyBullet (the only package that imports pybullet)."""
