"""Scenario YAML: reading a file and writing a resolved scenario.

Scenario YAML: reading a file (YAML 1.2 floats, no duplicate keys, errors with line and
column) and writing a resolved scenario (block style, vectors in flow style).
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

from naowbc.errors import ScenarioError


class _Loader(yaml.SafeLoader):
    """SafeLoader that reads ``1e-3`` as a float (YAML 1.2) and rejects duplicate keys."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:
        if isinstance(node, yaml.MappingNode):
            seen: set[Any] = set()
            for key_node, _ in node.value:
                key = self.construct_object(key_node, deep=deep)
                try:
                    duplicate = key in seen
                except TypeError:
                    continue  # unhashable key: the base class reports it
                if duplicate and key != "<<":
                    raise yaml.constructor.ConstructorError(
                        "while constructing a mapping",
                        node.start_mark,
                        f"found duplicate key {key!r}",
                        key_node.start_mark,
                    )
                seen.add(key)
        return super().construct_mapping(node, deep=deep)


_Loader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag != "tag:yaml.org,2002:float"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(
        r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
        |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
        |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
        re.X,
    ),
    list("-+0123456789."),
)


class _Dumper(yaml.SafeDumper):
    """Block style, except short lists of scalars (vectors) in flow style."""


def _represent_list(dumper: yaml.SafeDumper, data: list) -> yaml.Node:
    flow = all(isinstance(x, (int, float, str, bool)) or x is None for x in data)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)


_Dumper.add_representer(list, _represent_list)


def read_yaml(path: Path, file: str) -> dict[str, Any]:
    """Read a scenario YAML file (``file``: its name for messages) into a mapping."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ScenarioError(
            file, "", str(path), "an existing scenario file (no such file)"
        ) from None
    except IsADirectoryError:
        raise ScenarioError(file, "", str(path), "a scenario file, not a folder") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError(file, "", str(path), f"a readable UTF-8 YAML file ({exc})") from None
    try:
        data = yaml.load(text, Loader=_Loader)  # a SafeLoader subclass: no arbitrary objects
    except yaml.MarkedYAMLError as exc:
        problem = ": ".join(str(p) for p in (exc.context, exc.problem) if p)
        lines = text.splitlines()

        def line_at(mark: Any) -> str:
            return lines[mark.line].strip() if mark and mark.line < len(lines) else ""

        mark = exc.problem_mark or exc.context_mark
        if not line_at(mark) and line_at(exc.context_mark):
            mark = exc.context_mark  # e.g. an unclosed bracket: show where it opened
        if mark is None:
            raise ScenarioError(file, "", None, f"valid YAML ({problem})") from None
        line = line_at(mark)
        raise ScenarioError(
            file,
            f"line {mark.line + 1}, column {mark.column + 1}",
            line,
            f"valid YAML ({problem})",
        ) from None
    except yaml.YAMLError as exc:
        raise ScenarioError(file, "", None, f"valid YAML ({exc})") from None
    if not isinstance(data, dict):
        raise ScenarioError(
            file, "", data, "a mapping of scenario keys (name, duration, controller, initial, ...)"
        )
    return data


def dump_yaml(data: Any) -> str:
    """``data`` (plain values) as YAML, as a resolved scenario file is written."""
    return yaml.dump(data, Dumper=_Dumper, sort_keys=False, allow_unicode=True, width=100)
