"""A run's rerun recording (``recording.rrd``, docs/design.md §3): the 3-D robot and plots.

:func:`write_recording` turns the per-tick time series of a run into a ``.rrd`` file that
``rerun recording.rrd`` opens:

- ``world/ground``, and ``world/robot/<link>``: one entity per URDF link that has primitive
  shapes (box, cylinder, sphere), the shapes logged once as static data under
  ``world/robot/<link>/shapes``, the link's world pose (forward kinematics of the *full*
  model) on the ``sim_time`` timeline at ``robot_hz``;
- ``world/com``, ``world/com_ground``, ``world/cp``, ``world/cp_target``, ``world/cop``,
  ``world/foot_target_<side>`` (a foot-pose task's target sole position while it runs),
  ``world/push`` (an arrow ending at the pushed body, length = force × ``push_scale_m_per_n``,
  present only while a push acts), ``world/ball``, ``world/phase``;
- ``plots/<task>/<i>/desired|actual`` for every task in the series, ``plots/cp/x|y/...``,
  ``plots/angular_momentum/x|y|z|norm`` (CAM), ``plots/torso_tilt_deg``,
  ``plots/contact/left|right``, ``plots/push/x|y|z``,
  ``plots/estimator/roll_deg|pitch_deg|yaw_deg/est|true``, and
  ``plots/joints/<joint>/virtual|measured|command`` (position-controlled runs: the virtual
  model's joints against the encoders, the paper's Fig. 7(d), and the position sent where
  logged), ``plots/sensors/gyro|accel|fsr_left|fsr_right/<i>`` (a robot without ground
  truth: what it reported) at ``plot_hz``;
- ``info`` (a text document naming the scenario) and ``log/phase`` (phase changes).

The default blueprint opens on the robot, seen from about 1.5 m and followed, beside tabs
of small plots (balance, tasks, contact and push, estimator, joints) titled with their
colour keys; the side panels start collapsed.

Everything temporal goes through ``send_columns`` (columnar, one call per entity), so a
10 s run records in a fraction of a second. Uses the rerun-sdk 0.41 API
(``rr.RecordingStream``, ``rr.TimeColumn(duration=...)``, ``Archetype.columns(...)``).

Why this module is long (~870 lines): the blueprint and one small function per thing
logged (robot, markers, ball, phase, pushes, and each tab's plots) share one writer and
one colour scheme; each function is short, the module is the recording's one place.
"""

from __future__ import annotations

import contextlib
import functools
import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pinocchio as pin
import rerun as rr
import rerun.blueprint as rrb

from naowbc.errors import NaowbcError
from naowbc.experiment import timeseries as tsc
from naowbc.experiment.metrics import joint_tracking_error_rad
from naowbc.model import load_model
from naowbc.urdf import read_urdf

__all__ = ["APPLICATION_ID", "TIMELINE", "LinkShape", "urdf_link_shapes", "write_recording"]

APPLICATION_ID = "naowbc"
TIMELINE = "sim_time"

_DEFAULT_RGBA = (0.85, 0.85, 0.88, 1.0)
_GROUND_Z = 0.002  # ground markers float 2 mm above the ground box so they stay visible
_C_COM = (255, 150, 0)
_C_CP = (220, 30, 30)
_C_CP_TARGET = (30, 170, 60)
_C_COP = (40, 110, 230)
_C_PUSH = (230, 0, 200)
_C_BALL = (240, 240, 240)
_C_ACTUAL = (40, 110, 230)
_C_DESIRED = (150, 150, 150)
_XYZ_COLORS = (_C_CP, _C_CP_TARGET, _C_COP)  # x red, y green, z blue


@dataclass(frozen=True)
class LinkShape:
    """One primitive shape of a URDF link, in the link frame.

    ``kind`` is ``box`` (``size`` = full extents x, y, z), ``cylinder`` (``size`` = radius,
    length; axis along the shape's z) or ``sphere`` (``size`` = radius,).
    """

    kind: str
    size: tuple[float, ...]
    xyz: tuple[float, float, float]
    quat_xyzw: tuple[float, float, float, float]
    rgba: tuple[float, float, float, float]


def _quat_xyzw(rpy: tuple[float, float, float]) -> tuple[float, float, float, float]:
    x, y, z, w = (float(c) for c in pin.Quaternion(pin.rpy.rpyToMatrix(*rpy)).coeffs())
    return x, y, z, w


def urdf_link_shapes(urdf_path: str | Path) -> dict[str, list[LinkShape]]:
    """The primitive shapes of each link with their orientation as a quaternion.

    The primitive ``<visual>`` shapes of each link (``<collision>`` ones for links without
    visuals), as :meth:`naowbc.urdf.Urdf.link_shapes` reads them, with their orientation as
    a quaternion. Meshes are skipped; links without shapes are left out.
    """
    return {
        link: [
            LinkShape(
                shape.kind,
                shape.size,
                shape.xyz,
                _quat_xyzw(shape.rpy),
                shape.rgba or _DEFAULT_RGBA,  # type: ignore[arg-type]
            )
            for shape in shapes
        ]
        for link, shapes in read_urdf(urdf_path).link_shapes().items()
    }


