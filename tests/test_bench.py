"""``naowbc bench`` runs and reports every component it promises.

``naowbc bench`` runs and reports every component it promises (no timing is asserted:
speed is measured by the benchmark, not by tests).
"""

from __future__ import annotations

import json
import math

from click.testing import CliRunner

from naowbc.bench import (
    COMPONENTS,
    LOOP_COMPONENTS,
    RATIO_KEYS,
    RTF_RUNS,
    SIMULATION_COMPONENTS,
)
from naowbc.cli import main


def test_bench_reports_every_component_and_the_realtime_factors():
    result = CliRunner().invoke(main, ["bench", "--repeats", "40", "--json"])
    assert result.exit_code == 0, result.output
    figures = json.loads(result.output.strip().splitlines()[-1])
    keys = [f"{c}_{case}_us_{p}" for c in COMPONENTS for case in ("single", "double")
            for p in ("p50", "p99")]  # fmt: skip
    keys += [f"{c}_{case}_us_{p}" for c in LOOP_COMPONENTS for case in ("frozen", "full")
             for p in ("p50", "p99")]  # fmt: skip
    keys += [f"{c}_us_{p}" for c in SIMULATION_COMPONENTS for p in ("p50", "p99")]
    keys += [f"realtime_factor_{label}" for label, *_ in RTF_RUNS]
    keys += list(RATIO_KEYS)
    for key in keys:
        assert math.isfinite(figures[key]) and figures[key] > 0.0, key
