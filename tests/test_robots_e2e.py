"""A controller run end to end against a robot served on loopback in another process.

A controller run end to end against a robot served on loopback in another process
(``naowbc serve lola``): the scenario's controller, the safety layer and the LoLA backend
on this side; the emulated NAO6 behind a real UNIX socket on the other. Robot faults end
the run with exit code 4 and a ``robot_fault`` folder.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
import yaml
from click.testing import CliRunner

from naowbc.cli import main
from naowbc.paths import scenarios_dir
from naowbc.serve.lola import Fault, LolaServer

NAO6 = scenarios_dir() / "nao6_balance.yaml"
# The served robot's true torso tilt while it shifts onto one foot and holds: the
# emulated variant of the same scenario peaks at 8.3° (measured); a fall is beyond 45°.
# 15° leaves room for the loopback's jitter (late cycles on a loaded machine).
STANDING_TILT_LIMIT_RAD = np.radians(15.0)
# The positions the emulated NAO6 takes in the emulated variant track the virtual model to
# 1.4e-3 rad RMS (measured); the target for the emulated kick is 0.02 rad.
TRACKING_LIMIT_RAD = 0.02


def _scenario_on(tmp_path, socket_path: str, duration_s: float, **backend) -> str:
    """Write nao6_balance on ``socket_path`` to a scenario file; its path.

    nao6_balance on ``socket_path``; the watchdog at 0.5 s unless a test is about it (a
    loaded test machine makes the loopback's cycles late by up to ~0.35 s, measured).
    """
    data = yaml.safe_load(NAO6.read_text())
    data["duration"] = duration_s
    data["backend"].update(socket=socket_path, watchdog_s=0.5)
    data["backend"].update(backend)
    data.pop("variants")
    path = tmp_path / "nao6.yaml"
    path.write_text(yaml.safe_dump(data))
    return str(path)


def _serve(socket_path: str, record: str) -> subprocess.Popen:
    server = subprocess.Popen(
        [sys.executable, "-m", "naowbc.cli", "serve", "lola", "--socket", socket_path,
         "--record", record],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    line = server.stdout.readline()
    assert "serving the emulated NAO (v6) over LoLA" in line, server.stderr.read()
    return server


def _stop(server: subprocess.Popen) -> None:
    """Ctrl-C the server and wait for it.

    A server that has not stopped in 30 s is killed: the test fails on the timeout and
    leaves no server behind.
    """
    server.send_signal(signal.SIGINT)
    try:
        server.communicate(timeout=30)
    finally:
        if server.poll() is None:
            server.kill()
            server.communicate()


def _run_folder(out) -> str:
    (folder,) = [os.path.join(d, f) for d, _, fs in os.walk(out) for f in fs
                 if f == "manifest.json"]  # fmt: skip
    return os.path.dirname(folder)


def test_nao6_balance_on_a_served_nao6_stays_up(tmp_path):
    sock, record = str(tmp_path / "lola"), str(tmp_path / "record.npz")
    scenario = _scenario_on(tmp_path, sock, duration_s=4.0)
    server = _serve(sock, record)
    try:
        result = CliRunner().invoke(main, ["run", scenario, "--out", str(tmp_path / "out")])
    finally:
        _stop(server)
    assert result.exit_code == 0, result.output
    folder = _run_folder(tmp_path / "out")
    manifest = json.loads(open(os.path.join(folder, "manifest.json")).read())
    assert manifest["status"] == "ok" and manifest["metrics_source"] == "estimate"
    kinds = [e["kind"] for e in manifest["safety_events"]]
    assert kinds[0] == "start_ramp" and "stop_sequence" in kinds
    metrics = pd.read_csv(os.path.join(folder, "metrics.csv")).iloc[0]
    assert metrics["joint_tracking_rms_rad"] < TRACKING_LIMIT_RAD
    ts = pd.read_parquet(os.path.join(folder, "timeseries.parquet"))
    assert "hold" in set(ts["phase"]) and not ts["contact_right"].iloc[-1]  # on one foot
    # the robot's side: it stayed up, and every command it got was finite and in its limits
    data = np.load(record)
    # up to the end of the stop sequence's crouch (the last command at the run's stiffness,
    # 0.8; float32 on the wire). Then stiffness ramps to stop_stiffness 0 and the emulated
    # NAO folds out of the crouch (its model has no seat to sit on: see the README).
    stiff = data["command_stiffness"].max(axis=1) >= 0.8 - 1e-6
    crouched_s = data["command_sim_time_s"][np.flatnonzero(stiff)[-1]]
    during = data["truth_time_s"] <= crouched_s
    assert during.sum() > 3.0 / 0.012  # the run and the crouch, not only the start
    assert not data["truth_fell"][during].any()
    assert data["truth_tilt_rad"][during].max() < STANDING_TILT_LIMIT_RAD
    positions, stiffness = data["command_positions"], data["command_stiffness"]
    assert np.isfinite(positions).all() and np.isfinite(stiffness).all()
    float32_rounding = 1e-6  # an angle at a limit, rounded to float32 on the wire
    assert np.all(positions >= data["lower"] - float32_rounding)
    assert np.all(positions <= data["upper"] + float32_rounding)
    assert np.all((stiffness >= 0.0) & (stiffness <= 1.0))
    # the stop sequence ended at the scenario's stop stiffness (0)
    assert np.all(stiffness[-1] == 0.0)
    print(f"\nserved NAO6: true tilt max {np.degrees(data['truth_tilt_rad'][during].max()):.2f}°"
          f" (fell after the stop: {bool(data['truth_fell'].any())}), "
          f"tracking {metrics['joint_tracking_rms_rad']:.2e} rad, "
          f"tick p99 {metrics['tick_ms_p99']:.2f} ms")  # fmt: skip


# Each misbehaviour of the served NAO6 and the fault it must end the run with. They start
# 1.5 s in (125 frames: after the 1 s start ramp, while the controller runs).
ROBOT_FAULTS = {
    "nan": "non_finite",  # a NaN knee reading (the safety layer's sensor check)
    "out_of_range": "out_of_range",  # a knee reading 10 rad
    "frozen": "frozen",  # the same frame, byte for byte, for 1 s
    "temperature": "temperature",  # a knee's temperature status 2
    "garbage": "malformed",  # bytes that are not MessagePack (the LoLA backend)
    "truncate": "malformed",  # half a frame, then the socket closes
    "missing_key": "missing_key",  # frames without Gyroscope
    "silence": "watchdog",  # no frames, the socket open
    "drop": "connection",  # the socket closes
}


@pytest.mark.parametrize("misbehaviour", sorted(ROBOT_FAULTS))
def test_a_robot_fault_ends_the_run_with_exit_code_4_and_a_labelled_folder(tmp_path, misbehaviour):
    sock = str(tmp_path / "lola")
    with LolaServer(sock, fault=Fault(misbehaviour, after_frames=125)) as server:
        scenario = _scenario_on(tmp_path, sock, duration_s=4.0, watchdog_s=0.3)
        result = CliRunner().invoke(main, ["run", scenario, "--out", str(tmp_path / "out")])
        violations = server.command_violations()
    kind = ROBOT_FAULTS[misbehaviour]
    assert result.exit_code == 4, result.output
    faults = [line for line in result.output.splitlines() if "robot fault" in line]
    assert len(faults) == 1 and f"robot fault ({kind})" in faults[0], result.output
    folder = _run_folder(tmp_path / "out")
    manifest = json.loads(open(os.path.join(folder, "manifest.json")).read())
    assert manifest["status"] == "robot_fault" and kind in manifest["fault"]
    ts = pd.read_parquet(os.path.join(folder, "timeseries.parquet"))
    assert 0 < len(ts) < 4.0 / 0.012  # everything up to the fault, not beyond
    assert not any(violations.values()), violations  # nothing bad was ever sent


# --- NAOqi: the emulated V5 as ALMemory and DCM in a real qi session -----------------------

NAO5 = scenarios_dir() / "nao5_balance.yaml"


def test_nao5_balance_on_a_served_v5_stays_up(tmp_path):
    """nao5_balance through NAOqi's DCM on the served V5, stopped at stiffness 0.2.

    nao5_balance through NAOqi's DCM on the served V5, stopped at stiffness 0.2 (where
    the emulated NAO holds the crouch; at 0 it folds out of it: see the README), so that
    the robot's own truth covers the whole session.
    """
    from tests.test_naoqi import served, session

    data = yaml.safe_load(NAO5.read_text())
    data.pop("variants")
    data["duration"] = 4.0
    with served(tmp_path) as url:
        data["backend"].update(url=url, watchdog_s=0.5, stop_stiffness=0.2)
        path = tmp_path / "nao5.yaml"
        path.write_text(yaml.safe_dump(data))
        result = CliRunner().invoke(main, ["run", str(path), "--out", str(tmp_path / "out")])
        with session(url) as s:
            emu = s.service("NaowbcEmulator")
            truth, records, limits = emu.truth(), emu.commands(0), emu.jointLimits()
    assert result.exit_code == 0, result.output
    folder = _run_folder(tmp_path / "out")
    manifest = json.loads(open(os.path.join(folder, "manifest.json")).read())
    assert manifest["status"] == "ok" and manifest["metrics_source"] == "estimate"
    metrics = pd.read_csv(os.path.join(folder, "metrics.csv")).iloc[0]
    assert metrics["joint_tracking_rms_rad"] < TRACKING_LIMIT_RAD
    ts = pd.read_parquet(os.path.join(folder, "timeseries.parquet"))
    assert "hold" in set(ts["phase"]) and not ts["contact_right"].iloc[-1]  # on one foot
    assert not truth["fell"] and truth["error"] == ""
    assert truth["min_torso_up_z"] > np.cos(STANDING_TILT_LIMIT_RAD)
    for _, _, _alias, _update, keys, _times, values, accepted, reason in records:
        assert accepted, reason
        for key, per_actuator in zip(keys, values, strict=True):
            assert all(np.isfinite(v) for v in per_actuator)
            joint, what = key.split("/")[2], key.split("/")[3]
            low, high = limits[joint] if what == "Position" else (0.0, 1.0)
            assert all(low <= v <= high for v in per_actuator), (key, per_actuator)
    tracking, tick = metrics["joint_tracking_rms_rad"], metrics["tick_ms_p99"]
    print(f"\nserved V5: min torso up z {truth['min_torso_up_z']:.4f}, tracking "
          f"{tracking:.2e} rad, tick p99 {tick:.2f} ms")  # fmt: skip


def test_check_reads_the_served_nao6_and_sends_only_zero_stiffness_holds(tmp_path):
    sock = str(tmp_path / "lola")
    with LolaServer(sock) as server:
        scenario = _scenario_on(tmp_path, sock, duration_s=4.0)
        result = CliRunner().invoke(main, ["run", scenario, "--check"])
        commands = list(server.commands)
    assert result.exit_code == 0, result.output
    for shown in ("LKneePitch", "gyro", "FSR", "battery", "temp"):
        assert shown.lower() in result.output.lower(), shown
    one_second = round(1.0 / 0.012)
    assert len(commands) >= one_second
    assert all(np.all(c.stiffness == 0.0) for c in commands)
    assert not (tmp_path / "results").exists()  # a check writes no run folder
