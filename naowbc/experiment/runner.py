"""The runner: one scenario through one backend and the WBOSC controller, tick by tick.

Each control tick: observation → behaviour references → controller torque → saturation
in the motors' envelope at the joints' speeds (the controller knows it: it also holds a
joint at its speed limit, :data:`SPEED_LIMIT_FRACTION` of the no-load speed, as a
constraint, whose force the motor gives: :func:`speed_hold_torque`) → backend step with
the pushes active at that time. Ground truth is logged for metrics, with each tick's worst
joint speed and torque against the robot version's motors (:mod:`naowbc.actuators`). The
run stops half a second after a fall (metrics are taken until the fall), on divergence,
or on Ctrl-C.

Why this module is long (~700 lines): the loop, its two drivers (torque, position), the
robot-without-truth estimate and the fall criteria are one tick's story, read together.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, cast

import numpy as np
import pandas as pd

from naowbc.actuators import JointMotors
from naowbc.backends.base import (
    Backend,
    BackendInfo,
    Command,
    ExternalForce,
    Observation,
    PhysicsSteps,
    PositionCommand,
    RobotReading,
    TorqueCommand,
)
from naowbc.backends.registry import actuator_motors, plant_profile, rotor_inertia
from naowbc.control import quaternion as quat
from naowbc.control.controller import ControlTick, WboscController, speed_hold_torque
from naowbc.control.references import References
from naowbc.control.robot_state import RobotState, compute_robot_state
from naowbc.control.stance import standing_configuration
from naowbc.control.tasks import CapturePointTask, Task, TaskTerms
from naowbc.errors import DivergenceError, NaowbcError, RobotFault
from naowbc.experiment import timeseries as tsc
from naowbc.experiment.behaviour import Balance, Kick, OneFootStand
from naowbc.experiment.connect import connected
from naowbc.model import FSR_FRAMES, GRAVITY_MPS2, NaoModel, load_model
from naowbc.robot_description import (
    NaoProfile,
    joint_motors,
    profile_with_overrides,
    servo_delays_s,
)
from naowbc.safety import SafeRobot, SafetyEvent, StopRequested
from naowbc.scenario import CapturePointSpec, ComHeightSpec, Scenario

if TYPE_CHECKING:
    from naowbc.backends.emulated import EmulatedObservation

FALL_TILT_DEG = 45.0  # docs/design.md §3 fall criteria
_COS_FALL_TILT = math.cos(math.radians(FALL_TILT_DEG))  # torso up z below it: a fall
FALL_COM_HEIGHT_FRACTION = 0.6
AFTER_FALL_S = 0.5  # keep simulating this long after a fall, for the recording
# The controller's speed limit as a fraction of each joint's no-load speed: there the motor
# has 20 % of its stall torque left to hold the speed (the envelope falls linearly to zero
# at the no-load speed), so a held joint stays held. A choice of ours.
SPEED_LIMIT_FRACTION = 0.8
GROUND_Z_M = 0.0  # every backend's floor is the plane z = 0
_CAPTURE_POINT = CapturePointTask(1.0)  # the true CP of a state (its gain is not used)


@dataclass(frozen=True, eq=False)
class RunOutcome:
    """What a run produced, before it is written to a run folder.

    ``metrics_source``: ``"truth"`` when the backend has ground truth, ``"estimate"`` when
    the metrics come from the controller's belief (docs/design.md §3). ``fault``: the
    :class:`RobotFault`'s message of a run that ended with status ``robot_fault``.
    ``safety_events``: what the safety layer did on a robot (start ramp, clamps, warnings,
    fall protection, stop sequence).
    """

    scenario: Scenario
    joint_names: tuple[str, ...]
    timeseries: pd.DataFrame
    status: str  # ok | fell | diverged | interrupted | robot_fault
    fall_time_s: float | None
    fall_reason: str | None
    divergence: str | None
    wall_time_s: float
    simulated_s: float
    metrics_source: str = "truth"
    fault: str | None = None
    safety_events: tuple[SafetyEvent, ...] = ()


def build_tasks(scenario: Scenario) -> list[Task]:
    """Task objects from the scenario's task specs, in priority order."""
    return [spec.build(scenario) for spec in scenario.controller.tasks]


