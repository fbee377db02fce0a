"""The balance-region figure (matplotlib, Agg): a polar plot of the largest push stood.

Angle: the push direction in the world frame (0° forward, +x; 90° left, +y). Radius: force
in N. Per variant a closed curve through the largest survived force in each direction,
and a band up to the smallest fallen force (the bisection's bracket). The scenario's own
push is a black star.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import cast

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.projections.polar import PolarAxes

from naowbc.experiment.plots import _save
from naowbc.scenario import Scenario


def balance_map_figure(table: pd.DataFrame, scenario: Scenario, path: str | Path) -> Path:
    """Draw ``table`` (map.csv's columns) to ``path`` atomically; returns the path."""
    fig = Figure(figsize=(7.0, 7.0), layout="constrained")
    FigureCanvasAgg(fig)
    ax = cast(PolarAxes, fig.add_subplot(projection="polar"))
    for i, (variant, rows) in enumerate(table.groupby("variant", sort=False)):
        color = f"C{i}"
        theta = np.radians(np.append(rows.direction_deg, rows.direction_deg.iloc[0]))
        stood = np.append(rows.max_force_n, rows.max_force_n.iloc[0])
        fell = np.append(rows.min_fall_force_n, rows.min_fall_force_n.iloc[0])
        ax.plot(theta, stood, "o-", color=color, lw=1.8, ms=3.5, label=f"{variant} (stands)")
        ax.fill_between(theta, stood, np.where(np.isfinite(fell), fell, stood), color=color,
                        alpha=0.18, lw=0)  # fmt: skip
    push = scenario.pushes[0]
    fx, fy, _ = push.force
    ax.plot([math.atan2(fy, fx)], [math.hypot(fx, fy)], "k*", ms=12,
            label=f"scenario push ({math.hypot(fx, fy):.0f} N)")  # fmt: skip
    ax.set_theta_zero_location("N")  # forward (+x) up, left (+y) to the left: seen from above
    ax.set_theta_direction(1)
    ax.set_rlabel_position(200)
    ax.set_title(
        f"{scenario.name}: largest push stood, N ({push.body}, {push.duration:g} s at "
        f"t = {push.start:g} s)\nband: up to the smallest push that fell",
        fontsize=10,
    )
    ax.legend(loc="upper right", bbox_to_anchor=(1.12, 1.1), fontsize=8)
    return _save(fig, path)
