"""What the controller is asked to do at each tick: contact set, task targets, phase.

A behaviour maps (time, measured state) to references. :class:`Balance` holds the initial
stance: CP over the support centre (or a given target), CoM height at its initial value,
posture at the initial joint angles, any foot-pose task holding its initial foot pose.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from naowbc.control.robot_state import RobotState
from naowbc.control.stance import support_centre_world, support_feet
from naowbc.control.tasks import (
    CapturePointTarget,
    ComHeightTarget,
    FootPoseTarget,
    PostureTarget,
)


@dataclass(frozen=True, eq=False)
class References:
    feet: tuple[str, ...]
    targets: dict[str, object]
    phase: str


class Balance:
    """Stand still on the initial support."""

    phase = "balance"

    def __init__(
        self,
        initial: RobotState,
        support: str,
        com_height_m: float | None = None,
        cp_target_xy: np.ndarray | None = None,
    ):
        self.feet = support_feet(support)
        feet_pos = {k: f.position_world.copy() for k, f in initial.feet.items()}
        feet_rot = {k: f.rotation_world.copy() for k, f in initial.feet.items()}
        centre = support_centre_world(feet_pos, feet_rot, self.feet)
        ground = float(np.mean([feet_pos[f][2] for f in self.feet]))
        self.targets: dict[str, object] = {
            "com_height": ComHeightTarget(
                float(initial.com_world[2]) if com_height_m is None else com_height_m
            ),
            "capture_point": CapturePointTarget(
                centre if cp_target_xy is None else np.asarray(cp_target_xy, float), ground
            ),
            "posture": PostureTarget(initial.q[7:].copy()),
            **{
                f"foot_pose_{side}": FootPoseTarget(feet_pos[side], feet_rot[side])
                for side in ("left", "right")
            },
        }
        self._refs = References(self.feet, self.targets, self.phase)

    def references(self, time_s: float, state: RobotState | None = None) -> References:
        return self._refs