def _rgba8(rgba: tuple[float, ...]) -> list[int]:
    return [int(round(255 * min(max(c, 0.0), 1.0))) for c in rgba]


def _sample_indices(t: np.ndarray, hz: float) -> np.ndarray:
    """Indices of the first row at or after each multiple of ``1/hz``.

    Indices of the first row at or after each multiple of ``1/hz`` (all rows when the
    series is coarser than ``hz``).
    """
    n = len(t)
    if n == 0:
        return np.zeros(0, dtype=np.int64)
    if not np.isfinite(hz) or hz <= 0:
        return np.arange(n)
    bins = np.floor((t - t[0]) * hz + 1e-6)
    keep = np.ones(n, dtype=bool)
    keep[1:] = bins[1:] != bins[:-1]
    return np.flatnonzero(keep)


def _column(ts: pd.DataFrame, name: str, default: float = np.nan) -> np.ndarray:
    """:func:`~naowbc.experiment.timeseries.numeric`, ``default`` without the column."""
    values = tsc.numeric(ts, name)
    return np.full(len(ts), default) if values is None else values


def _stack(ts: pd.DataFrame, names: Iterable[str], default: float = np.nan) -> np.ndarray:
    """The columns ``names`` side by side, (len(ts), len(names))."""
    return np.column_stack([_column(ts, name, default) for name in names])


def _ffill(a: np.ndarray, fill: np.ndarray | float) -> np.ndarray:
    """Forward-fill the non-finite entries of an (n, k) array.

    Forward-fill non-finite entries of an (n, k) array (a diverged run holds its last
    finite pose), then put ``fill`` in the leading ones.
    """
    out = pd.DataFrame(np.where(np.isfinite(a), a, np.nan)).ffill().to_numpy(dtype=float)
    return np.where(np.isnan(out), fill, out)


def _time_index(times: np.ndarray) -> list[rr.TimeColumn]:
    return [rr.TimeColumn(TIMELINE, duration=np.asarray(times, dtype=float))]


class _Writer:
    """Sends the columns of one recording; holds the stream and the sampled times."""

    def __init__(self, rec: rr.RecordingStream, t: np.ndarray) -> None:
        self.rec = rec
        self.t = t

    def send(self, entity: str, idx: np.ndarray, columns: Iterable[rr.ComponentColumn]) -> None:
        """``columns`` (one row per index) at the times of rows ``idx``."""
        self.rec.send_columns(entity, indexes=_time_index(self.t[idx]), columns=columns)

    def scalars(
        self,
        entity: str,
        idx: np.ndarray,
        values: np.ndarray,
        **style: Any,  # rr.SeriesLines' keywords (colors, names, widths), each its own type
    ) -> None:
        """Send ``values`` at rows ``idx`` as a scalar series, with its ``style`` if given."""
        if len(idx) == 0:
            return
        if style:
            self.rec.log(entity, rr.SeriesLines(**style), static=True)
        self.send(entity, idx, rr.Scalars.columns(scalars=np.asarray(values, dtype=float)[idx]))

    def points(
        self,
        entity: str,
        idx: np.ndarray,
        xyz: np.ndarray,
        *,
        color: tuple[int, int, int],
        radius: float,
        labels: list[str] | None = None,
    ) -> None:
        """One point per sampled row; rows with a non-finite coordinate get none."""
        if len(idx) == 0:
            return
        xyz = xyz[idx]
        valid = np.all(np.isfinite(xyz), axis=1)
        self.rec.log(
            entity,
            rr.Points3D.from_fields(
                colors=[color], radii=[radius], show_labels=True if labels is not None else None
            ),
            static=True,
        )
        fields: dict[str, Any] = {"positions": xyz[valid]}  # rr.Points3D.columns' keywords
        if labels is not None:
            fields["labels"] = [labels[i] for i in np.flatnonzero(valid)]
        self.send(entity, idx, rr.Points3D.columns(**fields).partition(valid.astype(np.int64)))


