"""Scenario files: loading, variants, overrides, and the error messages of `validate`."""

from __future__ import annotations

import json
import math
import textwrap
from pathlib import Path
from typing import Literal

import click
import pytest
import yaml
from click.testing import CliRunner
from pydantic import Field, ValidationError

from naowbc.cli import main
from naowbc.control.tasks import CapturePointTask, ComHeightTask, PostureTask, Task
from naowbc.errors import ScenarioError
from naowbc.paths import models_dir, scenarios_dir
from naowbc.scenario import (
    DEFAULT_LOCKED_JOINTS,
    CapturePointSpec,
    ComHeightSpec,
    FootPoseSpec,
    ModelNames,
    Scenario,
    TaskSpecBase,
    load_scenario,
    load_scenario_file,
    merge_overrides,
    model_names,
    register_task,
    scenario_json_schema,
    task_types,
    unregister_task,
)
from naowbc.scenario.fields import Gain

TINY_URDF = """\
<?xml version="1.0"?>
<robot name="tiny">
  <link name="torso"/>
  <link name="LThigh"/>
  <link name="l_sole"/>
  <link name="r_sole"/>
  <joint name="LHipRoll" type="revolute">
    <parent link="torso"/><child link="LThigh"/>
    <limit lower="-0.4" upper="0.8" effort="10" velocity="5"/>
  </joint>
  <joint name="LWristYaw" type="revolute">
    <parent link="torso"/><child link="r_sole"/>
    <limit lower="-1" upper="1" effort="1" velocity="5"/>
  </joint>
  <joint name="l_sole_fixedjoint" type="fixed">
    <parent link="LThigh"/><child link="l_sole"/>
  </joint>
</robot>
"""

GOOD = """\
name: tiny_balance
description: test scenario
model: tiny.urdf
duration: 2.0
seed: 3
backend: {type: dart, physics_dt: 0.001, ground_friction: 0.7}
controller:
  dt: 0.002
  tasks:
    - {type: com_height, kp: 100.0, kd: 20.0}
    - {type: capture_point, k: 2.0}
    - {type: cam, kd: 20.0}
    - {type: posture, kp: 50.0, kd: 10.0}
initial:
  support: left
  posture: {LHipRoll: 0.1}
pushes:
  - {body: torso, force: [20.0, 15.0, 0.0], start: 1.0, duration: 0.1}
variants:
  cp:
    controller:
      tasks:
        - {type: capture_point, k: 3.0}
        - {type: posture, kp: 5.0, kd: 1.0}
  stiff:
    backend: {ground_friction: 1.2}
    initial: {support: double}
"""


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    (tmp_path / "tiny.urdf").write_text(TINY_URDF)
    return tmp_path


def write(folder: Path, text: str, name: str = "scn.yaml") -> Path:
    path = folder / name
    path.write_text(textwrap.dedent(text))
    return path


def replace_in_good(old: str, new: str) -> str:
    assert old in GOOD, old
    return GOOD.replace(old, new, 1)


def validate(*paths: Path):
    result = CliRunner().invoke(main, ["validate", *map(str, paths)])
    assert "Traceback" not in result.output
    return result


# ---------------------------------------------------------------------------- good files


def test_good_file_loads_with_typed_values(folder: Path) -> None:
    loaded = load_scenario_file(write(folder, GOOD))
    assert loaded.variant_names == ("cp", "stiff")
    scn = loaded.resolve()
    assert scn.variant == "base"
    assert scn.name == "tiny_balance"
    assert scn.duration == 2.0 and scn.seed == 3
    assert scn.controller.dt == 0.002
    assert [t.type for t in scn.controller.tasks] == [
        "com_height",
        "capture_point",
        "cam",
        "posture",
    ]
    assert isinstance(scn.controller.tasks[0], ComHeightSpec)
    assert scn.controller.tasks[0].height is None
    assert scn.pushes[0].force == (20.0, 15.0, 0.0)
    assert scn.initial.posture == {"LHipRoll": 0.1}
    assert scn.urdf_path == (folder / "tiny.urdf").resolve()
    # Only the default locked joints the model has.
    assert scn.controller.locked_joints == ("LWristYaw",)
    with pytest.raises(ValidationError):  # frozen
        scn.duration = 3.0  # type: ignore[misc]


def test_to_yaml_round_trips_through_load(folder: Path, tmp_path_factory) -> None:
    loaded = load_scenario_file(write(folder, GOOD))
    for variant in (None, "cp", "stiff"):
        scn = loaded.resolve(variant)
        text = scn.to_yaml()
        assert "variants" not in yaml.safe_load(text)
        # Written elsewhere (as a run folder's scenario.yaml): the model path still resolves.
        elsewhere = tmp_path_factory.mktemp("run") / "scenario.yaml"
        elsewhere.write_text(text)
        again = load_scenario(elsewhere)
        assert again == scn
        assert again.variant == scn.variant
        assert again.to_yaml() == text


