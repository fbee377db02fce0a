"""The virtual robot model.

The virtual robot model: substep convergence, the frozen-dynamics error, contact feet
kept in place, and nothing out of limits or non-finite ever emitted.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from naowbc.control.compiled import CORES
from naowbc.control.contact import contact_dynamics
from naowbc.control.robot_state import compute_robot_state
from naowbc.control.stance import standing_configuration, support_centre_world
from naowbc.control.tasks import (
    CamTask,
    CapturePointTarget,
    CapturePointTask,
    ComHeightTarget,
    ComHeightTask,
    PostureTarget,
    PostureTask,
)
from naowbc.control.virtual_model import VirtualModelConfig, VirtualRobot
from naowbc.control.wbosc import wbosc_torque
from naowbc.errors import DivergenceError
from naowbc.model import FOOT_FRAMES

TICK_S = 0.010  # NAO V5 control period


def balance_torque(nao, q, v, feet):
    s = compute_robot_state(nao, nao.create_data(), q, v, include_bias=False)
    positions = {k: f.position_world for k, f in s.feet.items()}
    rotations = {k: f.rotation_world for k, f in s.feet.items()}
    centre = support_centre_world(positions, rotations, feet)
    terms = [ComHeightTask(100.0, 20.0).evaluate(s, ComHeightTarget(float(s.com_world[2]) - 0.01)),
             CapturePointTask(0.5).evaluate(s, CapturePointTarget(centre + 0.01)),
             CamTask(20.0).evaluate(s),
             PostureTask(50.0, 10.0).evaluate(s, PostureTarget(q[7:] + 0.05))]  # fmt: skip
    c = contact_dynamics(s, feet)
    return wbosc_torque(c, terms).torque, c


def run(nao, q0, tau, feet, substeps, frozen):
    robot = VirtualRobot(nao, VirtualModelConfig(substeps=substeps, frozen_dynamics=frozen), q0)
    robot.integrate(tau, feet, TICK_S)
    return robot.q, robot.v


@pytest.fixture(scope="module")
def setup(request):
    from naowbc.model import load_model
    from tests.conftest import REDUCED_LOCK, URDF

    nao = load_model(URDF, REDUCED_LOCK)
    q0 = standing_configuration(nao, "left")
    tau, _ = balance_torque(nao, q0, np.zeros(nao.nv), ("left",))
    return nao, q0, tau


def test_substeps_converge_to_a_fine_step_reference(setup):
    nao, q0, tau = setup
    q_ref, v_ref = run(nao, q0, tau, ("left",), 2000, frozen=False)
    errors = []
    for n in (7, 70, 700):
        q, v = run(nao, q0, tau, ("left",), n, frozen=False)
        errors.append(np.abs(pin.difference(nao.model, q_ref, q)).max())
    # semi-implicit Euler is first order: 10× the substeps, ~10× less error (≥ 5× here)
    assert errors[1] < errors[0] / 5 and errors[2] < errors[1] / 5
    # 70 substeps (the paper's): below a tenth of an encoder count (2π/4096 = 1.5e-3 rad),
    # so the integration error is invisible to the robot
    print(f"max joint error after one 10 ms tick, 7/70/700 substeps: {errors}")
    assert errors[1] < 1.5e-4


def test_frozen_dynamics_error_is_small_against_the_full_integration(setup):
    nao, q0, tau = setup
    q_full, v_full = run(nao, q0, tau, ("left",), 70, frozen=False)
    q_frozen, v_frozen = run(nao, q0, tau, ("left",), 70, frozen=True)
    dq = np.abs(pin.difference(nao.model, q_full, q_frozen)[6:]).max()
    dv = np.abs(v_full[6:] - v_frozen[6:]).max()
    print(f"frozen vs full over one 10 ms tick: |Δq| {dq:.2e} rad, |Δv| {dv:.2e} rad/s")
    # A varies by ~|∂A/∂q| |Δq| over a tick; Δq here is ~1e-3 rad, so 1e-5 rad is
    # 1 % of the motion and < 1 % of an encoder count.
    assert dq < 1e-5 and dv < 5e-3


@pytest.mark.parametrize("feet", [("left",), ("left", "right")])
def test_contact_feet_stay_fixed(setup, feet, core):
    nao, _, _ = setup
    q0 = standing_configuration(nao, "double" if len(feet) == 2 else "left")
    robot = VirtualRobot(nao, VirtualModelConfig(), q0)
    data = nao.create_data()
    pin.framesForwardKinematics(nao.model, data, q0)
    anchors = {f: data.oMf[nao.frame_id(FOOT_FRAMES[f])].copy() for f in feet}
    for _ in range(50):  # 0.5 s of control ticks
        tau, c = balance_torque(nao, robot.q, robot.v, feet)
        robot.integrate(tau, feet, TICK_S)
        robot.sync(pin.Quaternion(robot.q[3:7]).matrix(), feet[0], anchors[feet[0]])
    pin.computeJointJacobians(nao.model, data, robot.q)
    pin.framesForwardKinematics(nao.model, data, robot.q)
    for f in feet:
        pose = data.oMf[nao.frame_id(FOOT_FRAMES[f])]
        drift = np.abs(pose.translation - anchors[f].translation).max()
        if f == feet[0]:  # the anchored stance sole: its position is exact by construction
            assert drift < 1e-12
        else:  # the second contact is held by the constraint alone: O(h) drift per tick
            assert drift < 1e-3
        pin.forwardKinematics(nao.model, data, robot.q, robot.v)
        twist = pin.getFrameVelocity(nao.model, data, nao.frame_id(FOOT_FRAMES[f]), pin.LOCAL)
        assert np.abs(twist.vector).max() < (1e-9 if f == feet[0] else 1e-2)


def test_commands_are_finite_and_inside_the_limits(setup):
    nao, q0, _ = setup
    lower, upper = nao.position_limits
    robot = VirtualRobot(nao, VirtualModelConfig(), q0)
    knee = nao.joint_index("LKneePitch")
    tau = np.zeros(nao.na)
    tau[knee] = -8.0  # drive the stance knee straight into its lower limit
    seen_clip = False
    for _ in range(100):
        cmd = robot.integrate(tau, ("left",), TICK_S)
        assert np.all(np.isfinite(cmd.positions))
        assert np.all(cmd.positions >= lower) and np.all(cmd.positions <= upper)
        assert np.all(np.abs(cmd.velocities) <= nao.velocity_limits)
        seen_clip |= cmd.clipped > 0
    assert seen_clip and cmd.positions[knee] == lower[knee]
    with pytest.raises(DivergenceError):
        robot.integrate(np.full(nao.na, np.nan), ("left",), TICK_S)


def test_frozen_closed_form_is_the_substep_loop(setup):
    """The frozen integrator's closed form against the substeps it stands for.

    The frozen integrator's closed form against the 70 semi-implicit Euler substeps it
    stands for, from a state with a brisk base twist (0.3 rad/s, 0.3 m/s scale): joints and
    velocities agree to round-off; the base differs at second order in its motion over
    the tick (bound 1e-5, seen 2.5e-6), and the next sync overwrites it anyway.
    """
    from naowbc.control.contact import contact_dynamics
    from naowbc.control.robot_state import compute_robot_state

    nao, q0, _ = setup
    rng = np.random.default_rng(1)
    v0 = np.zeros(nao.nv)
    v0[6:], v0[:6] = 0.5 * rng.standard_normal(nao.na), 0.3 * rng.standard_normal(6)
    tau, _ = balance_torque(nao, q0, v0, ("left",))
    robot = VirtualRobot(nao, VirtualModelConfig(substeps=70, frozen_dynamics=True), q0)
    robot.v = v0.copy()
    robot.integrate(tau, ("left",), TICK_S)
    state = compute_robot_state(nao, nao.create_data(), q0, v0, include_bias=False)
    vdot = contact_dynamics(state, ("left",)).acceleration(tau)
    q, v, h = q0.copy(), v0.copy(), TICK_S / 70
    for _ in range(70):
        v = v + h * vdot
        q = pin.integrate(nao.model, q, h * v)
    diff = pin.difference(nao.model, q, robot.q)
    assert np.abs(diff[6:]).max() < 1e-12 and np.abs(v - robot.v).max() < 1e-12
    assert np.abs(diff[:6]).max() < 1e-5


# The compiled sync (cpp/model.cpp Core::sync) against VirtualRobot.sync's Python steps: the
# same Pinocchio algorithms (the model rebuilt from the Python one's arrays), Eigen's
# quaternion and a 6×6 partial-pivoting LU as numpy's; the yaw's atan2 is numpy's (SIMD)
# against libm's, 1 ulp apart at times. Of each quantity's scale: measured ≤ 8e-17 (q) and
# 4.4e-16 (v, the base twist through the 6×6 solve) on 400 random states; 1e-12 leaves a
# factor of 1000 or more.
SYNC_RTOL = 1e-12


@pytest.mark.parametrize("stance", ["left", "right"])
def test_the_compiled_sync_equals_the_python_sync(setup, stance):
    nao, _, _ = setup
    rng = np.random.default_rng(3)
    data = nao.create_data()
    for _ in range(20):
        q = pin.integrate(nao.model, standing_configuration(nao, "double"),
                          0.2 * rng.standard_normal(nao.nv))  # fmt: skip
        v = rng.standard_normal(nao.nv)
        pin.framesForwardKinematics(nao.model, data, q)
        anchor = data.oMf[nao.frame_id(FOOT_FRAMES[stance])].copy()
        anchor.translation += 0.1 * rng.standard_normal(3)
        rotation = pin.exp3(0.3 * rng.standard_normal(3))
        robots = [VirtualRobot(nao, VirtualModelConfig(), q, core=c) for c in CORES]
        for robot in robots:
            robot.v = v.copy()
            robot.sync(rotation, stance, anchor)
        python, compiled = robots[CORES.index("python")], robots[CORES.index("compiled")]
        for name in ("q", "v"):
            expected, actual = getattr(python, name), getattr(compiled, name)
            err = np.abs(actual - expected).max()
            assert err <= SYNC_RTOL * np.abs(expected).max(), (name, err)
