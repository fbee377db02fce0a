"""Balance-region maps: per variant and push direction, the largest push the robot stands.

The push is the scenario's first push with its force turned about the vertical to point at
``direction_deg`` (world frame, 0 = +x forward, 90 = +y left) and scaled to ``force_n``;
its body, point, start and duration stay. In each direction a :class:`Bisection` grows the
force from the scenario's own magnitude until the robot falls, then halves the bracket
[largest survived, smallest fallen] to the tolerance. It assumes that a robot standing
a push stands every smaller one in that direction (the bracket is where that held).

Every run is stored as one JSON line in ``runs.jsonl`` (appended when it finishes), keyed by
the SHA-256 of the run's resolved scenario, so a rerun of the same map (or an overlapping
one: more directions, a finer tolerance, more variants) reuses what is there.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from naowbc.errors import ScenarioError
from naowbc.experiment import timeseries as tsc
from naowbc.experiment.engines import Engine
from naowbc.experiment.results import Manifest, atomic_write_text
from naowbc.experiment.runner import simulate
from naowbc.scenario import Scenario, ScenarioFile

GROWTH = 1.5  # force factor per step while no fall has been seen
MAP_COLUMNS = ("variant", "direction_deg", "max_force_n", "min_fall_force_n", "runs")


@dataclass
class Bisection:
    """The largest force survived in one direction, to ``tolerance_n``.

    Starts at ``start_n``; while nothing has fallen, grows by :data:`GROWTH` up to
    ``max_n`` (a robot that stands ``max_n`` is reported as such, with no fall force);
    then bisects [survived_n, fell_n]. A zero push is taken as survived without a run.
    """

    start_n: float
    tolerance_n: float
    max_n: float
    survived_n: float = 0.0
    fell_n: float | None = None
    runs: int = 0

    def next_force(self) -> float | None:
        """The force to run next, or None when the search is done."""
        if self.fell_n is None:
            if self.runs and self.survived_n >= self.max_n:
                return None
            return min(self.start_n if not self.runs else self.survived_n * GROWTH, self.max_n)
        if self.fell_n - self.survived_n <= self.tolerance_n:
            return None
        return 0.5 * (self.survived_n + self.fell_n)

    def record(self, force_n: float, fell: bool) -> None:
        """Record a run at ``force_n`` (N) and whether the robot fell."""
        self.runs += 1
        if fell:
            self.fell_n = force_n if self.fell_n is None else min(self.fell_n, force_n)
        else:
            self.survived_n = max(self.survived_n, force_n)


def directions_deg(n: int) -> tuple[float, ...]:
    """``n`` directions evenly around the vertical, from 0° (forward)."""
    return tuple(360.0 * i / n for i in range(n))


def pushed_scenario(scenario: Scenario, direction_deg: float, force_n: float) -> Scenario:
    """``scenario`` with its first push turned to ``direction_deg`` and scaled to ``force_n``.

    ``scenario`` with its first push turned about z to ``direction_deg`` (its
    horizontal part; a vertical part keeps its share) and scaled to ``force_n``.
    """
    first = scenario.pushes[0]
    f = np.asarray(first.force, dtype=float)
    turn = math.radians(direction_deg) - math.atan2(f[1], f[0])
    c, s = math.cos(turn), math.sin(turn)
    unit = np.array([c * f[0] - s * f[1], s * f[0] + c * f[1], f[2]]) / np.linalg.norm(f)
    force = tuple(float(x) for x in force_n * unit)
    pushes = (first.model_copy(update={"force": force}), *scenario.pushes[1:])
    return scenario.model_copy(update={"pushes": pushes})


def run_key(scenario: Scenario) -> str:
    """The key of a run in the store: the SHA-256 of the resolved scenario's YAML."""
    return hashlib.sha256(scenario.to_yaml().encode()).hexdigest()


def run_push(scenario: Scenario) -> dict:
    """One run, without recording: its compact record (the worker's job)."""
    outcome = simulate(scenario)
    ts = outcome.timeseries
    until = tsc.until(ts, outcome.fall_time_s)
    return {
        "status": outcome.status,
        "fall_time_s": outcome.fall_time_s,
        "fall_reason": outcome.fall_reason,
        "max_torso_tilt_deg": float(until[tsc.TORSO_TILT.name].max()) if len(until) else None,
        "simulated_s": outcome.simulated_s,
        "wall_time_s": outcome.wall_time_s,
    }