def test_model_names_reads_links_and_movable_joints(folder: Path) -> None:
    names = model_names(folder / "tiny.urdf")
    assert names == ModelNames(
        links=frozenset({"torso", "LThigh", "l_sole", "r_sole"}),
        joints=frozenset({"LHipRoll", "LWristYaw"}),
    )
    assert "l_sole_fixedjoint" not in names.joints


def test_yaml_exponent_floats_are_numbers(folder: Path) -> None:
    # Plain PyYAML reads 1e-3 as a string; scenario files read it as a number.
    scn = load_scenario(write(folder, replace_in_good("dt: 0.002", "dt: 2e-3")))
    assert scn.controller.dt == pytest.approx(0.002)


def test_default_locked_joints_and_explicit_list(folder: Path) -> None:
    assert DEFAULT_LOCKED_JOINTS == ("LWristYaw", "RWristYaw", "LHand", "RHand")
    text = replace_in_good("  dt: 0.002\n", "  dt: 0.002\n  locked_joints: [LHipRoll]\n")
    assert load_scenario(write(folder, text)).controller.locked_joints == ("LHipRoll",)


def test_foot_pose_may_repeat_once_per_foot(folder: Path) -> None:
    text = replace_in_good(
        "    - {type: cam, kd: 20.0}\n",
        "    - {type: cam, kd: 20.0}\n"
        "    - {type: foot_pose, foot: right, kp: 200.0, kd: 30.0}\n"
        "    - {type: foot_pose, foot: left, kp: 200.0, kd: 30.0}\n",
    )
    scn = load_scenario(write(folder, text))
    feet = [t.foot for t in scn.controller.tasks if isinstance(t, FootPoseSpec)]
    assert feet == ["right", "left"]


# ------------------------------------------------------------------ variants, overrides


def test_variant_mapping_merge_keeps_sibling_keys(folder: Path) -> None:
    scn = load_scenario_file(write(folder, GOOD)).resolve("stiff")
    assert scn.variant == "stiff"
    assert scn.backend.ground_friction == 1.2
    assert scn.backend.physics_dt == 0.001  # sibling kept
    assert scn.backend.type == "dart"
    assert scn.initial.support == "double"
    assert scn.initial.posture == {"LHipRoll": 0.1}  # sibling kept
    assert len(scn.controller.tasks) == 4  # untouched


def test_variant_lists_replace(folder: Path) -> None:
    scn = load_scenario_file(write(folder, GOOD)).resolve("cp")
    assert [t.type for t in scn.controller.tasks] == ["capture_point", "posture"]
    assert isinstance(scn.controller.tasks[0], CapturePointSpec)
    assert scn.controller.tasks[0].k == 3.0
    assert scn.controller.dt == 0.002  # sibling of tasks kept


def test_merge_overrides_rule_and_no_mutation() -> None:
    base = {"a": {"b": 1, "c": [1, 2]}, "d": 1}
    override = {"a": {"c": [3]}, "d": {"x": 1}}
    merged = merge_overrides(base, override)
    assert merged == {"a": {"b": 1, "c": [3]}, "d": {"x": 1}}
    assert base == {"a": {"b": 1, "c": [1, 2]}, "d": 1}


def test_unknown_variant_lists_the_allowed_names(folder: Path) -> None:
    loaded = load_scenario_file(write(folder, GOOD))
    with pytest.raises(ScenarioError) as info:
        loaded.resolve("cp+cam")
    assert info.value.value == "cp+cam"
    assert info.value.exit_code == 2
    assert "cp, stiff" in str(info.value)
    assert loaded.resolve("base") == loaded.resolve()


def test_seed_and_duration_overrides(folder: Path) -> None:
    loaded = load_scenario_file(write(folder, GOOD))
    scn = loaded.resolve("cp", seed=42, duration=5.0)
    assert (scn.seed, scn.duration, scn.variant) == (42, 5.0, "cp")
    assert loaded.resolve("cp").seed == 3  # the file is unchanged
    with pytest.raises(ScenarioError) as info:
        loaded.resolve(duration=-1.0)
    assert info.value.key_path == "duration"
    with pytest.raises(ScenarioError) as info:
        loaded.resolve(seed=-5)
    assert info.value.key_path == "seed" and info.value.value == -5
    # A shorter run than the push start is an error too.
    with pytest.raises(ScenarioError) as info:
        loaded.resolve(duration=0.5)
    assert info.value.key_path == "pushes[0].start"