def _forward_kinematics(
    ts: pd.DataFrame,
    rows: np.ndarray,
    urdf_path: Path,
    bodies: list[str],
    locked_positions: Mapping[str, float],
) -> tuple[dict[str, np.ndarray], np.ndarray]:
    """World poses of the BODY frames ``bodies`` at the given rows, and the CoM.

    World poses ``[x, y, z, qx, qy, qz, qw]`` (len(rows), 7) of the BODY frames named in
    ``bodies`` at the given rows of ``ts``, with the full model. Also returns the CoM.
    """
    nao = load_model(urdf_path)
    model = nao.model
    data = model.createData()
    n = len(rows)
    q = np.tile(pin.neutral(model), (max(n, 1), 1))
    if n:
        base = _stack(ts, tsc.BASE_POSITION.columns)[rows]
        quat = _stack(ts, tsc.BASE_ORIENTATION.columns)[rows]
        q[:n, :3] = _ffill(base, 0.0)
        quat = _ffill(quat, np.array([0.0, 0.0, 0.0, 1.0]))
        norm = np.linalg.norm(quat, axis=1, keepdims=True)
        bad = ~(norm[:, 0] > 1e-9)
        quat[bad] = (0.0, 0.0, 0.0, 1.0)
        norm[bad] = 1.0
        q[:n, 3:7] = quat / norm
        for name in nao.joint_names:
            iq = model.joints[model.getJointId(name)].idx_q
            fallback = float(locked_positions.get(name, 0.0))
            values = _column(ts, tsc.JOINT_POSITION[name], fallback)[rows]
            q[:n, iq] = _ffill(values[:, None], fallback)[:, 0]
    else:  # no data at all: stand the neutral robot on the ground
        for name, angle in locked_positions.items():
            if model.existJointName(name):
                q[0, model.joints[model.getJointId(name)].idx_q] = angle
    ids = {
        b: model.getFrameId(b, pin.FrameType.BODY)
        for b in bodies
        if model.existFrame(b, pin.FrameType.BODY)
    }
    poses = {b: np.empty((len(q), 7)) for b in ids}
    com = np.empty((len(q), 3))
    for k in range(len(q)):
        pin.framesForwardKinematics(model, data, q[k])
        for b, fid in ids.items():
            poses[b][k] = pin.SE3ToXYZQUAT(data.oMf[fid])
        com[k] = pin.centerOfMass(model, data, q[k], False)
    if n == 0:
        lowest = min(
            (data.oMf[model.getFrameId(f)].translation[2] for f in ("l_sole", "r_sole"))
            if all(model.existFrame(f) for f in ("l_sole", "r_sole"))
            else [0.0]
        )
        for pose in poses.values():
            pose[:, 2] -= lowest
    return poses, com


def _log_static_scene(
    rec: rr.RecordingStream, shapes: Mapping[str, list[LinkShape]], info: str
) -> None:
    rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    rec.log(
        "world/ground",
        rr.Boxes3D(
            centers=[[0.0, 0.0, -0.005]],
            half_sizes=[[1.5, 1.5, 0.005]],
            colors=[[120, 130, 120, 255]],
            fill_mode=rr.components.FillMode.Solid,
        ),
        static=True,
    )
    for link, link_shapes in shapes.items():
        entity = f"world/robot/{rr.escape_entity_path_part(link)}/shapes"
        by_kind: dict[str, list[LinkShape]] = {}
        for s in link_shapes:
            by_kind.setdefault(s.kind, []).append(s)
        for kind, group in by_kind.items():
            centers = [s.xyz for s in group]
            quats = [rr.Quaternion(xyzw=s.quat_xyzw) for s in group]
            colors = [_rgba8(s.rgba) for s in group]
            archetype: rr.Boxes3D | rr.Cylinders3D | rr.Ellipsoids3D
            if kind == "box":
                archetype = rr.Boxes3D(
                    half_sizes=[[0.5 * c for c in s.size] for s in group],
                    centers=centers,
                    quaternions=quats,
                    colors=colors,
                    fill_mode=rr.components.FillMode.Solid,
                )
            elif kind == "cylinder":
                archetype = rr.Cylinders3D(
                    radii=[s.size[0] for s in group],
                    lengths=[s.size[1] for s in group],
                    centers=centers,
                    quaternions=quats,
                    colors=colors,
                    fill_mode=rr.components.FillMode.Solid,
                )
            else:
                archetype = rr.Ellipsoids3D(
                    half_sizes=[[s.size[0]] * 3 for s in group],
                    centers=centers,
                    quaternions=quats,
                    colors=colors,
                    fill_mode=rr.components.FillMode.Solid,
                )
            rec.log(entity, archetype, static=True)
    rec.log("info", rr.TextDocument(info, media_type=rr.MediaType.MARKDOWN), static=True)


# Plot colours, named in the view titles because rerun's legend is drawn over the data.
_KEY_TASK = "blue actual, grey desired"
_KEY_CP = "red actual, green target"
_EYE_OFFSET = (0.7, -1.25, 0.4)  # m, from the look target: ahead of the robot, on its right
_LOOK_AHEAD = 0.2  # m: the eye looks a little ahead of the torso, where a kicked ball goes
_LOOK_HEIGHT = 0.25  # m: about the robot's hips
_C_LABEL = (60, 60, 70)  # the phase label in the 3-D view


def _look_target(ts: pd.DataFrame) -> tuple[float, float, float]:
    """Where the 3-D view looks at first: above the torso's first finite ground position."""
    xy = [0.0, 0.0]
    for k, a in enumerate(("x", "y")):
        values = _column(ts, tsc.BASE_POSITION[a])
        finite = values[np.isfinite(values)]
        if len(finite):
            xy[k] = float(finite[0])
    return (xy[0] + _LOOK_AHEAD, xy[1], _LOOK_HEIGHT)


