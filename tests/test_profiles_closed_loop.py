"""The position-controlled balance loop on the emulated NAO V4 and NAO6.

The position-controlled balance loop on the other emulated NAO versions: V4 (no yaw
gyro: the EKF takes a kinematic yaw rate) and NAO6 (12 ms LoLA cycle, controller.dt 0.012).
Same scenario as tests/test_closed_loop.py (V5), variants v4 and v6.
"""

from __future__ import annotations

import numpy as np
import pytest

from naowbc.experiment.metrics import compute_metrics
from naowbc.experiment.runner import simulate
from naowbc.paths import scenarios_dir
from naowbc.scenario import load_scenario_file

BALANCE = scenarios_dir() / "emulated_balance.yaml"
DURATION_S = 2.0  # ~0.3 s of wall time per run; past the start transient (peak tilt)
PROFILES = ("v4", "v6")
CYCLE_S = {"v4": 0.010, "v6": 0.012}

# Tolerances: the issue-5 targets the V5 run is held to (tests/test_closed_loop.py). A V4
# or NAO6 is the same robot to the controller apart from the yaw gyro and the cycle, so the
# same requirement holds. Measured (seed 0, 2 s): orientation ~0.03 deg, joint tracking
# ~0.0045 rad, for v4 and v6 alike. The orientation target alone is loose (the robot's own
# AngleX/AngleY reach ~0.10 deg here), so each run is also compared with that estimator.
# Across five OpenBLAS kernels the runs agree to 1e-6 (standing is not chaotic): v4 0.0282°
# and 4.06e-4 rad, v6 0.0279° and 4.07e-4 rad, onboard/EKF error ratio 2.32 (v4), 2.38 (v6).
ORIENTATION_RMS_TARGET_DEG = 1.0  # issue 5: EKF roll/pitch error, RMS
JOINT_TRACKING_RMS_TARGET_RAD = 0.02  # issue 5 (paper Fig. 7(d)): servos follow the copy


@pytest.fixture(scope="module")
def runs():
    loaded = load_scenario_file(BALANCE)
    out = {}
    for profile in PROFILES:
        ekf = loaded.resolve(profile, duration=DURATION_S)
        assert ekf.controller.estimator == "ekf"
        onboard = ekf.model_copy(
            update={"controller": ekf.controller.model_copy(update={"estimator": "onboard_angles"})}
        )
        for estimator, scenario in (("ekf", ekf), ("onboard_angles", onboard)):
            outcome = simulate(scenario)
            out[profile, estimator] = (outcome, compute_metrics(outcome))
    return out


@pytest.mark.parametrize("profile", PROFILES)
def test_the_robot_stays_up_and_the_ekf_meets_the_targets(runs, profile, record_property):
    outcome, m = runs[profile, "ekf"]
    record_property(f"{profile}_orientation_rms_deg", m["orientation_rms_deg"])
    record_property(f"{profile}_joint_tracking_rms_rad", m["joint_tracking_rms_rad"])
    assert outcome.scenario.backend.profile == profile
    assert outcome.status == "ok", outcome.fall_reason
    assert not m["fell"] and not np.isfinite(m["fall_time_s"])  # NaN: no fall
    assert m["orientation_rms_deg"] <= ORIENTATION_RMS_TARGET_DEG
    assert m["joint_tracking_rms_rad"] <= JOINT_TRACKING_RMS_TARGET_RAD


@pytest.mark.parametrize("profile", PROFILES)
def test_the_ekf_estimates_tilt_better_than_the_onboard_angles(runs, profile, record_property):
    ekf = runs[profile, "ekf"][1]["orientation_rms_deg"]
    onboard_outcome, onboard = runs[profile, "onboard_angles"]
    record_property(f"{profile}_onboard_over_ekf", onboard["orientation_rms_deg"] / ekf)
    assert onboard_outcome.scenario.controller.estimator == "onboard_angles"
    assert onboard_outcome.status == "ok", onboard_outcome.fall_reason
    assert ekf < onboard["orientation_rms_deg"]


@pytest.mark.parametrize("profile", PROFILES)
def test_the_loop_steps_at_the_profile_cycle(runs, profile):
    outcome, _ = runs[profile, "ekf"]
    cycle = CYCLE_S[profile]
    assert outcome.scenario.controller.dt == pytest.approx(cycle, abs=1e-12)
    t = outcome.timeseries["time_s"].to_numpy()
    np.testing.assert_allclose(np.diff(t), cycle, rtol=0, atol=1e-9)
    # the whole run, one row per cycle (v6: 167 rows at 12 ms, not 200 at 10 ms)
    assert len(t) == int(np.ceil(DURATION_S / cycle - 1e-9))
    assert t[-1] + cycle == pytest.approx(DURATION_S, abs=cycle)
