"""The paper's Fig. 4 push (scenarios/push_15N_20N.yaml), every variant run to its end.

The paper's Fig. 4 push (scenarios/push_15N_20N.yaml), every variant run to its end, on
the paper's fully torque-controllable robot (``actuators: ideal``, variants ``*_ideal``) and
on NAO's DC motors (``actuators: motor``, the default).

Asserted is what BLAS round-off cannot move, checked by hand under OPENBLAS_CORETYPE=
Haswell, SkylakeX, Prescott, Sandybridge and Nehalem (the figures each test records,
``record_property``, are in its JUnit XML):

- ideal, cp: this push is on its balance boundary: it falls at 1.88-2.94 s under three
  kernels and stands under Prescott and Nehalem, so only "no fall before the push ends"
  is checked.
- ideal, cp+cam (the paper's damping CAM): falls under every kernel, at 2.20-2.41 s.
- ideal, cp+flywheel: stands under every kernel, its torso tilting at most 33.38° (the
  fall criterion is 45°; 40° is asserted).
- motor (the backward-Euler motor law, naowbc.backends.motor_step, with end stops held
  as constraints since the ninth session): cp stands under every kernel (SkylakeX,
  Haswell, Prescott: its joints at up to 1.026 times their no-load speed), cp+flywheel
  falls at 1.594 s, and cp+cam loses its balance without meeting a fall criterion: by
  3.0 s its stance foot is 20 cm up and the robot stands on its swing foot, its CP
  0.36 m from its target, and DART diverges at 3.041 s (a joint past 1000 rad/s) under
  every kernel. Before the end stops were held it fell at 2.745 s.
"""

from __future__ import annotations

import numpy as np
import pytest

from naowbc.experiment.runner import simulate
from naowbc.model import SOLE_HALF_LENGTH_M
from naowbc.paths import scenarios_dir
from naowbc.scenario import load_scenario_file

FIG4 = scenarios_dir() / "push_15N_20N.yaml"
PUSH_END_S = 1.1
# A CP this far from its target has left the sole (0.16 m long): no ankle or CAM strategy
# brings it back without a step, so the robot has lost its balance.
LOST_CP_ERROR_M = 2 * SOLE_HALF_LENGTH_M


def _run(variant, record_property):
    sc = load_scenario_file(FIG4).resolve(variant)
    outcome = simulate(sc)
    record_property("fall_time_s", outcome.fall_time_s or float("nan"))
    record_property("max_tilt_deg", float(outcome.timeseries["torso_tilt_deg"].max()))
    return sc, outcome


def test_on_ideal_actuators_the_flywheel_cam_stands_the_fig4_push(record_property):
    sc, outcome = _run("cp+flywheel_ideal", record_property)
    assert outcome.status == "ok", outcome.fall_reason
    assert outcome.simulated_s == pytest.approx(sc.duration)
    assert outcome.timeseries["torso_tilt_deg"].max() < 40.0


def test_on_ideal_actuators_the_damping_cam_falls(record_property):
    _, outcome = _run("cp+cam_ideal", record_property)
    assert outcome.status == "fell", "the damping CAM stood the Fig. 4 push"
    assert outcome.fall_time_s > PUSH_END_S


def test_on_ideal_actuators_cp_alone_is_on_its_boundary(record_property):
    _, outcome = _run("cp_ideal", record_property)
    assert outcome.status in ("ok", "fell")
    assert outcome.fall_time_s is None or outcome.fall_time_s > PUSH_END_S


def test_on_the_motors_cp_alone_stands_the_fig4_push(record_property):
    sc, outcome = _run("cp", record_property)
    assert outcome.status == "ok", outcome.fall_reason
    assert outcome.simulated_s == pytest.approx(sc.duration)


def test_on_the_motors_the_flywheel_cam_falls_after_the_push(record_property):
    _, outcome = _run("cp+flywheel", record_property)
    assert outcome.status == "fell", outcome.status
    assert outcome.fall_time_s > PUSH_END_S


def test_on_the_motors_the_damping_cam_loses_its_balance_after_the_push(record_property):
    """cp+cam: a fall, or a divergence after its CP has left the sole for good.

    For a divergence, the CP is past :data:`LOST_CP_ERROR_M` from its target a tenth of a
    second before it (measured: from 2.66 s, the divergence at 3.041 s), so the balance
    was lost before the simulation failed, not because of it.
    """
    _, outcome = _run("cp+cam", record_property)
    assert outcome.status in ("fell", "diverged"), outcome.status
    if outcome.status == "fell":
        assert outcome.fall_time_s > PUSH_END_S
        return
    ts = outcome.timeseries
    before = ts[(ts["time_s"] > PUSH_END_S) & (ts["time_s"] < outcome.simulated_s - 0.1)]
    cp_error = np.hypot(
        before["cp_x"] - before["cp_target_x"], before["cp_y"] - before["cp_target_y"]
    )
    record_property("max_cp_error_m", float(cp_error.max()))
    assert cp_error.max() > LOST_CP_ERROR_M