def build_model(scenario: Scenario) -> NaoModel:
    """The controller's model of ``scenario``: its URDF, the controller's joints locked.

    With rotors in the plant (``backend.rotor_time_constant_s``), the model carries their
    inertia as Pinocchio's armature (added to the mass matrix's joint diagonal).
    """
    nao = load_model(scenario.urdf_path, scenario.controller.locked_joints, scenario.locked_angles)
    rotors = rotor_inertia(scenario, nao)
    return nao if rotors is None else nao.with_armature(rotors)


def robot_motors(scenario: Scenario, nao: NaoModel) -> JointMotors:
    """The motors of the scenario's robot version for ``nao``'s joints."""
    return joint_motors(plant_profile(scenario), nao.joint_names)


def controller_robot(scenario: Scenario) -> NaoProfile:
    """The robot description the controller assumes.

    The robot description the controller assumes (docs/design.md §6): ``backend.profile``
    with ``controller.robot_overrides``. ``backend.profile_overrides`` changes the robot
    (the plant) only, never this.
    """
    overrides = getattr(scenario.controller, "robot_overrides", None)
    return profile_with_overrides(scenario.backend.profile, overrides)


def make_behaviour(
    scenario: Scenario, initial: RobotState, controller: WboscController
) -> Kick | OneFootStand | Balance:
    """The scenario's behaviour: its kick, its one-foot stand, or else balance."""
    com_spec = scenario.task_spec(ComHeightSpec)
    com_height = None if com_spec is None else com_spec.height
    task_names = [t.name for t in controller.tasks]
    if scenario.kick is not None:
        return Kick(initial, scenario.kick, task_names, com_height)
    if scenario.one_foot is not None:
        # a OneFootStand is built from a OneFootSpec: it overrides every step of Kick that
        # reads the kick-only keys (naowbc.experiment.behaviour)
        return OneFootStand(initial, scenario.one_foot, task_names, com_height)  # type: ignore[arg-type]
    cp_spec = scenario.task_spec(CapturePointSpec)
    return Balance(
        initial,
        scenario.initial.support,
        com_height_m=com_height,
        cp_target_xy=None if cp_spec is None else cp_spec.target,
    )


def torso_tilt_deg(rotation_world: np.ndarray) -> float:
    """Angle between the torso z axis and the world vertical."""
    return math.degrees(math.acos(max(-1.0, min(1.0, float(rotation_world[2, 2])))))


@dataclass(frozen=True, eq=False)
class DriverStep:
    """One control tick's output.

    One control tick's output: the WBOSC tick, the torque it asked for, the command the
    backend gets, and extra logged columns.
    """

    tick: ControlTick
    torque: np.ndarray
    command: Command
    extra: dict[str, tuple[tuple[str, ...], np.ndarray]]


class TorqueDriver:
    """DART's fully torque-controlled NAO (the paper's Sec. VI).

    DART's fully torque-controlled NAO (the paper's Sec. VI): the WBOSC sees the true
    state and its torque, saturated in the motors' envelope at the joints' speeds, is
    applied for one tick.
    """

    def __init__(
        self, controller: WboscController, motors: JointMotors, speed_limits: np.ndarray
    ) -> None:
        self.controller = controller
        self.motors = motors
        self.speed_limits = speed_limits

    def compute(self, obs: Observation | RobotReading, refs: References) -> DriverStep:
        """One tick on the true state of ``obs``: the WBOSC torque for ``refs``, saturated.

        A joint the controller holds at its speed limit also gets the torque that holds
        it (:func:`speed_hold_torque`): on a torque-controlled robot no servo does.
        """
        obs = cast(Observation, obs)  # a torque-controlled robot (DART) has ground truth
        tick, torque = self.controller.tick_blended(obs.q, obs.v, refs)
        torque = torque + speed_hold_torque(tick, obs.v[6:], self.speed_limits)
        if not np.isfinite(torque).all():
            raise DivergenceError(f"non-finite controller torque at t = {obs.time_s:.3f} s")
        applied = self.motors.clip(torque, obs.v[6:])
        saturated = np.array([np.count_nonzero(applied != torque)], dtype=float)
        extra = {"saturated_joints": (tsc.SATURATED_JOINTS.columns, saturated)}
        return DriverStep(tick, torque, TorqueCommand(applied), extra)

    def truth(self, obs: Observation, step: DriverStep) -> RobotState:
        """The state the controller saw: the true one."""
        return step.tick.state  # the controller saw the true state

    def apply(
        self, backend: Backend, step: DriverStep, dt: float, forces: Sequence[ExternalForce]
    ) -> Observation | RobotReading:
        """Send ``step``'s command to ``backend`` for ``dt`` with ``forces``; the observation."""
        return backend.step(step.command, dt, forces)


