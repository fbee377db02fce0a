"""``naowbc compare``: several runs side by side, a comparison table and a Fig. 4 plot."""

from __future__ import annotations

import datetime as dt
import secrets
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from naowbc.experiment.metrics import METRIC_COLUMNS, metrics_frame
from naowbc.experiment.results import atomic_write_text
from naowbc.experiment.run import RunResult, run_scenario
from naowbc.experiment.runner import RunOutcome
from naowbc.scenario import Scenario


@dataclass(frozen=True, eq=False)
class Comparison:
    """A comparison's folder, its runs, its metrics table and its plot."""

    folder: Path
    runs: tuple[RunResult, ...]
    table: pd.DataFrame  # one row per run, METRIC_COLUMNS
    plot: Path | None


def run_label(scenario: Scenario) -> str:
    """A run's label: the scenario name, with ``:variant`` unless it is the base."""
    return scenario.name if scenario.variant == "base" else f"{scenario.name}:{scenario.variant}"


def compare(
    scenarios: Sequence[Scenario],
    out_root: Path = Path("results"),
    *,
    recording: bool = True,
    plot: bool = True,
    on_run: Callable[[int, Scenario], Callable[[float], None] | None] | None = None,
) -> Comparison:
    """Run each scenario and write the comparison table and plot.

    Run each scenario; write ``comparison.csv`` and ``comparison.png`` into
    ``<out>/<first name>/compare-<time>-<id>/`` next to the individual run folders.
    """
    runs = []
    for i, sc in enumerate(scenarios):
        progress = on_run(i, sc) if on_run else None
        runs.append(run_scenario(sc, out_root, recording=recording, progress=progress))
    table = pd.concat([metrics_frame(r.metrics) for r in runs], ignore_index=True)
    table.insert(0, "run_folder", [str(r.folder) for r in runs])
    now = dt.datetime.now()
    folder = (
        Path(out_root) / scenarios[0].name / f"compare-{now:%Y%m%d-%H%M%S}-{secrets.token_hex(3)}"
    )
    folder.mkdir(parents=True)
    atomic_write_text(folder / "comparison.csv", table.to_csv(index=False))
    png = None
    if plot:
        from naowbc.experiment.plots import comparison_figure

        png = comparison_figure(
            [(_column_title(r.outcome), r.outcome.timeseries, r.outcome.fall_time_s) for r in runs],
            folder / "comparison.png",
        )
    return Comparison(folder, tuple(runs), table[["run_folder", *METRIC_COLUMNS]], png)


def _column_title(outcome: RunOutcome) -> str:
    """A run's label, and how it ended when it did not complete (a fall has its line)."""
    label = run_label(outcome.scenario)
    if outcome.status in ("diverged", "interrupted", "robot_fault"):
        return f"{label} ({outcome.status} at {outcome.simulated_s:.2f} s)"
    return label