# ------------------------------------------------------------------------ bad files

BAD_CASES = {
    # id: (old, new, key path, shown value)
    "negative_duration": ("duration: 2.0", "duration: -1.5", "duration", "-1.5"),
    "nan_gain": ("kp: 100.0", "kp: .nan", "controller.tasks[0].kp", "nan"),
    "inf_force": (
        "force: [20.0, 15.0, 0.0]",
        "force: [20.0, .inf, 0.0]",
        "pushes[0].force[1]",
        "inf",
    ),
    "unknown_task_type": (
        "{type: cam, kd: 20.0}",
        "{type: cmo, kd: 20.0}",
        "controller.tasks[2].type",
        "'cmo'",
    ),
    "unknown_joint": (
        "posture: {LHipRoll: 0.1}",
        "posture: {LHipRol: 0.1}",
        "initial.posture",
        "'LHipRol'",
    ),
    "unknown_body": ("body: torso", "body: torsoo", "pushes[0].body", "'torsoo'"),
    "unknown_key": ("seed: 3", "seed: 3\nsede: 4", "sede", "4"),
    "unknown_task_key": (
        "{type: cam, kd: 20.0}",
        "{type: cam, kd: 20.0, kp: 1.0}",
        "controller.tasks[2].kp",
        "1.0",
    ),
    "wrong_type": ("kp: 50.0", "kp: fast", "controller.tasks[3].kp", "'fast'"),
    "unknown_cam_mode": (
        "{type: cam, kd: 20.0}",
        "{type: cam, kd: 20.0, mode: windmill}",
        "controller.tasks[2].mode",
        "'windmill'",
    ),
    "flywheel_key_in_damping_mode": (
        "{type: cam, kd: 20.0}",
        "{type: cam, kd: 20.0, max_moment: 3.0}",
        "controller.tasks[2].mode",
        "'damping'",
    ),
    "flywheel_without_cp_task": (
        "    - {type: capture_point, k: 2.0}\n    - {type: cam, kd: 20.0}",
        "    - {type: cam, kd: 20.0, mode: flywheel}",
        "controller.tasks[1].mode",
        "'flywheel'",
    ),
    "negative_max_moment": (
        "{type: cam, kd: 20.0}",
        "{type: cam, kd: 20.0, mode: flywheel, max_moment: -1}",
        "controller.tasks[2].max_moment",
        "-1",
    ),
    "dt_not_multiple": ("dt: 0.002", "dt: 0.0025", "controller.dt", "0.0025"),
    "bad_support": ("support: left", "support: both", "initial.support", "'both'"),
    "bad_backend": ("type: dart", "type: mujoco", "backend.type", "'mujoco'"),
    "physics_dt_too_big": ("physics_dt: 0.001", "physics_dt: 0.02", "backend.physics_dt", "0.02"),
    "k_zero": ("k: 2.0", "k: 0", "controller.tasks[1].k", "0"),
    "bool_gain": ("kd: 10.0", "kd: true", "controller.tasks[3].kd", "True"),
    "push_after_end": ("start: 1.0", "start: 2.0", "pushes[0].start", "2.0"),
    "duplicate_task": (
        "{type: cam, kd: 20.0}",
        "{type: com_height, kp: 1.0, kd: 1.0}",
        "controller.tasks[2].type",
        "'com_height'",
    ),
    "bad_name": ("name: tiny_balance", "name: Tiny Balance", "name", "'Tiny Balance'"),
    "missing_model": ("model: tiny.urdf", "model: nosuch.urdf", "model", "'nosuch.urdf'"),
    "error_in_variant": (
        "{type: capture_point, k: 3.0}",
        "{type: capture_point, k: -3.0}",
        "variants.cp: controller.tasks[0].k",
        "-3.0",
    ),
}


@pytest.mark.parametrize("case", list(BAD_CASES), ids=list(BAD_CASES))
def test_bad_file_message_names_file_key_path_and_value(folder: Path, case: str) -> None:
    old, new, key_path, shown = BAD_CASES[case]
    path = write(folder, replace_in_good(old, new), name=f"{case}.yaml")
    result = validate(path)
    assert result.exit_code == 2, result.output
    first = result.output.strip().splitlines()[0]
    assert first.startswith(f"error: {path}: {key_path}"), first
    assert f" = {shown}" in first, first


def test_bad_values_are_the_actual_input(folder: Path) -> None:
    with pytest.raises(ScenarioError) as info:
        load_scenario_file(write(folder, replace_in_good("kp: 100.0", "kp: .nan")))
    assert info.value.key_path == "controller.tasks[0].kp"
    assert math.isnan(info.value.value)
    assert info.value.allowed == "a finite number >= 0"


