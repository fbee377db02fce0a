"""Everything one control tick needs from the rigid-body model, computed once.

A tick calls Pinocchio twice: ``computeAllTerms`` (one pass of forward kinematics for the
placements, the joint Jacobians, the drifts, h, and the centroidal quantities, each by the
recursion of ``forwardKinematics``, ``computeJointJacobians``, ``nonLinearEffects`` and
``dccrba``, which would each redo the kinematics) and ``computeMinverse``; it reads two
frames. Every task and the contact model then work from this frozen snapshot, so no
quantity is computed twice across tasks.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin

from naowbc.model import FOOT_FRAMES, NaoModel

LOCAL = pin.ReferenceFrame.LOCAL
LOCAL_WORLD_ALIGNED = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


class FrameState:
    """A frame's pose, Jacobians and drifts (``J̇ v`` at zero joint acceleration).

    Local quantities (what contacts need) are computed eagerly; world-aligned ones (what
    the foot-pose task needs) on first use.
    """

    def __init__(
        self,
        rotation_world: np.ndarray,
        position_world: np.ndarray,
        jacobian_local: np.ndarray,
        drift_local: np.ndarray,
        v: np.ndarray,
    ) -> None:
        self.rotation_world: np.ndarray = rotation_world  # (3, 3)
        self.position_world: np.ndarray = position_world  # (3,)
        self.jacobian_local: np.ndarray = jacobian_local  # (6, nv), twist [v; ω] in the frame
        self.drift_local: np.ndarray = drift_local  # (6,) spatial acceleration at v̇ = 0
        self._v = v

    @functools.cached_property
    def _rotation6(self) -> np.ndarray:
        return pin.SE3(self.rotation_world, np.zeros(3)).action

    @functools.cached_property
    def twist_local(self) -> np.ndarray:
        """(6,) twist ``[v; ω]`` of the frame in its own axes."""
        return self.jacobian_local @ self._v

    @functools.cached_property
    def jacobian_world(self) -> np.ndarray:
        """(6, nv) LOCAL_WORLD_ALIGNED: origin velocity and ω in world axes."""
        return self._rotation6 @ self.jacobian_local

    @functools.cached_property
    def velocity_world(self) -> np.ndarray:
        """(6,) [ṗ; ω] in world axes."""
        return self._rotation6 @ self.twist_local

    @functools.cached_property
    def drift_world(self) -> np.ndarray:
        """(6,) classical origin acceleration and ω̇ at v̇ = 0, world axes.

        (6,) classical origin acceleration and ω̇ at v̇ = 0, world axes: the spatial
        acceleration plus ω × ṗ on the linear part.
        """
        twist = self.twist_local
        drift = self.drift_local.copy()
        drift[:3] += _skew(twist[3:]) @ twist[:3]
        return self._rotation6 @ drift


@dataclass(frozen=True, eq=False)
class RobotState:
    """Rigid-body quantities at ``(q, v)``.

    ``mass_matrix`` A and ``bias`` h = b + g (paper eq. 2); ``centroidal_map`` A_G and its
    time derivative (eq. 7, 9), ``centroidal_inertia`` I_G at the CoM in world axes (eq. 8).
    Momentum rows are [linear; angular] (Pinocchio order).
    """

    nao: NaoModel
    q: np.ndarray
    v: np.ndarray
    mass_kg: float
    mass_matrix_inv: np.ndarray
    bias: np.ndarray
    com_world: np.ndarray
    com_velocity_world: np.ndarray
    centroidal_map: np.ndarray  # A_G (6, nv)
    centroidal_map_dot_v: np.ndarray  # Ȧ_G v (6,)
    centroidal_inertia: np.ndarray  # I_G (6, 6)
    centroidal_inertia_dot_ang: np.ndarray  # angular block of İ_G (3, 3)
    feet: dict[str, FrameState]
    torso_rotation_world: np.ndarray
    # the compiled core's own copy of these quantities (naowbc.control.compiled), whose
    # read-only views the arrays above are; None for a state computed here. Not an init
    # field, so dataclasses.replace() drops it: a changed copy is no longer the core's.
    compiled: Any = field(default=None, init=False, repr=False, compare=False)

    @property
    def nv(self) -> int:
        """The number of velocity coordinates (6 + actuated joints)."""
        return self.v.shape[0]

    @functools.cached_property
    def mass_matrix(self) -> np.ndarray:
        """A (eq. 2), by CRBA on a fresh workspace; the tick itself only needs A⁻¹."""
        model = self.nao.model
        return _symmetrized(pin.crba(model, model.createData(), self.q), _upper_mask(model.nv))

    @property
    def centroidal_momentum(self) -> np.ndarray:
        """h_G = A_G v (eq. 7), [linear; angular] about the CoM."""
        return self.centroidal_map @ self.v


def _frame_state(model: pin.Model, data: pin.Data, frame_id: int, v: np.ndarray) -> FrameState:
    placement = pin.updateFramePlacement(model, data, frame_id)
    return FrameState(
        placement.rotation,
        placement.translation,
        pin.getFrameJacobian(model, data, frame_id, LOCAL),
        pin.getFrameAcceleration(model, data, frame_id, LOCAL).vector.copy(),  # data.a is reused
        v,
    )


_skew = pin.skew  # [x]× (0.1 µs; np.cross costs 14 µs per call)


def _centroidal_inertia_dot(
    inertia_ang: np.ndarray,
    map_dot: np.ndarray,
    base_rotation: np.ndarray,
    base_position: np.ndarray,
    base_omega_local: np.ndarray,
    com: np.ndarray,
) -> np.ndarray:
    """Angular block of İ_G, from the base columns of Ȧ_G.

    A rigid motion of the whole robot with base twist ``v_b`` has average velocity
    ``X v_b`` at G, so ``A_G[:, :6] = I_G X`` with ``X`` the motion transform from the base
    frame to the CoM frame (world axes). Differentiating, ``İ_G = (Ȧ_G[:, :6] − I_G Ẋ) X⁻¹``
    with ``Ẋ = X ad(ξ)``, ξ the base twist relative to the translating CoM frame. I_G is
    block diagonal at the CoM, and the angular rows of ``X ad(ξ)`` are ``[0, R [ω_b]×]``, so

        İ_ang = Ȧ_ang,lin (−Rᵀ [r]×) + (Ȧ_ang,ang − I_ang R [ω_b]×) Rᵀ,   r = p_b − c.
    """
    rotation_t = base_rotation.T
    return (
        map_dot[3:, :3] @ (-rotation_t @ _skew(base_position - com))
        + (map_dot[3:, 3:6] - inertia_ang @ base_rotation @ _skew(base_omega_local)) @ rotation_t
    )


def _symmetrized(upper: np.ndarray, upper_mask: np.ndarray) -> np.ndarray:
    """Pinocchio fills only the upper triangle of M and M⁻¹."""
    return np.where(upper_mask, upper, upper.T)


def compute_robot_state(
    nao: NaoModel, data: pin.Data, q: np.ndarray, v: np.ndarray, include_bias: bool = True
) -> RobotState:
    """Evaluate the model at ``(q, v)``.

    ``include_bias=False`` sets h = 0 (the paper drops gravity and Coriolis terms in its
    virtual-model mode, Sec. VII-C).
    """
    model = nao.model
    # One pass: computeAllTerms leaves the drifts (the body accelerations at v̇ = 0) in
    # data.a, the placements and world Jacobians (what the frames need), h = data.nle
    # (nonLinearEffects) and the centroidal quantities about the CoM (dccrba's). Read them
    # all before computeMinverse, which overwrites data.oYcrb.
    pin.computeAllTerms(model, data, q, v)
    upper_mask = _upper_mask(model.nv)
    feet = {
        side: _frame_state(model, data, nao.frame_id(name), v) for side, name in FOOT_FRAMES.items()
    }
    bias = data.nle.copy() if include_bias else np.zeros(model.nv)
    base = data.oMi[1]
    base_rotation = base.rotation.copy()
    com = data.com[0].copy()
    inertia_g = data.Ig.matrix()
    inertia_dot_ang = _centroidal_inertia_dot(
        inertia_g[3:, 3:], data.dAg, base_rotation, base.translation, v[3:6], com
    )
    com_velocity = data.vcom[0].copy()
    centroidal_map = data.Ag.copy()
    centroidal_map_dot_v = data.dAg @ v
    return RobotState(
        nao=nao,
        q=q,
        v=v,
        mass_kg=nao.total_mass_kg,
        mass_matrix_inv=_symmetrized(pin.computeMinverse(model, data, q), upper_mask),
        bias=bias,
        com_world=com,
        com_velocity_world=com_velocity,
        centroidal_map=centroidal_map,
        centroidal_map_dot_v=centroidal_map_dot_v,
        centroidal_inertia=inertia_g,
        centroidal_inertia_dot_ang=inertia_dot_ang,
        feet=feet,
        torso_rotation_world=base_rotation,
    )


@functools.cache
def _upper_mask(n: int) -> np.ndarray:
    return np.triu(np.ones((n, n), dtype=bool))
