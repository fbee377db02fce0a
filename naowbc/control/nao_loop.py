"""The paper's closed loop on a position-controlled NAO (Sec. VII, Fig. 6).

The paper's closed loop on a position-controlled NAO (Sec. VII, Fig. 6), sensors in,
joint-position commands out. Pure: arrays in, arrays out; no backend imports.

Each control cycle:

1. **Estimate** the torso orientation: the EKF (Sec. V) predicts with the gyro and updates
   with the stance foot's orientation relative to the IMU from the encoders and the
   flat-foot assumption, its covariance switched by the stance foot's FSRs — or, for the
   ``onboard_angles`` ablation, the robot's own AngleX/AngleY.
2. **Synchronize** the virtual robot: its base orientation is reset to the estimate and its
   base re-anchored on the stance sole (``measured_state`` ablation: its joints are also
   overwritten with the encoders and their finite-difference rates).
3. **WBOSC** on the virtual robot's clean state.
4. **Virtual model**: the torque drives the copy through the contact-constrained dynamics
   in N substeps; its joint positions, checked against the limits, are the command —
   optionally extrapolated by each servo's delay (``command_lead_s``; beyond the paper).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from naowbc.control import quaternion as quat
from naowbc.control.compiled import CompiledCore
from naowbc.control.controller import ControlTick, WboscController
from naowbc.control.ekf import EkfParams, OrientationEkf
from naowbc.control.references import References
from naowbc.control.virtual_model import JointCommand, VirtualModelConfig, VirtualRobot
from naowbc.model import FOOT_FRAMES, NaoModel

#: Where the torso orientation comes from, and what the WBOSC is fed: the one definition of
#: both vocabularies (the scenario schema's controller.estimator and controller.feedback
#: take these; docs/design.md §7: the lower layer owns them).
ESTIMATORS = ("ekf", "onboard_angles")
FEEDBACKS = ("virtual_model", "measured_state")


@dataclass(frozen=True, eq=False)
class LoopConfig:
    """``command_lead_s`` (scalar or per joint, s): the servo delay to compensate.

    The command is the virtual model's position extrapolated that far, ``q + lead · q̇`` (clipped to
    the limits), so a servo that lags its command by ``lead`` puts the real joint where the virtual
    model is (0: the paper's plain virtual-model positions).
    """

    estimator: str = "ekf"
    feedback: str = "virtual_model"
    stiffness: float = 1.0
    virtual: VirtualModelConfig = field(default_factory=VirtualModelConfig)
    ekf: EkfParams = field(default_factory=EkfParams)
    command_lead_s: float | np.ndarray = 0.0

    def __post_init__(self) -> None:
        if self.estimator not in ESTIMATORS:
            raise ValueError(f"estimator {self.estimator!r}: one of {ESTIMATORS}")
        if self.feedback not in FEEDBACKS:
            raise ValueError(f"feedback {self.feedback!r}: one of {FEEDBACKS}")
        if not 0.0 <= self.stiffness <= 1.0:
            raise ValueError(f"stiffness {self.stiffness!r}: in [0, 1]")
        lead = np.asarray(self.command_lead_s, dtype=float)
        if not (np.all(np.isfinite(lead)) and np.all(lead >= 0.0)):
            raise ValueError(f"command_lead_s {self.command_lead_s!r}: finite and >= 0")


@dataclass(frozen=True, eq=False)
class LoopTick:
    """One cycle of the loop: the command sent and what the loop computed for it."""

    command: JointCommand  # joint positions for the servos (and the copy's rates)
    virtual_positions: np.ndarray  # the copy's joint positions (= command without a lead)
    stiffness: np.ndarray
    control: ControlTick  # the WBOSC tick on the virtual robot
    torso_rotation_estimate: np.ndarray  # world ← torso, what the loop believed


def _rotation_from_roll_pitch(roll: float, pitch: float, yaw: float) -> np.ndarray:
    return quat.to_rotation_matrix(quat.from_roll_pitch_yaw(roll, pitch, yaw))


class PositionControlLoop:
    """Sensors → joint-position commands through estimator, virtual model and WBOSC."""

    def __init__(
        self,
        nao: NaoModel,
        controller: WboscController,
        config: LoopConfig,
        q0: np.ndarray,
        dt_s: float,
    ) -> None:
        self.nao = nao
        self.controller = controller
        self.config = config
        self.dt_s = dt_s
        self.virtual = VirtualRobot(nao, config.virtual, q0, core=controller.core)
        # the compiled core's model for the encoders' kinematics (on the controller's core)
        self._compiled = CompiledCore.of(nao) if controller.core == "compiled" else None
        self._data = nao.create_data()
        self._stance: str | None = None
        self._anchor: pin.SE3 | None = None
        self._ekf: OrientationEkf | None = None
        self._previous_joints: np.ndarray | None = None
        self._stiffness = np.full(nao.na, config.stiffness)
        self._lead = np.broadcast_to(np.asarray(config.command_lead_s, dtype=float), (nao.na,))
        self._has_lead = bool(np.any(self._lead))  # the config is frozen: decided once
        self._lower, self._upper = nao.position_limits

    # --- estimation -----------------------------------------------------------------------
    def _foot_imu_rotation(self, joints: np.ndarray, stance: str) -> np.ndarray:
        """M = (stance foot ← IMU) from the encoders.

        m = (stance foot ← IMU) from the encoders: the IMU is parallel to the torso, so
        it is the inverse of the sole's orientation in the torso frame.
        """
        if self._compiled is not None:
            return quat.from_rotation_matrix(self._compiled.sole_rotation_in_base(joints, stance).T)
        q = self.nao.neutral()
        q[7:] = joints
        model, data = self.nao.model, self._data
        pin.forwardKinematics(model, data, q)  # and this one frame (not all, as framesFK)
        sole = pin.updateFramePlacement(model, data, self.nao.frame_id(FOOT_FRAMES[stance]))
        return quat.from_rotation_matrix(sole.rotation.T)

    def _kinematic_yaw_rate(self, joints: np.ndarray, rates: np.ndarray, stance: str) -> float:
        """Torso yaw rate in the world if the stance sole does not turn.

        Torso yaw rate in the world if the stance sole does not turn (for robots without
        a yaw gyro): the base twist that keeps the sole still, rotated to the world.
        """
        q = self.virtual.q.copy()
        q[7:] = joints
        model, data = self.nao.model, self._data
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        jac = pin.getFrameJacobian(model, data, self.nao.frame_id(FOOT_FRAMES[stance]), pin.LOCAL)
        base_twist = -np.linalg.solve(jac[:, :6], jac[:, 6:] @ rates)
        return float((data.oMi[1].rotation @ base_twist[3:])[2])

    def _estimate(
        self,
        joints: np.ndarray,
        rates: np.ndarray,
        gyro: np.ndarray,
        fsr: Mapping[str, np.ndarray],
        angle_xy: np.ndarray,
        stance: str,
    ) -> np.ndarray:
        if self.config.estimator == "onboard_angles":
            yaw = quat.roll_pitch_yaw(quat.from_xyzw(self.virtual.q[3:7]))[2]
            return _rotation_from_roll_pitch(float(angle_xy[0]), float(angle_xy[1]), yaw)
        m = self._foot_imu_rotation(joints, stance)
        if self._ekf is None:  # start from the on-board tilt and the kinematic foot
            start = quat.from_roll_pitch_yaw(float(angle_xy[0]), float(angle_xy[1]), 0.0)
            self._ekf = OrientationEkf.from_kinematics(self.config.ekf, start, m,
                                                       core=self.controller.core)  # fmt: skip
        else:
            if stance != self._stance:
                self._ekf.switch_stance(quat.multiply(self._ekf.imu_orientation, quat.conjugate(m)))
            yaw_rate = None
            if not self.config.ekf.has_yaw_gyro:
                yaw_rate = self._kinematic_yaw_rate(joints, rates, stance)
            self._ekf.predict(gyro, self.dt_s, yaw_rate)
        self._ekf.update(m, fsr[stance], self.dt_s)
        return quat.to_rotation_matrix(self._ekf.imu_orientation)

    # --- one control cycle ----------------------------------------------------------------
    def tick(
        self,
        joint_positions: np.ndarray,
        gyro_rad_s: np.ndarray,
        fsr_kg: Mapping[str, np.ndarray],
        angle_xy_rad: np.ndarray,
        refs: References,
    ) -> LoopTick:
        """One cycle of the loop for ``refs``.

        One cycle for ``refs`` (``feet``: stance first; a ``blend`` as in
        :meth:`WboscController.tick_blended`).
        """
        stance = refs.feet[0]
        rates = (
            np.zeros(self.nao.na)
            if self._previous_joints is None
            else (joint_positions - self._previous_joints) / self.dt_s
        )
        self._previous_joints = joint_positions.copy()
        rotation = self._estimate(joint_positions, rates, gyro_rad_s, fsr_kg, angle_xy_rad,
                                  stance)  # fmt: skip
        vm = self.virtual
        if self.config.feedback == "measured_state":
            vm.set_joints(joint_positions, rates)
        if stance != self._stance:  # put the stance sole down where the copy has it
            pin.framesForwardKinematics(self.nao.model, self._data, vm.q)
            self._anchor = self._data.oMf[self.nao.frame_id(FOOT_FRAMES[stance])].copy()
            self._stance = stance
        vm.sync(rotation, stance, self._anchor)
        tick, torque = self.controller.tick_blended(vm.q, vm.v, refs)
        if refs.blend is None:
            command = vm.integrate(torque, refs.feet, self.dt_s, contact=tick.contact)
        else:
            # During a contact switch the leaving foot is still on the ground (it is only
            # being unloaded): the copy keeps it as a contact until the blend ends, so the
            # part of the torque meant for it is taken by the ground, not by the free leg.
            command = vm.integrate(torque, refs.blend[0].feet, self.dt_s,
                                   held_joints=tick.contact.held_joints)  # fmt: skip
        virtual_positions = command.positions
        if self._has_lead:
            led = np.clip(command.positions + self._lead * command.velocities, self._lower,
                          self._upper)  # fmt: skip
            command = dataclasses.replace(command, positions=led)
        return LoopTick(command, virtual_positions, self._stiffness.copy(), tick, rotation)