class RunStore:
    """``runs.jsonl``: one record per finished run, appended and synced as it arrives."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.records: dict[str, dict] = {}
        if path.exists():
            for line in path.read_text().splitlines():
                try:
                    record = json.loads(line)
                except json.JSONDecodeError:  # a line cut by a crash mid-write
                    continue
                self.records[record["key"]] = record

    def add(self, record: dict) -> None:
        """Append ``record`` to the store's file (flushed to disk)."""
        self.records[record["key"]] = record
        with open(self.path, "a") as f:
            f.write(json.dumps(record) + "\n")
            f.flush()
            os.fsync(f.fileno())


@dataclass(frozen=True)
class MapSpec:
    """What to map: variants of one scenario file, directions, bisection settings."""

    variants: tuple[str, ...]
    directions: int
    tolerance_n: float
    max_force_n: float
    seed: int | None = None
    duration: float | None = None


@dataclass
class MapProgress:
    """Counts for a progress display, updated as runs finish."""

    searches: int
    searches_done: int = 0
    runs_new: int = 0
    runs_reused: int = 0
    running: int = 0


@dataclass(frozen=True, eq=False)
class BalanceMap:
    """A balance map: the table of max forces, the progress counts and the polygon areas (N²)."""

    table: pd.DataFrame  # MAP_COLUMNS
    progress: MapProgress
    interrupted: bool
    areas_n2: dict[str, float] = field(default_factory=dict)


def region_area_n2(forces_n: Sequence[float]) -> float:
    """Area (N²) of the polygon through the max forces.

    Area (N²) of the polygon through the max forces at evenly spaced directions:
    ½ Σ r_i r_{i+1} sin(2π/n).
    """
    r = np.asarray(forces_n, dtype=float)
    if len(r) < 3:
        return float("nan")
    return float(0.5 * np.sin(2 * np.pi / len(r)) * np.sum(r * np.roll(r, -1)))


def resolve_for_map(loaded: ScenarioFile, spec: MapSpec) -> dict[str, Scenario]:
    """The scenario of each variant of ``spec``, checked to have a push to scale."""
    scenarios = {v: loaded.resolve(v, seed=spec.seed, duration=spec.duration)
                 for v in spec.variants}  # fmt: skip
    for variant, sc in scenarios.items():
        if not sc.pushes:
            raise ScenarioError(loaded.file, "pushes", [], f"at least one push (variant {variant}"
                                "): the map turns and scales the first push")  # fmt: skip
        if not np.linalg.norm(sc.pushes[0].force) > 0.0:
            allowed = "a non-zero force: its magnitude is where the search starts"
            raise ScenarioError(loaded.file, "pushes[0].force", list(sc.pushes[0].force), allowed)
    return scenarios


def build_map(
    scenarios: dict[str, Scenario],
    spec: MapSpec,
    engine: Engine,
    store: RunStore,
    on_update: Callable[[MapProgress], None] | None = None,
) -> BalanceMap:
    """Bisect every (variant, direction) at once.

    Bisect every (variant, direction) at once, as many runs in flight as the engine has
    workers; finished runs are stored as they arrive. Ctrl-C stops submitting, keeps
    what finished and returns the partial map (``interrupted``).
    """
    dirs = directions_deg(spec.directions)
    searches = {
        (v, d): Bisection(
            float(np.linalg.norm(sc.pushes[0].force)), spec.tolerance_n, spec.max_force_n
        )  # fmt: skip
        for v, sc in scenarios.items()
        for d in dirs
    }
    progress = MapProgress(len(searches))
    in_flight: dict[object, tuple[tuple[str, float], float, str]] = {}
    notify = on_update or (lambda p: None)

    def advance(search_key: tuple[str, float]) -> None:
        """Feed stored results to one search until it needs a new run, then submit it."""
        variant, direction = search_key
        search = searches[search_key]
        while (force := search.next_force()) is not None:
            sc = pushed_scenario(scenarios[variant], direction, force)
            key = run_key(sc)
            record = store.records.get(key)
            if record is None:
                handle = engine.submit(run_push, sc)
                in_flight[handle] = (search_key, force, key)
                return
            search.record(force, record["status"] != "ok")
            progress.runs_reused += 1
        progress.searches_done += 1

    interrupted = False
    try:
        for search_key in searches:
            advance(search_key)
            progress.running = len(in_flight)
            notify(progress)
            while len(in_flight) >= engine.workers:  # keep the workers busy, no more
                _finish_one(engine, in_flight, searches, store, progress, advance)
                notify(progress)
        while in_flight:
            _finish_one(engine, in_flight, searches, store, progress, advance)
            notify(progress)
    except KeyboardInterrupt:
        interrupted = True
    table = _table(searches)
    areas = {v: region_area_n2(table[table.variant == v].max_force_n) for v in scenarios}
    return BalanceMap(table, progress, interrupted, areas)


