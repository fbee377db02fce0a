"""The rerun recording: written from a synthetic run, then read back with rerun itself."""

from __future__ import annotations

import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pinocchio as pin
import pytest
import rerun as rr

from naowbc.experiment.recording import TIMELINE, urdf_link_shapes, write_recording
from naowbc.model import load_model
from tests.conftest import REDUCED_LOCK, URDF

PUSH = (0.5, 0.6)  # s
PUSH_FORCE = (20.0, 15.0, 0.0)  # N


def synthetic_ts(duration_s: float = 2.0, dt: float = 1e-3, *, ball: bool = True) -> pd.DataFrame:
    """A run-like time series from the reduced model.

    A run-like time series from the reduced model: joints swing sinusoidally around 0,
    the torso stands still, a push acts on the torso during ``PUSH``.
    """
    nao = load_model(URDF, REDUCED_LOCK)
    n = int(round(duration_s / dt))
    t = np.arange(n) * dt
    cols: dict[str, object] = {"time_s": t}
    for a, v in zip(("x", "y", "z"), (0.0, 0.0, 0.33), strict=True):
        cols[f"base_{a}"] = np.full(n, v)
    for a, v in zip(("qx", "qy", "qz", "qw"), (0.0, 0.0, 0.0, 1.0), strict=True):
        cols[f"base_{a}"] = np.full(n, v)
    lo, hi = nao.position_limits
    for k, name in enumerate(nao.joint_names):
        amp = 0.2 * min(hi[k] - lo[k], 1.0)
        mid = float(np.clip(0.0, lo[k] + amp, hi[k] - amp))
        cols[f"q_{name}"] = mid + amp * np.sin(2 * np.pi * 0.5 * t + k)
        cols[f"v_{name}"] = amp * np.pi * np.cos(2 * np.pi * 0.5 * t + k)
        cols[f"tau_{name}"] = np.zeros(n)
    com = np.column_stack([0.01 * np.sin(t), 0.02 * np.cos(t), np.full(n, 0.26)])
    for i, a in enumerate("xyz"):
        cols[f"com_{a}"] = com[:, i]
    cols["cp_x"], cols["cp_y"] = com[:, 0] + 0.005, com[:, 1] - 0.003
    cols["cp_target_x"], cols["cp_target_y"] = np.full(n, 0.03), np.full(n, 0.05)
    cop_x = np.full(n, 0.02)
    cop_x[(t > 1.2) & (t < 1.3)] = np.nan  # a flight phase
    cols["cop_x"], cols["cop_y"] = cop_x, np.full(n, 0.05)
    for i, a in enumerate("xyz"):
        cols[f"cam_{a}"] = 0.01 * np.sin(3 * t + i)
    cols["torso_tilt_deg"] = 2.0 * np.abs(np.sin(t))
    cols["contact_left"] = np.ones(n, dtype=bool)
    cols["contact_right"] = t < 1.0
    pushing = (t >= PUSH[0]) & (t < PUSH[1])
    for a, f in zip("xyz", PUSH_FORCE, strict=True):
        cols[f"push_{a}"] = np.where(pushing, f, 0.0)
    cols["push_body"] = np.where(pushing, "torso", "")
    cols["task_com_height_actual_0"] = com[:, 2]
    cols["task_com_height_desired_0"] = np.full(n, 0.26)
    cols["task_capture_point_actual_0"] = cols["cp_x"]
    cols["task_capture_point_actual_1"] = cols["cp_y"]
    cols["task_capture_point_desired_0"] = cols["cp_target_x"]
    cols["task_capture_point_desired_1"] = cols["cp_target_y"]
    for i, a in enumerate("xyz"):
        cols[f"task_cam_actual_{i}"] = cols[f"cam_{a}"]
        cols[f"task_cam_desired_{i}"] = np.zeros(n)
    if ball:
        cols["ball_x"], cols["ball_y"], cols["ball_z"] = (
            0.15 + 0.1 * t,
            np.full(n, -0.05),
            np.full(n, 0.05),
        )
    cols["phase"] = np.where(t < 1.0, "balance", "recover")
    cols["est_roll"], cols["true_roll"] = 0.01 * np.sin(t) + 0.001, 0.01 * np.sin(t)
    cols["est_pitch"], cols["true_pitch"] = 0.02 * np.sin(t) + 0.001, 0.02 * np.sin(t)
    cols["est_yaw"], cols["true_yaw"] = 0.03 * t + 0.001, 0.03 * t
    cols["vm_q_LKneePitch"], cols["meas_q_LKneePitch"] = (
        0.6 + 0.1 * np.sin(t),
        0.6 + 0.1 * np.sin(t - 0.04),
    )
    return pd.DataFrame(cols)


