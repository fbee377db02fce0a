"""The emulated NAO's sensor models, as pure functions.

The emulated NAO's sensor models, as pure functions (docs/nao-hardware.md §7): the
encoders' quantization and the four force cells under each sole (the foot's normal force
and CoP split onto the cells, and back).
"""

from __future__ import annotations

import math
from itertools import combinations
from typing import cast

import numpy as np
import pinocchio as pin

from naowbc.backends.base import FOOT_SIDES
from naowbc.errors import ModelError
from naowbc.model import FOOT_FRAMES, FSR_FRAMES, NaoModel


def quantize_angle(q: np.ndarray, bits: int) -> np.ndarray:
    """Round angles to the nearest multiple of ``2π / 2**bits`` (an absolute encoder)."""
    resolution = 2.0 * math.pi / 2**bits
    return np.round(np.asarray(q, dtype=float) / resolution) * resolution


# --- foot force sensors -----------------------------------------------------------------


def fsr_cell_positions(nao: NaoModel) -> dict[str, np.ndarray]:
    """Per foot, the (4, 2) FSR cell positions in the sole frame.

    Per foot, (4, 2) FSR cell positions (x, y) in m in the sole frame, cells in
    :data:`naowbc.model.FSR_FRAMES` order (FL, FR, RL, RR; docs/nao-hardware.md §7.3).
    """
    data = nao.create_data()
    pin.framesForwardKinematics(nao.model, data, nao.neutral())
    cells = {}
    for side in FOOT_SIDES:
        sole = data.oMf[nao.frame_id(FOOT_FRAMES[side])]
        local = np.array(
            [sole.actInv(data.oMf[nao.frame_id(f)]).translation for f in FSR_FRAMES[side]]
        )
        if np.abs(local[:, 2]).max() > 1e-9:
            raise ModelError(f"the FSR frames of the {side} foot are not on the sole plane")
        cells[side] = local[:, :2].copy()
    return cells


class FsrCells:
    """The four cells of one foot: distribute a normal force with a CoP onto them.

    :meth:`forces` returns the minimum-norm non-negative cell forces with the given total
    and CoP. The unconstrained minimum-norm solution (a fixed 4x3 pseudo-inverse) is used
    when it is non-negative; otherwise the optimum has a zero cell and is the cheapest
    non-negative solution on three cells (unique: three equations). A CoP outside the
    cells' quadrilateral has no non-negative solution: it is moved to the nearest point
    of the quadrilateral first (total force kept, CoP as close as possible).
    """

    def __init__(self, positions: np.ndarray) -> None:
        self.positions = np.asarray(positions, dtype=float)
        if self.positions.shape != (4, 2):
            raise ModelError(f"FSR positions must be (4, 2), got {self.positions.shape}")
        rows = np.vstack([np.ones(4), self.positions.T])  # total, x moment, y moment
        self._pinv = rows.T @ np.linalg.inv(rows @ rows.T)
        self._triangles = [
            (list(idx), np.linalg.inv(rows[:, idx]))
            for idx in combinations(range(4), 3)
            if abs(np.linalg.det(rows[:, idx])) > 1e-12
        ]
        # Quadrilateral boundary: FL, FR, RR, RL.
        ring = self.positions[[0, 1, 3, 2]]
        self._edges = list(zip(ring, np.roll(ring, -1, axis=0), strict=True))

    def forces(self, normal_force: float, cop: np.ndarray) -> np.ndarray:
        """(4,) cell forces (same unit as ``normal_force``) for a CoP (x, y) in m."""
        if not normal_force > 0.0:
            return np.zeros(4)
        weights = self._weights(np.asarray(cop, dtype=float))
        if weights is None:
            # a point of the cells' quadrilateral has a non-negative solution
            weights = cast(
                np.ndarray, self._weights(self._nearest_on_boundary(np.asarray(cop, dtype=float)))
            )
        return normal_force * weights

    def cop(self, forces: np.ndarray) -> np.ndarray:
        """The CoP (x, y) of cell forces (NaN without force)."""
        total = float(np.sum(forces))
        if total <= 0.0:
            return np.full(2, np.nan)
        return np.asarray(forces) @ self.positions / total

    def _weights(self, cop: np.ndarray, tol: float = 1e-12) -> np.ndarray | None:
        b = np.array([1.0, cop[0], cop[1]])
        weights = self._pinv @ b
        if weights.min() >= -tol:
            return np.maximum(weights, 0.0)
        best = None
        for idx, inverse in self._triangles:
            w = inverse @ b
            if w.min() >= -tol and (best is None or w @ w < best[1] @ best[1]):
                best = (idx, w)
        if best is None:
            return None
        weights = np.zeros(4)
        weights[best[0]] = np.maximum(best[1], 0.0)
        return weights

    def _nearest_on_boundary(self, p: np.ndarray) -> np.ndarray:
        best, best_d = None, math.inf
        for a, b in self._edges:
            ab = b - a
            s = min(1.0, max(0.0, float((p - a) @ ab) / float(ab @ ab)))
            c = a + s * ab
            d = float((p - c) @ (p - c))
            if d < best_d:
                best, best_d = c, d
        return cast(np.ndarray, best)  # set by the first edge (d < inf)
