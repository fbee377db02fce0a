"""Scenario files: the base and its named variants, loaded, merged and validated.

A scenario file holds a *base* scenario and optional named ``variants`` (partial
overrides). :func:`load_scenario_file` reads the file and validates the base and every
variant; :meth:`ScenarioFile.resolve` merges one variant into the base, applies
command-line overrides and returns a :class:`naowbc.scenario.Scenario`.

Every problem is a :class:`naowbc.errors.ScenarioError` (:mod:`naowbc.scenario.messages`).
When a file has several problems the error's message lists them one per line (the first
line is complete on its own) and ``error.errors`` holds them all.
"""

from __future__ import annotations

import copy
import dataclasses
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from naowbc.errors import ScenarioError
from naowbc.scenario.fields import BASE_VARIANT, NAME_PATTERN, NAME_RE, scenario_context
from naowbc.scenario.messages import convert, raise_all
from naowbc.scenario.schema import Scenario
from naowbc.scenario.yaml_io import read_yaml

_BASE_KEY = "\0base"  # cache key of the base in ScenarioFile (no variant name collides)


def _validate(
    data: dict[str, Any], file: str, base_dir: Path, prefix: str = ""
) -> tuple[Scenario | None, list[ScenarioError]]:
    try:
        scenario = Scenario.model_validate(data, context=scenario_context(data, base_dir))
    except ValidationError as exc:
        return None, convert(exc, file, prefix)
    return scenario, []


# ------------------------------------------------------------------------ merge, files


def merge_overrides(base: Mapping[str, Any], override: Mapping[str, Any]) -> dict[str, Any]:
    """Merge rule for variants: mappings merge key by key, lists and scalars replace.

    Returns a new dict; neither input is modified.
    """
    out = copy.deepcopy(dict(base))
    for key, value in override.items():
        if isinstance(value, Mapping) and isinstance(out.get(key), Mapping):
            out[key] = merge_overrides(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def _error_key(e: ScenarioError) -> tuple[str, str, str]:
    return (e.key_path, repr(e.value), e.allowed)


@dataclasses.dataclass(frozen=True)
class ScenarioFile:
    """A loaded, validated scenario file: the base and its variants (raw mappings).

    ``base`` has no ``variants`` key; ``variants`` maps each variant name to its override
    mapping, in file order. Treat both as read-only.
    """

    path: Path
    base: dict[str, Any]
    variants: dict[str, dict[str, Any]]
    display: str = ""
    _resolved: dict[str, Scenario] = dataclasses.field(
        default_factory=dict, repr=False, compare=False
    )

    @property
    def variant_names(self) -> tuple[str, ...]:
        """The names of the file's variants."""
        return tuple(self.variants)

    @property
    def file(self) -> str:
        """The path as the user gave it (for messages)."""
        return self.display or str(self.path)

    def resolve(
        self,
        variant: str | None = None,
        *,
        seed: int | None = None,
        duration: float | None = None,
    ) -> Scenario:
        """The scenario for ``variant`` (None or 'base': the base), with overrides applied.

        Raises ScenarioError for an unknown variant or a bad override value.
        """
        if variant is None or variant == BASE_VARIANT:
            data = copy.deepcopy(self.base)
            if variant == BASE_VARIANT:
                data["variant"] = BASE_VARIANT
            key = _BASE_KEY
        elif variant in self.variants:
            data = self._merged(variant)
            key = variant
        else:
            names = ", ".join(self.variant_names)
            allowed = (
                f"one of this file's variants: {names} (or {BASE_VARIANT!r} for none)"
                if names
                else f"{BASE_VARIANT!r}: this file defines no variants"
            )
            raise ScenarioError(self.file, "variants", variant, allowed)
        if seed is None and duration is None and key in self._resolved:
            return self._resolved[key]
        if seed is not None:
            data["seed"] = seed
        if duration is not None:
            data["duration"] = duration
        scenario, errors = _validate(data, self.file, self.path.parent)
        for e in errors:
            if e.key_path in ("seed", "duration"):
                e.allowed += " (value from the command line)"
        raise_all(errors)
        assert scenario is not None
        return scenario

    def _merged(self, variant: str) -> dict[str, Any]:
        data = merge_overrides(self.base, self.variants[variant])
        data["variant"] = variant
        return data


def load_scenario_file(path: str | Path) -> ScenarioFile:
    """Read and validate a scenario file: the base and every variant.

    Raises ScenarioError (every problem found, the first one complete on its own).
    """
    file = str(path)
    path = Path(path)
    raw = read_yaml(path, file)
    base_dir = path.resolve().parent
    errors: list[ScenarioError] = []  # problems of the variants mapping itself

    raw_variants = raw.pop("variants", None)
    variants: dict[str, dict[str, Any]] = {}
    if raw_variants is None:
        pass
    elif not isinstance(raw_variants, dict):
        errors.append(
            ScenarioError(file, "variants", raw_variants, "a mapping: variant name -> overrides")
        )
    else:
        for name, override in raw_variants.items():
            if not isinstance(name, str) or not NAME_RE.match(name) or name == BASE_VARIANT:
                errors.append(
                    ScenarioError(
                        file,
                        f"variants.{name}" if isinstance(name, str) else "variants",
                        name,
                        "a variant name of lower-case letters, digits and _ + - "
                        f"(regex {NAME_PATTERN}), not {BASE_VARIANT!r}",
                    )
                )
            elif not isinstance(override, dict):
                errors.append(
                    ScenarioError(
                        file,
                        f"variants.{name}",
                        override,
                        "a mapping of overrides merged into the base, e.g. "
                        "{controller: {tasks: [...]}}",
                    )
                )
            elif "variants" in override:
                errors.append(
                    ScenarioError(
                        file,
                        f"variants.{name}.variants",
                        override["variants"],
                        "no nested variants: a variant overrides base keys only",
                    )
                )
            else:
                variants[name] = override

    scenario_file = ScenarioFile(path=path, base=raw, variants=variants, display=file)
    base, base_errors = _validate(copy.deepcopy(raw), file, base_dir)
    errors = base_errors + errors
    if base is not None:
        scenario_file._resolved[_BASE_KEY] = base
    known = {_error_key(e) for e in base_errors}
    for name in variants:
        scenario, variant_errors = _validate(
            scenario_file._merged(name), file, base_dir, prefix=f"variants.{name}: "
        )
        for e in variant_errors:
            # A problem of the base shows up in every variant: report it once.
            bare = ScenarioError(file, e.key_path.split(": ", 1)[1], e.value, e.allowed)
            if _error_key(bare) not in known:
                errors.append(e)
        if scenario is not None:
            scenario_file._resolved[name] = scenario
    raise_all(errors)
    return scenario_file


def load_scenario(
    path: str | Path,
    variant: str | None = None,
    *,
    seed: int | None = None,
    duration: float | None = None,
) -> Scenario:
    """Shortcut: ``load_scenario_file(path).resolve(variant, seed=..., duration=...)``."""
    return load_scenario_file(path).resolve(variant, seed=seed, duration=duration)
