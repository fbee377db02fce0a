"""The JSON Schema of scenario files (``naowbc schema``, for editors' YAML completion)."""

from __future__ import annotations

import copy
from typing import Any

from naowbc.scenario.fields import BASE_VARIANT, NAME_PATTERN
from naowbc.scenario.schema import Scenario

_PARTIAL = ("BackendSpec", "ControllerSpec", "InitialSpec", "BallSpec")


def scenario_json_schema() -> dict[str, Any]:
    """JSON Schema (draft 2020-12) of the scenario file format, including ``variants``.

    A variant is a partial scenario: its mappings need no required keys (they merge into
    the base), but list items (tasks, pushes) are complete since lists replace.
    """
    schema = Scenario.model_json_schema(mode="validation")
    defs = schema.setdefault("$defs", {})
    for name in _PARTIAL:
        if name in defs:
            partial = copy.deepcopy(defs[name])
            partial.pop("required", None)
            partial["title"] = f"Partial{name}"
            defs[f"Partial{name}"] = partial

    def to_partial(node: Any) -> Any:
        if isinstance(node, dict):
            ref = node.get("$ref", "")
            name = ref.rsplit("/", 1)[-1]
            if name in _PARTIAL:
                return {**node, "$ref": f"#/$defs/Partial{name}"}
            return {k: to_partial(v) for k, v in node.items()}
        if isinstance(node, list):
            return [to_partial(v) for v in node]
        return node

    override_props = {k: to_partial(v) for k, v in schema["properties"].items() if k != "variant"}
    defs["Variant"] = {
        "title": "Variant",
        "description": "Partial scenario merged into the base: mappings merge key by key, "
        "lists and scalars replace.",
        "type": "object",
        "additionalProperties": False,
        "properties": override_props,
    }
    schema["properties"]["variants"] = {
        "title": "Variants",
        "description": "named overrides merged into the base (run one with --variant NAME)",
        "type": "object",
        "propertyNames": {"pattern": NAME_PATTERN, "not": {"const": BASE_VARIANT}},
        "additionalProperties": {"$ref": "#/$defs/Variant"},
        "default": {},
    }
    schema["title"] = "naowbc scenario"
    schema["description"] = (
        "A naowbc scenario file (see docs/design.md §2). Validate with: naowbc validate FILE"
    )
    return {"$schema": "https://json-schema.org/draft/2020-12/schema", **schema}