def _blueprint(
    tasks: Mapping[str, Iterable[int]],
    groups: list[str],
    *,
    look_target: tuple[float, float, float] = (0.0, 0.0, _LOOK_HEIGHT),
    estimator_angles: Iterable[str] = (),
    joints: Iterable[str] = (),
    estimate: bool = False,
) -> rrb.Blueprint:
    """The default layout of the recording's viewer.

    The default layout: the robot in 3-D, framed from about 1.5 m and following the
    torso, with the run's info and phases below it; beside it, one tab per group of plots
    (balance, tasks, contacts and push, estimator, joints), one small plot per quantity,
    each named with its colour key and no legend (rerun draws legends over the data).
    """
    hidden = rrb.PlotLegend(visible=False)

    def plot(origin: str, name: str) -> rrb.TimeSeriesView:
        return rrb.TimeSeriesView(origin=origin, name=name, plot_legend=hidden)

    tabs: list = []
    balance = []
    if "cp" in groups:
        balance += [plot(f"plots/cp/{a}", f"{tsc.CP.label(f'capture point {a}')}: {_KEY_CP}")
                    for a in "xy"]  # fmt: skip
    if "angular_momentum" in groups:
        balance.append(
            plot(
                "plots/angular_momentum",
                f"{tsc.CAM.label('CAM')}: |CAM| black, x red, y green, z blue",
            )
        )
    if "torso_tilt_deg" in groups:
        balance.append(plot("plots/torso_tilt_deg", tsc.TORSO_TILT.label("torso tilt")))
    if balance:
        tabs.append(rrb.Vertical(*balance, name="balance (estimate)" if estimate else "balance"))
    components = [
        plot(f"plots/{task}/{i}", f"{task}[{i}]: {_KEY_TASK}")
        for task, idx in tasks.items()
        for i in idx
    ]
    if components:
        tabs.append(rrb.Grid(*components, grid_columns=2, name="tasks"))
    contact = []
    if "contact" in groups:
        contact.append(plot("plots/contact", "contact (1 = in contact): left red, right blue"))
    if "push" in groups:
        push = rrb.TimeSeriesView(
            origin="plots/push",
            name=f"{tsc.PUSH.label('push force')}: x red, y green, z blue",
            plot_legend=hidden,
            overrides={  # the push series are logged without colours
                f"plots/push/{a}": rr.SeriesLines.from_fields(colors=[rgb])
                for a, rgb in zip(tsc.XYZ, _XYZ_COLORS, strict=True)
            },
        )
        contact.append(push)
    if contact:
        tabs.append(rrb.Vertical(*contact, name="contact, push"))
    angles = list(estimator_angles)
    if "estimator" in groups and angles:
        tabs.append(
            rrb.Vertical(
                *[
                    plot(
                        f"plots/estimator/{a}_deg", f"{a} ({tsc.DEGREES}): blue estimate, grey true"
                    )
                    for a in angles
                ],
                name="estimator",
            )
        )
    joint_views = [plot(f"plots/joints/{j}", tsc.VIRTUAL_POSITION.label(j)) for j in joints]
    if joint_views:
        tabs.append(
            rrb.Grid(*joint_views, grid_columns=3, name="joints: blue measured, grey virtual")
        )

    if "sensors" in groups:
        tabs.append(
            rrb.Vertical(
                plot("plots/sensors/gyro", "gyro (rad/s): x red, y green, z blue"),
                plot("plots/sensors/accel", "accelerometer (m/s²): x red, y green, z blue"),
                plot("plots/sensors/fsr_left", "left FSRs (kg): FL, FR, RL, RR"),
                plot("plots/sensors/fsr_right", "right FSRs (kg): FL, FR, RL, RR"),
                name="sensors",
            )
        )

    eye = rrb.EyeControls3D(
        position=[c + d for c, d in zip(look_target, _EYE_OFFSET, strict=True)],
        look_target=list(look_target),
        eye_up=[0.0, 0.0, 1.0],
        tracking_entity="world/robot/torso",
    )
    left = rrb.Vertical(
        rrb.Spatial3DView(
            origin="world",
            name="robot",
            eye_controls=eye,
            # the phase label's box takes the point's colour: dark, so its white text reads
            overrides={"world/phase": rr.Points3D.from_fields(colors=[_C_LABEL])},
        ),
        rrb.Horizontal(
            rrb.TextDocumentView(origin="info", name="run"),
            rrb.TextLogView(origin="log", name="phases"),
        ),
        row_shares=[6, 1],
    )
    panels = (
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(state="collapsed"),
    )
    if not tabs:
        return rrb.Blueprint(left, *panels)
    return rrb.Blueprint(
        rrb.Horizontal(left, rrb.Tabs(*tabs), column_shares=[1, 1]),
        *panels,
    )


@dataclass(frozen=True, eq=False)
class _Contents:
    """What a time series has to plot.

    What a time series has to plot: per task its components and their kinds (actual,
    desired), the groups of plots, the estimator's angles and the joints tracked against
    the virtual model.
    """

    tasks: dict[str, dict[int, set[str]]]
    groups: list[str]
    angles: list[str]
    joints: list[str]


