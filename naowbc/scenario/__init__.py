"""Scenario files: YAML -> frozen, typed, validated values (docs/design.md §2).

One concern per module:

- :mod:`~naowbc.scenario.fields` — field types and validators, the validation context
  (the robot model's joint and link names, read with :mod:`naowbc.urdf`);
- :mod:`~naowbc.scenario.tasks` — the task specs and the task registry: each spec builds
  its control task (``spec.build(scenario)``);
- :mod:`~naowbc.scenario.backend` — the ``backend`` mapping and the robot-cycle checks;
- :mod:`~naowbc.scenario.schema` — the controller, initial state, pushes, ball, kick and
  :class:`Scenario`;
- :mod:`~naowbc.scenario.yaml_io` — YAML reading and writing;
- :mod:`~naowbc.scenario.messages` — pydantic errors -> :class:`naowbc.errors.ScenarioError`;
- :mod:`~naowbc.scenario.load` — files, variants, merging, command-line overrides;
- :mod:`~naowbc.scenario.json_schema` — the JSON Schema (``naowbc schema``).

Layering (docs/design.md §7): above the control core and the backends' profiles (the task
specs build control tasks; the controller's vocabularies and the NAO profiles are theirs),
below the experiment layer.
"""

from naowbc.scenario.backend import BackendSpec, PlantErrorSpec
from naowbc.scenario.fields import (
    BASE_VARIANT,
    DEFAULT_MODEL,
    NAME_PATTERN,
    resolve_model_path,
    scenario_context,
)
from naowbc.scenario.json_schema import scenario_json_schema
from naowbc.scenario.load import ScenarioFile, load_scenario, load_scenario_file, merge_overrides
from naowbc.scenario.messages import MISSING, ScenarioErrorList
from naowbc.scenario.schema import (
    DEFAULT_LOCKED_JOINTS,
    BallSpec,
    ControllerSpec,
    InitialSpec,
    KickSpec,
    OneFootSpec,
    PushSpec,
    Scenario,
    VirtualModelSpec,
)
from naowbc.scenario.tasks import (
    TASK_SPECS,
    CamSpec,
    CapturePointSpec,
    ComHeightSpec,
    FootPoseSpec,
    PostureSpec,
    TaskSpec,
    TaskSpecBase,
    register_task,
    task_spec_classes,
    task_types,
    unregister_task,
)
from naowbc.urdf import ModelNames, model_names

__all__ = [
    "BASE_VARIANT",
    "DEFAULT_LOCKED_JOINTS",
    "DEFAULT_MODEL",
    "MISSING",
    "NAME_PATTERN",
    "TASK_SPECS",
    "BackendSpec",
    "BallSpec",
    "CamSpec",
    "CapturePointSpec",
    "ComHeightSpec",
    "ControllerSpec",
    "FootPoseSpec",
    "InitialSpec",
    "KickSpec",
    "OneFootSpec",
    "ModelNames",
    "PlantErrorSpec",
    "PostureSpec",
    "PushSpec",
    "Scenario",
    "ScenarioErrorList",
    "ScenarioFile",
    "TaskSpec",
    "TaskSpecBase",
    "VirtualModelSpec",
    "load_scenario",
    "load_scenario_file",
    "merge_overrides",
    "model_names",
    "register_task",
    "resolve_model_path",
    "scenario_context",
    "scenario_json_schema",
    "task_spec_classes",
    "task_types",
    "unregister_task",
]
