"""The dynamic kick: trajectory continuity, the contact switch, and a short kick in DART."""

from __future__ import annotations

import numpy as np
import pytest

from naowbc.control.robot_state import compute_robot_state
from naowbc.control.stance import standing_configuration
from naowbc.experiment.behaviour import Kick
from naowbc.experiment.metrics import compute_metrics
from naowbc.experiment.runner import build_model, simulate
from naowbc.paths import scenarios_dir
from naowbc.scenario import load_scenario

KICK = scenarios_dir() / "kick.yaml"
# Every kick phase has ended by 3.65 s with the shipped timings; 4 s shows the hold.
SHORT_S = 4.0


@pytest.fixture(scope="module")
def kick_behaviour():
    sc = load_scenario(KICK, "ideal")  # the paper's swing
    nao = build_model(sc)
    q = standing_configuration(nao, "double")
    state = compute_robot_state(nao, nao.create_data(), q, np.zeros(nao.nv))
    names = ["com_height", "capture_point", "foot_pose_right", "cam", "posture"]
    return sc, Kick(state, sc.kick, names)


def test_trajectories_are_continuous_in_position_and_velocity_at_every_boundary(kick_behaviour):
    _, kick = kick_behaviour
    eps = 1e-7
    # a (1 − cos) segment's velocity peaks at π Δ / 2T; over ±ε a continuous signal moves
    # by at most peak·2ε (position) and peak_acc·2ε (velocity): far below these bounds
    for name, start in kick.phases[1:]:
        before = kick.swing_foot_target(start - eps)
        after = kick.swing_foot_target(start + eps)
        np.testing.assert_allclose(before.position_world, after.position_world, atol=1e-5,
                                   err_msg=name)  # fmt: skip
        np.testing.assert_allclose(before.velocity_world, after.velocity_world, atol=1e-3,
                                   err_msg=name)  # fmt: skip
        cp_before = kick.references(start - eps).targets.capture_point.position_xy
        cp_after = kick.references(start + eps).targets.capture_point.position_xy
        np.testing.assert_allclose(cp_before, cp_after, atol=1e-6, err_msg=name)
    # and the swing covers the paper's 27 cm in 0.1 s
    t = kick.timing
    x0 = kick.swing_foot_target(t.swing).position_world[0]
    x1 = kick.swing_foot_target(t.recover).position_world[0]
    assert abs((x1 - x0) - 0.27) < 1e-12 and abs((t.recover - t.swing) - 0.1) < 1e-12


def test_switch_blends_from_double_to_single_support(kick_behaviour):
    _, kick = kick_behaviour
    t = kick.timing
    assert kick.references(t.switch - 1e-6).feet == ("left", "right")
    mid = kick.references(0.5 * (t.switch + t.lift))
    assert mid.feet == ("left",) and mid.blend is not None
    assert 0.4 < mid.blend[1] < 0.6 and mid.blend[0].feet == ("left", "right")
    assert "foot_pose_right" not in mid.blend[0].active and "foot_pose_right" in mid.active
    assert kick.references(t.lift + 1e-6).blend is None


@pytest.fixture(scope="module")
def short_kick():
    sc = load_scenario(KICK, None, duration=SHORT_S)
    outcome = simulate(sc)
    return outcome, compute_metrics(outcome)


def test_short_kick_stays_up_and_sends_the_ball_forward(short_kick, record_property):
    """The torque-controlled kick within its margins.

    Margins, measured across five OpenBLAS kernels (the torque-controlled kick on the
    V5 motors is not chaotic: they agree to round-off): 0.82 m forward in the 4 s against
    0.5, lateral/forward 0.104 against 0.3, launch 1.167 m/s against 1.0.
    """
    outcome, m = short_kick
    assert outcome.status == "ok", outcome.fall_reason
    ts = outcome.timeseries
    dx = ts["ball_x"].iloc[-1] - ts["ball_x"].iloc[0]
    record_property("ball_x_m", dx)
    record_property(
        "ball_lateral_over_forward", abs(ts["ball_y"].iloc[-1] - ts["ball_y"].iloc[0]) / dx
    )
    record_property("ball_speed_mps", m["ball_speed_mps"])
    assert ts["ball_x"].iloc[-1] - ts["ball_x"].iloc[0] > 0.5  # rolled forward by > 0.5 m
    assert abs(ts["ball_y"].iloc[-1] - ts["ball_y"].iloc[0]) < 0.3 * (
        ts["ball_x"].iloc[-1] - ts["ball_x"].iloc[0]
    )  # ... and mostly straight ahead
    # the V5 motors' kick launches the 70 g ball at 1.167 m/s under the Haswell, SkylakeX,
    # Prescott and Sandybridge kernels alike (the run is not chaotic before the kick):
    # a 17 % margin (the paper's ideal kick: 3.5 m/s)
    assert m["ball_speed_mps"] > 1.0
    assert set(ts["phase"]) == {"balance", "shift", "settle", "switch", "lift", "windup",
                                "swing", "recover", "hold"}  # fmt: skip


def test_contact_switch_keeps_the_stance_foot_fixed_and_the_torque_continuous(
    short_kick, record_property
):
    """The contact switch: the stance sole stays put and the torque stays continuous.

    Margins, measured across five OpenBLAS kernels (they agree to round-off): the stance
    sole moves 0.0009 mm against 1 mm; the blended switch's jump is 0.084 N·m against 0.5,
    and the instantaneous switch's is 31 × larger against 2 ×.
    """
    outcome, m = short_kick
    ts = outcome.timeseries
    around = ts[ts["phase"].isin(["settle", "switch", "lift"])]
    foot = around[["left_foot_x", "left_foot_y", "left_foot_z"]].to_numpy()
    record_property("stance_foot_drift_m", np.abs(foot - foot[0]).max())
    record_property("switch_torque_jump_nm", m["switch_torque_jump_nm"])
    assert np.abs(foot - foot[0]).max() < 1e-3  # the stance sole moves < 1 mm
    # the blended switch's largest per-tick torque change is small compared with the stall
    # torques (8.5-13 N·m) and with the jump an instantaneous switch would make
    assert m["switch_torque_jump_nm"] < 0.5
    unblended = load_scenario(KICK, None, duration=2.2)
    unblended = unblended.model_copy(
        update={"kick": unblended.kick.model_copy(update={"switch_duration": 0.001})}
    )
    jump = compute_metrics(simulate(unblended))["switch_torque_jump_nm"]
    record_property("unblended_over_blended_jump", jump / m["switch_torque_jump_nm"])
    assert jump > 2 * m["switch_torque_jump_nm"]
