"""``naowbc bench``: per-component timings (a benchmark, not a test).

1. One WBOSC tick: the paper's balance controller, com_height > capture_point > cam >
   posture, on the reduced model (wrists locked, na = 22), in single (left) and double
   support, at a fixed state: the whole tick on the compiled core (``tick``, the
   controller's default) and on the Python core (``tick_python``), the Python core's
   components (``robot_state``, ``contact``, ``tasks``, ``wbosc``) and the compiled
   rigid-body quantities (``robot_state_compiled``).
2. One 10 ms cycle of the position-controlled loop (EKF + WBOSC + 70 virtual-model
   substeps), with the dynamics frozen over the cycle or re-evaluated at every substep.
3. The simulation: one DART physics step (1 ms, torque-controlled robot), one emulated-NAO
   cycle (10 physics steps with servos and sensors), and the real-time factor of whole
   scenario runs (simulated time / wall time, time series and metrics included, no
   recording).
4. Issue 14's ratios, measured in the same run (machines differ up to 5x in Python speed,
   so the ratios are what to quote): DART's own bare ``world.step()`` on a torque-controlled
   run's world (``dart_world_step_us_p50``), the wall time of that run per simulated
   millisecond over it, the compiled tick over the Python one, and the position-controlled
   loop's compute per 10 ms cycle (on the compiled core, the controller's default), and
   the floor of the run's figure, a loop that does only what any Python loop over dartpy
   must (``floor_loop``, :func:`bench_floor_loop`); with the interpreter's speed
   (``python_pass_ns``, ``python -m timeit "pass"``) to compare machines.

Timings are wall-clock ``perf_counter``; median and p99.
"""

from __future__ import annotations

import time
import timeit
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from naowbc.control.compiled import CompiledCore
from naowbc.control.contact import contact_dynamics
from naowbc.control.controller import WboscController
from naowbc.control.references import References
from naowbc.control.robot_state import RobotState, compute_robot_state
from naowbc.control.stance import standing_configuration, support_feet
from naowbc.control.tasks import (
    CamTask,
    CapturePointTask,
    ComHeightTask,
    PostureTask,
    Task,
)
from naowbc.control.wbosc import wbosc_torque
from naowbc.experiment.behaviour import Balance
from naowbc.model import NaoModel, load_model
from naowbc.paths import models_dir

if TYPE_CHECKING:
    from naowbc.backends.dart import DartBackend
    from naowbc.scenario import Scenario

REDUCED_LOCK = ("LWristYaw", "RWristYaw")
COMPONENTS = (
    "robot_state", "contact", "tasks", "wbosc", "tick_python", "robot_state_compiled", "tick",
)  # fmt: skip


def timed_us(fn: Callable[[], object], repeats: int, warmup: int = 0) -> np.ndarray:
    """Wall time of each of ``repeats`` calls of ``fn`` in µs, after ``warmup`` calls."""
    for _ in range(warmup):
        fn()
    out = np.empty(repeats)
    for i in range(repeats):
        t0 = time.perf_counter()
        fn()
        out[i] = time.perf_counter() - t0
    return out * 1e6


def bench_tick(support: str, repeats: int = 2000, warmup: int = 200) -> dict[str, np.ndarray]:
    """Microsecond samples per component for one support case."""
    nao = load_model(models_dir() / "nao_h25_v50.urdf", REDUCED_LOCK)
    feet = support_feet(support)
    rng = np.random.default_rng(0)
    q = standing_configuration(nao, support)
    v = 0.1 * rng.standard_normal(nao.nv)
    tasks: list[Task] = [
        ComHeightTask(100.0, 20.0),
        CapturePointTask(2.0),
        CamTask(20.0),
        PostureTask(50.0, 10.0),
    ]
    controller = WboscController(nao, tasks, core="compiled")
    python = WboscController(nao, tasks, core="python")
    compiled = CompiledCore(nao)
    data = nao.create_data()
    s = compute_robot_state(nao, data, q, v)
    targets = Balance(s, support).references(0.0).targets
    c = contact_dynamics(s, feet)
    terms = controller.task_terms(s, feet, targets)
    parts = {
        "robot_state": lambda: compute_robot_state(nao, data, q, v),
        "contact": lambda: contact_dynamics(s, feet),
        "tasks": lambda: controller.task_terms(s, feet, targets),
        "wbosc": lambda: wbosc_torque(c, terms),
        "tick_python": lambda: python.tick(q, v, feet, targets),
        "robot_state_compiled": lambda: compiled.robot_state(q, v),
        "tick": lambda: controller.tick(q, v, feet, targets),
    }
    for fn in parts.values():
        timed_us(fn, warmup)
    return {name: timed_us(fn, repeats) for name, fn in parts.items()}


