"""The time-series columns.

The time-series columns: every column a run writes is named by
naowbc.experiment.timeseries, and task columns parse back to what wrote them.
"""

from __future__ import annotations

import pytest

from naowbc.experiment import timeseries as tsc
from naowbc.experiment.runner import simulate
from naowbc.paths import scenarios_dir
from naowbc.scenario import load_scenario_file


def _named_columns(joints) -> set[str]:
    """Every non-task column the module names, for ``joints``."""
    names: set[str] = set()
    for value in vars(tsc).values():
        families = value.values() if isinstance(value, dict) else [value]
        for f in families:
            if isinstance(f, tsc.Family):
                names.update(f.columns)
            elif isinstance(f, tsc.JointFamily):
                names.update(f.columns(joints))
    return names


@pytest.mark.parametrize("scenario", ["kick.yaml", "emulated_balance.yaml"])
def test_every_column_of_a_run_is_named_by_the_module(scenario):
    sc = load_scenario_file(scenarios_dir() / scenario).resolve(None, duration=0.1)
    outcome = simulate(sc)
    named = _named_columns(outcome.joint_names)
    tasks = [c for c in outcome.timeseries.columns if tsc.parse_task_column(c) is not None]
    assert tasks, "the run logs its tasks"
    assert set(outcome.timeseries.columns) - set(tasks) <= named


def test_task_columns_parse_back():
    for task in ("com_height", "capture_point", "cam", "foot_pose_right"):
        columns = tsc.task_columns(task, tsc.TASK_KINDS, 3)
        parsed = [tsc.parse_task_column(c) for c in columns]
        assert [(p.task, p.kind, p.index) for p in parsed] == [
            (task, kind, i) for kind in tsc.TASK_KINDS for i in range(3)
        ]
    assert tsc.parse_task_column("cp_target_x") is None
    assert tsc.parse_task_column("task_cam_actual_x") is None


def test_foot_pose_side_and_components():
    columns = ["time_s", *tsc.task_columns("com_height", ("actual", "desired"), 1),
               *tsc.foot_position_columns("right", "desired"),
               *tsc.foot_position_columns("right", "actual")]  # fmt: skip
    assert tsc.foot_pose_side(columns) == "right"
    assert tsc.foot_pose_side(columns[:3]) is None
    found = tsc.task_components(columns)
    assert found["foot_pose_right"] == {i: {"actual", "desired"} for i in range(3)}
    assert found["com_height"] == {0: {"actual", "desired"}}
    assert tsc.CAM.label("CAM") == "CAM (kg·m²/s)" and tsc.TORSO_TILT.name == "torso_tilt_deg"