class PositionDriver:
    """A position-controlled NAO (the paper's Sec. VII).

    A position-controlled NAO (the paper's Sec. VII): sensors → estimator → virtual
    model → WBOSC → joint positions. Ground truth is used for metrics only.
    """

    def __init__(
        self,
        nao: NaoModel,
        controller: WboscController,
        scenario: Scenario,
        q0: np.ndarray,
        info: BackendInfo | None = None,
    ) -> None:
        from naowbc.control.ekf import EkfParams
        from naowbc.control.nao_loop import LoopConfig, PositionControlLoop
        from naowbc.control.virtual_model import VirtualModelConfig

        c = scenario.controller
        profile = controller_robot(scenario)  # the description, not the plant
        if info is not None and profile.has_yaw_gyro and not info.has_yaw_gyro:
            raise NaowbcError(
                f"the controller's robot ({profile.name}) has a yaw gyro, the backend's has "
                "none: set controller.robot_overrides: {has_yaw_gyro: false}"
            )
        config = LoopConfig(
            estimator=c.estimator,
            feedback=c.feedback,
            stiffness=c.stiffness,
            virtual=VirtualModelConfig(
                c.virtual_model.substeps, c.virtual_model.frozen_dynamics, c.gravity_compensation
            ),  # fmt: skip
            ekf=EkfParams(has_yaw_gyro=profile.has_yaw_gyro),
            command_lead_s=servo_delays_s(profile, nao.joint_names)
            if c.servo_delay_compensation
            else 0.0,
        )
        self.nao = nao
        self.loop = PositionControlLoop(nao, controller, config, q0, c.dt)
        self.measure_on(nao)
        self._names = {
            "vm": tsc.VIRTUAL_POSITION.columns(nao.joint_names),
            "meas": tsc.MEASURED_POSITION.columns(nao.joint_names),
            "est": tsc.ESTIMATE.columns + tsc.TRUTH.columns,
        }

    def compute(self, obs: Observation | RobotReading, refs: References) -> DriverStep:
        """One tick from the robot's sensors in ``obs``: the position command for ``refs``."""
        # a position-controlled robot reports its sensors (with ground truth: EmulatedObservation)
        sensors = cast("EmulatedObservation | RobotReading", obs).sensors
        out = self.loop.tick(sensors.joint_positions, sensors.gyro_rad_s, sensors.fsr_kg,
                             sensors.angle_xy_rad, refs)  # fmt: skip

        est = quat.roll_pitch_yaw(quat.from_rotation_matrix(out.torso_rotation_estimate))
        if isinstance(obs, Observation):
            true = quat.roll_pitch_yaw(quat.from_xyzw(obs.q[3:7]))
        else:  # no ground truth
            true = np.full(3, np.nan)
        extra = {
            "vm": (self._names["vm"], out.virtual_positions),
            "meas": (self._names["meas"], sensors.joint_positions),
            "est": (self._names["est"], np.array([*est, *true])),
            "vm_clipped": (tsc.VM_CLIPPED.columns, np.array([out.command.clipped], dtype=float)),
        }
        command = PositionCommand(out.command.positions, out.stiffness)
        return DriverStep(out.control, out.control.torque, command, extra)

    def measure_on(self, plant: NaoModel) -> None:
        """Take the ground truth's mass-dependent quantities with ``plant``'s inertias.

        Take the ground truth's mass-dependent quantities with ``plant``'s inertias (the
        emulated robot's, which may differ from the controller's model).
        """
        self._plant, self._data = plant, plant.create_data()

    def truth(self, obs: Observation, step: DriverStep) -> RobotState:
        """The true state of ``obs`` (the plant's inertias, :meth:`measure_on`)."""
        return compute_robot_state(self._plant, self._data, obs.q, obs.v)

    def apply(
        self, backend: Backend, step: DriverStep, dt: float, forces: Sequence[ExternalForce]
    ) -> Observation | RobotReading:
        """Send ``step``'s command to ``backend`` for ``dt`` with ``forces``; the observation."""
        return backend.step(step.command, dt, forces)


