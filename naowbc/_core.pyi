"""Type stub of the compiled core (cpp/core.cpp, cpp/model.cpp); see naowbc.control.compiled."""

from collections.abc import Sequence
from typing import Any

import numpy as np

class State:
    """One tick's rigid-body quantities, owned by the core (read-only numpy views)."""

    def array(self, i: int) -> np.ndarray:
        """Array i, a new view per call.

        Of (A⁻¹, h, c, ċ, A_G, Ȧ_G v, I_G, İ_G,ang, R_torso, then per foot R, p, J, drift).
        """
        ...

class TickResult:
    """The owner of a tick's arrays, viewed on request (read-only numpy views)."""

    def contact(self, i: int) -> np.ndarray:
        """Array i of (J_c, γ_c, Λ_c, J̄_c, P, w, Φ, B, B⁺, K)."""
        ...
    def term(self, k: int, i: int) -> np.ndarray | None:
        """Array i of level k's compiled (J, drift, u, actual, desired, error).

        J is None for a joint-space task.
        """
        ...

class Core:
    """The Pinocchio model rebuilt from a pin.Model's arrays."""

    def __init__(
        self,
        kinds: list[str],
        parents: list[int],
        placements: np.ndarray,
        inertias: np.ndarray,
        axes: np.ndarray,
        armature: np.ndarray,
        gravity: np.ndarray,
        foot_joints: list[int],
        foot_placements: np.ndarray,
        total_mass_kg: float,
    ) -> None: ...
    def robot_state(self, q: np.ndarray, v: np.ndarray, include_bias: bool) -> State:
        """The rigid-body quantities at (q, v)."""
        ...

class Stack:
    """A controller's task stack, packed once: kinds and parameters in ``evaluate``'s layouts."""

    def __init__(
        self,
        core: Core,
        kinds: list[int],
        params: list[np.ndarray],
        include_bias: bool,
        hold: bool,
        lower: np.ndarray,
        upper: np.ndarray,
        speed_limits: np.ndarray,
    ) -> None: ...
    def tick(
        self,
        q: np.ndarray,
        v: np.ndarray,
        feet: list[int],
        order: Sequence[int],
        targets: Sequence[Any],
    ) -> tuple[np.ndarray, tuple[int, ...], State, TickResult]:
        """The whole tick at (q, v), every level compiled: (torque, held, state, result)."""
        ...
    def tick_on(
        self,
        state: State,
        feet: list[int],
        order: Sequence[int],
        targets: Sequence[Any],
    ) -> tuple[np.ndarray, tuple[int, ...], None, TickResult]:
        """The tick on ``state``; a Python level's target is its TaskTerms."""
        ...