def read_chunks(path: Path) -> dict[str, list[rr.chunk.Chunk]]:
    """All chunks of the file's (only) recording, by entity path without the leading '/'."""
    reader = rr.chunk.RrdReader(path)
    assert len(reader.recordings()) == 1
    by_entity: dict[str, list] = {}
    for chunk in reader.stream().to_chunks():
        by_entity.setdefault(chunk.entity_path.lstrip("/"), []).append(chunk)
    return by_entity


def temporal_column(chunks, component: str) -> tuple[np.ndarray, list]:
    """(times in s, per-row batches) of one component over the temporal chunks."""
    times: list[float] = []
    rows: list = []
    for chunk in chunks:
        if chunk.is_static:
            continue
        batch = chunk.to_record_batch()
        if component not in batch.schema.names:
            continue
        times += [v.total_seconds() for v in batch.column(TIMELINE).to_pandas()]
        rows += batch.column(component).to_pylist()
    order = np.argsort(times, kind="stable")
    return np.asarray(times)[order], [rows[i] for i in order]


def verify_with_cli(path: Path) -> None:
    rerun_cli = shutil.which("rerun") or str(Path(sys.executable).with_name("rerun"))
    if not Path(rerun_cli).exists():
        pytest.skip("rerun CLI not installed")
    result = subprocess.run(
        [rerun_cli, "rrd", "verify", str(path)], capture_output=True, text=True, timeout=60
    )
    assert result.returncode == 0, result.stderr


@pytest.fixture(scope="module")
def ts() -> pd.DataFrame:
    return synthetic_ts()


