"""Static figures: Fig. 4 style comparison and one-run figures are written as PNGs."""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from naowbc.experiment.plots import comparison_figure, run_figure

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def synthetic_run(duration_s: float, *, fall_at: float | None = None) -> pd.DataFrame:
    t = np.arange(0.0, duration_s, 1e-3)
    grow = np.where(t > (fall_at or np.inf) - 0.5, np.exp(3 * (t - (fall_at or 0))), 1.0)
    push = (t >= 1.0) & (t < 1.1)
    return pd.DataFrame(
        {
            "time_s": t,
            "cp_x": 0.02 * np.sin(3 * t) * grow,
            "cp_y": 0.01 * np.cos(3 * t),
            "cp_target_x": np.full_like(t, 0.03),
            "cp_target_y": np.full_like(t, 0.05),
            "cam_x": 0.01 * np.sin(5 * t),
            "cam_y": 0.02 * np.sin(4 * t) * grow,
            "cam_z": 0.005 * np.cos(2 * t),
            "torso_tilt_deg": np.minimum(3.0 * np.abs(np.sin(t)) * grow, 90.0),
            "push_x": np.where(push, 20.0, 0.0),
            "push_y": np.where(push, 15.0, 0.0),
            "push_z": np.zeros_like(t),
        }
    )


def png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == PNG_SIGNATURE
    assert data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def test_comparison_figure(tmp_path):
    runs = [
        ("cp", synthetic_run(3.0, fall_at=2.2), 2.2),
        ("cp+cam", synthetic_run(3.0), None),
    ]
    path = comparison_figure(runs, tmp_path / "out" / "comparison.png")
    assert path == tmp_path / "out" / "comparison.png"
    width, height = png_size(path)
    assert 600 <= width <= 3000 and 500 <= height <= 2000
    assert width > height  # two columns side by side
    assert not list(path.parent.glob("*.tmp"))


def test_columns_scale_the_width(tmp_path):
    one = png_size(comparison_figure([("a", synthetic_run(1.0), None)], tmp_path / "1.png"))
    three = png_size(
        comparison_figure([(k, synthetic_run(1.0), None) for k in "abc"], tmp_path / "3.png")
    )
    assert three[0] > 2 * one[0] and three[1] == one[1]


def test_run_figure(tmp_path):
    path = run_figure(synthetic_run(2.0, fall_at=1.5), tmp_path / "run.png", "push", 1.5)
    width, height = png_size(path)
    assert 300 <= width <= 1500 and 500 <= height <= 2000


def test_missing_columns_and_empty_runs(tmp_path):
    ts = synthetic_run(1.0)[["time_s", "cp_x"]]
    path = comparison_figure(
        [("partial", ts, None), ("empty", ts.iloc[:0], 0.0)], tmp_path / "p.png"
    )
    png_size(path)
    with pytest.raises(ValueError, match="at least one run"):
        comparison_figure([], tmp_path / "none.png")


def test_position_controlled_runs_get_estimation_and_tracking_rows_cut_at_the_fall():
    """With encoder and estimate columns the figure has two more rows.

    With encoder and estimate columns the figure has two more rows (tilt estimate error,
    joint tracking), and their curves stop at the fall as the metrics do.
    """
    from naowbc.experiment.plots import _figure

    torque = synthetic_run(2.0)
    position = synthetic_run(2.0).assign(
        est_roll=0.01, true_roll=0.0, est_pitch=0.0, true_pitch=0.0,
        vm_q_LKneePitch=0.6, meas_q_LKneePitch=0.62,
    )  # fmt: skip
    assert len(_figure([("a", torque, None)]).axes) == 3
    fig = _figure([("a", torque, None), ("b", position, 1.5)])
    assert len(fig.axes) == 5 * 2
    tracking = fig.axes[9].get_lines()[0]  # last row, second column
    y = np.asarray(tracking.get_ydata(), dtype=float)
    t = np.asarray(tracking.get_xdata(), dtype=float)
    np.testing.assert_allclose(y[t <= 1.5], 0.02)
    assert np.all(np.isnan(y[t > 1.5]))
