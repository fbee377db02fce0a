"""One run end to end: a run folder, the simulation, and every result file in it."""

from __future__ import annotations

import dataclasses
import io
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from naowbc.experiment.metrics import compute_metrics, metrics_frame
from naowbc.experiment.results import Manifest, atomic_write_bytes, atomic_write_text, new_run_dir
from naowbc.experiment.runner import RunOutcome, simulate
from naowbc.safety import SafetyEvent
from naowbc.scenario import Scenario


@dataclass(frozen=True, eq=False)
class RunResult:
    """A run's folder, its metrics and its outcome."""

    folder: Path
    metrics: dict[str, object]
    outcome: RunOutcome


def run_scenario(
    scenario: Scenario,
    out_root: Path = Path("results"),
    *,
    recording: bool = True,
    progress: Callable[[float], None] | None = None,
    on_event: Callable[[SafetyEvent], None] | None = None,
) -> RunResult:
    """Run ``scenario`` and write its run folder (docs/design.md §3).

    A run that ends on a robot fault is written as any other, up to the fault, with status
    ``robot_fault`` in ``metrics.csv`` and ``manifest.json`` (the caller exits 4).
    """
    folder = new_run_dir(out_root, scenario.name, scenario.variant)
    manifest = Manifest(folder, scenario.name, scenario.variant, scenario.seed)
    atomic_write_text(folder / "scenario.yaml", scenario.to_yaml())
    outcome = simulate(scenario, progress=progress, on_event=on_event)
    metrics = compute_metrics(outcome)
    buf = io.BytesIO()
    outcome.timeseries.to_parquet(buf, index=False)
    atomic_write_bytes(folder / "timeseries.parquet", buf.getvalue())
    atomic_write_text(folder / "metrics.csv", metrics_frame(metrics).to_csv(index=False))
    if recording:
        from naowbc.experiment.recording import write_recording

        write_recording(
            folder / "recording.rrd",
            outcome.timeseries,
            scenario.urdf_path,
            scenario_name=scenario.name,
            variant=scenario.variant,
            locked_positions=scenario.locked_angles,
            metrics_source=outcome.metrics_source,
        )
    manifest.finish(
        outcome.status,
        fall_time_s=outcome.fall_time_s,
        fall_reason=outcome.fall_reason,
        divergence=outcome.divergence,
        fault=outcome.fault,
        safety_events=[dataclasses.asdict(e) for e in outcome.safety_events],
        metrics_source=outcome.metrics_source,
        simulated_s=outcome.simulated_s,
        wall_time_s=outcome.wall_time_s,
    )
    return RunResult(folder, metrics, outcome)
