"""One backend contract for every backend.

One backend contract (docs/design.md §6, issue 12): what every backend declares, the one
``step(command, duration_s, external_forces)``, the registry, the robot description kept
apart from the plant, a run without ground truth, robot faults (exit 4) and ``--check``.
"""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

from naowbc.backends import registry
from naowbc.backends.base import (
    Backend,
    BackendInfo,
    PositionCommand,
    RobotReading,
    TorqueCommand,
)
from naowbc.backends.dart import DartBackend
from naowbc.backends.dart_world import DartWorld
from naowbc.backends.emulated import EmulatedBackend
from naowbc.cli import main
from naowbc.control.stance import standing_configuration
from naowbc.errors import NaowbcError, RobotFault
from naowbc.experiment.metrics import compute_metrics
from naowbc.experiment.runner import (
    PositionDriver,
    build_model,
    build_tasks,
    controller_robot,
    simulate,
)
from naowbc.model import load_model
from naowbc.paths import models_dir, scenarios_dir
from naowbc.scenario import load_scenario

EMULATED = scenarios_dir() / "emulated_balance.yaml"


@pytest.fixture(scope="module")
def nao():
    return load_model(models_dir() / "nao_h25_v50.urdf")


def _with(scenario, **sections):
    """``scenario`` with some fields of its sections replaced (``backend={...}``)."""
    update = {
        name: getattr(scenario, name).model_copy(update=fields) for name, fields in sections.items()
    }
    return scenario.model_copy(update=update)


# --- the contract -----------------------------------------------------------------------


def test_every_backend_declares_what_it_is(nao):
    dart = DartBackend(nao, physics_dt=0.001)
    assert dart.info == BackendInfo("torque", None, 0.001, True, True)
    emulated = EmulatedBackend(nao, "v4")
    assert emulated.info == BackendInfo("position", 0.01, 0.001, False, True)
    assert EmulatedBackend(nao, "v6", ground_truth=False).info.has_ground_truth is False
    for backend in (dart, emulated):
        assert isinstance(backend, Backend) and isinstance(backend.sim, DartWorld)
        assert not hasattr(backend, "step_command") and not hasattr(backend, "control_period_s")
    # the emulated NAO shares the world by composition, not by inheritance
    assert not issubclass(EmulatedBackend, DartBackend)


def test_each_backend_takes_the_command_of_its_actuation(nao):
    q = standing_configuration(nao, "double")
    hold = PositionCommand(q[7:].copy(), np.ones(nao.na))
    dart = DartBackend(nao, physics_dt=0.001)
    dart.reset(q, np.zeros(nao.nv))
    with pytest.raises(NaowbcError, match="torque controlled: it takes a TorqueCommand"):
        dart.step(hold, 0.001)
    assert dart.step(TorqueCommand(np.zeros(nao.na)), 0.002).time_s == pytest.approx(0.002)
    emulated = EmulatedBackend(nao, "v5")
    emulated.reset(q, np.zeros(nao.nv))
    with pytest.raises(NaowbcError, match="position controlled"):
        emulated.step(TorqueCommand(np.zeros(nao.na)), 0.01)
    with pytest.raises(NaowbcError, match="one command per cycle of 0.01 s"):
        emulated.step(hold, 0.02)
    assert emulated.step(hold, 0.01).time_s == pytest.approx(0.01)


def test_without_ground_truth_the_emulated_nao_reports_sensors_only(nao):
    q = standing_configuration(nao, "double")
    hold = PositionCommand(q[7:].copy(), np.ones(nao.na))
    truthful = EmulatedBackend(nao, "v5", seed=3)
    blind = EmulatedBackend(nao, "v5", seed=3, ground_truth=False)
    for first in (truthful.reset(q, np.zeros(nao.nv)), blind.reset(q, np.zeros(nao.nv))):
        assert first.sensors.joint_positions.shape == (nao.na,)
    for _ in range(5):
        seen, reading = truthful.step(hold, 0.01), blind.step(hold, 0.01)
    assert isinstance(reading, RobotReading) and not hasattr(reading, "q")
    # the same robot: the same sensor stream, bit for bit
    np.testing.assert_array_equal(reading.sensors.joint_positions, seen.sensors.joint_positions)
    np.testing.assert_array_equal(reading.sensors.gyro_rad_s, seen.sensors.gyro_rad_s)


def test_the_registry_builds_by_type_and_refuses_an_unregistered_type(nao, monkeypatch):
    sc = load_scenario(EMULATED)
    assert isinstance(registry.make_backend(sc, nao), EmulatedBackend)
    monkeypatch.delitem(registry.BACKENDS, "lola")
    with pytest.raises(NaowbcError, match="'lola'.*registered: dart, emulated"):
        registry.make_backend(_with(sc, backend={"type": "lola"}), nao)
    built = []
    monkeypatch.setitem(registry.BACKENDS, "lola", lambda s, n: built.append(s) or "a robot")
    assert registry.make_backend(_with(sc, backend={"type": "lola"}), nao) == "a robot"
    assert len(built) == 1


