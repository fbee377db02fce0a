"""The metrics table of a run (docs/design.md §3): one row, NaN where a metric does not apply.

Tracking metrics are taken until the fall (a fallen robot's errors say nothing about the
controller); ``tick_ms`` and ``realtime_factor`` describe the whole run.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from naowbc.experiment import timeseries as tsc

if TYPE_CHECKING:
    from naowbc.experiment.runner import RunOutcome

METRIC_COLUMNS = (
    "scenario", "variant", "backend", "seed", "status", "fell", "fall_time_s",
    "max_cp_error_m", "rms_cp_error_m", "max_com_height_error_m", "max_torso_tilt_deg",
    "rms_cam", "peak_cam", "swing_foot_rms_m", "ball_distance_m", "ball_speed_mps",
    "ball_at_rest", "tick_ms_p50", "tick_ms_p99", "realtime_factor", "orientation_rms_deg",
    "joint_tracking_rms_rad", "switch_torque_jump_nm", "peak_speed_ratio",
    "peak_envelope_excess_nm", "metrics_source",
)  # fmt: skip
METRIC_UNITS = {  # the unit of each dimensional metric
    "fall_time_s": "s", "max_cp_error_m": "m", "rms_cp_error_m": "m",
    "max_com_height_error_m": "m", "max_torso_tilt_deg": "°", "rms_cam": "kg·m²/s",
    "peak_cam": "kg·m²/s", "swing_foot_rms_m": "m", "ball_distance_m": "m",
    "ball_speed_mps": "m/s", "tick_ms_p50": "ms", "tick_ms_p99": "ms",
    "orientation_rms_deg": "°", "joint_tracking_rms_rad": "rad",
    "switch_torque_jump_nm": "N·m", "peak_envelope_excess_nm": "N·m",
}  # fmt: skip
# metrics_source: "truth" (the robot's true state, a simulation) or "estimate" (a robot
# without ground truth: every metric is taken on the controller's belief, docs/design.md §3).
SWING_PHASES = ("lift", "windup", "swing", "recover")
# At rest below this speed: with the Webots damping (a rolling ball slows at 0.477 /s) a
# ball this slow rolls 4 cm further, under 1 % of the kicks' travel.
BALL_REST_MPS = 0.02
NAN = float("nan")


def _norm_rows(ts: pd.DataFrame, columns: tuple[str, ...]) -> np.ndarray:
    return np.sqrt(np.sum(ts[list(columns)].to_numpy() ** 2, axis=1))


def compute_metrics(outcome: RunOutcome) -> dict[str, object]:
    """Metrics of a :class:`~naowbc.experiment.runner.RunOutcome`."""
    sc = outcome.scenario
    ts = outcome.timeseries
    until = tsc.until(ts, outcome.fall_time_s)
    m: dict[str, object] = dict.fromkeys(METRIC_COLUMNS, NAN)
    m.update(
        scenario=sc.name, variant=sc.variant, backend=sc.backend.type, seed=sc.seed,
        status=outcome.status, fell=outcome.status == "fell",
        fall_time_s=NAN if outcome.fall_time_s is None else float(outcome.fall_time_s),
        metrics_source=outcome.metrics_source,
    )  # fmt: skip
    if len(until):
        cp, target = tsc.CP, tsc.CP_TARGET
        if cp["x"] in until:
            err = np.hypot(until[cp["x"]] - until[target["x"]], until[cp["y"]] - until[target["y"]])
            m["max_cp_error_m"] = float(err.max())
            m["rms_cp_error_m"] = float(np.sqrt(np.mean(err**2)))
        actual, desired = (tsc.task_column("com_height", kind, 0) for kind in ("actual", "desired"))
        if actual in until:
            err = until[desired] - until[actual]
            m["max_com_height_error_m"] = float(np.abs(err).max())
        m["max_torso_tilt_deg"] = float(until[tsc.TORSO_TILT.name].max())
        cam = _norm_rows(until, tsc.CAM.columns)
        m["rms_cam"] = float(np.sqrt(np.mean(cam**2)))
        m["peak_cam"] = float(cam.max())
        m.update(_kick_metrics(until, ts))
        if tsc.SPEED_RATIO.name in until:  # against the robot version's real motors
            m["peak_speed_ratio"] = float(until[tsc.SPEED_RATIO.name].max())
            m["peak_envelope_excess_nm"] = float(until[tsc.ENVELOPE_EXCESS.name].max())
        m.update(_estimation_metrics(until))
    if len(ts):
        m["tick_ms_p50"] = float(np.median(ts[tsc.TICK_MS.name]))
        m["tick_ms_p99"] = float(np.percentile(ts[tsc.TICK_MS.name], 99))
    if outcome.wall_time_s > 0 and outcome.simulated_s > 0:
        m["realtime_factor"] = outcome.simulated_s / outcome.wall_time_s
    return m


def metrics_frame(metrics: dict[str, object]) -> pd.DataFrame:
    """The metrics as a one-row table, in METRIC_COLUMNS order."""
    return pd.DataFrame([{k: metrics[k] for k in METRIC_COLUMNS}])


def format_value(value: object) -> str:
    """A metric for display: floats to 4 significant digits, NaN as a dash."""
    if isinstance(value, float):
        if math.isnan(value):
            return "—"
        return f"{value:.4g}"
    return str(value)


def ball_metrics(time_s: np.ndarray, xy: np.ndarray) -> dict[str, object]:
    """The ball's launch speed, whether it came to rest, and its travel at rest.

    Per-tick speeds come from the positions' differences; a running median over five ticks
    removes any spike of up to two ticks (a contact impulse, a solver jolt: a position off
    for one tick shows in two speed samples), so the launch speed, the largest filtered
    speed, is the speed the ball keeps after leaving the foot (for a free roll it is the
    speed two ticks later: 1 % low on a 10 ms tick with the Webots damping, 0.1 % on 1 ms).
    The ball is at rest from the first tick after the launch from which its filtered speed
    stays below :data:`BALL_REST_MPS` to the end of the run; ``ball_distance_m`` is its
    horizontal travel from the start to there, or NaN (``ball_at_rest`` false) when it is
    still rolling at the end.
    """
    raw = np.hypot(*np.diff(xy, axis=0).T) / np.diff(time_s)
    padded = np.pad(raw, 2, mode="edge")
    speed = np.median(np.lib.stride_tricks.sliding_window_view(padded, 5), axis=1)
    launch = int(np.argmax(speed))
    moving = np.flatnonzero(speed[launch:] >= BALL_REST_MPS)
    rest = launch + (int(moving[-1]) + 1 if len(moving) else 0)
    at_rest = rest < len(speed)
    return {
        "ball_speed_mps": float(speed[launch]),
        "ball_at_rest": bool(at_rest),
        "ball_distance_m": float(np.hypot(*(xy[rest] - xy[0]))) if at_rest else NAN,
    }


def _kick_metrics(until: pd.DataFrame, ts: pd.DataFrame) -> dict[str, object]:
    """Kick metrics: swing-foot tracking, ball launch speed and travel, torque step.

    Swing-foot tracking (until a fall), the ball's launch speed and travel (whole run:
    a ball keeps rolling after a fall), the largest torque step across the contact switch.
    """
    out: dict[str, object] = {}
    phase = until[tsc.PHASE.name] if tsc.PHASE.name in until else None
    side = tsc.foot_pose_side(until.columns)
    if phase is not None and side is not None:
        swinging = until[phase.isin(SWING_PHASES)]
        if len(swinging):
            desired, actual = (tsc.foot_position_columns(side, k) for k in ("desired", "actual"))
            err = np.sqrt(sum((swinging[d] - swinging[a]) ** 2
                              for d, a in zip(desired, actual, strict=True)))  # fmt: skip
            out["swing_foot_rms_m"] = float(np.sqrt(np.mean(err**2)))
    ball = tsc.BALL
    if ball["x"] in ts and len(ts) > 1:
        xy = ts[[ball["x"], ball["y"]]].to_numpy()
        out.update(ball_metrics(ts[tsc.TIME.name].to_numpy(), xy))
    if phase is not None and (phase == "switch").any():
        tau = until[tsc.JOINT_TORQUE.present(until.columns)].to_numpy()
        idx = np.flatnonzero(phase.to_numpy() == "switch")
        window = slice(max(idx[0] - 1, 0), min(idx[-1] + 2, len(tau)))
        out["switch_torque_jump_nm"] = float(np.abs(np.diff(tau[window], axis=0)).max())
    return out


def tilt_estimate_error_rad(ts: pd.DataFrame) -> np.ndarray | None:
    """Per tick, the torso tilt estimate's error (rad).

    Per tick, the torso tilt estimate's error: roll and pitch against the truth (yaw is
    unobservable from a flat foot and not used); None without estimator columns.
    """
    est, true = tsc.ESTIMATE, tsc.TRUTH
    if est["roll"] not in ts:
        return None
    roll, pitch = (ts[est[a]] - ts[true[a]] for a in ("roll", "pitch"))
    return np.hypot(roll.to_numpy(), pitch.to_numpy())


def joint_tracking_error_rad(ts: pd.DataFrame) -> tuple[list[str], np.ndarray] | None:
    """Per tick and joint, the virtual model's angle minus the encoder's (rad).

    The joints with virtual-model and measured columns, and per tick and joint the
    virtual model's angle minus the encoder's (the paper's Fig. 7(d)); None if none.
    """
    vm, meas = tsc.VIRTUAL_POSITION, tsc.MEASURED_POSITION
    joints = [j for j in vm.joints(ts.columns) if meas[j] in ts.columns]
    if not joints:
        return None
    virtual = ts[list(vm.columns(joints))].to_numpy()
    return joints, virtual - ts[list(meas.columns(joints))].to_numpy()


def _estimation_metrics(until: pd.DataFrame) -> dict[str, float]:
    """Position-controlled runs: the estimate and joint tracking RMS.

    Position-controlled runs: RMS over ticks of :func:`tilt_estimate_error_rad` and RMS
    over joints and ticks of :func:`joint_tracking_error_rad`.
    """
    out: dict[str, float] = {}
    tilt = tilt_estimate_error_rad(until)
    if tilt is not None:
        out["orientation_rms_deg"] = float(np.degrees(np.sqrt(np.mean(tilt**2))))
    tracking = joint_tracking_error_rad(until)
    if tracking is not None:
        out["joint_tracking_rms_rad"] = float(np.sqrt(np.mean(tracking[1] ** 2)))
    return out