@pytest.fixture(scope="module")
def recording(ts, tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("rec") / "recording.rrd"
    out = write_recording(
        path,
        ts,
        URDF,
        scenario_name="push-test",
        variant="cp+cam",
        locked_positions=dict.fromkeys(REDUCED_LOCK, 0.0),
        ground_friction_note="mu = 0.8",
    )
    assert out == path
    return path


def test_urdf_shapes_are_the_links_with_primitives():
    shapes = urdf_link_shapes(URDF)
    assert {"torso", "Head", "l_ankle", "r_ankle", "LThigh", "RTibia"} <= set(shapes)
    assert not {"l_sole", "imu", "LFsrFL", "Neck"} & set(shapes)  # massless / shapeless
    assert shapes["Head"][0].kind == "sphere" and shapes["Head"][0].size == (0.06,)
    assert shapes["torso"][0].kind == "box" and shapes["torso"][0].size == (0.09, 0.12, 0.17)
    bicep = shapes["LBicep"][0]
    assert bicep.kind == "cylinder" and bicep.size == (0.022, 0.07)
    # rpy (0, pi/2, 0): the cylinder's z axis becomes the link's x axis
    rot = pin.Quaternion(np.array(bicep.quat_xyzw)).toRotationMatrix()
    np.testing.assert_allclose(rot @ [0, 0, 1], [1, 0, 0], atol=1e-7)


def test_file_is_complete_and_atomic(recording):
    assert recording.is_file() and recording.stat().st_size > 0
    assert not recording.with_suffix(".rrd.tmp").exists()
    entry = rr.chunk.RrdReader(recording).recordings()[0]
    assert entry.application_id == "naowbc"
    assert rr.chunk.RrdReader(recording).blueprints(), "a default blueprint is stored"
    assert len(rr.chunk.RrdReader(recording).store()) > 0, "the footer (chunk manifest) is there"
    verify_with_cli(recording)


def test_recording_name(recording):
    props = read_chunks(recording)["__properties"]
    names = [
        v
        for c in props
        for col in c.to_record_batch().schema.names
        if col.endswith(":name")
        for v in c.to_record_batch().column(col).to_pylist()
    ]
    assert ["push-test/cp+cam"] in names


def test_expected_entities(recording):
    entities = set(read_chunks(recording))
    expected = {
        "world/ground",
        "world/robot/torso",
        "world/robot/torso/shapes",
        "world/robot/Head/shapes",
        "world/robot/l_ankle",
        "world/com",
        "world/com_ground",
        "world/cp",
        "world/cp_target",
        "world/cop",
        "world/push",
        "world/ball",
        "world/phase",
        "log/phase",
        "info",
        "plots/capture_point/0/actual",
        "plots/capture_point/1/desired",
        "plots/com_height/0/desired",
        "plots/com_height/0/actual",
        "plots/cp/x/actual",
        "plots/cp/y/target",
        "plots/angular_momentum/norm",
        "plots/angular_momentum/z",
        "plots/cam/2/actual",
        "plots/torso_tilt_deg",
        "plots/contact/left",
        "plots/contact/right",
        "plots/estimator/roll_deg/est",
        "plots/estimator/pitch_deg/true",
        "plots/estimator/yaw_deg/est",
        "plots/joints/LKneePitch/virtual",
        "plots/joints/LKneePitch/measured",
    }
    assert expected <= entities, expected - entities
    assert not any(e.startswith("plots/posture") for e in entities)


def blueprint_components(path: Path) -> dict[str, dict[str, object]]:
    """The file's default blueprint: each blueprint entity's last component values."""
    reader = rr.chunk.RrdReader(path)
    store = reader.store(store=reader.blueprints()[0])
    found: dict[str, dict[str, object]] = {}
    for chunk in store.stream().to_chunks():
        batch = chunk.to_record_batch()
        for name in batch.schema.names:
            if ":" in name:
                value = batch.column(name).to_pylist()[-1]
                single = isinstance(value, list) and len(value) == 1
                found.setdefault(chunk.entity_path, {})[name] = value[0] if single else value
    return found


def test_default_blueprint_frames_the_robot_and_shows_every_plot(recording, ts):
    blueprint = blueprint_components(recording)
    views = [v for v in blueprint.values() if "ViewBlueprint:class_identifier" in v]
    plots = [
        v["ViewBlueprint:space_origin"]
        for v in views
        if v["ViewBlueprint:class_identifier"] == "TimeSeries"
    ]
    series = {e for e in read_chunks(recording) if e.startswith("plots/")}

    def under(entity: str, origin: str) -> bool:
        return entity == origin or entity.startswith(origin + "/")

    # every plot shows something, and every logged series is in some plot
    assert all(any(under(e, o) for e in series) for o in plots), plots
    assert all(any(under(e, o) for o in plots) for e in series), series
    # no legend (rerun draws it over the data): each plot's title names its colours
    legends = [v["PlotLegend:visible"] for e, v in blueprint.items() if e.endswith("/PlotLegend")]
    assert len(legends) == len(plots) and not any(legends)
    assert all(" red" in v["ViewBlueprint:display_name"] for v in views
               if v["ViewBlueprint:space_origin"] in ("plots/cp/x", "plots/push"))  # fmt: skip
    # the 3-D view follows the torso, from 1-3 m, looking at where the robot stands
    (eye,) = [v for e, v in blueprint.items() if e.endswith("/EyeControls3D")]
    assert eye["EyeControls3D:tracking_entity"] == "world/robot/torso"
    target = np.asarray(eye["EyeControls3D:look_target"])
    distance = np.linalg.norm(np.asarray(eye["EyeControls3D:position"]) - target)
    assert 1.0 < distance < 3.0
    start = np.array([ts["base_x"].iloc[0], ts["base_y"].iloc[0]])
    assert np.linalg.norm(target[:2] - start) < 0.3 and 0.1 < target[2] < 0.5


def test_robot_transforms_at_robot_rate(recording, ts):
    chunks = read_chunks(recording)
    duration = ts["time_s"].iloc[-1] - ts["time_s"].iloc[0]
    times, translations = temporal_column(chunks["world/robot/torso"], "Transform3D:translation")
    assert abs(len(times) - duration * 50.0) <= 2
    np.testing.assert_allclose(np.diff(times), 1 / 50.0, atol=1.5e-3)
    np.testing.assert_allclose(np.array([r[0] for r in translations]), [[0, 0, 0.33]] * len(times))
    # the feet move with the joints: forward kinematics of the full model at the logged time
    times, foot = temporal_column(chunks["world/robot/l_ankle"], "Transform3D:translation")
    full = load_model(URDF)
    data = full.model.createData()
    row = ts.iloc[int(np.argmin(np.abs(ts["time_s"] - times[10])))]
    q = pin.neutral(full.model)
    q[:3] = [0, 0, 0.33]
    for name in full.joint_names:
        q[full.model.joints[full.model.getJointId(name)].idx_q] = row.get(f"q_{name}", 0.0)
    pin.framesForwardKinematics(full.model, data, q)
    expected = data.oMf[full.model.getFrameId("l_ankle", pin.FrameType.BODY)].translation
    np.testing.assert_allclose(foot[10][0], expected, atol=1e-9)


def test_push_arrow_only_during_push(recording):
    times, vectors = temporal_column(read_chunks(recording)["world/push"], "Arrows3D:vectors")
    present = np.array([len(v) > 0 for v in vectors])
    assert present.any()
    inside = (times >= PUSH[0] - 1e-9) & (times < PUSH[1] - 1e-9)
    np.testing.assert_array_equal(present, inside)
    assert np.any(np.isclose(times, PUSH[0])) and np.any(np.isclose(times, PUSH[1]))
    first = np.array(vectors[int(np.flatnonzero(present)[0])][0])
    np.testing.assert_allclose(first, np.array(PUSH_FORCE) * 0.01, rtol=1e-6)


def test_cop_missing_during_flight(recording):
    times, positions = temporal_column(read_chunks(recording)["world/cop"], "Points3D:positions")
    empty = np.array([len(p) == 0 for p in positions])
    assert empty.any()
    assert np.all((times[empty] > 1.2) & (times[empty] < 1.3))


def test_task_plots_at_plot_rate(recording, ts):
    chunks = read_chunks(recording)
    times, values = temporal_column(chunks["plots/capture_point/0/actual"], "Scalars:scalars")
    assert abs(len(times) - 2.0 * 200.0) <= 2
    at = np.searchsorted(ts["time_s"].to_numpy(), times - 1e-9)
    np.testing.assert_allclose(
        [v[0] for v in values], ts["task_capture_point_actual_0"].to_numpy()[at]
    )
    times, values = temporal_column(chunks["plots/contact/right"], "Scalars:scalars")
    # the contact change at 1 s is logged exactly
    k = int(np.argmin(np.abs(times - 1.0)))
    assert times[k] == pytest.approx(1.0) and values[k] == [0.0] and values[k - 1] == [1.0]


@pytest.mark.parametrize("rows", [0, 1])
def test_interrupted_runs_still_give_a_file(ts, tmp_path, rows):
    path = write_recording(
        tmp_path / "recording.rrd", ts.iloc[:rows], URDF, scenario_name="s", variant="v"
    )
    chunks = read_chunks(path)
    assert "world/robot/torso" in chunks and "world/robot/torso/shapes" in chunks
    verify_with_cli(path)


def test_empty_frame_without_columns(tmp_path):
    path = write_recording(tmp_path / "r.rrd", pd.DataFrame(), URDF, scenario_name="s", variant="v")
    assert "world/robot/Head/shapes" in read_chunks(path)


def test_ten_second_recording_time(tmp_path):
    ts10 = synthetic_ts(10.0)
    start = time.perf_counter()
    path = write_recording(tmp_path / "ten.rrd", ts10, URDF, scenario_name="s", variant="v")
    elapsed = time.perf_counter() - start
    size_mb = path.stat().st_size / 1e6
    print(f"\n10 s recording ({len(ts10)} rows): {elapsed:.3f} s, {size_mb:.2f} MB")