def simulate(
    scenario: Scenario,
    progress: Callable[[float], None] | None = None,
    on_event: Callable[[SafetyEvent], None] | None = None,
) -> RunOutcome:
    """Run ``scenario`` to the end (or a fall, divergence, robot fault or Ctrl-C).

    Run ``scenario`` to the end (or a fall, divergence, robot fault or Ctrl-C) and return
    the log.

    The loop follows what the backend declares (:class:`BackendInfo`, docs/design.md §6),
    never its type name: ``actuation`` picks the driver (torque: WBOSC torques; position:
    estimator → virtual model → WBOSC → joint positions); without ``has_ground_truth``
    the metrics and falls come from the controller's belief (:class:`_Estimate`) and the
    run is labelled ``metrics_source = "estimate"``. A :class:`RobotFault` ends the run
    with status ``robot_fault``; everything up to it is kept.
    """
    nao = build_model(scenario)
    q0 = standing_configuration(nao, scenario.initial.support, scenario.initial.posture)
    v0 = np.zeros(nao.nv)
    dt = scenario.controller.dt
    n_ticks = round(scenario.duration / dt)
    log = tsc.TimeSeriesLog(n_ticks + 1)
    joints = nao.joint_names
    status, fall_time, fall_reason, divergence, fault = "ok", None, None, None, None
    source = "truth"
    events: list[SafetyEvent] = []

    def _collect(event: SafetyEvent) -> None:
        events.append(event)
        if on_event is not None:
            on_event(event)

    robot = robot_motors(scenario, nao)  # the robot version's motors: monitor and backend
    motor_monitor = _MotorMonitor(robot)
    pushes = _Pushes(scenario)
    wall_start = time.perf_counter()
    try:
        with connected(scenario, nao, robot, _collect) as backend:
            info = backend.info
            source = "truth" if info.has_ground_truth else "estimate"
            position_controlled = info.actuation == "position"
            motors = actuator_motors(scenario, nao)
            speed_limits = SPEED_LIMIT_FRACTION * motors.no_load_speed_rad_s
            controller = WboscController(
                nao,
                build_tasks(scenario),
                include_bias=scenario.controller.gravity_compensation,
                hold_limits=scenario.controller.hold_joint_limits,
                speed_limits=None if position_controlled else speed_limits,
            )
            initial_state = compute_robot_state(nao, nao.create_data(), q0, v0)
            behaviour = make_behaviour(scenario, initial_state, controller)
            driver = (
                PositionDriver(nao, controller, scenario, q0, info)
                if position_controlled
                else TorqueDriver(controller, motors, speed_limits)
            )
            estimate = None if info.has_ground_truth else _Estimate(nao)
            if position_controlled and info.has_ground_truth and hasattr(backend, "plant_model"):
                # a simulated plant's own inertias (position_controlled: a PositionDriver)
                cast(PositionDriver, driver).measure_on(backend.plant_model())
            com_start_z = float(initial_state.com_world[2])
            controller_state = initial_state  # what the controller saw last tick
            obs = backend.reset(q0, v0)
            for k in range(n_ticks):
                t = k * dt
                refs = behaviour.references(t, controller_state)
                t0 = time.perf_counter()
                step = driver.compute(obs, refs)
                tick_ms = (time.perf_counter() - t0) * 1e3
                controller_state = step.tick.state
                seen: Observation
                if estimate is None:
                    seen = cast(Observation, obs)  # a backend with ground truth
                    truth = driver.truth(seen, step)
                else:  # no ground truth: the controller's belief, named as an estimate
                    truth = step.tick.state
                    seen = estimate.observation(cast(RobotReading, obs), truth)
                true_terms = _true_task_terms(controller, step.tick, truth, refs)
                active = pushes.at(t)
                _record(log, t, seen, truth, step, true_terms, joints, active, refs.phase, tick_ms)
                if estimate is not None:
                    estimate.record(log, cast(RobotReading, obs), step)
                if seen.physics_steps is not None:
                    motor_monitor.add(log, seen.physics_steps)
                log.rows += 1
                fall = (
                    _first_fall(seen, com_start_z)
                    if estimate is None
                    else _estimated_fall(truth, com_start_z, seen.time_s)
                )
                if fall is None and isinstance(backend, SafeRobot) and backend.fell:
                    fall = (seen.time_s, f"fall protection ({backend.fall_direction})")
                if fall and fall_time is None:
                    status = "fell"
                    fall_time, fall_reason = fall
                if fall_time is not None and t - fall_time >= AFTER_FALL_S:
                    break
                obs = driver.apply(backend, step, dt, active.forces)
                if progress is not None:
                    progress(obs.time_s)
    except DivergenceError as exc:
        divergence = str(exc)
        if fall_time is None:  # a controller that blows up after a fall: still a fall
            status = "diverged"
    except RobotFault as exc:
        status, fault = "robot_fault", str(exc)
    except (KeyboardInterrupt, StopRequested):  # Ctrl-C, or the robot's chest button
        status = "interrupted"
    motor_monitor.write(log)
    wall = time.perf_counter() - wall_start
    ts = log.frame()
    simulated = float(ts[tsc.TIME.name].iloc[-1] + dt) if len(ts) else 0.0
    return RunOutcome(
        scenario=scenario,
        joint_names=joints,
        timeseries=ts,
        status=status,
        fall_time_s=fall_time,
        fall_reason=fall_reason,
        divergence=divergence,
        wall_time_s=wall,
        simulated_s=simulated,
        metrics_source=source,
        fault=fault,
        safety_events=tuple(events),
    )