def _contents(ts: pd.DataFrame) -> _Contents:
    groups = []
    if tsc.has(ts, tsc.CP["x"]) or tsc.has(ts, tsc.CP_TARGET["x"]):
        groups.append("cp")
    if tsc.has(ts, tsc.CAM["x"]):
        groups.append("angular_momentum")
    if tsc.has(ts, tsc.TORSO_TILT.name):
        groups.append("torso_tilt_deg")
    if any(tsc.has(ts, c) for c in tsc.CONTACT.columns):
        groups.append("contact")
    if tsc.has(ts, tsc.PUSH["x"]):
        groups.append("push")
    if any(tsc.has(ts, f[a]) for f in (tsc.ESTIMATE, tsc.TRUTH) for a in ("roll", "pitch")):
        groups.append("estimator")
    tracking = joint_tracking_error_rad(ts)
    joints = [] if tracking is None else tracking[0]
    if joints:
        groups.append("joints")
    if tsc.has(ts, tsc.GYRO["x"]):
        groups.append("sensors")
    angles = [a for a in tsc.ANGLES if tsc.has(ts, tsc.ESTIMATE[a]) or tsc.has(ts, tsc.TRUTH[a])]
    return _Contents(tsc.task_components(ts.columns), groups, angles, joints)


def _info(
    scenario_name: str,
    variant: str,
    t: np.ndarray,
    ground_friction_note: str | None,
    metrics_source: str,
) -> str:
    info = f"# {scenario_name} / {variant}\n\n{len(t)} control ticks"
    if len(t):
        info += f", {t[0]:.3f} s to {t[-1]:.3f} s"
    if ground_friction_note:
        info += f"\n\nground: {ground_friction_note}"
    if metrics_source == "estimate":
        info += (
            "\n\n**No ground truth** (metrics_source = estimate): the robot, CoM, CP, CoP, "
            "tilt and tasks shown are the controller's belief (EKF or on-board angles, "
            "virtual model, FSRs); the sensors tab shows what the robot reported."
        )
    return info


def write_recording(
    path: str | Path,
    ts: pd.DataFrame,
    urdf_path: str | Path,
    *,
    scenario_name: str,
    variant: str,
    locked_positions: Mapping[str, float] | None = None,
    push_scale_m_per_n: float = 0.01,
    robot_hz: float = 50.0,
    plot_hz: float = 200.0,
    ground_friction_note: str | None = None,
    ball_radius_m: float | None = None,
    metrics_source: str = "truth",
) -> Path:
    """Write the rerun recording of one run to ``path`` (atomically) and return ``path``.

    ``ts`` is the run's time series (one row per control tick, columns as in
    ``timeseries.parquet``); any column may be missing and ``ts`` may have 0 or 1 rows (an
    interrupted run) — the file is valid anyway. Joints absent from ``ts`` (locked ones)
    are drawn at ``locked_positions`` (default 0 rad). ``ball_radius_m`` defaults to the
    lowest height of the ball's centre (it rests on the ground), else 5 cm.
    ``metrics_source = "estimate"`` (a robot without ground truth) says in the run's info
    and the balance tab that the robot, CoM, CP, CoP and tasks are the controller's belief.
    """
    path = Path(path)
    urdf_path = Path(urdf_path)
    locked_positions = dict(locked_positions or {})
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".rrd.tmp")

    n = len(ts)
    t = np.nan_to_num(
        _column(ts, tsc.TIME.name) if tsc.has(ts, tsc.TIME.name) else np.arange(n) * 1e-3
    )
    shapes = urdf_link_shapes(urdf_path)
    contents = _contents(ts)
    info = _info(scenario_name, variant, t, ground_friction_note, metrics_source)

    rec = rr.RecordingStream(APPLICATION_ID, send_properties=True)
    # rerun binds its module function is_enabled(recording) as this method, which its own
    # annotations do not describe
    if not rec.is_enabled():  # type: ignore[misc]
        raise NaowbcError(
            f"cannot write {path}: rerun logging is disabled (RERUN={os.environ.get('RERUN')!r});"
            " unset RERUN, or run without a recording (--no-recording)"
        )
    try:
        blueprint = _blueprint(
            {task: sorted(comps) for task, comps in sorted(contents.tasks.items())},
            contents.groups,
            look_target=_look_target(ts),
            estimator_angles=contents.angles,
            joints=contents.joints,
            estimate=metrics_source == "estimate",
        )
        rec.save(tmp, default_blueprint=blueprint)
        rec.send_recording_name(f"{scenario_name}/{variant}")
        _log_static_scene(rec, shapes, info)
        w = _Writer(rec, t)
        robot = _robot_kinematics(ts, t, robot_hz, urdf_path, sorted(set(shapes) | {"torso"}),
                                  locked_positions)  # fmt: skip
        _log_robot(w, robot, static=n == 0)
        if n:
            com = _com(ts, robot)
            _log_markers(w, ts, robot.rows, com)
            _log_ball(w, ts, robot.rows, ball_radius_m)
            _log_phase(w, ts, robot.rows, com)
            if tsc.has(ts, tsc.PUSH["x"]):
                _log_pushes(w, ts, robot, push_scale_m_per_n)
        rows = _sample_indices(t, plot_hz)
        _plot_tasks(w, ts, rows, contents.tasks)
        _plot_balance(w, ts, rows)
        _plot_contact_and_push(w, ts, rows)
        _plot_estimator(w, ts, rows)
        _plot_joints(w, ts, rows, contents.joints)
        _plot_sensors(w, ts, rows)

        rec.flush()
        rec.disconnect()
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(Exception):
            rec.disconnect()
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise
    return path


