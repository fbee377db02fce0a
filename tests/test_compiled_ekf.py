"""The compiled orientation EKF (cpp/ekf.cpp) against the Python reference (naowbc.control.ekf).

Both do the same arithmetic in a different order of floating-point operations (Eigen's
fixed-size kernels and partial-pivoting LU against numpy's BLAS and LAPACK's gesv), so
they agree to round-off, not bit for bit. Random sequences of predicts (rates from 1e-4
rad/s, the small-angle Taylor branches, to 10 rad/s), updates (flat and tipped feet, a
tilted ground normal, an unnormalized measurement) and stance switches, from random
states (a stance foot of any heading, tilted a few degrees) and covariances; each
quantity is compared relative to its own scale (its largest entry; ``P`` entrywise of
``√(P_ii P_jj)``, since its entries span 1e-9 to 1e-1 and the largest would not check
the bias block):

- :data:`STEP_RTOL`, one call from the same state (the compiled twin is a copy of the
  reference made before every call): one step's round-off. Measured ≤ 8e-14, from the
  update: the 5×5 solve for ``K`` has ``S`` of condition number up to 4e6 (a foot not
  flat: the FSR switch's 1e6 variance factor), which multiplies the rounding of
  ``P Hᵀ``; a predict's is ≤ 1e-15.
- :data:`SEQUENCE_RTOL`, the two filters run side by side over whole sequences, never
  re-synchronized: the steps' round-off adds up where the measurements damp it slowly
  (the gyro bias, the common yaw of ``q̂`` and ``ẑ``), to ≤ 1.1e-11 (the innovation,
  of its own ~0.1 rad) after :data:`N_STEPS` steps, the worst of ten seeds.

Both leave a factor of 100 or more for another BLAS kernel's or compiler's rounding.
"""

from __future__ import annotations

import copy

import numpy as np
import pytest

from naowbc.control import ekf
from naowbc.control import quaternion as quat
from naowbc.control.compiled import CORE_ENV
from naowbc.control.controller import WboscController
from naowbc.control.nao_loop import LoopConfig, PositionControlLoop
from naowbc.control.references import References
from naowbc.control.robot_state import compute_robot_state
from naowbc.control.stance import standing_configuration
from naowbc.control.tasks import CamTask, CapturePointTask, ComHeightTask, PostureTask
from naowbc.experiment.behaviour import Balance

STEP_RTOL = 1e-11  # one call from the same state, of each quantity's scale
SEQUENCE_RTOL = 1e-9  # whole sequences, never re-synchronized
# The loop's outputs over N_CYCLES on both cores (EKF and WBOSC), of each one's scale: the
# torque's round-off dominates, as in tests/test_compiled_core.py (TICK_RTOL, the same
# size); measured ≤ 5.4e-13 (torque), 2.6e-13 (the copy's rates), 2e-15 (the torso
# rotation estimate), 8e-17 (the commanded positions), the virtual robot's synchronization
# on both cores too.
LOOP_RTOL = 1e-10
N_SEQUENCES = 20
N_STEPS = 150  # 1.5 s at 100 Hz each: covariance well past its transient
FLAT_FSR = np.array([0.6, 0.7, 0.5, 0.6])  # kg, one foot's four cells, flat
TIPPED_FSR = np.array([0.0, 0.0, 1.1, 1.3])  # two cells unloaded: not flat


def assert_close(actual, expected, rtol, what):
    scale = max(float(np.abs(expected).max(initial=0.0)), 1e-300)
    err = float(np.abs(np.asarray(actual) - expected).max(initial=0.0))
    assert err <= rtol * scale, f"{what}: {err:.3g} > {rtol:g} × {scale:.3g}"


def covariance_error(actual, expected):
    """The disagreement of two covariances in correlation units, max |ΔP_ij| / √(P_ii P_jj)."""
    d = np.sqrt(np.diag(expected))
    return float(np.max(np.abs(actual - expected) / np.outer(d, d)))


def random_foot(rng):
    """A stance foot's orientation: any heading, tilted a few degrees (the filter's domain)."""
    roll, pitch = rng.normal(scale=0.05, size=2)
    return quat.from_roll_pitch_yaw(roll, pitch, rng.uniform(-np.pi, np.pi))


def random_filters(rng, params):
    q0, z0 = quat.normalize(rng.normal(size=4)), random_foot(rng)
    b0 = rng.normal(scale=0.05, size=3)
    a = rng.normal(size=(9, 9))
    p0 = 0.01 * a @ a.T + np.diag([0.04] * 6 + [0.0025] * 3)
    return tuple(ekf.OrientationEkf(params, q0, z0, b0, p0, core=c) for c in ("python", "compiled"))


def random_step(rng, filters, has_yaw_gyro):
    """One random call, the same on both filters; True for an update."""
    dt = float(rng.uniform(0.005, 0.02))
    action = rng.random()
    if action < 0.45:
        # rates from 1e-4 rad/s (θ below quaternion._SMALL_ANGLE: the Taylor branches) to
        # 10 rad/s (a fall)
        gyro = rng.normal(size=3) * 10.0 ** rng.uniform(-4, 1)
        if not has_yaw_gyro and rng.random() < 0.5:
            gyro = gyro[:2]
        yaw_rate = float(rng.normal(scale=0.3)) if rng.random() < 0.7 else None
        for f in filters:
            f.predict(gyro, dt, yaw_rate)
        return False
    if action < 0.95:
        m = quat.multiply(
            quat.multiply(quat.conjugate(filters[0].foot_orientation), filters[0].imu_orientation),
            quat.exp(rng.normal(scale=0.05, size=3)),
        ) * rng.uniform(0.5, 2.0)  # not normalized: the filters normalize it
        fsr = FLAT_FSR if rng.random() < 0.7 else TIPPED_FSR
        normal = None if rng.random() < 0.5 else rng.normal(size=3) + np.array([0, 0, 3.0])
        for f in filters:
            f.update(m, fsr, dt, ground_normal=normal)
        return True
    z_new = random_foot(rng)
    z_std_rad = None if rng.random() < 0.5 else 0.1  # located through kinematics, or not
    for f in filters:
        f.switch_stance(z_new, z_std_rad)
    return False