def test_allowed_text_is_plain_words(folder: Path) -> None:
    cases = {
        ("{type: cam, kd: 20.0}", "{type: cmo, kd: 20.0}"): (
            "one of: com_height, capture_point, cam, foot_pose, posture"
        ),
        ("posture: {LHipRoll: 0.1}", "posture: {LHipRol: 0.1}"): "a joint of tiny.urdf",
        ("body: torso", "body: torsoo"): "did you mean 'torso'?",
        ("seed: 3", "seed: 3\nsede: 4"): "did you mean 'seed'?",
        ("dt: 0.002", "dt: 0.0025"): "an integer multiple of backend.physics_dt",
        ("start: 1.0", "start: 2.0"): "push starts after the run ends",
    }
    for (old, new), allowed in cases.items():
        with pytest.raises(ScenarioError) as info:
            load_scenario_file(write(folder, replace_in_good(old, new)))
        assert allowed in info.value.allowed, (new, info.value.allowed)


def test_yaml_syntax_error_gives_line_and_column(folder: Path) -> None:
    path = write(folder, "name: x\nduration: 1.0\ncontroller: {dt: 0.001\ninitial: {}\n")
    result = validate(path)
    assert result.exit_code == 2
    assert str(path) in result.output
    assert "line 3, column" in result.output or "line 4, column" in result.output
    assert "valid YAML" in result.output


def test_duplicate_yaml_key_is_an_error(folder: Path) -> None:
    path = write(folder, replace_in_good("seed: 3", "seed: 3\nseed: 4"))
    result = validate(path)
    assert result.exit_code == 2
    assert "duplicate key 'seed'" in result.output and "line " in result.output


def test_missing_file_and_non_mapping_top_level(folder: Path) -> None:
    result = validate(folder / "nope.yaml")
    assert result.exit_code == 2
    assert "nope.yaml" in result.output and "no such file" in result.output
    result = validate(write(folder, "- 1\n- 2\n"))
    assert result.exit_code == 2
    assert "a mapping of scenario keys" in result.output


def test_missing_required_keys(folder: Path) -> None:
    with pytest.raises(ScenarioError) as info:
        load_scenario_file(write(folder, "name: x\nmodel: tiny.urdf\n"))
    paths = [e.key_path for e in info.value.errors]
    assert paths == ["duration", "controller", "initial"]
    assert "a required key" in info.value.allowed


def test_several_errors_listed_first_line_complete(folder: Path) -> None:
    text = replace_in_good("duration: 2.0", "duration: -1.0")
    text = text.replace("kd: 20.0}\n    - {type: capture", "kd: .nan}\n    - {type: capture")
    path = write(folder, text)
    with pytest.raises(ScenarioError) as info:
        load_scenario_file(path)
    lines = str(info.value).splitlines()
    assert lines[0] == f"{path}: duration = -1.0: a finite number > 0 (s)"
    assert any("controller.tasks[0].kd = nan" in line for line in lines[1:])
    # A base problem is reported once, not once more per variant.
    assert sum("duration = -1.0" in line for line in lines) == 1


def test_kick_section_is_checked_key_by_key(folder: Path) -> None:
    path = write(folder, GOOD + "kick: {foot: right}\n")
    result = validate(path)
    assert result.exit_code == 2
    assert f"{path}: kick.foot = " in result.output and "stance" in result.output
    bad = write(folder, GOOD + "kick: {swing_duration: -0.1}\n")
    result = validate(bad)
    assert result.exit_code == 2 and "kick.swing_duration = -0.1" in result.output
    # the base stands on its left foot and has no swing-foot task: both are named
    single = write(folder, GOOD + "kick: {stance: left, swing_distance: 0.27}\n")
    result = validate(single)
    assert result.exit_code == 2 and "initial.support = 'left'" in result.output
    # (without GOOD's variants, whose task lists have no swing-foot task either)
    no_swing_task = GOOD.split("variants:")[0].replace("support: left", "support: double")
    result = validate(write(folder, no_swing_task + "kick: {stance: left}\n"))
    assert result.exit_code == 2 and "controller.tasks" in result.output
    assert "foot_pose" in result.output and "right" in result.output
    good = no_swing_task.replace(
        "    - {type: cam, kd: 20.0}\n",
        "    - {type: cam, kd: 20.0}\n    - {type: foot_pose, foot: right, kp: 400, kd: 40}\n",
    )
    assert validate(write(folder, good + "kick: {stance: left}\n")).exit_code == 0


