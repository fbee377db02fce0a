"""Scenario regression: run a suite and compare its metrics with a committed baseline.

Scenario regression: run a suite, compare metrics with a committed baseline, with a
verdict that is the same on any CPU.

Why a plain "stored value ± tolerance" is not enough: a run that is pushed or falls is
chaotic. The BLAS kernel OpenBLAS picks for the CPU changes the last digits of every
``numpy.linalg`` call; a contact, or a joint held at its limit, turns those digits into
a different fall (on ideal actuators ``push_15N_20N:cp`` fell at 2.09–2.27 s, or not at
all within 3 s, depending on the kernel). So each entry is judged on two sets of metrics:

- ``pre_push.*``: the metrics over the window up to the end of the first push, before
  the trajectories of different kernels part (measured: within 1e-12). Round-off
  cannot move these beyond the tight default tolerance.
- the whole-run metrics, whose spread across kernels was measured by hand and stored in
  the baseline's ``spread`` section: a value passes when it lies within the tolerance of
  the stored value, or inside the measured range widened by ``margin`` × its width on
  each side (status and ``fell``: one of the values seen).

The baseline file (YAML)::

    suite:                       # scenario paths are relative to the baseline file
      - {scenario: ../scenarios/push_15N_20N.yaml, variant: cp, duration: 3.0}
    tolerances:                  # a metric moved when |new − old| > abs + rel·|old|
      default: {abs: 1.0e-4, rel: 0.02}
      fall_time_s: {abs: 0.02, rel: 0.0}
    spread:                      # written by `naowbc regress --spread RUN.json ...`
      kernels: [Haswell, SkylakeX, ...]
      margin: 1.0
      runs:
        "push_15N_20N:cp": {status: [fell, ok], fall_time_s: [2.094, 2.268], ...}
    results:
      "push_15n_20n:cp": {status: fell, fall_time_s: 2.23, pre_push.max_cp_error_m: ...}

NaN (null) matches NaN. Timing metrics (``tick_ms_*``, ``realtime_factor``) depend on the
machine and are not compared.
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TypeGuard, cast

import yaml

from naowbc.errors import ScenarioError
from naowbc.experiment import timeseries as tsc
from naowbc.experiment.metrics import METRIC_COLUMNS, compute_metrics
from naowbc.experiment.results import atomic_write_text
from naowbc.experiment.runner import RunOutcome, simulate
from naowbc.scenario import Scenario, load_scenario_file

EXACT = ("status", "fell")
NOT_COMPARED = ("scenario", "variant", "backend", "seed", "tick_ms_p50", "tick_ms_p99",
                "realtime_factor", "metrics_source")  # fmt: skip
DEFAULT_TOLERANCE = {"abs": 1e-4, "rel": 0.02}
PRE_PUSH = "pre_push."
# The measured range is widened by this many of its own widths on each side: a handful of
# kernels samples round-off's effect on a chaotic run, and a kernel not measured can land
# outside the range that the measured ones span.
DEFAULT_SPREAD_MARGIN = 1.0


@dataclass(frozen=True)
class SuiteEntry:
    """One run of the regression suite: a scenario file, its variant and duration."""

    scenario: str  # path as written in the baseline file
    variant: str | None = None
    duration: float | None = None

    def key(self, resolved: Scenario) -> str:
        """The entry's key in the baseline: ``<name>:<variant>``."""
        return f"{resolved.name}:{resolved.variant}"


@dataclass(frozen=True)
class Moved:
    """A metric that moved beyond what the baseline allows."""

    entry: str
    metric: str
    baseline: object
    new: object
    allowed: str


@dataclass(frozen=True, eq=False)
class RegressionReport:
    """The suite's results, the metrics that moved and the entries without a baseline."""

    results: dict[str, dict[str, object]]
    moved: tuple[Moved, ...]
    missing: tuple[str, ...]  # suite entries without a stored result

    @property
    def ok(self) -> bool:
        """Whether nothing moved and nothing is missing."""
        return not self.moved and not self.missing


def blas_kernel() -> str:
    """The OpenBLAS kernel numpy runs with (e.g. ``SkylakeX``), as threadpoolctl reports."""
    import numpy  # noqa: F401  (loads the BLAS that threadpoolctl inspects)
    from threadpoolctl import threadpool_info

    for info in threadpool_info():
        if info.get("user_api") == "blas":
            return str(info.get("architecture") or info.get("internal_api") or "unknown")
    return "unknown"


