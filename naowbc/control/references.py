"""What the controller is asked to track at one tick: typed task targets and references.

Each operational task (docs/design.md §5) takes one target type; :class:`Targets` holds one
of each kind and a task picks its own with ``Task.target(targets, feet)``
(:mod:`naowbc.control.tasks`). :class:`References` is the controller's whole input for a
tick: the contact set, the targets, the active tasks and a contact-switch blend.
:meth:`Targets.standing` is the one place a stance's targets are built; behaviours derive
the others from it with :func:`dataclasses.replace` and :meth:`Targets.with_foot_pose`.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from naowbc.control.robot_state import RobotState
from naowbc.control.stance import support_centre_world


@dataclass(frozen=True)
class ComHeightTarget:
    """CoM height target (world z, m) with its velocity and acceleration."""

    height_m: float
    velocity_mps: float = 0.0
    acceleration_mps2: float = 0.0


@dataclass(frozen=True, eq=False)
class CapturePointTarget:
    """Capture-point target (world xy, m) and the support-surface height."""

    position_xy: np.ndarray  # world, m
    ground_height_m: float = 0.0  # support-surface height: h = z_CoM − ground (eq. 23)


@dataclass(frozen=True, eq=False)
class CamTarget:
    """What the flywheel CAM task needs each tick.

    What the flywheel CAM task needs each tick: the CP target of the CP law whose CMP it
    completes, and the feet in contact (their soles are the support polygon).
    """

    capture_point: CapturePointTarget
    feet: tuple[str, ...]


@dataclass(frozen=True, eq=False)
class FootPoseTarget:
    """Sole-frame pose target in world axes, with its twist and acceleration ``[ṗ; ω]``."""

    position_world: np.ndarray
    rotation_world: np.ndarray = field(default_factory=lambda: np.eye(3))
    velocity_world: np.ndarray = field(default_factory=lambda: np.zeros(6))  # [ṗ; ω]
    acceleration_world: np.ndarray = field(default_factory=lambda: np.zeros(6))


@dataclass(frozen=True, eq=False)
class PostureTarget:
    """Joint-space posture target (rad), with optional joint velocities (rad/s)."""

    positions: np.ndarray  # (na,) rad
    velocities: np.ndarray | None = None


@dataclass(frozen=True, eq=False)
class Targets:
    """One tick's targets, one per task kind (None: no such target; a task given None fails).

    ``foot_pose`` is by foot side (``left``, ``right``). The CAM task's target is not stored: it is
    the capture-point target and the contact set (:class:`CamTarget`).
    """

    com_height: ComHeightTarget | None = None
    capture_point: CapturePointTarget | None = None
    posture: PostureTarget | None = None
    foot_pose: Mapping[str, FootPoseTarget] = field(default_factory=dict)

    @classmethod
    def standing(
        cls,
        initial: RobotState,
        feet: tuple[str, ...],
        com_height_m: float | None = None,
        cp_target_xy: np.ndarray | None = None,
    ) -> Targets:
        """Targets that hold the stance of ``initial`` on ``feet``.

        Hold the stance of ``initial`` on ``feet``: the CoM at its height (or
        ``com_height_m``), the CP over the support's centre (or at ``cp_target_xy``) on the
        soles' mean height, the joints at their angles and each sole at its pose.
        """
        feet_pos = {k: f.position_world.copy() for k, f in initial.feet.items()}
        feet_rot = {k: f.rotation_world.copy() for k, f in initial.feet.items()}
        centre = support_centre_world(feet_pos, feet_rot, feet)
        ground = float(np.mean([feet_pos[f][2] for f in feet]))
        return cls(
            com_height=ComHeightTarget(
                float(initial.com_world[2]) if com_height_m is None else com_height_m
            ),
            capture_point=CapturePointTarget(
                centre if cp_target_xy is None else np.asarray(cp_target_xy, float), ground
            ),
            posture=PostureTarget(initial.q[7:].copy()),
            foot_pose={side: FootPoseTarget(feet_pos[side], feet_rot[side]) for side in feet_pos},
        )

    def with_foot_pose(self, side: str, target: FootPoseTarget) -> Targets:
        """These targets with ``side``'s sole at ``target``."""
        return dataclasses.replace(self, foot_pose={**self.foot_pose, side: target})


@dataclass(frozen=True, eq=False)
class References:
    """One tick's references.

    ``active`` names the tasks in use (None: all); ``blend`` asks for ``(1 − α) τ(blend.refs) + α
    τ(self)`` during a contact switch.
    """

    feet: tuple[str, ...]
    targets: Targets
    phase: str
    active: frozenset[str] | None = None
    blend: tuple[References, float] | None = None