def test_variant_named_base_is_rejected(folder: Path) -> None:
    path = write(folder, GOOD + "  base: {seed: 1}\n")
    result = validate(path)
    assert result.exit_code == 2
    assert "variants.base" in result.output


# ------------------------------------------------------------------- locked joint angles


def test_locked_joint_angle_outside_its_limits_is_a_scenario_error(folder: Path, tmp_path) -> None:
    # LWristYaw is locked by default; tiny.urdf limits it to [-1, 1] rad. A locked joint is
    # held at its initial angle, so initial.posture.LWristYaw is the angle it is locked at.
    path = write(
        folder,
        replace_in_good("posture: {LHipRoll: 0.1}", "posture: {LHipRoll: 0.1, LWristYaw: 1.5}"),
    )
    for args in (["validate", str(path)],
                 ["run", str(path), "--out", str(tmp_path / "r"), "--no-recording"]):  # fmt: skip
        result = CliRunner().invoke(main, args)
        assert result.exit_code == 2, (args, result.output)
        assert "Traceback" not in result.output
        first = result.output.strip().splitlines()[0]
        assert first.startswith(f"error: {path}: initial.posture.LWristYaw = 1.5: "), first
        assert "[-1.0, 1.0] rad" in first and "locked_joints" in first, first
    assert not (tmp_path / "r").exists()  # rejected before anything ran


def test_initial_posture_angle_outside_its_limits_is_a_scenario_error(
    folder: Path, tmp_path
) -> None:
    # LHipRoll is not locked: the robot cannot start outside tiny.urdf's [-0.4, 0.8] rad either.
    path = write(folder, replace_in_good("posture: {LHipRoll: 0.1}", "posture: {LHipRoll: 2.5}"))
    for args in (["validate", str(path)],
                 ["run", str(path), "--out", str(tmp_path / "r"), "--no-recording"]):  # fmt: skip
        result = CliRunner().invoke(main, args)
        assert result.exit_code == 2, (args, result.output)
        assert "Traceback" not in result.output
        first = result.output.strip().splitlines()[0]
        assert first.startswith(f"error: {path}: initial.posture.LHipRoll = 2.5: "), first
        assert "[-0.4, 0.8] rad" in first and "locked_joints" not in first, first
    assert not (tmp_path / "r").exists()


def test_locked_joint_angle_error_on_the_nao_model_and_in_a_variant(tmp_path) -> None:
    # The reported bug: `naowbc run` built the reduced model, whose ModelError exited 1.
    if not (models_dir() / "nao_h25_v50.urdf").is_file():
        pytest.skip("models/nao_h25_v50.urdf not there yet")
    text = (scenarios_dir() / "emulated_balance.yaml").read_text()
    text = text.replace("variants:\n", "variants:\n  head: {initial: {posture: {HeadYaw: 2.5}}}\n")
    path = tmp_path / "emulated_balance.yaml"
    path.write_text(text)
    for args in (["validate", str(path)],
                 ["run", str(path), "--variant", "head", "--out", str(tmp_path / "r"),
                  "--no-recording"]):  # fmt: skip
        result = CliRunner().invoke(main, args)
        assert result.exit_code == 2, (args, result.output)
        assert "Traceback" not in result.output
        first = result.output.strip().splitlines()[0]
        assert first.startswith(f"error: {path}: "), first
        assert "initial.posture.HeadYaw = 2.5" in first, first
        assert "[-2.08567, 2.08567] rad" in first, first
    # validate names the variant the problem is in
    result = CliRunner().invoke(main, ["validate", str(path)])
    assert "variants.head: initial.posture.HeadYaw = 2.5" in result.output


def test_locked_joint_whose_default_angle_is_outside_its_limits(folder: Path) -> None:
    # No initial.posture entry: LWristYaw would be locked at 0 rad, outside [0.2, 1].
    (folder / "tiny.urdf").write_text(
        TINY_URDF.replace('lower="-1" upper="1"', 'lower="0.2" upper="1"')
    )
    result = validate(write(folder, GOOD))
    assert result.exit_code == 2, result.output
    first = result.output.strip().splitlines()[0]
    assert "controller.locked_joints[0] = 'LWristYaw'" in first, first
    assert "0.0 rad" in first and "[0.2, 1.0] rad" in first, first