# ------------------------------------------------------------------- the 3-D view
@dataclass(frozen=True, eq=False)
class _Robot:
    """The robot's links at the rows the 3-D view shows.

    The robot's links at the rows the 3-D view shows: ``rows`` (at ``robot_hz``),
    ``push_rows`` (those and every change of push), ``fk_rows`` (both); ``poses`` of the
    links and pushed bodies (len(fk_rows), 7) and the model's CoM (len(fk_rows), 3).
    """

    rows: np.ndarray
    push_rows: np.ndarray
    fk_rows: np.ndarray
    poses: dict[str, np.ndarray]
    com: np.ndarray


def _robot_kinematics(
    ts: pd.DataFrame,
    t: np.ndarray,
    robot_hz: float,
    urdf_path: Path,
    links: list[str],
    locked_positions: Mapping[str, float],
) -> _Robot:
    rows = _sample_indices(t, robot_hz)
    push_rows = _push_rows(ts, rows) if tsc.has(ts, tsc.PUSH["x"]) else rows
    fk_rows = np.union1d(rows, push_rows)
    pushed: set[str] = set()
    if tsc.has(ts, tsc.PUSH_BODY.name):
        for names in ts[tsc.PUSH_BODY.name].dropna().astype(str).unique():
            pushed.update(b for b in names.split(",") if b)
    bodies = sorted(set(links) | pushed)
    poses, com = _forward_kinematics(ts, fk_rows, urdf_path, bodies, locked_positions)
    return _Robot(rows, push_rows, fk_rows, poses, com)


def _log_robot(w: _Writer, robot: _Robot, static: bool) -> None:
    """Log ``world/robot/<link>``: each link's world pose.

    ``world/robot/<link>``: each link's world pose at the robot rows (static without
    rows: the neutral robot standing on the ground).
    """
    at = np.searchsorted(robot.fk_rows, robot.rows)
    for link, pose in robot.poses.items():
        entity = f"world/robot/{rr.escape_entity_path_part(link)}"
        if static:
            quaternion = rr.Quaternion(xyzw=pose[0, 3:])
            w.rec.log(entity, rr.Transform3D(translation=pose[0, :3], quaternion=quaternion),
                      static=True)  # fmt: skip
        else:
            w.send(
                entity,
                robot.rows,
                rr.Transform3D.columns(translation=pose[at, :3], quaternion=pose[at, 3:]),
            )


def _com(ts: pd.DataFrame, robot: _Robot) -> np.ndarray:
    """The logged CoM (n, 3), or the model's at the robot's rows when there is none."""
    if tsc.has(ts, tsc.COM["x"]):
        return _stack(ts, tsc.COM.columns)
    com = np.full((len(ts), 3), np.nan)
    com[robot.fk_rows] = robot.com[: len(robot.fk_rows)]
    return com


def _on_ground(xy: np.ndarray) -> np.ndarray:
    """Ground markers (n, 3) at the horizontal positions ``xy`` (n, 2)."""
    return np.column_stack([xy[:, 0], xy[:, 1], np.full(len(xy), _GROUND_Z)])


def _log_markers(w: _Writer, ts: pd.DataFrame, rows: np.ndarray, com: np.ndarray) -> None:
    """Log the CoM, the CP, its target, the CoP and a foot-pose target.

    ``world/com`` and its ground point, the CP, its target and the CoP on the ground,
    and a foot-pose task's target sole position while the task runs.
    """
    w.points("world/com", rows, com, color=_C_COM, radius=0.015)
    w.points("world/com_ground", rows, _on_ground(com), color=_C_COM, radius=0.008)
    for name, family, color in (("cp", tsc.CP, _C_CP), ("cp_target", tsc.CP_TARGET, _C_CP_TARGET),
                                ("cop", tsc.COP, _C_COP)):  # fmt: skip
        if tsc.has(ts, *family.columns):
            w.points(f"world/{name}", rows, _on_ground(_stack(ts, family.columns)), color=color,
                     radius=0.012)  # fmt: skip
    for side in tsc.SIDES:
        columns = tsc.foot_position_columns(side, "desired")
        if tsc.has(ts, *columns):
            w.points(f"world/foot_target_{side}", rows, _stack(ts, columns),
                     color=_C_CP_TARGET, radius=0.01)  # fmt: skip


def _log_ball(w: _Writer, ts: pd.DataFrame, rows: np.ndarray, radius: float | None) -> None:
    """Log ``world/ball`` wherever its position is known.

    ``world/ball`` wherever its position is known; ``radius`` defaults to the lowest
    height of its centre (it rests on the ground), else 5 cm.
    """
    if not tsc.has(ts, *tsc.BALL.columns):
        return
    ball = _stack(ts, tsc.BALL.columns)
    if radius is None:
        zmin = np.nanmin(ball[:, 2]) if np.isfinite(ball[:, 2]).any() else np.nan
        radius = float(zmin) if np.isfinite(zmin) and 0.005 < zmin < 0.5 else 0.05
    known = rows[np.all(np.isfinite(ball[rows]), axis=1)]
    lengths = np.isin(rows, known).astype(np.int64)
    w.rec.log("world/ball",
              rr.Ellipsoids3D.from_fields(colors=[_C_BALL], fill_mode=rr.components.FillMode.Solid),
              static=True)  # fmt: skip
    w.send("world/ball", rows,
           rr.Ellipsoids3D.columns(centers=ball[known], half_sizes=np.full((len(known), 3), radius))
           .partition(lengths))  # fmt: skip


