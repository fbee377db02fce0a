"""The NAO model in Pinocchio: loading, the reduced model, named frames and limits.

Conventions (docs/design.md §4): ``q = [p_world, quat(x, y, z, w), joints]``, ``v = [v_lin, ω]`` of
the torso in the torso (local) frame, then joint rates. ``na = nv - 6`` actuated joints,
ordered as in :attr:`NaoModel.joint_names`.

Hip yaw-pitch: on the real robot LHipYawPitch and RHipYawPitch are one motor. The model
keeps them as two independent revolute joints (as the paper's simulation treats NAO as fully
torque-controllable); hardware backends command the left one and the controller's posture
task keeps the two equal. See models/PROVENANCE.md.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TypeVar

import numpy as np
import pinocchio as pin

from naowbc.errors import ModelError

_T = TypeVar("_T")

FOOT_FRAMES = {"left": "l_sole", "right": "r_sole"}
FOOT_BODIES = {"left": "l_ankle", "right": "r_ankle"}
FSR_FRAMES = {
    "left": ("LFsrFL", "LFsrFR", "LFsrRL", "LFsrRR"),
    "right": ("RFsrFL", "RFsrFR", "RFsrRL", "RFsrRR"),
}
SOLE_HALF_LENGTH_M = 0.080
SOLE_HALF_WIDTH_M = 0.0444
# Sole-rectangle centre in the sole frame (docs/nao-hardware.md §2.4: 30 mm ahead, 5.62 mm outward).
SOLE_CENTRE_OFFSET_M = {"left": np.array([0.030, 0.00562]), "right": np.array([0.030, -0.00562])}
GRAVITY_MPS2 = 9.81


def both_sides(table: Mapping[str, _T]) -> dict[str, _T]:
    """Expand a per-motor table keyed without side to joint names.

    Expand a per-motor table keyed without side (``"HipRoll"``) to joint names
    (``"LHipRoll"``, ``"RHipRoll"``); head joints have no side.
    """
    return {
        joint: value
        for name, value in table.items()
        for joint in ([name] if name.startswith("Head") else [f"L{name}", f"R{name}"])
    }


@dataclass(frozen=True, eq=False)
class NaoModel:
    """A Pinocchio model of NAO with a floating torso, possibly with some joints locked."""

    urdf_path: Path
    model: pin.Model
    joint_names: tuple[str, ...]
    total_mass_kg: float
    locked_joints: Mapping[str, float] = field(default_factory=dict)
    # frame name -> id, filled by frame_id: the robot state asks for its feet every tick,
    # and Pinocchio finds a frame by comparing names
    _frame_ids: dict[str, int] = field(default_factory=dict, init=False, repr=False)

    @property
    def nq(self) -> int:
        """The number of configuration coordinates (7 for the free flyer + joints)."""
        return self.model.nq

    @property
    def nv(self) -> int:
        """The number of velocity coordinates (6 for the free flyer + joints)."""
        return self.model.nv

    @property
    def na(self) -> int:
        """The number of actuated joints."""
        return self.model.nv - 6

    def frame_id(self, name: str) -> int:
        """The Pinocchio id of frame ``name``."""
        frame = self._frame_ids.get(name)
        if frame is None:
            if not self.model.existFrame(name):
                raise ModelError(f"no frame {name!r} in {self.urdf_path.name}")
            frame = self._frame_ids[name] = self.model.getFrameId(name)
        return frame

    def joint_index(self, name: str) -> int:
        """Index of an actuated joint in ``tau`` / ``v[6:]`` / ``q[7:]``."""
        try:
            return self.joint_names.index(name)
        except ValueError:
            raise ModelError(
                f"{name!r} is not an actuated joint of this model; allowed: "
                + ", ".join(self.joint_names)
            ) from None

    def create_data(self) -> pin.Data:
        """A fresh Pinocchio workspace for the model."""
        return self.model.createData()

    @property
    def position_limits(self) -> tuple[np.ndarray, np.ndarray]:
        """Position limits ``(lower, upper)`` of the actuated joints, rad."""
        return self.model.lowerPositionLimit[7:].copy(), self.model.upperPositionLimit[7:].copy()

    @property
    def velocity_limits(self) -> np.ndarray:
        """Velocity limits of the actuated joints, rad/s."""
        return self.model.velocityLimit[6:].copy()

    @property
    def effort_limits(self) -> np.ndarray:
        """The URDF ``effort`` (continuous-rating) values, N·m."""
        return self.model.effortLimit[6:].copy()

    def neutral(self) -> np.ndarray:
        """The neutral configuration (base at the origin, all joints at 0)."""
        return pin.neutral(self.model)

    def with_armature(self, armature_kgm2: np.ndarray) -> NaoModel:
        """This model with ``armature_kgm2`` (na,) on its joints' mass-matrix diagonal.

        A copy: Pinocchio's ``model.armature`` (a rotor's inertia seen at its joint, added
        to the joint's diagonal of the mass matrix by crba and ABA); the base gets none.
        """
        model = self.model.copy()
        model.armature[6:] = armature_kgm2
        return replace(self, model=model)


def load_model(
    urdf_path: str | Path,
    locked_joints: Iterable[str] = (),
    locked_positions: Mapping[str, float] | None = None,
) -> NaoModel:
    """Load the URDF and make the reduced model.

    Load the URDF with a free-flyer root; lock ``locked_joints`` at ``locked_positions``
    (default 0 rad) to make the reduced model (``pin.buildReducedModel``).
    """
    urdf_path = Path(urdf_path)
    if not urdf_path.is_file():
        raise ModelError(f"model file not found: {urdf_path}")
    full = pin.buildModelFromUrdf(str(urdf_path), pin.JointModelFreeFlyer())
    locked_positions = dict(locked_positions or {})
    lock = [name for name in locked_joints if full.existJointName(name)]
    unknown = set(locked_positions) - set(lock)
    if unknown:
        raise ModelError(f"locked positions given for joints that are not locked: {unknown}")
    for name in lock:
        idx = full.joints[full.getJointId(name)].idx_q
        angle = locked_positions.get(name, 0.0)
        lo, hi = full.lowerPositionLimit[idx], full.upperPositionLimit[idx]
        if not lo <= angle <= hi:
            raise ModelError(
                f"locked angle {angle} rad of {name} is outside its limits [{lo}, {hi}] rad"
            )
    model = full
    if lock:
        q_ref = pin.neutral(full)
        for name in lock:
            q_ref[full.joints[full.getJointId(name)].idx_q] = locked_positions.get(name, 0.0)
        model = pin.buildReducedModel(full, [full.getJointId(n) for n in lock], q_ref)
    names = tuple(model.names[i] for i in range(2, model.njoints))
    if any(model.joints[i].nv != 1 for i in range(2, model.njoints)):
        raise ModelError("every joint after the free flyer must be a 1-DoF joint")
    return NaoModel(
        urdf_path=urdf_path,
        model=model,
        joint_names=names,
        total_mass_kg=float(sum(inertia.mass for inertia in model.inertias)),
        locked_joints={n: float(locked_positions.get(n, 0.0)) for n in lock},
    )