# FSR total (kg) above which a foot counts as touching the ground, without ground truth.
CONTACT_FSR_KG = 0.5


class _Estimate:
    """A robot without ground truth: what the metrics and the recording take instead.

    A robot without ground truth (docs/design.md §3, ``metrics_source = estimate``):
    what the metrics and the recording take in place of the truth, from the controller's
    belief. The state is the WBOSC's input (the virtual model, its base oriented by the
    EKF or the on-board angles); foot contacts and the CoP come from the FSRs at the
    belief's foot poses; pushes and the ball are unknown. Also logs the sensors.
    """

    def __init__(self, nao: NaoModel) -> None:
        self.nao = nao
        self._data = nao.create_data()
        self._fsr_ids = {side: [nao.frame_id(f) for f in FSR_FRAMES[side]] for side in tsc.SIDES}
        self._cols: dict[str, tuple[str, ...]] = {
            "gyro": tsc.GYRO.columns,
            "accel": tsc.ACCEL.columns,
            "fsr": tuple(c for side in tsc.SIDES for c in tsc.FSR[side].columns),
            "cmd_q": tsc.COMMAND_POSITION.columns(nao.joint_names),
            "cmd_stiffness": tsc.COMMAND_STIFFNESS.columns(nao.joint_names),
        }

    def observation(self, reading: RobotReading, belief: RobotState) -> Observation:
        import pinocchio as pin

        sensors = reading.sensors
        pin.framesForwardKinematics(self.nao.model, self._data, belief.q)
        contact, wrench, moment, force = {}, {}, np.zeros(2), 0.0
        for side in tsc.SIDES:
            kg = np.asarray(sensors.fsr_kg[side], dtype=float)
            newton = kg * GRAVITY_MPS2
            contact[side] = bool(kg.sum() > CONTACT_FSR_KG)
            wrench[side] = np.array([0.0, 0.0, float(newton.sum()), 0.0, 0.0, 0.0])
            for f, frame in zip(newton, self._fsr_ids[side], strict=True):
                moment += f * self._data.oMf[frame].translation[:2]
                force += f
        cop = np.array([*(moment / force), 0.0]) if force > 0.0 else np.full(3, np.nan)
        return Observation(
            time_s=reading.time_s,
            q=belief.q,
            v=belief.v,
            foot_contact=contact,
            foot_wrench_world=wrench,
            cop_world=cop,
        )

    def record(self, log: tsc.TimeSeriesLog, reading: RobotReading, step: DriverStep) -> None:
        """The sensors and the command sent, per tick."""
        sensors, c = reading.sensors, self._cols
        log.put("gyro", sensors.gyro_rad_s, c["gyro"])
        log.put("accel", sensors.accel_mps2, c["accel"])
        log.put("fsr", np.concatenate([sensors.fsr_kg[s] for s in tsc.SIDES]), c["fsr"])
        log.put(tsc.BATTERY_CHARGE.name, sensors.battery_charge)
        command = step.command
        if isinstance(command, PositionCommand):
            log.put("cmd_q", command.positions, c["cmd_q"])
            log.put("cmd_stiffness", command.stiffness, c["cmd_stiffness"])