def _log_phase(w: _Writer, ts: pd.DataFrame, rows: np.ndarray, com: np.ndarray) -> None:
    """``world/phase``: the phase as a label above the CoM; ``log/phase``: its changes."""
    if not tsc.has(ts, tsc.PHASE.name):
        return
    phase = ts[tsc.PHASE.name].fillna("").astype(str).to_numpy()
    if not np.any(phase != ""):
        return
    w.points("world/phase", rows, com + np.array([0.0, 0.0, 0.3]), color=(255, 255, 255),
             radius=0.002, labels=list(phase[rows]))  # fmt: skip
    changes = _changes(phase)
    w.send("log/phase", changes,
           rr.TextLog.columns(text=[f"phase: {p or '-'}" for p in phase[changes]],
                              level=["INFO"] * len(changes)))  # fmt: skip


def _changes(values: np.ndarray) -> np.ndarray:
    """Rows whose value differs from the previous row's (and the first row)."""
    if len(values) == 0:
        return np.zeros(0, dtype=np.int64)
    change = np.ones(len(values), dtype=bool)
    change[1:] = values[1:] != values[:-1]
    return np.flatnonzero(change)


def _push_force(ts: pd.DataFrame) -> np.ndarray:
    """The total push (n, 3), N, zero where nothing pushes."""
    return np.nan_to_num(_stack(ts, tsc.PUSH.columns, 0.0))


def _push_rows(ts: pd.DataFrame, robot_rows: np.ndarray) -> np.ndarray:
    """Rows at which to log the push arrow.

    Rows at which to log the push arrow: the robot rows plus every row where the push
    starts, stops or changes (so that a push shorter than a robot frame still shows).
    """
    force = _push_force(ts)
    changes = [_changes(force[:, k]) for k in range(force.shape[1])]
    if tsc.has(ts, tsc.PUSH_BODY.name):
        changes.append(_changes(ts[tsc.PUSH_BODY.name].astype(str).to_numpy()))
    return functools.reduce(np.union1d, changes, robot_rows)


def _log_pushes(w: _Writer, ts: pd.DataFrame, robot: _Robot, scale: float) -> None:
    """Log ``world/push``: an arrow at the pushed body along the push force.

    ``world/push``: an arrow whose tip is at the pushed body (the mean of the bodies'
    origins when several are pushed at once; the CoM for an unknown body), pointing along
    the total push force, at every push row; no arrow while nothing pushes.
    """
    force = _push_force(ts)
    names = (
        ts[tsc.PUSH_BODY.name].fillna("").astype(str).to_numpy()
        if tsc.has(ts, tsc.PUSH_BODY.name)
        else np.full(len(ts), "")
    )
    origins, vectors, labels, lengths = [], [], [], []
    for row in robot.push_rows:
        f = force[row]
        if not np.any(f != 0.0):
            lengths.append(0)
            continue
        k = int(np.searchsorted(robot.fk_rows, row))
        bodies = [b for b in str(names[row]).split(",") if b in robot.poses]
        tip = (
            np.mean([robot.poses[b][k, :3] for b in bodies], axis=0)
            if bodies
            else np.asarray(robot.com[k], dtype=float)
        )
        vec = f * scale
        origins.append(tip - vec)
        vectors.append(vec)
        labels.append(f"{names[row] or 'push'} {np.linalg.norm(f):.1f} N")
        lengths.append(1)
    w.rec.log(
        "world/push",
        rr.Arrows3D.from_fields(colors=[_C_PUSH], radii=[0.006], show_labels=True),
        static=True,
    )
    w.send(
        "world/push",
        robot.push_rows,
        rr.Arrows3D.columns(
            origins=np.reshape(origins, (-1, 3)),
            vectors=np.reshape(vectors, (-1, 3)),
            labels=labels,
        ).partition(np.asarray(lengths, dtype=np.int64)),
    )


# ------------------------------------------------------------------------ the plots
def _plot_tasks(
    w: _Writer, ts: pd.DataFrame, rows: np.ndarray, tasks: Mapping[str, Mapping[int, set[str]]]
) -> None:
    """``plots/<task>/<i>/actual|desired``."""
    for task, comps in sorted(tasks.items()):
        for i, kinds in sorted(comps.items()):
            for kind in sorted(kinds):
                w.scalars(
                    f"plots/{task}/{i}/{kind}",
                    rows,
                    _column(ts, tsc.task_column(task, kind, i)),
                    colors=[_C_ACTUAL if kind == "actual" else _C_DESIRED],
                    names=[f"{task}[{i}] {kind}"],
                )