def _clean(value: object) -> object:
    if isinstance(value, float) and math.isnan(value):
        return None
    if hasattr(value, "item"):
        return value.item()
    return value


def load_baseline(path: Path) -> dict:
    """The baseline file's contents (a scenario error if missing or not YAML)."""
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
    spread = data.get("spread")
    if spread is not None and not (
        isinstance(spread, dict) and isinstance(spread.get("runs"), dict)
    ):
        raise ScenarioError(
            str(path), "spread", spread, "a mapping with kernels, margin and runs (per entry)"
        )
    return data


def pre_push_window_s(scenario: Scenario) -> float | None:
    """End of the first push: the window whose metrics round-off cannot move."""
    if not scenario.pushes:
        return None
    first = min(scenario.pushes, key=lambda p: p.start)
    return float(first.start + first.duration)


def _until(outcome: RunOutcome, end_s: float) -> RunOutcome:
    ts = outcome.timeseries
    fell = outcome.fall_time_s is not None and outcome.fall_time_s <= end_s
    return dataclasses.replace(
        outcome,
        timeseries=tsc.until(ts, end_s),
        status="fell" if fell else "ok",
        fall_time_s=outcome.fall_time_s if fell else None,
    )


def entry_metrics(outcome: RunOutcome) -> dict[str, object]:
    """The compared metrics of one run: the whole run's, and the pre-push window's."""
    metrics = compute_metrics(outcome)
    result = {k: _clean(metrics[k]) for k in METRIC_COLUMNS if k not in NOT_COMPARED}
    end_s = pre_push_window_s(outcome.scenario)
    if end_s is not None:
        window = compute_metrics(_until(outcome, end_s))
        result.update({PRE_PUSH + k: _clean(window[k]) for k in METRIC_COLUMNS
                       if k not in NOT_COMPARED and _clean(window[k]) is not None})  # fmt: skip
    return result


def _tolerance(metric: str, tolerances: dict) -> dict[str, float]:
    if metric.removeprefix(PRE_PUSH) in EXACT:
        return {"abs": 0.0, "rel": 0.0}
    return tolerances.get(metric.removeprefix(PRE_PUSH), tolerances["default"])


def _within(old: object, new: object, tol: dict[str, float]) -> bool:
    if old is None or new is None:
        return old is None and new is None
    if isinstance(old, bool) or isinstance(new, bool) or isinstance(old, str):
        return old == new
    old_f, new_f = float(cast(float, old)), float(cast(float, new))  # numbers by now
    return abs(new_f - old_f) <= tol["abs"] + tol["rel"] * abs(old_f)


def _is_number(value: object) -> TypeGuard[int | float]:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _split(seen: list) -> tuple[list[float], list[object]]:
    """The values seen across kernels: (numbers, labels: statuses, flags, null)."""
    return [float(v) for v in seen if _is_number(v)], [v for v in seen if not _is_number(v)]


def _in_spread(new: object, seen: list, margin: float) -> bool:
    """Whether ``new`` is within the kernel spread.

    ``new`` is one of the labels seen across kernels, or a number inside their range
    widened by ``margin`` × its width on each side.
    """
    numbers, labels = _split(seen)
    if not _is_number(new):
        return new in labels
    if not numbers:
        return False
    lo, hi = min(numbers), max(numbers)
    width = hi - lo
    return lo - margin * width <= float(new) <= hi + margin * width


def _allowed_text(tol: dict[str, float], seen: list | None, margin: float) -> str:
    if tol["abs"] == 0.0 and tol["rel"] == 0.0:
        text = "equal"
    else:
        text = f"±({tol['abs']:g} + {tol['rel']:g}·|old|)"
    if seen:
        numbers, labels = _split(seen)
        parts = sorted({str(v) for v in labels})
        if numbers:
            lo, hi = min(numbers), max(numbers)
            w = margin * (hi - lo)
            parts.append(f"[{lo - w:.4g}, {hi + w:.4g}]")
        text += " or across kernels " + " | ".join(parts)
    return text


