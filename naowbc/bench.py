"""``naowbc bench``: per-component timings (a benchmark, not a test).

1. One WBOSC tick: the paper's balance controller, com_height > capture_point > cam >
   posture, on the reduced model (wrists locked, na = 22), in single (left) and double
   support, at a fixed state.
2. One 10 ms cycle of the position-controlled loop (EKF + WBOSC + 70 virtual-model
   substeps), with the dynamics frozen over the cycle or re-evaluated at every substep.
3. The simulation: one DART physics step (1 ms, torque-controlled robot), one emulated-NAO
   cycle (10 physics steps with servos and sensors), and the real-time factor of whole
   scenario runs (simulated time / wall time, time series and metrics included, no
   recording).

Timings are wall-clock ``perf_counter``; median and p99.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np
import pinocchio as pin

from naowbc.control.contact import contact_dynamics
from naowbc.control.controller import WboscController
from naowbc.control.references import References
from naowbc.control.robot_state import compute_robot_state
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
from naowbc.model import load_model
from naowbc.paths import models_dir

REDUCED_LOCK = ("LWristYaw", "RWristYaw")
COMPONENTS = ("robot_state", "contact", "tasks", "wbosc", "tick")


def _timed(fn: Callable[[], object], repeats: int) -> np.ndarray:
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
    controller = WboscController(nao, tasks)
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
        "tick": lambda: controller.tick(q, v, feet, targets),
    }
    for fn in parts.values():
        _timed(fn, warmup)
    return {name: _timed(fn, repeats) for name, fn in parts.items()}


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
    controller = WboscController(nao, tasks, include_bias=False)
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
        _timed(fn, warmup)
    return {name: _timed(fn, repeats) for name, fn in parts.items()}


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
            samples.append(_timed(step, 100))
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


def run_bench(repeats: int = 2000) -> dict[str, float]:
    """Flatten the timings to one figure per key.

    Flat figures: ``<component>_<single|double>_us_p50/p99`` and the contract keys
    ``tick_single_us_p50``, ``tick_single_us_p99``, ``tick_double_us_p50``, ... .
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
    figures["repeats"] = repeats
    figures["pinocchio_version"] = pin.__version__
    return figures