def _plot_balance(w: _Writer, ts: pd.DataFrame, rows: np.ndarray) -> None:
    """Log the balance plots.

    ``plots/cp/x|y/actual|target``, ``plots/angular_momentum/x|y|z|norm`` and
    ``plots/torso_tilt_deg``.
    """
    for a in ("x", "y"):
        for kind, family, color, name in (
            ("actual", tsc.CP, _C_CP, f"CP {a}"),
            ("target", tsc.CP_TARGET, _C_CP_TARGET, f"CP target {a}"),
        ):
            if tsc.has(ts, family[a]):
                w.scalars(f"plots/cp/{a}/{kind}", rows, _column(ts, family[a]), colors=[color],
                          names=[name])  # fmt: skip
    if tsc.has(ts, *tsc.CAM.columns):
        cam = _stack(ts, tsc.CAM.columns)
        for k, (a, rgb) in enumerate(zip(tsc.XYZ, _XYZ_COLORS, strict=True)):
            w.scalars(f"plots/angular_momentum/{a}", rows, cam[:, k], colors=[rgb],
                      names=[f"CAM {a}"])  # fmt: skip
        w.scalars("plots/angular_momentum/norm", rows, np.linalg.norm(cam, axis=1),
                  colors=[(0, 0, 0)], names=["|CAM|"], widths=[2.0])  # fmt: skip
    if tsc.has(ts, tsc.TORSO_TILT.name):
        w.scalars("plots/torso_tilt_deg", rows, _column(ts, tsc.TORSO_TILT.name),
                  colors=[_C_COM], names=[tsc.TORSO_TILT.label("torso tilt")])  # fmt: skip


def _plot_contact_and_push(w: _Writer, ts: pd.DataFrame, rows: np.ndarray) -> None:
    """Log the contact and push plots.

    ``plots/contact/left|right`` and ``plots/push/x|y|z``, as steps; every change shows,
    not only the ``rows`` sampled.
    """
    step = rr.components.InterpolationMode.StepAfter
    for side, color in zip(tsc.SIDES, (_C_CP, _C_COP), strict=True):
        if tsc.has(ts, tsc.CONTACT[side]):
            flag = _column(ts, tsc.CONTACT[side], 0.0)
            w.scalars(
                f"plots/contact/{side}",
                np.union1d(rows, _changes(flag)),
                flag,
                colors=[color],
                names=[f"{side} contact"],
                interpolation_mode=step,
            )
    if tsc.has(ts, tsc.PUSH["x"]):
        force = _push_force(ts)
        for k, a in enumerate(tsc.XYZ):
            w.scalars(f"plots/push/{a}", np.union1d(rows, _changes(force[:, k])), force[:, k],
                      names=[tsc.PUSH.label(f"push {a}")], interpolation_mode=step)  # fmt: skip


def _plot_estimator(w: _Writer, ts: pd.DataFrame, rows: np.ndarray) -> None:
    """``plots/estimator/roll_deg|pitch_deg|yaw_deg/est|true``, in degrees."""
    for angle in tsc.ANGLES:
        for kind, family, color in (
            ("est", tsc.ESTIMATE, _C_ACTUAL),
            ("true", tsc.TRUTH, _C_DESIRED),
        ):
            if tsc.has(ts, family[angle]):
                w.scalars(f"plots/estimator/{angle}_deg/{kind}", rows,
                          np.degrees(_column(ts, family[angle])), colors=[color],
                          names=[f"{angle} {kind} ({tsc.DEGREES})"])  # fmt: skip


def _plot_sensors(w: _Writer, ts: pd.DataFrame, rows: np.ndarray) -> None:
    """Log the sensor plots.

    ``plots/sensors/gyro|accel|fsr_left|fsr_right/<i>``: what a robot without ground
    truth reported.
    """
    colors = (_C_CP, _C_CP_TARGET, _C_COP, _C_PUSH)
    families = {"gyro": tsc.GYRO, "accel": tsc.ACCEL, **{f"fsr_{s}": tsc.FSR[s] for s in tsc.SIDES}}
    for name, family in families.items():
        for i, column in enumerate(family.columns):
            if tsc.has(ts, column):
                w.scalars(f"plots/sensors/{name}/{i}", rows, _column(ts, column),
                          colors=[colors[i]], names=[family.label(column)])  # fmt: skip


def _plot_joints(w: _Writer, ts: pd.DataFrame, rows: np.ndarray, joints: Iterable[str]) -> None:
    """Log the joint plots.

    ``plots/joints/<joint>/virtual|measured|command``: the virtual model's joints against
    the encoders (the paper's Fig. 7(d)), and the positions sent where they are logged.
    """
    for joint in joints:
        for kind, family, color in (("virtual", tsc.VIRTUAL_POSITION, _C_DESIRED),
                                    ("measured", tsc.MEASURED_POSITION, _C_ACTUAL),
                                    ("command", tsc.COMMAND_POSITION, _C_CP_TARGET)):  # fmt: skip
            if not tsc.has(ts, family[joint]):
                continue
            w.scalars(f"plots/joints/{joint}/{kind}", rows, _column(ts, family[joint]),
                      colors=[color], names=[family.label(f"{joint} {kind}")])  # fmt: skip
