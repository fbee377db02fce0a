"""The experiment tool end to end on the DART backend.

The experiment tool end to end on the DART backend: runs, results layout, divergence,
interruption, determinism, comparisons and the shipped scenarios.
"""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

import pandas as pd
import pytest
import yaml
from click.testing import CliRunner

from naowbc.cli import main
from naowbc.experiment.compare import _column_title
from naowbc.experiment.metrics import METRIC_COLUMNS, compute_metrics
from naowbc.experiment.run import run_scenario
from naowbc.experiment.runner import simulate
from naowbc.paths import scenarios_dir
from naowbc.scenario import load_scenario, load_scenario_file

SCENARIOS = sorted(scenarios_dir().glob("*.yaml"))
TIMING = ("tick_ms_p50", "tick_ms_p99", "realtime_factor")
RUN_FILES = {"metrics.csv", "timeseries.parquet", "recording.rrd", "scenario.yaml",
             "manifest.json"}  # fmt: skip


def write_scenario(tmp_path: Path, **overrides) -> Path:
    data = {
        "name": "t",
        "duration": 0.3,
        "controller": {
            "tasks": [
                {"type": "com_height", "kp": 100.0, "kd": 20.0},
                {"type": "capture_point", "k": 0.5},
                {"type": "posture", "kp": 50.0, "kd": 10.0},
            ]
        },
        "initial": {"support": "left"},
    }
    data.update(overrides)
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_run_writes_the_documented_folder_and_json(tmp_path):
    path = write_scenario(tmp_path)
    res = CliRunner().invoke(main, ["run", str(path), "--out", str(tmp_path / "r"), "--json"])
    assert res.exit_code == 0, res.output
    metrics = json.loads(res.output.strip().splitlines()[-1])
    assert metrics["status"] == "ok" and metrics["fell"] is False
    (folder,) = (tmp_path / "r" / "t").iterdir()
    assert folder.name.endswith(folder.name.split("-")[-1]) and "-base-" in folder.name
    assert {p.name for p in folder.iterdir()} == RUN_FILES
    table = pd.read_csv(folder / "metrics.csv")
    assert list(table.columns) == list(METRIC_COLUMNS) and len(table) == 1
    ts = pd.read_parquet(folder / "timeseries.parquet")
    assert len(ts) == 300  # one row per 1 ms control tick over 0.3 s
    for col in ("time_s", "com_x", "cp_x", "cp_target_x", "cop_x", "cam_z", "tau_LKneePitch",
                "contact_left", "push_x", "task_com_height_actual_0"):  # fmt: skip
        assert col in ts, col
    manifest = json.loads((folder / "manifest.json").read_text())
    assert manifest["status"] == "ok" and manifest["seed"] == 0 and manifest["end_time"]
    resolved = load_scenario(folder / "scenario.yaml", None)  # the saved scenario reloads
    assert resolved.duration == 0.3 and resolved.variant == "base"


def test_divergence_is_detected_reported_and_exits_3(tmp_path):
    # 1e7 N on the torso for 10 ms: the state blows up within a few physics steps
    push = {"body": "torso", "force": [1e7, 0.0, 0.0], "start": 0.05, "duration": 0.01}
    path = write_scenario(tmp_path, pushes=[push])
    res = CliRunner().invoke(main, ["run", str(path), "--out", str(tmp_path), "--no-recording"])
    assert res.exit_code == 3, res.output
    assert "Traceback" not in res.output
    (folder,) = (tmp_path / "t").iterdir()
    manifest = json.loads((folder / "manifest.json").read_text())
    assert manifest["status"] == "diverged" and manifest["divergence"]
    assert pd.read_csv(folder / "metrics.csv")["status"][0] == "diverged"


def test_interrupted_run_leaves_a_readable_labelled_folder(tmp_path):
    sc = load_scenario(write_scenario(tmp_path, duration=2.0), None)

    def ctrl_c(t):
        if t > 0.2:
            raise KeyboardInterrupt

    result = run_scenario(sc, tmp_path / "r", progress=ctrl_c)
    assert result.outcome.status == "interrupted"
    manifest = json.loads((result.folder / "manifest.json").read_text())
    assert manifest["status"] == "interrupted"
    ts = pd.read_parquet(result.folder / "timeseries.parquet")
    assert 150 < len(ts) < 400
    assert (result.folder / "recording.rrd").stat().st_size > 0
    assert not list(result.folder.glob(".*.tmp"))  # atomic writes left no temporaries