def _estimated_fall(
    belief: RobotState, com_start_z: float, time_s: float
) -> tuple[float, str] | None:
    """The fall criteria on the controller's belief.

    The fall criteria (docs/design.md §3) on the controller's belief: the estimated torso
    tilt and CoM height (a non-foot contact cannot be seen without ground truth).
    """
    tilt = torso_tilt_deg(belief.torso_rotation_world)
    if tilt > FALL_TILT_DEG:
        return time_s, f"estimated torso tilt {tilt:.0f}° > {FALL_TILT_DEG:.0f}°"
    if belief.com_world[2] < FALL_COM_HEIGHT_FRACTION * com_start_z:
        return time_s, f"estimated CoM height below {FALL_COM_HEIGHT_FRACTION:.0%} of its start"
    return None


@dataclass(frozen=True, eq=False)
class _ActivePushes:
    """The pushes acting at one time, their total force (N, world) and pushed bodies."""

    forces: tuple[ExternalForce, ...]
    total_world: np.ndarray
    bodies: str  # comma-separated, each once


class _Pushes:
    """The scenario's pushes, built once, and those active at a time.

    The scenario's pushes as :class:`ExternalForce`, built once, and per set of them
    active together the total and the bodies logged (built at the set's first tick: per
    tick they cost as much as writing the rest of the row).
    """

    def __init__(self, scenario: Scenario) -> None:
        self._pushes = tuple(
            (push.start, push.duration, ExternalForce(push.body, np.asarray(push.force),
             None if push.point is None else np.asarray(push.point)))
            for push in scenario.pushes
        )  # fmt: skip
        self._sets: dict[tuple[int, ...], _ActivePushes] = {}

    def at(self, t: float) -> _ActivePushes:
        """The pushes acting at time ``t`` (s)."""
        active = tuple(
            i
            for i, (start, duration, _) in enumerate(self._pushes)
            # [start, start + duration), with a half-tick guard against float round-off
            if start - 1e-9 <= t < start + duration - 1e-9
        )
        pushes = self._sets.get(active)
        if pushes is None:
            forces = tuple(self._pushes[i][2] for i in active)
            pushes = self._sets[active] = _ActivePushes(
                forces,
                sum((f.force_world for f in forces), np.zeros(3)),
                ",".join(dict.fromkeys(f.body for f in forces)),
            )
        return pushes