def test_emulated_controller_dt_must_be_the_profile_cycle(tmp_path) -> None:
    # An emulated NAO takes one command per low-level cycle: NAO6 (v6) is 12 ms, V4 10 ms.
    if not (models_dir() / "nao_h25_v50.urdf").is_file():
        pytest.skip("models/nao_h25_v50.urdf not there yet")
    text = (scenarios_dir() / "emulated_balance.yaml").read_text()
    text = text.replace(
        "variants:\n",
        "variants:\n  six: {backend: {profile: v6}}\n"
        "  four: {backend: {profile: v4}, controller: {dt: 0.012}}\n",
    )
    path = tmp_path / "emulated_balance.yaml"
    path.write_text(text)
    result = validate(path)
    assert result.exit_code == 2, result.output
    assert f"error: {path}: variants.six: controller.dt = 0.01: the v6 cycle, 0.012 s" in (
        result.output
    )
    assert f"{path}: variants.four: controller.dt = 0.012: the v4 cycle, 0.01 s" in result.output


def test_the_runner_locks_joints_at_locked_angles() -> None:
    if not (models_dir() / "nao_h25_v50.urdf").is_file():
        pytest.skip("models/nao_h25_v50.urdf not there yet")
    from naowbc.experiment.runner import build_model

    built: dict[tuple, dict[str, float]] = {}
    for path in SHIPPED:
        loaded = load_scenario_file(path)
        for variant in (None, *loaded.variant_names):
            scn = loaded.resolve(variant)
            key = (scn.urdf_path, tuple(scn.locked_angles.items()))
            if key not in built:
                built[key] = dict(build_model(scn).locked_joints)
            assert built[key] == scn.locked_angles, (path.name, variant)


# ------------------------------------------------------------------ the task registry


class WaistSpec(TaskSpecBase):
    """A task type defined outside naowbc.scenario: one spec class, one registry line."""

    type: Literal["waist"] = "waist"
    kp: Gain = Field(description="stiffness, 1/s^2; a finite number >= 0")

    def build(self, scenario: Scenario) -> Task:
        cp = scenario.task_spec(CapturePointSpec)  # another task's keys, typed
        return PostureTask(self.kp, cp.k if cp is not None else 0.0)


@pytest.fixture
def waist_task():
    register_task(WaistSpec)  # the one registry line
    yield WaistSpec
    unregister_task(WaistSpec)


def test_a_registered_task_type_validates_and_builds(folder: Path, waist_task) -> None:
    from naowbc.experiment.runner import build_tasks

    text = replace_in_good("{type: cam, kd: 20.0}", "{type: waist, kp: 7.0}")
    scn = load_scenario(write(folder, text))
    assert [t.type for t in scn.controller.tasks][2] == "waist"
    assert isinstance(scn.controller.tasks[2], WaistSpec)
    assert scn.task_spec(WaistSpec) == WaistSpec(kp=7.0)
    tasks = build_tasks(scn)
    assert tasks[2] == PostureTask(7.0, 2.0)  # kd from the capture_point task's k
    assert [type(t) for t in tasks] == [ComHeightTask, CapturePointTask, PostureTask, PostureTask]
    assert "waist" in task_types()
    # The messages and the JSON schema derive from the registry too.
    bad = write(folder, replace_in_good("{type: cam, kd: 20.0}", "{type: waits, kp: 1.0}"))
    with pytest.raises(ScenarioError) as info:
        load_scenario_file(bad)
    assert info.value.allowed == (
        "a task type (did you mean 'waist'?): one of: com_height, capture_point, cam, "
        "foot_pose, posture, waist"
    )
    tasks_schema = scenario_json_schema()["$defs"]["ControllerSpec"]["properties"]["tasks"]
    assert tasks_schema["items"]["discriminator"]["mapping"]["waist"] == "#/$defs/WaistSpec"
    assert tasks_schema["description"].endswith("foot_pose, posture, waist")


def test_an_unregistered_task_type_is_unknown_again(folder: Path) -> None:
    register_task(WaistSpec)
    unregister_task(WaistSpec)
    assert "waist" not in task_types()
    text = replace_in_good("{type: cam, kd: 20.0}", "{type: waist, kp: 7.0}")
    with pytest.raises(ScenarioError) as info:
        load_scenario_file(write(folder, text))
    assert info.value.key_path == "controller.tasks[2].type"
    assert "waist" not in json.dumps(scenario_json_schema())


def test_each_built_in_spec_builds_its_task(folder: Path) -> None:
    from naowbc.control.tasks import FlywheelCamTask

    text = replace_in_good("{type: cam, kd: 20.0}", "{type: cam, kd: 5.0, mode: flywheel}")
    scn = load_scenario(write(folder, text))
    cam = scn.controller.tasks[2].build(scn)
    assert isinstance(cam, FlywheelCamTask)
    assert cam.k == scn.task_spec(CapturePointSpec).k == 2.0
    assert scn.task_spec(FootPoseSpec) is None


