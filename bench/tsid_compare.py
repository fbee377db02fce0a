"""naowbc against TSID, one controller tick side by side in one run (issue 14).

The issue's stack in single (left) support on the reduced NAO model (wrists locked,
na = 22): com_height > capture_point > cam > posture. naowbc solves it as a strict
hierarchy (WBOSC); TSID has one cost level, so there it is the same four tasks as weighted
costs (1e3, 1e2, 1e1, 1) over a rigid 6-D contact of the left sole, on the same Pinocchio
model and at the same state. TSID's tasks get naowbc's desired accelerations as feed-forward
references (gains 0), so both solve the same problem; TSID's tick is
``computeProblemData`` + ``solve`` + ``getActuatorForces``, naowbc's is
``WboscController.tick`` (model quantities, contact model, task terms, torque).

When ``import tsid`` fails (its PyPI wheel crashes against pinocchio 4.1 with a
MemoryError; its bindings rebuild from source in about 25 minutes) it says so and times
naowbc only. Timings differ between machines up to 5x; the ratio of one run is what to
quote, with the interpreter's speed printed to compare machines.

    python bench/tsid_compare.py [--repeats 2000]
"""

from __future__ import annotations

import argparse

import numpy as np

from naowbc.bench import REDUCED_LOCK, python_pass_ns, timed_us
from naowbc.control.controller import WboscController
from naowbc.control.robot_state import compute_robot_state
from naowbc.control.stance import standing_configuration
from naowbc.control.tasks import CamTask, CapturePointTask, ComHeightTask, PostureTask
from naowbc.experiment.behaviour import Balance
from naowbc.model import (
    FOOT_FRAMES,
    SOLE_CENTRE_OFFSET_M,
    SOLE_HALF_LENGTH_M,
    SOLE_HALF_WIDTH_M,
    load_model,
)
from naowbc.paths import models_dir

SUPPORT = "left"
WEIGHTS = (1e3, 1e2, 1e1, 1.0)  # TSID's stand-in for the priorities, highest first
FRICTION = 0.7


def _sample(tsid, n: int, acceleration: np.ndarray):
    """A TSID trajectory sample of size ``n`` with the acceleration given.

    A TSID trajectory sample of size ``n``: position and velocity 0, the acceleration
    given (the older bindings name the setters pos/vel/acc, the newer value/derivative/
    second_derivative).
    """
    sample = tsid.TrajectorySample(n)
    zero = np.zeros(n)
    if hasattr(sample, "second_derivative"):
        sample.value(zero)
        sample.derivative(zero)
        sample.second_derivative(acceleration)
    else:
        sample.pos(zero)
        sample.vel(zero)
        sample.acc(acceleration)
    return sample