def test_same_scenario_and_seed_give_identical_metrics(tmp_path):
    push = {"body": "torso", "force": [10.0, 5.0, 0.0], "start": 0.1, "duration": 0.1}
    sc = load_scenario(write_scenario(tmp_path, duration=0.5, pushes=[push]), None)
    first, second = (compute_metrics(simulate(sc)) for _ in range(2))
    for key in METRIC_COLUMNS:
        if key not in TIMING:
            assert repr(first[key]) == repr(second[key]), key


def test_fall_is_a_result_not_an_error(tmp_path, record_property):
    """An 80 N push falls the robot within (0.1, 2.0) s.

    An 80 N push falls the robot at 0.318 s on the motor plant under each of five
    OpenBLAS kernels (0.332-0.345 s on ideal actuators, where the fall was chaotic), well
    inside the asserted (0.1, 2.0) s.
    """
    push = {"body": "torso", "force": [80.0, 0.0, 0.0], "start": 0.1, "duration": 0.1}
    path = write_scenario(tmp_path, duration=2.0, pushes=[push])
    res = CliRunner().invoke(main, ["run", str(path), "--out", str(tmp_path), "--no-recording",
                                    "--json"])  # fmt: skip
    assert res.exit_code == 0, res.output
    metrics = json.loads(res.output.strip().splitlines()[-1])
    assert metrics["status"] == "fell" and metrics["fell"] is True
    record_property("fall_time_s", metrics["fall_time_s"])
    assert 0.1 < metrics["fall_time_s"] < 2.0


def test_compare_variants_writes_table_and_plot(tmp_path):
    res = CliRunner().invoke(main, [
        "compare", str(scenarios_dir() / "push_15N_20N.yaml"), "--variant", "cp",
        "--variant", "cp+cam", "--duration", "1.2", "--out", str(tmp_path), "--no-recording",
    ])  # fmt: skip
    assert res.exit_code == 0, res.output
    (folder,) = (tmp_path / "push_15n_20n").glob("compare-*")
    table = pd.read_csv(folder / "comparison.csv")
    assert list(table["variant"]) == ["cp", "cp+cam"]
    assert (folder / "comparison.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "cp+cam" in res.output and "max_cp_error_m" in res.output


def test_a_comparison_column_says_how_a_run_that_did_not_complete_ended():
    """A diverged (or interrupted, faulted) run's column title says so and when."""
    sc = load_scenario_file(scenarios_dir() / "push_15N_20N.yaml").resolve("cp+cam")
    label = "push_15n_20n:cp+cam"
    for status, title in (
        ("diverged", f"{label} (diverged at 3.04 s)"),
        ("fell", label),
        ("ok", label),
    ):
        outcome = SimpleNamespace(scenario=sc, status=status, simulated_s=3.041)
        assert _column_title(outcome) == title


@pytest.mark.parametrize("variant, mode", [("cp+cam", "damping"), ("cp+flywheel", "flywheel")])
def test_push_variants_differ_only_by_the_cam_task(variant, mode):
    loaded = load_scenario_file(scenarios_dir() / "push_15N_20N.yaml")
    cp, cpcam = (loaded.resolve(v).model_dump() for v in ("cp", variant))
    tasks_cp, tasks_cpcam = cp["controller"].pop("tasks"), cpcam["controller"].pop("tasks")
    assert [t for t in tasks_cpcam if t["type"] != "cam"] == list(tasks_cp)
    assert [t["mode"] for t in tasks_cpcam if t["type"] == "cam"] == [mode]
    cp.pop("variant"), cpcam.pop("variant")
    assert cp == cpcam


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.name)
def test_every_shipped_scenario_validates_and_runs_briefly(path, tmp_path):
    loaded = load_scenario_file(path)
    for variant in loaded.variant_names or [None]:
        first_push_end = min((p.start + p.duration for p in loaded.resolve(variant).pushes),
                             default=0.0)  # fmt: skip
        sc = loaded.resolve(variant, duration=max(0.3, first_push_end + 0.05))
        if sc.backend.type in ("lola", "naoqi"):
            continue  # a robot: tests/test_robots_e2e.py runs these against served robots
        outcome = simulate(sc)
        assert outcome.status == "ok", (path.name, variant, outcome.fall_reason)