LOOP_COMPONENTS = ("ekf", "wbosc_tick", "virtual_model", "loop_tick")


def bench_loop(repeats: int = 500, warmup: int = 50, frozen: bool = True) -> dict[str, np.ndarray]:
    """Time the position-controlled loop of Sec. VII, one 10 ms V5 cycle.

    The position-controlled loop of Sec. VII on the paper's virtual model: EKF predict +
    update, WBOSC tick (bias off) and 70 virtual-model substeps, one 10 ms V5 cycle.
    """
    from naowbc.control.ekf import OrientationEkf
    from naowbc.control.nao_loop import LoopConfig, PositionControlLoop
    from naowbc.control.virtual_model import VirtualModelConfig, VirtualRobot

    nao = load_model(models_dir() / "nao_h25_v50.urdf", REDUCED_LOCK)
    q = standing_configuration(nao, "left")
    tasks: list[Task] = [ComHeightTask(100.0, 20.0), CapturePointTask(0.5), CamTask(20.0),
             PostureTask(50.0, 10.0)]  # fmt: skip
    controller = WboscController(nao, tasks, include_bias=False, core="compiled")
    s = compute_robot_state(nao, nao.create_data(), q, np.zeros(nao.nv))
    targets = Balance(s, "left").references(0.0).targets
    config = LoopConfig(virtual=VirtualModelConfig(substeps=70, frozen_dynamics=frozen))
    loop = PositionControlLoop(nao, controller, config, q, 0.01)
    joints = q[7:].copy()
    gyro = np.array([0.001, -0.002, 0.0005])
    fsr = {"left": np.full(4, 1.3), "right": np.zeros(4)}
    angles = np.zeros(2)
    refs = References(("left",), targets, "balance")
    loop.tick(joints, gyro, fsr, angles, refs)
    ekf = OrientationEkf.from_kinematics(config.ekf, np.array([1.0, 0, 0, 0]),
                                         np.array([1.0, 0, 0, 0]))  # fmt: skip
    robot = VirtualRobot(nao, config.virtual, q)
    tick = controller.tick(q, np.zeros(nao.nv), ("left",), targets)

    def ekf_step() -> None:
        ekf.predict(gyro, 0.01)
        ekf.update(np.array([1.0, 0, 0, 0]), fsr["left"], 0.01)

    def vm_step() -> None:
        robot.q, robot.v = q.copy(), np.zeros(nao.nv)
        robot.integrate(tick.torque, ("left",), 0.01, contact=tick.contact if frozen else None)

    parts = {
        "ekf": ekf_step,
        "wbosc_tick": lambda: controller.tick(q, np.zeros(nao.nv), ("left",), targets),
        "virtual_model": vm_step,
        "loop_tick": lambda: loop.tick(joints, gyro, fsr, angles, refs),
    }
    for fn in parts.values():
        timed_us(fn, warmup)
    return {name: timed_us(fn, repeats) for name, fn in parts.items()}


SIMULATION_COMPONENTS = ("dart_physics_step", "emulated_cycle")
# (label, scenario file, variant, simulated seconds) for the real-time factor
RTF_RUNS = (
    ("balance_left", "balance_left.yaml", None, 2.0),
    ("emulated_balance", "emulated_balance.yaml", "ekf", 3.0),
    ("emulated_kick", "emulated_kick.yaml", "ekf", 6.0),
)