# --- the robot description the controller uses ------------------------------------------


def _command_lead(scenario):
    nao = build_model(scenario)
    from naowbc.control.controller import WboscController

    controller = WboscController(nao, build_tasks(scenario), include_bias=False)
    q0 = standing_configuration(nao, scenario.initial.support, scenario.initial.posture)
    return np.array(PositionDriver(nao, controller, scenario, q0).loop.config.command_lead_s)


def test_profile_overrides_change_the_robot_and_robot_overrides_the_controller():
    sc = load_scenario(EMULATED)
    assert sc.controller.servo_delay_compensation
    lead = _command_lead(sc)
    plant = _with(sc, backend={"profile_overrides": {"latency_cycles": 3}})
    np.testing.assert_array_equal(_command_lead(plant), lead)  # the controller does not know
    assert controller_robot(plant).latency_cycles == 1
    assert registry.plant_profile(plant).latency_cycles == 3
    believed = _with(sc, controller={"robot_overrides": {"latency_cycles": 3}})
    np.testing.assert_allclose(_command_lead(believed) - lead, 2 * 0.01, rtol=0, atol=1e-12)
    assert registry.plant_profile(believed).latency_cycles == 1  # the robot is unchanged


def test_a_controller_expecting_a_yaw_gyro_on_a_robot_without_one_is_refused(nao):
    sc = load_scenario(EMULATED)
    plant = _with(sc, backend={"profile_overrides": {"has_yaw_gyro": False}})
    with pytest.raises(NaowbcError, match="robot_overrides: {has_yaw_gyro: false}"):
        simulate(plant.model_copy(update={"duration": 0.05}))


# --- no ground truth ----------------------------------------------------------------------


def _blind(monkeypatch):
    def factory(scenario, nao):
        backend = registry._emulated(scenario, nao)
        backend.ground_truth = False
        return backend

    monkeypatch.setitem(registry.BACKENDS, "emulated", factory)


def test_a_run_without_ground_truth_takes_its_metrics_from_the_belief(monkeypatch):
    # no start ramp, so that the robot behind the safety layer starts as the simulation does
    sc = _with(load_scenario(EMULATED, duration=0.3), backend={"start_ramp_s": 0.0})
    seen = simulate(sc)
    _blind(monkeypatch)
    blind = simulate(sc)
    assert (seen.metrics_source, blind.metrics_source) == ("truth", "estimate")
    assert blind.status == "ok" and len(blind.timeseries) == len(seen.timeseries) == 30
    ts, truth_ts = blind.timeseries, seen.timeseries
    # The controller saw the same robot: the safety layer's start (a hold of the measured
    # posture, no ramp here) puts it one cycle apart from the simulation's start, which moved
    # the virtual model's joints by at most 2.2e-3 rad over these 0.3 s (measured); 1e-2 rad
    # is a quarter of a degree-scale posture change, which a different robot would show.
    vm = [c for c in ts if c.startswith("vm_q_")]
    np.testing.assert_allclose(ts[vm].to_numpy(), truth_ts[vm].to_numpy(), atol=1e-2)
    # the recording's sensors and commands
    for col in ("gyro_x", "accel_z", "fsr_left_0", "fsr_right_3", "cmd_q_LKneePitch",
                "cmd_stiffness_LKneePitch", "battery_charge"):  # fmt: skip
        assert col in ts, col
    assert ts["true_roll"].isna().all()
    m = compute_metrics(blind)
    assert m["metrics_source"] == "estimate" and compute_metrics(seen)["metrics_source"] == "truth"
    assert np.isnan(m["orientation_rms_deg"]) and np.isnan(m["peak_speed_ratio"])
    # the belief is close to the truth on a robot standing still
    assert abs(m["max_torso_tilt_deg"] - compute_metrics(seen)["max_torso_tilt_deg"]) < 1.0
    assert m["max_cp_error_m"] < 0.02
    # (row 0: the simulation's reset reads no FSR force yet; the robot's start cycle did)
    np.testing.assert_allclose(ts["cop_x"].iloc[1:], truth_ts["cop_x"].iloc[1:], atol=0.02)
    # (at the reset the FSRs read nothing yet)
    assert ts["contact_left"].iloc[1:].all() and not ts["contact_right"].any()


