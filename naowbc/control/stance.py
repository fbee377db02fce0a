"""Standing configurations and support geometry.

``standing_configuration`` solves a small damped least-squares inverse kinematics problem
(Pinocchio frames) for a base pose and leg angles that put the stance sole(s) flat on the
ground and the CoM above the support centre, staying close to a nominal bent-knee posture.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pinocchio as pin

from naowbc.errors import ModelError
from naowbc.model import FOOT_FRAMES, SOLE_CENTRE_OFFSET_M, NaoModel

# Nominal posture: knees bent (the paper's boot-up crouch), arms down along the body.
NOMINAL_POSTURE_RAD: dict[str, float] = {
    "LHipPitch": -0.45,
    "LKneePitch": 0.9,
    "LAnklePitch": -0.45,
    "RHipPitch": -0.45,
    "RKneePitch": 0.9,
    "RAnklePitch": -0.45,
    "LShoulderPitch": 1.45,
    "LShoulderRoll": 0.15,
    "LElbowYaw": -1.2,
    "LElbowRoll": -0.5,
    "RShoulderPitch": 1.45,
    "RShoulderRoll": -0.15,
    "RElbowYaw": 1.2,
    "RElbowRoll": 0.5,
}
FOOT_SEPARATION_M = 0.10  # sole-frame origins at y = ±5 cm (the hip offsets)
SWING_LIFT_M = 0.02  # swing sole height in single support
SWING_SEPARATION_M = 0.090  # stance-to-swing sole origins in single support (1.2 cm gap)
IK_ITERATIONS = 100
IK_TOLERANCE = 1e-10  # squared task error at which the IK stops (sub-micrometre)


def support_centre_world(
    foot_positions: Mapping[str, np.ndarray],
    foot_rotations: Mapping[str, np.ndarray],
    feet: tuple[str, ...],
) -> np.ndarray:
    """Centre of the support of ``feet`` on the ground, world xy.

    Centre of the sole rectangle(s) of ``feet`` on the ground, world xy (the default CP
    target, docs/design.md §5). Two feet: the midpoint of both centres.
    """
    centres = [
        foot_positions[f][:2] + foot_rotations[f][:2, :2] @ SOLE_CENTRE_OFFSET_M[f] for f in feet
    ]
    return np.mean(centres, axis=0)


def support_feet(support: str) -> tuple[str, ...]:
    """The feet in contact for a support: ``("left", "right")`` for "double", else that foot."""
    return ("left", "right") if support == "double" else (support,)


def nominal_joint_positions(
    nao: NaoModel, overrides: Mapping[str, float] | None = None
) -> np.ndarray:
    """The nominal posture's joint angles (rad, one per actuated joint) with ``overrides``."""
    joints = np.zeros(nao.na)
    for name, angle in {**NOMINAL_POSTURE_RAD, **(overrides or {})}.items():
        if name in nao.joint_names:
            joints[nao.joint_index(name)] = angle
        elif name not in nao.locked_joints:
            raise ModelError(f"unknown joint {name!r}")
    return joints


def standing_configuration(
    nao: NaoModel, support: str, posture: Mapping[str, float] | None = None
) -> np.ndarray:
    """A configuration ``q`` standing on ``support`` ("left", "right", "double").

    Stance sole(s) flat at z = 0 with origins at y = ±5 cm; in single support the swing sole
    lifted 2 cm, flat, 9 cm beside the stance sole; the torso upright; the CoM above the
    support centre. The remaining freedom stays near the nominal posture (with ``posture``
    overrides).
    """
    model, data = nao.model, nao.create_data()
    nominal = nominal_joint_positions(nao, posture)
    q = nao.neutral()
    q[7:] = nominal
    q[2] = 0.30
    stance = support_feet(support)
    goals = {}
    for side, sign in (("left", 1.0), ("right", -1.0)):
        if side in stance:
            y, lift = sign * FOOT_SEPARATION_M / 2, 0.0
        else:  # beside the stance foot (the torso has shifted over it), soles clear
            y, lift = -sign * FOOT_SEPARATION_M / 2 + sign * SWING_SEPARATION_M, SWING_LIFT_M
        goals[side] = pin.SE3(np.eye(3), np.array([0.0, y, lift]))
    com_goal = support_centre_world(
        {s: g.translation for s, g in goals.items()},
        {s: g.rotation for s, g in goals.items()},
        stance,
    )
    ids = {side: nao.frame_id(name) for side, name in FOOT_FRAMES.items()}
    for _ in range(IK_ITERATIONS):
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        rows, errs = [], []
        for side, fid in ids.items():
            err = pin.log6(data.oMf[fid].inverse() * goals[side]).vector
            jac = pin.Jlog6(data.oMf[fid].inverse() * goals[side]) @ pin.getFrameJacobian(
                model, data, fid, pin.LOCAL
            )
            rows.append(jac)
            errs.append(err)
        torso_rotation = data.oMi[1].rotation  # keep the torso upright
        rows.append(pin.getJointJacobian(model, data, 1, pin.LOCAL)[3:])
        errs.append(pin.log3(torso_rotation.T))
        com = pin.centerOfMass(model, data, q)
        rows.append(pin.jacobianCenterOfMass(model, data, q)[:2])
        errs.append(com_goal - com[:2])
        jac = np.vstack(rows)
        err = np.concatenate(errs)
        if err @ err < IK_TOLERANCE:
            break
        # Goals first; the nominal posture only in their null space (so the goals are met
        # exactly, and the remaining freedom stays close to the nominal angles).
        jac_pinv = np.linalg.pinv(jac)
        towards_nominal = np.zeros(nao.nv)
        towards_nominal[6:] = 0.5 * (nominal - q[7:])
        dq = jac_pinv @ err + (towards_nominal - jac_pinv @ (jac @ towards_nominal))
        q = pin.integrate(model, q, dq)
    else:
        raise ModelError(f"could not find a standing configuration for support {support!r}")
    lower, upper = nao.position_limits
    if np.any(q[7:] < lower) or np.any(q[7:] > upper):
        bad = [
            n
            for n, x, lo, hi in zip(nao.joint_names, q[7:], lower, upper, strict=True)
            if not lo <= x <= hi
        ]
        raise ModelError(f"the standing configuration violates joint limits: {bad}")
    return q
