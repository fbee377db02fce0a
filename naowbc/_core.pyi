"""Type stub of the compiled core (cpp/core.cpp, cpp/model.cpp, cpp/ekf.cpp).

See naowbc.control.compiled and naowbc.control.ekf.
"""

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
    def sync(
        self,
        q: np.ndarray,
        v: np.ndarray,
        base_rotation: np.ndarray,
        foot: int,
        anchor_rotation: np.ndarray,
        anchor_translation: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray]:
        """VirtualRobot.sync's new (q, v) on the rebuilt model."""
        ...
    def sole_rotation_in_base(self, joints: np.ndarray, foot: int) -> np.ndarray:
        """The rotation base ← the foot's sole at these joint positions."""
        ...

def ekf_predict(
    q: np.ndarray,
    b: np.ndarray,
    p: np.ndarray,
    gyro: np.ndarray,
    gyro_var: np.ndarray,
    foot_var: float,
    bias_var: float,
    dt: float,
) -> tuple[np.ndarray, np.ndarray]:
    """(q̂, P) after OrientationEkf.predict's arithmetic (cpp/ekf.cpp)."""
    ...

def ekf_update(
    q: np.ndarray,
    z: np.ndarray,
    b: np.ndarray,
    p: np.ndarray,
    foot_imu_rotation: np.ndarray,
    ground_normal: np.ndarray,
    kinematic_var: float,
    flat_var: float,
    dt: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(q̂, ẑ, b̂, P, K, y, S) after OrientationEkf.update's arithmetic (cpp/ekf.cpp)."""
    ...

def contact_constrained_acceleration(
    mass: np.ndarray, force: np.ndarray, jacobian: np.ndarray
) -> np.ndarray:
    """The emulated servo law's contact solve (cpp/plant.cpp; emulated.py states it)."""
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