def test_without_ground_truth_a_fall_is_seen_on_the_estimated_tilt(monkeypatch):
    sc = load_scenario(EMULATED, duration=1.5)
    sc = _with(sc, controller={"stiffness": 0.05}, backend={"start_ramp_s": 0.0})  # too weak
    truth = simulate(sc)
    _blind(monkeypatch)
    blind = simulate(sc)
    assert truth.status == blind.status == "fell"
    # seen from the sensors: the safety layer's fall detection (tilt and rate, earlier
    # than the 45° criterion) or the estimated tilt, never from the truth
    assert blind.fall_reason.startswith(("fall protection", "estimated"))
    assert abs(blind.fall_time_s - truth.fall_time_s) < 0.3


# --- robot faults ---------------------------------------------------------------------------


class FaultAt(Backend):
    """The emulated NAO, whose link stalls at ``fault_s``: a watchdog fault."""

    def __init__(self, inner: EmulatedBackend, fault_s: float):
        self.inner, self.fault_s = inner, fault_s

    @property
    def info(self) -> BackendInfo:
        return self.inner.info

    def reset(self, q, v):
        return self.inner.reset(q, v)

    def step(self, command, duration_s, external_forces=()):
        if self.inner.time_s >= self.fault_s - 1e-9:
            raise RobotFault("watchdog", f"no sensor packet for 100 ms at {self.fault_s} s")
        return self.inner.step(command, duration_s, external_forces)


def test_a_robot_fault_ends_the_run_keeps_its_folder_and_exits_4(tmp_path, monkeypatch):
    monkeypatch.setitem(
        registry.BACKENDS, "emulated", lambda s, n: FaultAt(registry._emulated(s, n), 0.3)
    )
    out = tmp_path / "r"
    res = CliRunner().invoke(main, ["run", str(EMULATED), "--duration", "1", "--out", str(out)])
    assert res.exit_code == 4, res.output
    assert "robot fault (watchdog): no sensor packet" in res.output
    (folder,) = (out / "emulated_balance").iterdir()
    manifest = json.loads((folder / "manifest.json").read_text())
    assert manifest["status"] == "robot_fault" and "watchdog" in manifest["fault"]
    assert pd.read_csv(folder / "metrics.csv")["status"].iloc[0] == "robot_fault"
    ts = pd.read_parquet(folder / "timeseries.parquet")
    assert ts["time_s"].iloc[-1] == pytest.approx(0.3)  # everything up to the fault
    assert (folder / "recording.rrd").stat().st_size > 0


def test_the_help_documents_exit_code_4():
    res = CliRunner().invoke(main, ["--help"])
    assert "4 robot fault" in " ".join(res.output.split())


# --- --check --------------------------------------------------------------------------------


def test_check_reads_the_robot_and_sends_only_zero_stiffness_holds(tmp_path, monkeypatch):
    sent, readings = [], []

    class Spy(FaultAt):
        def reset(self, q, v):
            readings.append(self.inner.reset(q, v))
            return readings[-1]

        def step(self, command, duration_s, external_forces=()):
            sent.append(command)
            readings.append(self.inner.step(command, duration_s, external_forces))
            return readings[-1]

    monkeypatch.setitem(
        registry.BACKENDS, "emulated", lambda s, n: Spy(registry._emulated(s, n), np.inf)
    )
    res = CliRunner().invoke(main, ["run", str(EMULATED), "--check", "--out", str(tmp_path)])
    assert res.exit_code == 0, res.output
    for text in ("100 cycles", "LKneePitch", "gyro x", "accel z", "FSR left", "battery",
                 "AngleY"):  # fmt: skip
        assert text in res.output, text
    assert len(sent) == 100 and not list(tmp_path.iterdir())  # no run folder
    for command, before in zip(sent, readings, strict=False):
        assert isinstance(command, PositionCommand)
        np.testing.assert_array_equal(command.stiffness, 0.0)
        np.testing.assert_array_equal(command.positions, before.sensors.joint_positions)


def test_check_refuses_a_torque_controlled_simulation(tmp_path):
    res = CliRunner().invoke(main, ["run", str(scenarios_dir() / "balance_left.yaml"), "--check"])
    assert res.exit_code == 1 and "torque controlled" in res.output


def test_the_recording_of_a_run_without_ground_truth_says_so_and_shows_the_sensors(
    tmp_path, monkeypatch
):
    from naowbc.experiment.run import run_scenario
    from tests.test_recording import read_chunks

    _blind(monkeypatch)
    result = run_scenario(load_scenario(EMULATED, duration=0.1), tmp_path)
    assert pd.read_csv(result.folder / "metrics.csv")["metrics_source"].iloc[0] == "estimate"
    chunks = read_chunks(result.folder / "recording.rrd")
    sensors = ("plots/sensors/gyro/0", "plots/sensors/fsr_left/3")
    joints = ("plots/joints/LKneePitch/command", "plots/joints/LKneePitch/measured")
    for entity in (*sensors, *joints):
        assert entity in chunks, entity
    (info,) = [c for c in chunks["info"] if c.is_static]
    assert "No ground truth" in str(info.to_record_batch().to_pydict())