def _tsid_tick(tsid, nao, q, v, terms):
    """TSID's formulation of the stack and its tick, or raise."""
    model = nao.model
    try:
        robot = tsid.RobotWrapper(model, tsid.FLOATING_BASE_SYSTEM, False)
    except (AttributeError, TypeError):
        robot = tsid.RobotWrapper(model, False)
    formulation = tsid.InverseDynamicsFormulationAccForce("tsid", robot, False)
    formulation.computeProblemData(0.0, q, v)
    data = formulation.data()

    centre = SOLE_CENTRE_OFFSET_M[SUPPORT]
    corners = np.array(
        [
            [centre[0] + sx * SOLE_HALF_LENGTH_M, centre[1] + sy * SOLE_HALF_WIDTH_M, 0.0]
            for sx in (1, -1)
            for sy in (1, -1)
        ]
    ).T  # 3 x 4, in the sole frame
    frame = FOOT_FRAMES[SUPPORT]
    contact = tsid.Contact6d(
        "contact_" + frame, robot, frame, corners, np.array([0.0, 0.0, 1.0]), FRICTION, 0.0, 1e3
    )
    contact.setKp(np.zeros(6))
    contact.setKd(np.zeros(6))
    contact.setReference(robot.framePosition(data, model.getFrameId(frame)))
    formulation.addRigidContact(contact, 1e-5)

    by_name = {t.name: t for t in terms}
    com_height = tsid.TaskComEquality("com_height", robot)
    com_height.setMask(np.array([0.0, 0.0, 1.0]))
    capture_point = tsid.TaskComEquality("capture_point", robot)
    capture_point.setMask(np.array([1.0, 1.0, 0.0]))
    com_acc = np.array([*by_name["capture_point"].desired_acceleration,
                        *by_name["com_height"].desired_acceleration])  # fmt: skip
    tasks = [(com_height, com_acc), (capture_point, com_acc)]
    if hasattr(tsid, "TaskAMEquality"):
        cam = tsid.TaskAMEquality("cam", robot)
        s = compute_robot_state(nao, nao.create_data(), q, v)
        inertia = s.centroidal_inertia[3:, 3:]
        tasks.append((cam, inertia @ by_name["cam"].desired_acceleration))
    else:
        cam = None
        print("TSID has no TaskAMEquality (CAM): its stack is com_height, capture_point, posture")
    posture = tsid.TaskJointPosture("posture", robot)
    tasks.append((posture, by_name["posture"].desired_acceleration))
    weights = WEIGHTS if cam is not None else (WEIGHTS[0], WEIGHTS[1], WEIGHTS[3])
    for (task, acc), weight in zip(tasks, weights, strict=True):
        task.setKp(np.zeros(len(acc)))
        task.setKd(np.zeros(len(acc)))
        task.setReference(_sample(tsid, len(acc), acc))
        formulation.addMotionTask(task, weight, 1, 0.0)

    solver = tsid.SolverHQuadProgFast("qp")
    solver.resize(formulation.nVar, formulation.nEq, formulation.nIn)

    def tick():
        problem = formulation.computeProblemData(0.0, q, v)
        solution = solver.solve(problem)
        return formulation.getActuatorForces(solution)

    tau = tick()
    if not np.isfinite(tau).all() or len(tau) != nao.na:
        raise RuntimeError(f"TSID returned torques of shape {np.shape(tau)}, finite: "
                           f"{bool(np.isfinite(tau).all())}")  # fmt: skip
    return tick


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=2000)
    args = parser.parse_args()

    nao = load_model(models_dir() / "nao_h25_v50.urdf", REDUCED_LOCK)
    rng = np.random.default_rng(0)
    q = standing_configuration(nao, SUPPORT)
    v = 0.1 * rng.standard_normal(nao.nv)
    tasks = [ComHeightTask(100.0, 20.0), CapturePointTask(0.5), CamTask(20.0),
             PostureTask(50.0, 10.0)]  # fmt: skip
    controller = WboscController(nao, tasks)
    s = compute_robot_state(nao, nao.create_data(), q, v)
    targets = Balance(s, SUPPORT).references(0.0).targets
    feet = (SUPPORT,)
    terms = controller.task_terms(s, feet, targets)

    print(f"stack: {' > '.join(t.name for t in tasks)}, {SUPPORT} single support, "
          f"na = {nao.na}, {args.repeats} ticks each")  # fmt: skip
    print(f'interpreter: python -m timeit "pass" = {python_pass_ns():.1f} ns per loop')
    warmup = max(args.repeats // 10, 10)
    ours = timed_us(lambda: controller.tick(q, v, feet, targets), args.repeats, warmup)
    print(f"naowbc tick: p50 {np.median(ours):8.1f} us, p99 {np.percentile(ours, 99):8.1f} us")
    try:
        import tsid
    except Exception as exc:  # noqa: BLE001 - any failure to import is reported, not raised
        print(
            f"TSID: cannot import tsid ({type(exc).__name__}: {exc}); naowbc timed alone. "
            "(Its PyPI wheel crashes against pinocchio 4.1 with a MemoryError; its "
            "bindings rebuild from source in about 25 minutes.)"
        )
        return
    try:
        tick = _tsid_tick(tsid, nao, q, v, terms)
    except Exception as exc:  # noqa: BLE001 - TSID's API differs between versions
        print(
            f"TSID {getattr(tsid, '__version__', '?')}: imported, but the stack could not "
            f"be built ({type(exc).__name__}: {exc}); naowbc timed alone."
        )
        return
    theirs = timed_us(tick, args.repeats, warmup)
    print(f"TSID tick:   p50 {np.median(theirs):8.1f} us, p99 {np.percentile(theirs, 99):8.1f} us"
          f"  (tsid {getattr(tsid, '__version__', '?')})")  # fmt: skip
    print(f"naowbc / TSID, p50: {np.median(ours) / np.median(theirs):.2f}  "
          f"(< 1: naowbc faster), p99: "
          f"{np.percentile(ours, 99) / np.percentile(theirs, 99):.2f}")  # fmt: skip


if __name__ == "__main__":
    main()