def bench_simulation(repeats: int) -> dict[str, np.ndarray]:
    """µs per DART physics step and per emulated cycle, both for a standing robot."""
    from naowbc.backends.base import PositionCommand, TorqueCommand
    from naowbc.backends.dart import DartBackend
    from naowbc.backends.emulated import EmulatedBackend

    nao = load_model(models_dir() / "nao_h25_v50.urdf")
    q = standing_configuration(nao, "double")
    dart = DartBackend(nao, physics_dt=0.001)
    emulated = EmulatedBackend(nao, "v5")
    hold = PositionCommand(q[7:].copy(), np.ones(nao.na))
    zero = np.zeros(nao.na)
    out = {}
    for name, backend, step in (
        ("dart_physics_step", dart, lambda: dart.step(TorqueCommand(zero), 0.001)),
        ("emulated_cycle", emulated, lambda: emulated.step(hold)),
    ):
        samples = []
        for _ in range(max(repeats // 200, 3)):  # short runs from standing: no fall yet
            backend.reset(q, np.zeros(nao.nv))
            samples.append(timed_us(step, 100))
        out[name] = np.concatenate(samples)
    return out


def bench_realtime_factors() -> dict[str, float]:
    """Simulated time over wall time of :data:`RTF_RUNS`."""
    from naowbc.experiment.runner import simulate
    from naowbc.paths import scenarios_dir
    from naowbc.scenario import load_scenario

    factors = {}
    for label, file, variant, duration in RTF_RUNS:
        outcome = simulate(load_scenario(scenarios_dir() / file, variant, duration=duration))
        factors[label] = outcome.simulated_s / outcome.wall_time_s
    return factors


# The torque-controlled run whose world and wall time give the issue-14 ratio.
RATIO_RUN = "balance_left"
POSITION_CYCLE_S = 0.01  # NAO V5's cycle, that of bench_loop
RATIO_KEYS = (
    "dart_world_step_us_p50",
    "dart_world_step_us_p99",
    "run_us_per_sim_ms",
    "run_per_sim_ms_over_world_step",
    "floor_loop_us_per_sim_ms",
    "floor_loop_over_world_step",
    "run_over_floor_loop",
    "tick_single_compiled_over_python_p50",
    "tick_double_compiled_over_python_p50",
    "position_loop_p50_over_cycle",
    "position_loop_p99_over_cycle",
    "python_pass_ns",
)


@dataclass(frozen=True, eq=False)
class _RatioRun:
    """The :data:`RATIO_RUN` scenario's pieces, as its run builds them, at its initial state."""

    scenario: Scenario
    nao: NaoModel
    q0: np.ndarray
    v0: np.ndarray
    controller: WboscController
    state: RobotState
    backend: DartBackend


def _ratio_run() -> _RatioRun:
    """The world, model, controller and initial state of :data:`RATIO_RUN` (close the backend)."""
    from naowbc.backends.dart import DartBackend
    from naowbc.backends.registry import make_backend
    from naowbc.experiment.runner import build_model, build_tasks
    from naowbc.paths import scenarios_dir
    from naowbc.scenario import load_scenario

    scenario = load_scenario(scenarios_dir() / f"{RATIO_RUN}.yaml")
    nao = build_model(scenario)
    q0 = standing_configuration(nao, scenario.initial.support, scenario.initial.posture)
    v0 = np.zeros(nao.nv)
    controller = WboscController(nao, build_tasks(scenario),
                                 include_bias=scenario.controller.gravity_compensation)  # fmt: skip
    state = compute_robot_state(nao, nao.create_data(), q0, v0)
    backend = make_backend(scenario, nao)
    assert isinstance(backend, DartBackend)  # RATIO_RUN runs on the dart backend
    return _RatioRun(scenario, nao, q0, v0, controller, state, backend)


def bench_world_step(repeats: int, batch: int = 100) -> np.ndarray:
    """µs per bare ``world.step()`` of DART, in batches of ``batch`` steps.

    µs per bare ``world.step()`` of DART, nothing of the backend's Python around it, on
    the world of the :data:`RATIO_RUN` scenario (its backend, model, physics_dt, motors'
    friction), the robot standing in its initial support with the controller's first
    torques (set before each step, outside the timing), in batches of ``batch`` steps from
    the initial state.
    """
    run = _ratio_run()
    support = run.scenario.initial.support
    targets = Balance(run.state, support).references(0.0).targets
    torque = run.controller.tick(run.q0, run.v0, support_feet(support), targets).torque
    backend = run.backend
    try:
        forces = backend.state_map.torque_to_dart(torque)
        world, skeleton = backend.world, backend.skeleton
        samples = []
        for _ in range(max(repeats // batch, 3)):
            backend.reset(run.q0, run.v0)
            out = np.empty(batch)
            for i in range(batch):
                skeleton.setForces(forces)
                t0 = time.perf_counter()
                world.step()
                out[i] = time.perf_counter() - t0
            samples.append(out)
    finally:
        backend.close()
    return np.concatenate(samples) * 1e6


def bench_floor_loop(steps: int = 1000) -> float:
    """µs per simulated ms of the least a Python loop over dartpy does to run the controller.

    µs per simulated ms of the least any Python loop over dartpy must do to run the
    :data:`RATIO_RUN` scenario's controller at its rate: read DART's state, convert it,
    tick the compiled controller on the behaviour's references, apply the torque inside
    the motors' envelope and call ``world.step()`` (nothing observed, recorded or checked).
    The run's own figure over this one is what the loop's bookkeeping costs; this one over
    ``dart_world_step_us_p50`` is the floor of the issue-14 run ratio with DART driven from
    Python (dartpy has no C++ API to run the loop in compiled code).
    """
    from naowbc.experiment.runner import actuator_motors, make_behaviour

    run = _ratio_run()
    controller, state, backend = run.controller, run.state, run.backend
    behaviour = make_behaviour(run.scenario, state, controller)
    motors = actuator_motors(run.scenario, run.nao)
    dt = run.scenario.controller.dt
    try:
        backend.reset(run.q0, run.v0)
        skeleton, world, state_map = backend.skeleton, backend.world, backend.state_map
        joints = state_map.dart_joint_indices
        forces = np.zeros(skeleton.getNumDofs())
        per_tick = round(dt / backend.info.physics_dt_s)
        t0 = time.perf_counter()
        for k in range(steps):
            q, v = state_map.from_dart(skeleton.getPositions(), skeleton.getVelocities())
            tick, torque = controller.tick_blended(q, v, behaviour.references(k * dt, state))
            state = tick.state
            forces[joints] = motors.clip(torque, v[6:])
            for _ in range(per_tick):
                skeleton.setForces(forces)
                world.step()
        wall_s = time.perf_counter() - t0
    finally:
        backend.close()
    return wall_s * 1e6 / (steps * dt * 1e3)


def python_pass_ns(number: int = 1_000_000, repeat: int = 5) -> float:
    """The interpreter's speed, to compare machines: ns per loop of ``pass``.

    ns per loop of ``python -m timeit "pass"`` (best of ``repeat``): the interpreter's
    speed, to compare machines.
    """
    return min(timeit.repeat("pass", number=number, repeat=repeat)) / number * 1e9


def ratio_figures(figures: dict[str, float], world_step_us: np.ndarray) -> dict[str, float]:
    """Issue 14's ratios from the figures of this bench run (see the module docstring)."""
    p50 = float(np.median(world_step_us))
    run_us = 1e3 / figures[f"realtime_factor_{RATIO_RUN}"]  # wall µs per simulated ms
    floor_us = figures["floor_loop_us_per_sim_ms"]
    cycle_us = POSITION_CYCLE_S * 1e6
    return {
        "dart_world_step_us_p50": p50,
        "dart_world_step_us_p99": float(np.percentile(world_step_us, 99)),
        "run_us_per_sim_ms": run_us,
        "run_per_sim_ms_over_world_step": run_us / p50,
        "floor_loop_over_world_step": floor_us / p50,
        "run_over_floor_loop": run_us / floor_us,
        "tick_single_compiled_over_python_p50": figures["tick_single_us_p50"]
        / figures["tick_python_single_us_p50"],
        "tick_double_compiled_over_python_p50": figures["tick_double_us_p50"]
        / figures["tick_python_double_us_p50"],
        "position_loop_p50_over_cycle": figures["loop_tick_frozen_us_p50"] / cycle_us,
        "position_loop_p99_over_cycle": figures["loop_tick_frozen_us_p99"] / cycle_us,
        "python_pass_ns": python_pass_ns(),
    }


def run_bench(repeats: int = 2000) -> dict[str, float]:
    """Flatten the timings to one figure per key.

    Flat figures: ``<component>_<single|double>_us_p50/p99`` and the contract keys
    ``tick_single_us_p50``, ``tick_single_us_p99``, ``tick_double_us_p50``, ... (the
    compiled core; ``tick_python_single_us_p50``, ...: the Python core).
    """
    figures: dict[str, float] = {}
    for support, label in (("left", "single"), ("double", "double")):
        samples = bench_tick(support, repeats)
        for name, us in samples.items():
            figures[f"{name}_{label}_us_p50"] = float(np.median(us))
            figures[f"{name}_{label}_us_p99"] = float(np.percentile(us, 99))
    for frozen, label in ((True, "frozen"), (False, "full")):
        samples = bench_loop(max(repeats // 4, 50) if frozen else max(repeats // 40, 20),
                             frozen=frozen)  # fmt: skip
        for name, us in samples.items():
            figures[f"{name}_{label}_us_p50"] = float(np.median(us))
            figures[f"{name}_{label}_us_p99"] = float(np.percentile(us, 99))
    for name, us in bench_simulation(repeats).items():
        figures[f"{name}_us_p50"] = float(np.median(us))
        figures[f"{name}_us_p99"] = float(np.percentile(us, 99))
    for label, factor in bench_realtime_factors().items():
        figures[f"realtime_factor_{label}"] = factor
    figures["floor_loop_us_per_sim_ms"] = bench_floor_loop()
    figures.update(ratio_figures(figures, bench_world_step(repeats)))
    figures["repeats"] = repeats
    figures["pinocchio_version"] = pin.__version__
    return figures
