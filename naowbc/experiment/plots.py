"""Static figures of runs (matplotlib, Agg): the paper's Fig. 4 layout.

One column per run, three rows sharing their y-limits across columns:
(1) capture point x and y, actual (solid) vs target (dashed); (2) centroidal angular
momentum, its norm and components; (3) torso tilt from vertical. Push intervals are shaded,
a fall is a red vertical line with its time. No pyplot: each call builds its own
:class:`matplotlib.figure.Figure`, so it is safe in threads and needs no display.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from naowbc.experiment import timeseries as tsc
from naowbc.experiment.metrics import joint_tracking_error_rad, tilt_estimate_error_rad

__all__ = ["comparison_figure", "run_figure"]

Run = tuple[str, pd.DataFrame, float | None]

_X_COLOR, _Y_COLOR = "tab:blue", "tab:orange"
_CAM_COLORS = {"x": "tab:red", "y": "tab:green", "z": "tab:blue"}


def _time(ts: pd.DataFrame) -> np.ndarray:
    t = tsc.numeric(ts, tsc.TIME.name)
    return t if t is not None else np.arange(len(ts), dtype=float) * 1e-3


def _push_spans(ts: pd.DataFrame, t: np.ndarray) -> list[tuple[float, float]]:
    columns = [tsc.numeric(ts, c) for c in tsc.PUSH.columns]
    forces = [np.nan_to_num(f) for f in columns if f is not None]
    if not forces or len(t) == 0:
        return []
    active = np.any(np.column_stack(forces) != 0.0, axis=1)
    edges = np.flatnonzero(np.diff(np.concatenate([[0], active.astype(np.int8), [0]])))
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    return [(t[a], t[b - 1] + dt) for a, b in zip(edges[::2], edges[1::2], strict=True)]


def _draw_cp(ax: Axes, ts: pd.DataFrame, t: np.ndarray, fall_time_s: float | None = None) -> None:
    for a, color in (("x", _X_COLOR), ("y", _Y_COLOR)):
        actual, target = tsc.numeric(ts, tsc.CP[a]), tsc.numeric(ts, tsc.CP_TARGET[a])
        if actual is not None:
            ax.plot(t, actual, color=color, lw=1.4, label=f"CP {a}")
        if target is not None:
            ax.plot(t, target, color=color, lw=1.0, ls="--", label=f"target {a}")
    ax.set_ylabel(tsc.CP.label("capture point"))


def _draw_cam(ax: Axes, ts: pd.DataFrame, t: np.ndarray, fall_time_s: float | None = None) -> None:
    comps = {a: tsc.numeric(ts, tsc.CAM[a]) for a in tsc.CAM.components}
    present = {a: c for a, c in comps.items() if c is not None}
    for a, c in present.items():
        ax.plot(t, c, color=_CAM_COLORS[a], lw=0.9, alpha=0.8, label=f"CAM {a}")
    if present:
        norm = np.linalg.norm(np.column_stack(list(present.values())), axis=1)
        ax.plot(t, norm, color="black", lw=1.6, label="|CAM|")
    ax.set_ylabel(tsc.CAM.label("CAM"))


def _draw_tilt(ax: Axes, ts: pd.DataFrame, t: np.ndarray, fall_time_s: float | None = None) -> None:
    tilt = tsc.numeric(ts, tsc.TORSO_TILT.name)
    if tilt is not None:
        ax.plot(t, tilt, color="tab:purple", lw=1.4, label="torso tilt")
    ax.set_ylabel(tsc.TORSO_TILT.label("torso tilt"))
    ax.set_xlabel(tsc.TIME.label("time"))


def _until_fall(t: np.ndarray, y: np.ndarray, fall_time_s: float | None) -> np.ndarray:
    """``y`` with the samples after a fall masked.

    ``y`` with the samples after a fall masked (the metrics stop there too; a fallen
    robot's estimate errors wrap around and would flatten the plot).
    """
    if fall_time_s is None or not np.isfinite(fall_time_s):
        return y
    return np.where(t <= fall_time_s, y, np.nan)


def _draw_estimation(
    ax: Axes, ts: pd.DataFrame, t: np.ndarray, fall_time_s: float | None = None
) -> None:
    """Plot the tilt estimate's error until a fall.

    Position-controlled runs: the tilt estimate's error, what orientation_rms_deg
    averages, until a fall.
    """
    error = tilt_estimate_error_rad(ts)
    if error is not None:
        ax.plot(t, _until_fall(t, np.degrees(error), fall_time_s), color="tab:blue", lw=1.2,
                label="roll/pitch estimate error")  # fmt: skip
    ax.set_ylabel(f"tilt estimate error ({tsc.DEGREES})")  # the radians, shown in degrees


def _draw_tracking(
    ax: Axes, ts: pd.DataFrame, t: np.ndarray, fall_time_s: float | None = None
) -> None:
    """Plot the rms distance of the joints from the virtual model until a fall.

    Position-controlled runs: the rms distance of the joints from the virtual model
    (joint_tracking_rms_rad, the paper's Fig. 7(d)), until a fall.
    """
    tracking = joint_tracking_error_rad(ts)
    if tracking is not None:
        rms = np.sqrt(np.mean(tracking[1] ** 2, axis=1))
        ax.plot(t, _until_fall(t, rms, fall_time_s), color="tab:orange", lw=1.2,
                label="joints − virtual model, rms")  # fmt: skip
    ax.set_ylabel(tsc.VIRTUAL_POSITION.label("joint tracking"))
    ax.set_xlabel(tsc.TIME.label("time"))


_ROWS = (_draw_cp, _draw_cam, _draw_tilt)
_POSITION_ROWS = _ROWS + (_draw_estimation, _draw_tracking)


def _figure(runs: Sequence[Run]) -> Figure:
    if not runs:
        raise ValueError("comparison_figure needs at least one run (label, ts, fall_time_s)")
    ncols = len(runs)
    position = any(joint_tracking_error_rad(ts) is not None for _, ts, _ in runs)
    rows = _POSITION_ROWS if position else _ROWS
    fig = Figure(figsize=(max(4.0, 4.2 * ncols), 2.7 * len(rows)), dpi=110, layout="constrained")
    FigureCanvasAgg(fig)
    axes = np.asarray(fig.subplots(len(rows), ncols, sharey="row", squeeze=False))
    for j, (label, ts, fall_time_s) in enumerate(runs):
        t = _time(ts)
        spans = _push_spans(ts, t)
        for i, draw in enumerate(rows):
            ax: Axes = axes[i, j]
            draw(ax, ts, t, fall_time_s)
            for k, (a, b) in enumerate(spans):
                ax.axvspan(a, b, color="0.85", zorder=0, label="push" if k == 0 else None)
            if fall_time_s is not None and np.isfinite(fall_time_s):
                ax.axvline(fall_time_s, color="red", lw=1.5, label="fall")
                if i == 0:
                    ax.annotate(
                        f"fall {fall_time_s:.2f} s",
                        xy=(fall_time_s, 1.0),
                        xycoords=("data", "axes fraction"),
                        xytext=(3, -3),
                        textcoords="offset points",
                        color="red",
                        va="top",
                        fontsize=8,
                    )
            ax.grid(True, lw=0.4, alpha=0.5)
            if len(t):
                ax.set_xlim(t[0], t[-1] if t[-1] > t[0] else t[0] + 1e-3)
            if j > 0:
                ax.set_ylabel("")
                ax.tick_params(labelleft=False)
            if i < len(rows) - 1:
                ax.set_xlabel("")
            if j == 0 and ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize=7, loc="best", ncols=2)
        axes[0, j].set_title(label)
    return fig


def _save(fig: Figure, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    try:
        fig.savefig(tmp, format="png")
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return path


def comparison_figure(runs: Sequence[Run], path: str | Path) -> Path:
    """Write a Fig. 4 style PNG, one column per run.

    Fig. 4 style PNG, one column per ``(label, ts, fall_time_s or None)``; written
    atomically to ``path``, which is returned.
    """
    return _save(_figure(runs), path)


def run_figure(
    ts: pd.DataFrame, path: str | Path, title: str, fall_time_s: float | None = None
) -> Path:
    """The same rows for one run."""
    return _save(_figure([(title, ts, fall_time_s)]), path)