def _first_fall(obs: Observation, com_start_z: float) -> tuple[float, str] | None:
    """The first physics step since the last observation that meets a fall criterion.

    The first physics step since the last observation that meets a fall criterion
    (docs/design.md §3), as (its time, why), or None.
    """
    steps = cast(PhysicsSteps, obs.physics_steps)  # a backend with ground truth reports them
    for k in range(len(steps.time_s)):
        if steps.torso_up_z[k] < _COS_FALL_TILT:
            tilt = math.degrees(math.acos(max(-1.0, min(1.0, float(steps.torso_up_z[k])))))
            reason = f"torso tilt {tilt:.0f}° > {FALL_TILT_DEG:.0f}°"
        elif steps.com_height_m[k] < FALL_COM_HEIGHT_FRACTION * com_start_z:
            reason = f"CoM height below {FALL_COM_HEIGHT_FRACTION:.0%} of its start"
        elif steps.non_foot_ground_contact[k]:
            reason = "ground contact of " + ", ".join(steps.non_foot_ground_contact[k])
        else:
            continue
        return float(steps.time_s[k]), reason
    return None


def _true_task_terms(
    controller: WboscController, tick: ControlTick, truth: RobotState, refs: References
) -> tuple[TaskTerms, ...]:
    """The tick's operational tasks evaluated on the true state.

    The tick's operational tasks evaluated on the true state (the controller's own terms
    when it saw the true state), so that every task metric is the robot's, not the
    controller's belief.
    """
    if truth is tick.state:
        return tick.terms
    operational = {t.name for t in tick.terms if not t.joint_space}
    true = iter(controller.task_terms(truth, refs.feet, refs.targets, operational))
    return tuple(t if t.joint_space else next(true) for t in tick.terms)


class _MotorMonitor:
    """Per tick, the worst joint speed ratio and torque envelope excess.

    Per tick, the worst joint speed as a fraction of its no-load speed and the worst
    torque's excess over the envelope (N·m), over the physics steps since the last tick,
    against the robot version's real motors (whatever the simulation's actuators).

    The loop only keeps each tick's physics steps (:meth:`add`); :meth:`write` computes
    both columns for the whole run at its end, in one pass over all the steps: per tick
    the same few numpy calls cost a third of a DART step.
    """

    def __init__(self, motors: JointMotors) -> None:
        self.motors = motors
        self._torques: list[np.ndarray] = []  # per tick, (steps, na) N·m
        self._velocities: list[np.ndarray] = []  # per tick, (steps, na) rad/s

    def add(self, log: tsc.TimeSeriesLog, steps: PhysicsSteps) -> None:
        """Keep this row's physics steps (``log``'s columns are declared at the first)."""
        if not self._torques:
            log.declare(tsc.SPEED_RATIO.name)
            log.declare(tsc.ENVELOPE_EXCESS.name)
        self._torques.append(steps.joint_torques)
        self._velocities.append(steps.joint_velocities)

    def write(self, log: tsc.TimeSeriesLog) -> None:
        """Fill the two columns of every row kept.

        Fill the two columns of every row kept: per row, the maximum over its steps,
        each step's envelope taken between its start speed (the previous step's end; the
        first step's own) and its end speed.
        """
        if not self._torques:
            return
        first = np.cumsum([0] + [len(t) for t in self._torques[:-1]])  # each row's first step
        tau = np.concatenate(self._torques)
        end = np.concatenate(self._velocities)
        start = np.concatenate((end[:1], end[:-1]))
        ratio = self.motors.speed_ratio(end)
        excess = self.motors.envelope_excess_nm(tau, start, end)
        log.fill(tsc.SPEED_RATIO.name, np.maximum.reduceat(ratio, first))
        log.fill(tsc.ENVELOPE_EXCESS.name, np.maximum.reduceat(excess, first))