def compare(
    key: str, result: dict[str, object], old: dict, tolerances: dict, spread: dict
) -> list[Moved]:
    """The metrics of ``result`` that moved.

    The metrics of ``result`` that moved beyond both the tolerance around the stored
    value and the kernel spread.
    """
    seen_by_metric = (spread.get("runs") or {}).get(key) or {}
    margin = float(spread.get("margin", DEFAULT_SPREAD_MARGIN))
    moved = []
    for metric, new in result.items():
        before = old.get(metric)
        tol = _tolerance(metric, tolerances)
        # the pre-push window is not chaotic: held to the tolerance alone
        seen = None if metric.startswith(PRE_PUSH) else seen_by_metric.get(metric)
        if _within(before, new, tol) or (seen is not None and _in_spread(new, seen, margin)):
            continue
        moved.append(Moved(key, metric, before, new, _allowed_text(tol, seen, margin)))
    return moved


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
    spread = data.get("spread") or {}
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
        results[key] = entry_metrics(simulate(resolved))
        if key not in stored:
            missing.append(key)
            continue
        moved.extend(compare(key, results[key], stored[key], tolerances, spread))
    return data, RegressionReport(results, tuple(moved), tuple(missing))


HEADER = """\
# naowbc regression baseline: the suite, per-metric tolerances, the spread of every metric
# across OpenBLAS kernels (measured by hand) and the stored results.
# Rewrite the results:  naowbc regress --baseline <this file> --update
# Re-measure the spread (one command per kernel, the variable set by hand, never in CI):
#   for k in Haswell SkylakeX Prescott Sandybridge Nehalem; do
#     OPENBLAS_CORETYPE=$k naowbc regress --baseline <this file> --save-run /tmp/$k.json; done
#   naowbc regress --baseline <this file> --spread /tmp/*.json
"""


def _write(path: Path, data: dict) -> None:
    out = {k: data[k] for k in ("suite", "tolerances", "spread", "results") if data.get(k)}
    atomic_write_text(path, HEADER + yaml.safe_dump(out, sort_keys=False, width=100))


def write_baseline(path: Path, data: dict, results: dict[str, dict[str, object]]) -> list[str]:
    """Store ``results`` and return the keys whose spread was dropped.

    Store ``results``; drop the spread of every entry whose new result it would not
    admit (it was measured on other code) and return those entries' keys.
    """
    merged = {**(data.get("results") or {}), **results}
    spread = data.get("spread") or {}
    margin = float(spread.get("margin", DEFAULT_SPREAD_MARGIN))
    runs = dict(spread.get("runs") or {})
    stale = []
    for key, result in results.items():
        seen = runs.get(key)
        if seen is None:
            continue
        if any(m in seen and not _in_spread(v, seen[m], margin) for m, v in result.items()):
            stale.append(key)
            del runs[key]
    if spread:
        spread = {**spread, "runs": runs}
    _write(path, {**data, "results": merged, "spread": spread})
    return stale


def save_run(path: Path, results: dict[str, dict[str, object]]) -> None:
    """One kernel's results, for :func:`write_spread`."""
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(path, json.dumps({"kernel": blas_kernel(), "results": results}, indent=1))


def write_spread(path: Path, data: dict, run_files: Sequence[Path]) -> dict:
    """The ``spread`` section from runs saved under different kernels.

    The ``spread`` section from runs saved under different kernels: per entry and metric,
    the sorted distinct values seen for status and flags, [min, max] for numbers (with
    null added when some kernel had none).
    """
    runs = []
    for f in run_files:
        try:
            runs.append(json.loads(Path(f).read_text()))
        except (OSError, json.JSONDecodeError) as exc:
            raise ScenarioError(str(f), "", None, f"a file written by --save-run ({exc})") from None
    kernels = [r.get("kernel", "unknown") for r in runs]
    if len(set(kernels)) < 2:
        raise ScenarioError(
            ", ".join(map(str, run_files)), "kernel", kernels,
            "runs saved under at least two different OpenBLAS kernels",
        )  # fmt: skip
    spread_runs: dict[str, dict[str, list]] = {}
    for key in sorted(set().union(*(r["results"] for r in runs))):
        per_metric: dict[str, list] = {}
        values = [r["results"][key] for r in runs if key in r["results"]]
        for metric in values[0]:
            seen = [v.get(metric) for v in values]
            numbers, labels = _split(seen)
            ends = [min(numbers), max(numbers)] if numbers else []
            per_metric[metric] = sorted(set(labels), key=str) + ends
        spread_runs[key] = per_metric
    spread = {
        "kernels": kernels,
        "margin": float((data.get("spread") or {}).get("margin", DEFAULT_SPREAD_MARGIN)),
        "runs": spread_runs,
    }
    _write(path, {**data, "spread": spread})
    return spread