def _finish_one(
    engine: Engine,
    in_flight: dict[object, tuple[tuple[str, float], float, str]],
    searches: dict[tuple[str, float], Bisection],
    store: RunStore,
    progress: MapProgress,
    advance: Callable[[tuple[str, float]], None],
) -> None:
    handle, result = engine.next_done()
    search_key, force, key = in_flight.pop(handle)
    if result["status"] == "interrupted":  # Ctrl-C reached the worker first
        raise KeyboardInterrupt
    variant, direction = search_key
    store.add({"key": key, "variant": variant, "direction_deg": direction, "force_n": force,
               **result})  # fmt: skip
    searches[search_key].record(force, result["status"] != "ok")
    progress.runs_new += 1
    advance(search_key)
    progress.running = len(in_flight)


def _table(searches: dict) -> pd.DataFrame:
    """The map's table: one row per (variant, direction).

    One row per (variant, direction), in the searches' order (variants as given,
    directions ascending).
    """
    rows = [
        (v, d, s.survived_n, np.nan if s.fell_n is None else s.fell_n, s.runs)
        for (v, d), s in searches.items()
    ]
    return pd.DataFrame(rows, columns=list(MAP_COLUMNS))


def make_map(
    loaded: ScenarioFile,
    spec: MapSpec,
    folder: Path,
    engine: Engine,
    on_update: Callable[[MapProgress], None] | None = None,
) -> tuple[BalanceMap, dict[str, Path]]:
    """Write the map of ``spec`` into ``folder``.

    The map of ``spec`` into ``folder``: runs.jsonl (as runs finish), then map.csv,
    map.png and manifest.json (``running`` at the start, ``ok`` or ``interrupted`` at the
    end). Check the scenarios first with :func:`resolve_for_map` to fail before starting
    an engine.
    """
    from naowbc.experiment.map_plot import balance_map_figure

    scenarios = resolve_for_map(loaded, spec)
    first = next(iter(scenarios.values()))
    push = first.pushes[0]
    folder.mkdir(parents=True, exist_ok=True)
    manifest = Manifest(folder, first.name, "+".join(spec.variants), first.seed)
    started = time.perf_counter()
    result = build_map(scenarios, spec, engine, RunStore(folder / "runs.jsonl"), on_update)
    files = {
        "csv": atomic_write_text(folder / "map.csv", result.table.to_csv(index=False)),
        "png": balance_map_figure(result.table, first, folder / "map.png"),
        "manifest": folder / "manifest.json",
        "runs": folder / "runs.jsonl",
    }
    manifest.finish(
        "interrupted" if result.interrupted else "ok",
        scenario_file=loaded.file,
        variants=list(spec.variants),
        directions=spec.directions,
        tolerance_n=spec.tolerance_n,
        max_force_n=spec.max_force_n,
        duration_s=first.duration,
        push={"body": push.body, "start_s": push.start, "duration_s": push.duration,
              "point": None if push.point is None else list(push.point),
              "scenario_force_n": list(push.force)},
        region_area_n2=result.areas_n2,
        runs_new=result.progress.runs_new,
        runs_reused=result.progress.runs_reused,
        wall_time_s=time.perf_counter() - started,
        **engine.info,
    )  # fmt: skip
    return result, files