# ------------------------------------------------------- backend: real-robot settings

NEW_KEY_CASES = {
    # id: (old, new, the message after "error: FILE: ")
    "socket": (
        "ground_friction: 0.7}",
        "ground_friction: 0.7, socket: ''}",
        "backend.socket = '': a path of LoLA's UNIX socket (a non-empty string), e.g. /tmp/robocup",
    ),
    "url": (
        "ground_friction: 0.7}",
        "ground_friction: 0.7, url: 'tcp://nao.local'}",
        "backend.url = 'tcp://nao.local': a NAOqi address tcp://HOST:PORT (port 1-65535), "
        "e.g. tcp://127.0.0.1:9559",
    ),
    "accel_sign": (
        "ground_friction: 0.7}",
        "ground_friction: 0.7, accel_sign: 2}",
        "backend.accel_sign = 2: -1 or 1 (the factor on LoLA's raw accelerometer; B-Human "
        "negates it: -1)",
    ),
    "start_ramp_s": (
        "ground_friction: 0.7}",
        "ground_friction: 0.7, start_ramp_s: -1}",
        "backend.start_ramp_s = -1: a finite number >= 0 (s)",
    ),
    "stop_stiffness": (
        "ground_friction: 0.7}",
        "ground_friction: 0.7, stop_stiffness: 1.5}",
        "backend.stop_stiffness = 1.5: a finite number >= 0 and <= 1",
    ),
    "stop_ramp_s": (
        "ground_friction: 0.7}",
        "ground_friction: 0.7, stop_ramp_s: .nan}",
        "backend.stop_ramp_s = nan: a finite number >= 0 (s)",
    ),
    "watchdog_s": (
        "ground_friction: 0.7}",
        "ground_friction: 0.7, watchdog_s: 0}",
        "backend.watchdog_s = 0: a finite number > 0 (s)",
    ),
    "lola_profile": (
        "type: dart",
        "type: lola",
        "backend.profile = 'v5': one of: v6: the lola backend talks to a NAO6 through LoLA",
    ),
    "lola_cycle": (
        "type: dart",
        "type: lola, profile: v6",
        "controller.dt = 0.002: the v6 cycle, 0.012 s: a NAO takes one command per low-level cycle",
    ),
    "naoqi_profile": (
        "type: dart",
        "type: naoqi, profile: v6",
        "backend.profile = 'v6': one of: v4, v5: the naoqi backend talks to a NAO V4/V5 "
        "through the DCM (NAOqi)",
    ),
    "naoqi_cycle": (
        "type: dart",
        "type: naoqi, profile: v4",
        "controller.dt = 0.002: the v4 cycle, 0.01 s: a NAO takes one command per low-level cycle",
    ),
    "robot_overrides": (
        "dt: 0.002",
        "dt: 0.002\n  robot_overrides: {latency_cycles: -1}",
        "controller.robot_overrides.latency_cycles = -1: ",
    ),
}


@pytest.mark.parametrize("case", list(NEW_KEY_CASES), ids=list(NEW_KEY_CASES))
def test_backend_robot_keys_messages(folder: Path, case: str) -> None:
    old, new, message = NEW_KEY_CASES[case]
    path = write(folder, replace_in_good(old, new), name=f"{case}.yaml")
    result = validate(path)
    assert result.exit_code == 2, result.output
    first = result.output.strip().splitlines()[0]
    if message.endswith(": "):  # the profile's own words follow (naowbc.robot_description)
        assert first.startswith(f"error: {path}: {message}"), first
    else:
        assert first == f"error: {path}: {message}", first


def test_robot_overrides_error_is_the_profile_overrides_error(folder: Path) -> None:
    plant = "type: emulated, profile: v5, profile_overrides: {latency_cycles: -1}"
    text = replace_in_good("type: dart", plant).replace("dt: 0.002", "dt: 0.01")
    with pytest.raises(ScenarioError) as as_plant:
        load_scenario_file(write(folder, text, "plant.yaml"))
    text = replace_in_good("dt: 0.002", "dt: 0.002\n  robot_overrides: {latency_cycles: -1}")
    with pytest.raises(ScenarioError) as as_belief:
        load_scenario_file(write(folder, text, "belief.yaml"))
    assert as_plant.value.key_path == "backend.profile_overrides.latency_cycles"
    assert as_belief.value.key_path == "controller.robot_overrides.latency_cycles"
    assert (as_belief.value.value, as_belief.value.allowed) == (
        as_plant.value.value,
        as_plant.value.allowed,
    )


