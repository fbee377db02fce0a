"""The virtual robot model (paper Sec. VII-B/C, Fig. 6): torques → joint positions.

NAO accepts only joint positions. Each control tick the WBOSC torque drives a copy of the
model through the contact-constrained forward dynamics of eq. 3,
``v̇ = A⁻¹ N_cᵀ (Uᵀ τ − h) − J̄_c γ_c``, integrated in N substeps (70 per 10 ms in the
paper, dt = 1/7 ms); the copy's joint positions go to the robot's position servos and its
clean velocities feed the next WBOSC tick.

Two integrators:

- ``frozen`` (default): A, h, J_c and γ_c are held at their values at the start of the tick
  (the paper updates the mass matrix "only occasionally", Sec. VII-B), so v̇ is constant
  over the tick and the N semi-implicit Euler substeps have a closed form (one Lie-group
  integration of their summed displacement).
- ``full``: every substep re-evaluates the model (the reference; ~70× the cost).

Synchronization with the real robot (Sec. VII-C): the joints are the copy's own (the real
joints follow them through the servos); the floating-base orientation is reset from the
orientation estimate each tick, and the base position and velocity are re-anchored so the
stance sole stays where it was put down, with zero twist (a flat foot does not move).

On the compiled core (``core=``, as for the WBOSC controller) the synchronization's
kinematics run in C++ on the core's Pinocchio model (:meth:`CompiledCore.sync
<naowbc.control.compiled.CompiledCore.sync>`), the same steps as :meth:`VirtualRobot.sync`
states, without the ~20 Python-level calls; equal to round-off
(tests/test_virtual_model.py).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from naowbc.control.compiled import CompiledCore, resolve_core
from naowbc.control.contact import ContactDynamics, contact_dynamics
from naowbc.control.robot_state import compute_robot_state
from naowbc.errors import DivergenceError
from naowbc.model import FOOT_FRAMES, NaoModel


@dataclass(frozen=True)
class VirtualModelConfig:
    """How the virtual model is integrated: substeps per cycle and which dynamics terms it keeps."""

    substeps: int = 70
    frozen_dynamics: bool = True
    include_bias: bool = False  # the paper drops gravity and Coriolis (they cancel)


@dataclass(frozen=True, eq=False)
class JointCommand:
    """What may be sent to the servos: finite and inside the position limits."""

    positions: np.ndarray
    velocities: np.ndarray
    clipped: int  # joints that were held at a limit this tick


class VirtualRobot:
    """The copy of the robot the WBOSC controls (Fig. 6).

    ``core``: ``compiled`` or ``python``, who computes :meth:`sync` (module docstring);
    None: :func:`~naowbc.control.compiled.default_core`.
    """

    def __init__(
        self, nao: NaoModel, config: VirtualModelConfig, q0: np.ndarray, core: str | None = None
    ) -> None:
        if config.substeps < 1:
            raise ValueError("the virtual model needs at least one substep")
        self.core = resolve_core(core)
        self._compiled = CompiledCore.of(nao) if self.core == "compiled" else None
        self.nao = nao
        self.config = config
        self.q = np.array(q0, dtype=float)
        self.v = np.zeros(nao.nv)
        self._data = nao.create_data()
        self._lower, self._upper = nao.position_limits
        self._vmax = nao.velocity_limits

    # --- synchronization with the real robot ------------------------------------------
    def sync(self, base_rotation_world: np.ndarray, stance: str, anchor: pin.SE3) -> None:
        """Reset the base orientation and place the base on the ``stance`` sole.

        Reset the base orientation (from the estimator), then place the base so that the
        ``stance`` sole is at ``anchor`` and give it the velocity that keeps that sole
        still: J_b v_b + J_j v_j = 0 for the sole's twist.
        """
        if self._compiled is not None:  # these steps, in C++ (cpp/model.cpp Core::sync)
            self.q, self.v = self._compiled.sync(self.q, self.v, base_rotation_world, stance,
                                                 anchor)  # fmt: skip
            return
        model, data = self.nao.model, self._data
        fid = self.nao.frame_id(FOOT_FRAMES[stance])
        q = self.q.copy()
        q[3:7] = pin.Quaternion(base_rotation_world).coeffs()
        q[:3] = 0.0
        pin.framesForwardKinematics(model, data, q)
        sole = data.oMf[fid]  # with the base at the origin
        # rotate so the sole's yaw matches the anchor (the estimator's yaw is not observable
        # from a flat foot; the anchor keeps the stance foot's heading)
        yaw = _yaw(anchor.rotation) - _yaw(sole.rotation)
        r_yaw = pin.utils.rotate("z", yaw)
        q[3:7] = pin.Quaternion(r_yaw @ base_rotation_world).coeffs()
        pin.framesForwardKinematics(model, data, q)
        q[:3] = anchor.translation - data.oMf[fid].translation
        pin.computeJointJacobians(model, data, q)
        jac = pin.getFrameJacobian(model, data, fid, pin.LOCAL)
        v = self.v.copy()
        v[:6] = -np.linalg.solve(jac[:, :6], jac[:, 6:] @ v[6:])
        self.q, self.v = q, v

    def set_joints(self, positions: np.ndarray, velocities: np.ndarray) -> None:
        """Overwrite the joint state (the ``measured_state`` ablation feeds it encoders)."""
        self.q[7:] = positions
        self.v[6:] = velocities

    # --- forward dynamics -----------------------------------------------------------------
    def integrate(
        self, tau: np.ndarray, feet: tuple[str, ...], dt_s: float,
        contact: ContactDynamics | None = None, held_joints: tuple[int, ...] = (),
    ) -> JointCommand:  # fmt: skip
        """Advance the copy by ``dt_s`` under ``tau``.

        Advance the copy by ``dt_s`` under ``tau`` with ``feet`` in contact and the
        ``held_joints`` held at their limits (see :mod:`naowbc.control.contact`).

        ``contact`` (frozen mode) is the contact model at the current state, usually the
        one the WBOSC tick just built — reusing it is what makes the 70 substeps cheap; its
        feet and held joints then replace ``feet`` and ``held_joints``.
        """
        if contact is not None:
            feet, held_joints = contact.feet, contact.held_joints
        model = self.nao.model
        h = dt_s / self.config.substeps
        q, v = self.q, self.v
        if self.config.frozen_dynamics:
            if contact is None:
                state = compute_robot_state(self.nao, self._data, q, v, self.config.include_bias)
                contact = contact_dynamics(state, feet, held_joints)
            # N semi-implicit Euler substeps with a constant v̇, in closed form: v_k =
            # v₀ + k h v̇ and q_N = q₀ ⊕ h Σ_k v_k with h Σ_k v_k = N h v₀ + h² v̇ N(N+1)/2.
            # Exact for the joints (to round-off); the base's N small SE(3) steps become
            # one step along their sum, which differs at second order in the tick's base
            # motion (2.5e-6 for a 0.3 rad/s, 0.3 m/s base twist) and is overwritten at
            # the next sync anyway.
            vdot = contact.acceleration(tau)
            n = self.config.substeps
            q = pin.integrate(model, q, h * (n * v + h * (n * (n + 1) / 2) * vdot))
            v = v + n * h * vdot
        else:
            for _ in range(self.config.substeps):
                state = compute_robot_state(self.nao, self._data, q, v, self.config.include_bias)
                v = v + h * contact_dynamics(state, feet, held_joints).acceleration(tau)
                q = pin.integrate(model, q, h * v)
        if not (np.isfinite(q).all() and np.isfinite(v).all()):
            raise DivergenceError("the virtual robot model's state became non-finite")
        self.q, self.v = q, v
        return self.joint_command()

    def joint_command(self) -> JointCommand:
        """Clip joint positions and velocities into the limits.

        Joint positions and velocities clipped into the limits; a joint at a limit stops
        there (its velocity is zeroed in the copy, so the copy never leaves the limits).
        """
        joints, rates = self.q[7:], self.v[6:]
        low, high = joints < self._lower, joints > self._upper
        fast = np.abs(rates) > self._vmax
        clipped = low | high | fast
        if clipped.any():
            joints = np.clip(joints, self._lower, self._upper)
            rates = np.where(low | high, 0.0, np.clip(rates, -self._vmax, self._vmax))
            self.q[7:], self.v[6:] = joints, rates
        return JointCommand(joints.copy(), rates.copy(), int(np.count_nonzero(clipped)))


def _yaw(rotation: np.ndarray) -> float:
    return float(np.arctan2(rotation[1, 0], rotation[0, 0]))
