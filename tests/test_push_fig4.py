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
- motor (the backward-Euler motor law of the eighth session, naowbc.backends.motor_step):
  cp stands under every kernel (SkylakeX, Haswell, Prescott, Nehalem, Sandybridge: its
  joints at up to 1.026 times their no-load speed), cp+cam falls at 2.745-2.746 s and
  cp+flywheel at 1.594 s.
"""

from __future__ import annotations

import pytest

from naowbc.experiment.runner import simulate
from naowbc.paths import scenarios_dir
from naowbc.scenario import load_scenario_file

FIG4 = scenarios_dir() / "push_15N_20N.yaml"
PUSH_END_S = 1.1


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


@pytest.mark.parametrize("variant", ["cp+cam", "cp+flywheel"])
def test_on_the_motors_the_cam_variants_fall_after_the_push(variant, record_property):
    _, outcome = _run(variant, record_property)
    assert outcome.status == "fell", outcome.status
    assert outcome.fall_time_s > PUSH_END_S