def test_backend_robot_keys_defaults_and_a_valid_lola_scenario(folder: Path) -> None:
    scn = load_scenario(write(folder, GOOD))
    b = scn.backend
    assert (b.socket, b.url, b.accel_sign) == ("/tmp/robocup", "tcp://127.0.0.1:9559", -1)
    assert (b.start_ramp_s, b.stop_stiffness, b.stop_ramp_s, b.watchdog_s) == (1.0, 0.0, 1.0, 0.1)
    assert scn.controller.robot_overrides == {}
    lola = replace_in_good("type: dart", "type: lola, profile: v6, accel_sign: 1")
    scn = load_scenario(write(folder, lola.replace("dt: 0.002", "dt: 0.012"), "lola.yaml"))
    assert (scn.backend.type, scn.backend.accel_sign) == ("lola", 1)
    naoqi = replace_in_good("type: dart", "type: naoqi, url: 'tcp://nao.local:9559'")
    scn = load_scenario(write(folder, naoqi.replace("dt: 0.002", "dt: 0.01"), "naoqi.yaml"))
    assert scn.backend.url == "tcp://nao.local:9559"
    text = replace_in_good("dt: 0.002", "dt: 0.002\n  robot_overrides: {latency_cycles: 2}")
    assert load_scenario(write(folder, text)).controller.robot_overrides == {"latency_cycles": 2}


# ------------------------------------------------------------------------------ CLI


def test_validate_ok_lists_variants_and_mixed_exit_code(folder: Path) -> None:
    good = write(folder, GOOD, name="good.yaml")
    result = validate(good)
    assert result.exit_code == 0, result.output
    assert result.output.strip() == f"ok  {good} (variants: cp, stiff)"
    bad = write(folder, replace_in_good("duration: 2.0", "duration: 0"), name="bad.yaml")
    result = validate(good, bad)
    assert result.exit_code == 2
    assert f"ok  {good}" in result.output and f"error: {bad}: duration = 0" in result.output


def test_schema_command_prints_json_schema() -> None:
    result = CliRunner().invoke(main, ["schema"])
    assert result.exit_code == 0
    schema = json.loads(result.output)
    assert "controller" in schema["properties"]
    assert "variants" in schema["properties"]
    assert schema == scenario_json_schema()
    task_schema = json.dumps(schema["$defs"]["ControllerSpec"])
    assert "capture_point" in task_schema or "CapturePointSpec" in task_schema


def test_unexpected_error_is_one_line_without_traceback_unless_debug() -> None:
    @main.command("boom-test")
    def boom() -> None:
        raise RuntimeError("kaboom\nsecond line")

    try:
        result = CliRunner().invoke(main, ["boom-test"])
        assert result.exit_code == 1
        assert "Traceback" not in result.output
        lines = result.output.strip().splitlines()
        assert len(lines) == 1 and "error: RuntimeError: kaboom" in lines[0]
        result = CliRunner().invoke(main, ["--debug", "boom-test"])
        assert result.exit_code == 1
        assert "Traceback" in result.output
    finally:
        main.commands.pop("boom-test")


def test_naowbc_error_exit_code_from_any_command() -> None:
    @main.command("bad-input-test")
    def bad_input() -> None:
        raise ScenarioError("f.yaml", "duration", -1, "a finite number > 0")

    try:
        result = CliRunner().invoke(main, ["bad-input-test"])
        assert result.exit_code == 2
        assert result.output.strip() == "error: f.yaml: duration = -1: a finite number > 0"
    finally:
        main.commands.pop("bad-input-test")
    assert isinstance(main, click.Group)


# ------------------------------------------------------------- shipped scenario files

SHIPPED = sorted(scenarios_dir().glob("*.yaml"))


@pytest.mark.parametrize("path", SHIPPED, ids=[p.name for p in SHIPPED])
def test_shipped_scenarios_validate(path: Path) -> None:
    if not (models_dir() / "nao_h25_v50.urdf").is_file():
        pytest.skip("models/nao_h25_v50.urdf not there yet")
    loaded = load_scenario_file(path)
    for variant in (None, *loaded.variant_names):
        scn = loaded.resolve(variant)
        assert isinstance(scn, Scenario)
        assert scn.variant == (variant or "base")


def test_balance_left_is_the_baseline() -> None:
    if not (models_dir() / "nao_h25_v50.urdf").is_file():
        pytest.skip("models/nao_h25_v50.urdf not there yet")
    scn = load_scenario(scenarios_dir() / "balance_left.yaml")
    assert scn.initial.support == "left"
    assert scn.duration == 10.0 and scn.pushes == ()
    assert [t.type for t in scn.controller.tasks] == [
        "com_height",
        "capture_point",
        "cam",
        "posture",
    ]
