"""Task laws: the capture-point law on a linear inverted pendulum (paper eq. 23-28)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from naowbc.control.robot_state import compute_robot_state
from naowbc.control.stance import standing_configuration
from naowbc.control.tasks import (
    CapturePointTarget,
    CapturePointTask,
    FootPoseTarget,
    FootPoseTask,
)
from naowbc.model import GRAVITY_MPS2
from tests.test_dynamics import random_state


def test_cp_law_on_a_linear_inverted_pendulum_converges_at_rate_k_omega(nao):
    """On the LIP ẍ = ω²(x − r) (eq. 23) the CoP that realises the task's u is r = x − u/ω².

    Eq. 28 then gives r = x_cp + K (x_cp − x_cp^d) (eq. 25) and ẋ_cp = −K ω (x_cp − x_cp^d):
    exponential convergence at rate K ω.
    """
    q = standing_configuration(nao, "left")
    s0 = compute_robot_state(nao, nao.create_data(), q, np.zeros(nao.nv))
    height = 0.26
    k_gain = 2.0
    omega = np.sqrt(GRAVITY_MPS2 / height)
    task = CapturePointTask(k_gain)
    target = CapturePointTarget(np.array([0.03, 0.05]))
    x = np.array([0.05, 0.02])
    xd = np.array([0.10, -0.15])
    dt = 1e-4
    cp0_error = x + xd / omega - target.position_xy
    t_end = 0.5
    for _ in range(round(t_end / dt)):
        com = np.array([x[0], x[1], height])
        state = dataclasses.replace(s0, com_world=com, com_velocity_world=np.array([*xd, 0.0]))
        terms = task.evaluate(state, target)
        u = terms.desired_acceleration
        cop = x - u / omega**2
        cp = terms.actual
        # eq. 25 holds for the CoP the law implies (exactly, up to round-off)
        np.testing.assert_allclose(cop, cp + k_gain * (cp - target.position_xy), atol=1e-12)
        # the LIP integrated exactly over a step with the CoP held (a zero-order hold)
        ch, sh = np.cosh(omega * dt), np.sinh(omega * dt)
        x, xd = cop + (x - cop) * ch + xd / omega * sh, (x - cop) * omega * sh + xd * ch
    cp_error = x + xd / omega - target.position_xy
    # With the CoP held over each step, x_cp − r grows by e^{ω dt}, so the CP error shrinks
    # by exactly 1 − K (e^{ω dt} − 1) per step ...
    steps = round(t_end / dt)
    discrete = cp0_error * (1.0 - k_gain * np.expm1(omega * dt)) ** steps
    np.testing.assert_allclose(cp_error, discrete, rtol=1e-9)
    # ... which tends to the continuous law e^{−K ω t}; at dt = 0.1 ms the hold costs
    # (K + K²) ω² dt t / 2 ≈ 0.6 % after 0.5 s.
    continuous = cp0_error * np.exp(-k_gain * omega * t_end)
    np.testing.assert_allclose(cp_error, continuous, rtol=1e-2)
    assert np.linalg.norm(cp_error) < 0.01 * np.linalg.norm(cp0_error)


@pytest.mark.parametrize(
    "yaw, roll, rows",
    [(False, True, [0, 1, 2, 3, 4]), (True, False, [0, 1, 2, 4, 5]), (False, False, [0, 1, 2, 4])],
)
def test_foot_pose_without_yaw_or_roll_keeps_exactly_the_other_rows(nao, rng, yaw, roll, rows):
    """The reduced foot-pose tasks are the full task's rows with some removed.

    The reduced foot-pose tasks are the full task's rows (position; rotation about world
    x = roll, y = pitch, z = yaw) with the dropped ones removed, nothing else changed.
    """
    q, v = random_state(nao, rng, "left")
    s = compute_robot_state(nao, nao.create_data(), q, v)
    target = FootPoseTarget(s.feet["right"].position_world + 0.02, np.eye(3))
    full = FootPoseTask("right", 100.0, 20.0).evaluate(s, target)
    reduced = FootPoseTask("right", 100.0, 20.0, yaw=yaw, roll=roll).evaluate(s, target)
    np.testing.assert_array_equal(reduced.jacobian, full.jacobian[rows])
    np.testing.assert_array_equal(reduced.drift, full.drift[rows])
    np.testing.assert_array_equal(reduced.desired_acceleration, full.desired_acceleration[rows])
    np.testing.assert_array_equal(reduced.error, full.error[rows])