def assert_filters_agree(compiled, python, rtol, updated):
    for get in ("imu_orientation", "foot_orientation", "gyro_bias"):
        assert_close(getattr(compiled, get), getattr(python, get), rtol, get)
    assert covariance_error(compiled.covariance, python.covariance) <= rtol
    p = compiled.covariance
    assert np.array_equal(p, p.T)  # symmetrized exactly, as the reference
    if updated:
        assert compiled.foot_flat == python.foot_flat
        for get in ("last_gain", "last_innovation", "last_innovation_covariance"):
            assert_close(getattr(compiled, get), getattr(python, get), rtol, get)


def compiled_twin(python):
    """A compiled filter in exactly the reference's state (yaw-rate filter included)."""
    twin = copy.deepcopy(python)
    twin.core = "compiled"
    return twin


@pytest.mark.parametrize("has_yaw_gyro", [True, False], ids=["v5", "v4_no_yaw_gyro"])
def test_each_compiled_step_equals_the_python_step(has_yaw_gyro):
    rng = np.random.default_rng(2026)
    params = ekf.EkfParams(has_yaw_gyro=has_yaw_gyro)
    for _ in range(N_SEQUENCES):
        python, _ = random_filters(rng, params)
        for _ in range(N_STEPS):
            compiled = compiled_twin(python)
            updated = random_step(rng, (python, compiled), has_yaw_gyro)
            assert_filters_agree(compiled, python, STEP_RTOL, updated)


@pytest.mark.parametrize("has_yaw_gyro", [True, False], ids=["v5", "v4_no_yaw_gyro"])
def test_compiled_ekf_equals_the_python_ekf_over_whole_sequences(has_yaw_gyro):
    rng = np.random.default_rng(2027)
    params = ekf.EkfParams(has_yaw_gyro=has_yaw_gyro)
    for _ in range(N_SEQUENCES):
        python, compiled = random_filters(rng, params)
        for _ in range(N_STEPS):
            updated = random_step(rng, (python, compiled), has_yaw_gyro)
            assert_filters_agree(compiled, python, SEQUENCE_RTOL, updated)


def test_the_ekf_core_is_chosen_by_argument_or_environment(monkeypatch):
    monkeypatch.delenv(CORE_ENV, raising=False)
    assert ekf.OrientationEkf().core == "compiled"
    monkeypatch.setenv(CORE_ENV, "python")
    assert ekf.OrientationEkf().core == "python"
    assert ekf.OrientationEkf(core="compiled").core == "compiled"
    assert ekf.OrientationEkf.from_kinematics(None, quat.IDENTITY, quat.IDENTITY).core == "python"
    with pytest.raises(ValueError, match="allowed are compiled, python"):
        ekf.OrientationEkf(core="fast")


def test_the_compiled_update_rejects_a_zero_measurement():
    f = ekf.OrientationEkf(core="compiled")
    with pytest.raises(ValueError, match="normalize"):
        f.update(np.zeros(4), FLAT_FSR, 0.01)


# ------------------------------------------------------------------ the loop on both cores
N_CYCLES = 20


def make_loop(nao, core, q0, has_yaw_gyro):
    tasks = [ComHeightTask(100.0, 20.0), CapturePointTask(0.5), CamTask(20.0),
             PostureTask(50.0, 10.0)]  # fmt: skip
    controller = WboscController(nao, tasks, include_bias=False, core=core)
    config = LoopConfig(ekf=ekf.EkfParams(has_yaw_gyro=has_yaw_gyro))
    return PositionControlLoop(nao, controller, config, q0, 0.01)


@pytest.mark.parametrize("has_yaw_gyro", [True, False], ids=["v5", "v4_no_yaw_gyro"])
def test_the_loop_gives_the_same_commands_on_both_cores(nao, rng, has_yaw_gyro):
    q0 = standing_configuration(nao, "left")
    s = compute_robot_state(nao, nao.create_data(), q0, np.zeros(nao.nv))
    refs = References(("left",), Balance(s, "left").references(0.0).targets, "balance")
    loops = [make_loop(nao, core, q0, has_yaw_gyro) for core in ("python", "compiled")]
    assert [loop.controller.core for loop in loops] == ["python", "compiled"]
    joints = q0[7:].copy()
    for _ in range(N_CYCLES):
        # the robot follows the last command with encoder noise; a swaying torso
        joints = joints + rng.normal(scale=2e-3, size=nao.na)
        gyro = rng.normal(scale=0.05, size=3)
        fsr = {"left": rng.uniform(0.8, 1.5, size=4), "right": np.zeros(4)}
        angles = rng.normal(scale=0.02, size=2)
        python, compiled = (loop.tick(joints, gyro, fsr, angles, refs) for loop in loops)
        assert loops[1]._ekf is not None and loops[1]._ekf.core == "compiled"
        assert_close(compiled.torso_rotation_estimate, python.torso_rotation_estimate,
                     LOOP_RTOL, "torso rotation")  # fmt: skip
        assert_close(compiled.control.torque, python.control.torque, LOOP_RTOL, "torque")
        for get in ("positions", "velocities"):
            assert_close(getattr(compiled.command, get), getattr(python.command, get),
                         LOOP_RTOL, get)  # fmt: skip
        joints = compiled.command.positions.copy()
