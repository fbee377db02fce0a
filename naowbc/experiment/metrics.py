"""The metrics table of a run (docs/design.md §3): one row, NaN where a metric does not apply.

Tracking metrics are taken until the fall (a fallen robot's errors say nothing about the
controller); ``tick_ms`` and ``realtime_factor`` describe the whole run.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

METRIC_COLUMNS = (
    "scenario", "variant", "backend", "seed", "status", "fell", "fall_time_s",
    "max_cp_error_m", "rms_cp_error_m", "max_com_height_error_m", "max_torso_tilt_deg",
    "rms_cam", "peak_cam", "swing_foot_rms_m", "ball_distance_m", "ball_speed_mps",
    "ball_at_rest", "tick_ms_p50", "tick_ms_p99", "realtime_factor", "orientation_rms_deg",
    "joint_tracking_rms_rad", "switch_torque_jump_nm", "peak_speed_ratio",
    "peak_envelope_excess_nm", "metrics_source",
)  # fmt: skip
# metrics_source: "truth" (the robot's true state, a simulation) or "estimate" (a robot
# without ground truth: every metric is taken on the controller's belief, docs/design.md §3).
SWING_PHASES = ("lift", "windup", "swing", "recover")
# At rest below this speed: with the Webots damping (a rolling ball slows at 0.477 /s) a
# ball this slow rolls 4 cm further, under 1 % of the kicks' travel.
BALL_REST_MPS = 0.02
NAN = float("nan")


def _norm_rows(ts: pd.DataFrame, columns: list[str]) -> np.ndarray:
    return np.sqrt(np.sum(ts[columns].to_numpy() ** 2, axis=1))


def compute_metrics(outcome) -> dict[str, object]:
    """Metrics of a :class:`~naowbc.experiment.runner.RunOutcome`."""
    sc = outcome.scenario
    ts = outcome.timeseries
    until = ts if outcome.fall_time_s is None else ts[ts["time_s"] <= outcome.fall_time_s]
    m: dict[str, object] = dict.fromkeys(METRIC_COLUMNS, NAN)
    m.update(
        scenario=sc.name, variant=sc.variant, backend=sc.backend.type, seed=sc.seed,
        status=outcome.status, fell=outcome.status == "fell",
        fall_time_s=NAN if outcome.fall_time_s is None else float(outcome.fall_time_s),
        metrics_source=getattr(outcome, "metrics_source", "truth"),
    )  # fmt: skip
    if len(until):
        if "cp_x" in until:
            err = np.hypot(
                until["cp_x"] - until["cp_target_x"], until["cp_y"] - until["cp_target_y"]
            )
            m["max_cp_error_m"] = float(err.max())
            m["rms_cp_error_m"] = float(np.sqrt(np.mean(err**2)))
        if "task_com_height_actual_0" in until:
            err = until["task_com_height_desired_0"] - until["task_com_height_actual_0"]
            m["max_com_height_error_m"] = float(np.abs(err).max())
        m["max_torso_tilt_deg"] = float(until["torso_tilt_deg"].max())
        cam = _norm_rows(until, ["cam_x", "cam_y", "cam_z"])
        m["rms_cam"] = float(np.sqrt(np.mean(cam**2)))
        m["peak_cam"] = float(cam.max())
        m.update(_kick_metrics(until, ts))
        if "speed_ratio" in until:  # against the robot version's real motors
            m["peak_speed_ratio"] = float(until["speed_ratio"].max())
            m["peak_envelope_excess_nm"] = float(until["envelope_excess_nm"].max())
        m.update(_estimation_metrics(until))
    if len(ts):
        m["tick_ms_p50"] = float(np.median(ts["tick_ms"]))
        m["tick_ms_p99"] = float(np.percentile(ts["tick_ms"], 99))
    if outcome.wall_time_s > 0 and outcome.simulated_s > 0:
        m["realtime_factor"] = outcome.simulated_s / outcome.wall_time_s
    return m


def metrics_frame(metrics: dict[str, object]) -> pd.DataFrame:
    return pd.DataFrame([{k: metrics[k] for k in METRIC_COLUMNS}])


def format_value(value: object) -> str:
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
    """Swing-foot tracking (until a fall), the ball's launch speed and travel (whole run:
    a ball keeps rolling after a fall), the largest torque step across the contact switch."""
    out: dict[str, float] = {}
    phase = until["phase"] if "phase" in until else None
    foot_cols = [c for c in until if c.startswith("task_foot_pose_") and "_actual_" in c]
    if phase is not None and foot_cols:
        swinging = until[phase.isin(SWING_PHASES)]
        side = foot_cols[0].split("_")[3]
        if len(swinging):
            err = np.sqrt(sum(
                (swinging[f"task_foot_pose_{side}_desired_{i}"]
                 - swinging[f"task_foot_pose_{side}_actual_{i}"]) ** 2
                for i in range(3)
            ))  # fmt: skip
            out["swing_foot_rms_m"] = float(np.sqrt(np.mean(err**2)))
    if "ball_x" in ts and len(ts) > 1:
        out.update(ball_metrics(ts["time_s"].to_numpy(), ts[["ball_x", "ball_y"]].to_numpy()))
    if phase is not None and (phase == "switch").any():
        tau = until[[c for c in until if c.startswith("tau_")]].to_numpy()
        idx = np.flatnonzero(phase.to_numpy() == "switch")
        window = slice(max(idx[0] - 1, 0), min(idx[-1] + 2, len(tau)))
        out["switch_torque_jump_nm"] = float(np.abs(np.diff(tau[window], axis=0)).max())
    return out


def tilt_estimate_error_rad(ts: pd.DataFrame) -> np.ndarray | None:
    """Per tick, the torso tilt estimate's error: roll and pitch against the truth (yaw is
    unobservable from a flat foot and not used); None without estimator columns."""
    if "est_roll" not in ts:
        return None
    return np.hypot(ts["est_roll"] - ts["true_roll"], ts["est_pitch"] - ts["true_pitch"]).to_numpy()


def joint_tracking_error_rad(ts: pd.DataFrame) -> tuple[list[str], np.ndarray] | None:
    """The joints with virtual-model and measured columns, and per tick and joint the
    virtual model's angle minus the encoder's (the paper's Fig. 7(d)); None if none."""
    joints = [str(c)[len("vm_q_") :] for c in ts.columns if str(c).startswith("vm_q_")]
    joints = [j for j in joints if f"meas_q_{j}" in ts.columns]
    if not joints:
        return None
    vm = ts[[f"vm_q_{j}" for j in joints]].to_numpy()
    return joints, vm - ts[[f"meas_q_{j}" for j in joints]].to_numpy()


def _estimation_metrics(until: pd.DataFrame) -> dict[str, float]:
    """Position-controlled runs: RMS over ticks of :func:`tilt_estimate_error_rad` and RMS
    over joints and ticks of :func:`joint_tracking_error_rad`."""
    out: dict[str, float] = {}
    tilt = tilt_estimate_error_rad(until)
    if tilt is not None:
        out["orientation_rms_deg"] = float(np.degrees(np.sqrt(np.mean(tilt**2))))
    tracking = joint_tracking_error_rad(until)
    if tracking is not None:
        out["joint_tracking_rms_rad"] = float(np.sqrt(np.mean(tracking[1] ** 2)))
    return out
