"""The model families of the benchmark, each a function of n (and a seed)."""

from __future__ import annotations

import numpy as np


def sparse(n: int, seed: int = 0) -> np.ndarray:
    """Random clutter with room between boxes: many components, few contacts."""
    rng = np.random.default_rng(seed)
    lo = rng.uniform(0, 2.4 * n ** (1 / 3), (n, 3))
    return np.stack([lo, lo + rng.uniform(0.3, 1.5, (n, 3))], axis=1)


def dense(n: int, seed: int = 0) -> np.ndarray:
    """Random clutter packed tight: few components, many contacts per box."""
    rng = np.random.default_rng(seed)
    lo = rng.uniform(0, n ** (1 / 3), (n, 3))
    return np.stack([lo, lo + rng.uniform(0.5, 2.0, (n, 3))], axis=1)


def lattice(n: int, seed: int = 0) -> np.ndarray:
    """Unit cubes stacked face to face in an m x m x m block: every height ties."""
    m = max(1, round(n ** (1 / 3)))
    grid = np.stack(np.meshgrid(*[np.arange(m)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
    lo = grid.astype(float)
    return np.stack([lo, lo + 1.0], axis=1)


def bars(n: int, seed: int = 0) -> np.ndarray:
    """Long bars crossing in two layers: every bar meets half the others (k ~ n^2 / 4)."""
    half = max(1, n // 2)
    length = 2.0 * half
    along_x = [[[0, 2 * i, 0], [length, 2 * i + 1, 1]] for i in range(half)]
    along_y = [[[2 * j, 0, 0.5], [2 * j + 1, length, 1.5]] for j in range(n - half)]
    return np.array(along_x + along_y, dtype=float)


FAMILIES = {"sparse": sparse, "dense": dense, "lattice": lattice, "bars": bars}