def _row_columns(joints: Sequence[str]) -> dict[str, tuple[str, ...]]:
    """The column names of a run's blocks, fixed once."""
    return {
        "base": tsc.BASE_POSITION.columns + tsc.BASE_ORIENTATION.columns,
        "q": tsc.JOINT_POSITION.columns(joints), "v": tsc.JOINT_VELOCITY.columns(joints),
        "tau": tsc.JOINT_TORQUE.columns(joints),
        "com": tsc.COM.columns + tsc.COM_VELOCITY.columns, "cam": tsc.CAM.columns,
        "cop": tsc.COP.columns, "contact": tsc.CONTACT.columns,
        "feet": tsc.FOOT["left"].columns + tsc.FOOT["right"].columns,
        "push": tsc.PUSH.columns, "ball": tsc.BALL.columns,
        "cp": tsc.CP.columns + tsc.CP_TARGET.columns,
    }  # fmt: skip


def _record(
    log: tsc.TimeSeriesLog,
    t: float,
    obs: Observation,
    truth: RobotState,
    step: DriverStep,
    true_terms: tuple[TaskTerms, ...],
    joints: Sequence[str],
    pushes: _ActivePushes,
    phase: str,
    tick_ms: float,
) -> None:
    """One row of the log: ground truth for metrics and the controller's belief.

    One row: ground truth (``truth``, ``obs``, ``true_terms``: the tasks on the true
    state) for metrics; where the controller saw another state (the virtual model's on a
    position-controlled robot), its view of each task as its ``belief`` columns.
    """
    s = truth
    tick = step.tick
    if not log.blocks:  # first row: fix the column names once
        log.names = _row_columns(joints)
    n = log.names
    log.put(tsc.TIME.name, t)
    log.put("base", obs.q[:7], n["base"])
    log.put("q", obs.q[7:], n["q"])
    log.put("v", obs.v[6:], n["v"])
    log.put("tau", step.torque, n["tau"])  # the WBOSC torque (before any saturation)
    log.put("com", np.concatenate((s.com_world, s.com_velocity_world)), n["com"])
    log.put("cam", s.centroidal_momentum[3:], n["cam"])
    log.put(tsc.TORSO_TILT.name, torso_tilt_deg(s.torso_rotation_world))
    log.put("cop", obs.cop_world[:2], n["cop"])
    log.put_flags("contact", [obs.foot_contact[side] for side in tsc.SIDES], n["contact"])
    feet = np.concatenate([s.feet[side].position_world for side in tsc.SIDES])
    log.put("feet", feet, n["feet"])
    # a non-foot ground contact at any physics step since the last tick
    log.put_flags(tsc.NON_FOOT_CONTACT.name, bool(obs.non_foot_ground_contact),
                  tsc.NON_FOOT_CONTACT.columns)  # fmt: skip
    log.put("push", pushes.total_world, n["push"])
    log.put_text(tsc.PUSH_BODY.name, pushes.bodies)
    believed = true_terms is not tick.terms
    kinds = tsc.TASK_KINDS if believed else tsc.TASK_KINDS[:2]
    for terms, belief in zip(true_terms, tick.terms, strict=True):
        if terms.joint_space:
            continue
        if terms.name == "capture_point":  # the true CP against the controller's target
            cp = _CAPTURE_POINT.capture_point(s, GROUND_Z_M)
            log.put("cp", np.concatenate((cp, terms.desired)), n["cp"])
        key = f"task {terms.name}"  # the block's key; its columns are the task's
        cols = n.get(key)
        if cols is None:
            cols = n[key] = tsc.task_columns(terms.name, kinds, len(terms.actual))
        values = (terms.actual, terms.desired, belief.actual)[: len(kinds)]
        log.put(key, np.concatenate(values), cols)
    if obs.ball_position is not None:
        log.put("ball", obs.ball_position, n["ball"])
    for name, (columns, extra) in step.extra.items():
        log.put(name, extra, columns)
    log.put_text(tsc.PHASE.name, phase)
    log.put(tsc.TICK_MS.name, tick_ms)
