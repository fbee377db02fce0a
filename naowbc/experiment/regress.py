"""Scenario regression: run a suite, compare metrics with a committed baseline.

The baseline file (YAML) holds the suite, the tolerances and the stored results::

    suite:                       # scenario paths are relative to the baseline file
      - {scenario: ../scenarios/balance_left.yaml, duration: 3.0}
      - {scenario: ../scenarios/push_15N_20N.yaml, variant: cp}
    tolerances:                  # a metric moved when |new − old| > abs + rel·|old|
      default: {abs: 1.0e-4, rel: 0.02}
      fall_time_s: {abs: 0.01, rel: 0.0}
    results:
      "push_15N_20N:cp": {status: fell, fall_time_s: 1.76, ...}

``status`` and ``fell`` must match exactly; NaN (null) matches NaN. Timing metrics
(``tick_ms_*``, ``realtime_factor``) depend on the machine and are not compared.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import yaml

from naowbc.errors import ScenarioError
from naowbc.experiment.metrics import METRIC_COLUMNS, compute_metrics
from naowbc.experiment.results import atomic_write_text
from naowbc.experiment.runner import simulate
from naowbc.experiment.scenario import Scenario, load_scenario_file

EXACT = ("status", "fell")
NOT_COMPARED = ("scenario", "variant", "backend", "seed", "tick_ms_p50", "tick_ms_p99",
                "realtime_factor")  # fmt: skip
DEFAULT_TOLERANCE = {"abs": 1e-4, "rel": 0.02}


@dataclass(frozen=True)
class SuiteEntry:
    scenario: str  # path as written in the baseline file
    variant: str | None = None
    duration: float | None = None

    def key(self, resolved: Scenario) -> str:
        return f"{resolved.name}:{resolved.variant}"


@dataclass(frozen=True)
class Moved:
    entry: str
    metric: str
    baseline: object
    new: object
    allowed: str


@dataclass(frozen=True, eq=False)
class RegressionReport:
    results: dict[str, dict[str, object]]
    moved: tuple[Moved, ...]
    missing: tuple[str, ...]  # suite entries without a stored result

    @property
    def ok(self) -> bool:
        return not self.moved and not self.missing


def _clean(value: object) -> object:
    if isinstance(value, float) and math.isnan(value):
        return None
    if hasattr(value, "item"):
        return value.item()
    return value


def load_baseline(path: Path) -> dict:
    if not path.is_file():
        raise ScenarioError(str(path), "", None, "an existing baseline file")
    try:
        data = yaml.safe_load(path.read_text()) or {}
    except yaml.YAMLError as exc:
        raise ScenarioError(str(path), "", None, f"valid YAML ({exc})") from None
    suite = data.get("suite")
    if not isinstance(suite, list) or not suite:
        raise ScenarioError(
            str(path), "suite", suite, "a non-empty list of {scenario, variant?, duration?}"
        )
    for i, item in enumerate(suite):
        if (
            not isinstance(item, dict)
            or "scenario" not in item
            or set(item) - {"scenario", "variant", "duration"}
        ):
            raise ScenarioError(
                str(path),
                f"suite[{i}]",
                item,
                "a mapping with scenario and optional variant, duration",
            )
    return data


def _within(old: object, new: object, tol: dict[str, float]) -> bool:
    if old is None or new is None:
        return old is None and new is None
    if isinstance(old, bool) or isinstance(new, bool) or isinstance(old, str):
        return old == new
    return abs(float(new) - float(old)) <= tol["abs"] + tol["rel"] * abs(float(old))


def run_suite(
    baseline_path: Path,
    only: Sequence[str] = (),
    on_entry: Callable[[str], None] | None = None,
) -> tuple[dict, RegressionReport]:
    """Run the suite (or the entries whose scenario file name is in ``only``)."""
    data = load_baseline(baseline_path)
    base_dir = baseline_path.parent
    entries = [SuiteEntry(**item) for item in data["suite"]]
    if only:
        wanted = {Path(p).name for p in only}
        unknown = wanted - {Path(e.scenario).name for e in entries}
        if unknown:
            raise ScenarioError(
                str(baseline_path), "suite", sorted(unknown),
                "scenarios listed in the baseline's suite: "
                + ", ".join(sorted({Path(e.scenario).name for e in entries})),
            )  # fmt: skip
        entries = [e for e in entries if Path(e.scenario).name in wanted]
    tolerances = {**{"default": DEFAULT_TOLERANCE}, **(data.get("tolerances") or {})}
    stored = data.get("results") or {}
    results: dict[str, dict[str, object]] = {}
    moved: list[Moved] = []
    missing: list[str] = []
    for entry in entries:
        resolved = load_scenario_file(base_dir / entry.scenario).resolve(
            entry.variant, duration=entry.duration
        )
        key = entry.key(resolved)
        if on_entry:
            on_entry(key)
        metrics = compute_metrics(simulate(resolved))
        result = {k: _clean(metrics[k]) for k in METRIC_COLUMNS if k not in NOT_COMPARED}
        results[key] = result
        old = stored.get(key)
        if old is None:
            missing.append(key)
            continue
        for metric, new in result.items():
            before = old.get(metric)
            tol = (
                {"abs": 0.0, "rel": 0.0}
                if metric in EXACT
                else tolerances.get(metric, tolerances["default"])
            )
            if not _within(before, new, tol):
                allowed = (
                    "equal" if metric in EXACT else f"±({tol['abs']:g} + {tol['rel']:g}·|old|)"
                )
                moved.append(Moved(key, metric, before, new, allowed))
    return data, RegressionReport(results, tuple(moved), tuple(missing))


def write_baseline(path: Path, data: dict, results: dict[str, dict[str, object]]) -> None:
    merged = {**(data.get("results") or {}), **results}
    out = {"suite": data["suite"], "tolerances": data.get("tolerances") or {}, "results": merged}
    header = (
        "# naowbc regression baseline: the suite, per-metric tolerances and stored results.\n"
        "# Rewrite the results with: naowbc regress --baseline <this file> --update\n"
    )
    atomic_write_text(path, header + yaml.safe_dump(out, sort_keys=False, width=100))
