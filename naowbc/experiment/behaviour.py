"""What the controller is asked to do at each tick: contact set, active tasks, targets.

A behaviour maps time to :class:`~naowbc.control.references.References`, the controller's
typed input. :class:`Balance` holds the initial stance; :class:`Kick` is the paper's
dynamic kick (Sec. VI-B, VII-D) as explicit phases.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from naowbc.control.references import (
    CapturePointTarget,
    FootPoseTarget,
    PostureTarget,
    References,
    Targets,
)
from naowbc.control.robot_state import RobotState
from naowbc.control.stance import support_centre_world, support_feet
from naowbc.control.tasks import foot_pose_task_name

if TYPE_CHECKING:
    from naowbc.scenario import KickSpec, OneFootSpec

OTHER = {"left": "right", "right": "left"}


@dataclass(frozen=True, eq=False)
class Segment:
    """A sinusoidal (1 − cos) move from ``start`` to ``end``.

    A sinusoidal (1 − cos) move from ``start`` to ``end`` over ``[t0, t0 + duration]``:
    position and velocity are continuous, velocity is zero at both ends.
    """

    t0: float
    duration: float
    start: np.ndarray
    end: np.ndarray

    @property
    def t1(self) -> float:
        """The end time of the segment, s."""
        return self.t0 + self.duration

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(position, velocity, acceleration) at ``t`` (clamped to the segment)."""
        s = min(max((t - self.t0) / self.duration, 0.0), 1.0)
        delta = self.end - self.start
        w = math.pi / self.duration
        pos = self.start + delta * 0.5 * (1.0 - math.cos(math.pi * s))
        inside = 0.0 < s < 1.0
        vel = delta * 0.5 * w * math.sin(math.pi * s) if inside else np.zeros_like(delta)
        acc = delta * 0.5 * w * w * math.cos(math.pi * s) if inside else np.zeros_like(delta)
        return pos, vel, acc


class Balance:
    """Stand still on the initial support; a foot-pose task holds its foot's initial pose."""

    def __init__(
        self,
        initial: RobotState,
        support: str,
        com_height_m: float | None = None,
        cp_target_xy: np.ndarray | None = None,
    ) -> None:
        feet = support_feet(support)
        targets = Targets.standing(initial, feet, com_height_m, cp_target_xy)
        self._refs = References(feet, targets, "balance")

    def references(self, time_s: float, state: RobotState | None = None) -> References:
        """The references, the same at every time."""
        return self._refs


@dataclass(frozen=True)
class KickTiming:
    """Phase start times (s), derived from a kick spec."""

    shift: float
    settle: float
    switch: float
    lift: float
    windup: float
    swing: float
    recover: float
    hold: float

    @classmethod
    def from_spec(cls, spec: KickSpec) -> KickTiming:
        """Each phase starts when the one before it ends, from ``spec.shift_start``."""
        starts = [spec.shift_start]
        for duration in (spec.shift_duration, spec.settle_duration, spec.switch_duration,
                         spec.lift_duration, spec.windup_duration, spec.swing_duration,
                         spec.recover_duration):  # fmt: skip
            starts.append(starts[-1] + duration)
        return cls(*starts)


class Kick:
    """The dynamic kick.

    The dynamic kick: double support → CP shift → settle → contact switch → lift → wind-up →
    swing → recover → hold (see :class:`naowbc.scenario.KickSpec`).

    Tasks: the swing foot's ``foot_pose_<side>`` task is active from the switch on; before,
    that foot is a contact. During the switch the torque blends from the double-support
    solution to the single-support one with a sinusoidal weight, so the torque is
    continuous across the change of contact set.
    """

    def __init__(
        self,
        initial: RobotState,
        spec: KickSpec,
        task_names: Iterable[str],
        com_height_m: float | None = None,
    ) -> None:
        self.spec = spec
        self.stance = spec.stance
        self.swing_side = OTHER[self.stance]
        self.swing_task = foot_pose_task_name(self.swing_side)
        targets = Targets.standing(initial, ("left", "right"), com_height_m, None)
        feet_pos = {side: foot.position_world for side, foot in targets.foot_pose.items()}
        feet_rot = {side: foot.rotation_world for side, foot in targets.foot_pose.items()}
        self.timing = self._timing(spec)
        t = self.timing.shift
        stance_centre = support_centre_world(feet_pos, feet_rot, (self.stance,))
        assert targets.capture_point is not None  # Targets.standing sets it
        self.cp_shift = Segment(t, spec.shift_duration, targets.capture_point.position_xy,
                                stance_centre)  # fmt: skip
        self.ground = float(feet_pos[self.stance][2])
        self._build_swing(feet_pos[self.swing_side], feet_rot[self.swing_side])
        self._rebased = False
        self.base_targets = targets
        self.all_tasks = frozenset(task_names)
        if self.swing_task not in self.all_tasks:
            raise ValueError(f"a kick needs a {self.swing_task} task in the task list")
        self._double_support_tasks = self.all_tasks - {self.swing_task}

    @staticmethod
    def _timing(spec: KickSpec) -> KickTiming:
        return KickTiming.from_spec(spec)

    def _build_swing(self, p0: np.ndarray, rotation: np.ndarray) -> None:
        """The swing sole's segments from its pose ``p0`` at the switch."""
        spec, t = self.spec, self.timing
        lifted = p0 + np.array([0.0, 0.0, spec.lift_height])
        back = lifted - np.array([spec.windup_back, 0.0, 0.0])
        front = back + np.array([spec.swing_distance, 0.0, 0.0])
        self.foot_segments: tuple[tuple[str, Segment], ...] = (
            ("lift", Segment(t.lift, spec.lift_duration, p0, lifted)),
            ("windup", Segment(t.windup, spec.windup_duration, lifted, back)),
            ("swing", Segment(t.swing, spec.swing_duration, back, front)),
            ("recover", Segment(t.recover, spec.recover_duration, front, lifted)),
        )
        self.foot_rotation = rotation

    @property
    def phases(self) -> tuple[tuple[str, float], ...]:
        """The kick's phases and their start times (s), in order."""
        t = self.timing
        return (("balance", 0.0), ("shift", t.shift), ("settle", t.settle),
                ("switch", t.switch), ("lift", t.lift),
                ("windup", t.windup), ("swing", t.swing), ("recover", t.recover),
                ("hold", t.hold))  # fmt: skip

    def phase(self, time_s: float) -> str:
        """The phase the kick is in at ``time_s``."""
        name = "balance"
        for phase, start in self.phases:
            if time_s >= start - 1e-12:
                name = phase
        return name

    def swing_foot_target(self, time_s: float) -> FootPoseTarget:
        """The swing sole's pose target at ``time_s``, world axes."""
        segment = self.foot_segments[0][1]
        for _, seg in self.foot_segments:
            if time_s >= seg.t0 - 1e-12:
                segment = seg
        pos, vel, acc = segment.at(time_s)
        return FootPoseTarget(pos, self.foot_rotation, np.concatenate((vel, np.zeros(3))),
                              np.concatenate((acc, np.zeros(3))))  # fmt: skip

    def _cp_target(self, time_s: float) -> CapturePointTarget:
        return CapturePointTarget(self.cp_shift.at(time_s)[0], self.ground)

    def references(self, time_s: float, state: RobotState | None = None) -> References:
        """``state``: the controller's latest state.

        At the switch the swing trajectory is re-based on the swing sole's pose in it, so the swing
        foot starts from where the controller has it (on a position-controlled robot the virtual
        model's foot sits a few mm off its initial pose after seconds of double support; pulling it
        back would press the real foot into the ground).
        """
        phase = self.phase(time_s)
        if state is not None and not self._rebased and time_s >= self.timing.switch - 1e-12:
            foot = state.feet[self.swing_side]
            self._build_swing(foot.position_world.copy(), foot.rotation_world.copy())
            # hold the posture the robot has reached on the stance foot, not the initial
            # double-support one (0.4 rad away after the CP shift)
            self.base_targets = dataclasses.replace(
                self.base_targets, posture=PostureTarget(state.q[7:].copy())
            )
            self._rebased = True
        targets = dataclasses.replace(self.base_targets, capture_point=self._cp_target(time_s))
        double = References(("left", "right"), targets, phase, self._double_support_tasks)
        if phase in ("balance", "shift", "settle"):
            return double
        single_targets = targets.with_foot_pose(self.swing_side, self.swing_foot_target(time_s))
        single = References((self.stance,), single_targets, phase, self.all_tasks)
        if phase == "switch":
            s = (time_s - self.timing.switch) / self.spec.switch_duration
            alpha = 0.5 * (1.0 - math.cos(math.pi * min(max(s, 0.0), 1.0)))
            return dataclasses.replace(single, blend=(double, alpha))
        return single


class OneFootStand(Kick):
    """Stand, shift onto one foot and hold (see :class:`naowbc.scenario.OneFootSpec`).

    Stand, shift onto one foot and hold (see :class:`naowbc.scenario.OneFootSpec`): the
    kick's double support → CP shift → settle → contact switch → lift, then hold on the
    stance foot with the free sole ``lift_height`` up, to the end of the run.
    """

    # a OneFootStand is built from a OneFootSpec (the kick's first phases), not a KickSpec;
    # it overrides every step of Kick that reads the spec's kick-only keys
    @staticmethod
    def _timing(spec: OneFootSpec) -> KickTiming:  # type: ignore[override]
        starts = [spec.shift_start]
        for duration in (spec.shift_duration, spec.settle_duration, spec.switch_duration,
                         spec.lift_duration):  # fmt: skip
            starts.append(starts[-1] + duration)
        shift, settle, switch, lift, hold = starts
        return KickTiming(shift, settle, switch, lift, windup=hold, swing=hold, recover=hold,
                          hold=hold)  # fmt: skip

    def _build_swing(self, p0: np.ndarray, rotation: np.ndarray) -> None:
        lifted = p0 + np.array([0.0, 0.0, self.spec.lift_height])
        self.foot_segments = (
            ("lift", Segment(self.timing.lift, self.spec.lift_duration, p0, lifted)),
        )
        self.foot_rotation = rotation

    @property
    def phases(self) -> tuple[tuple[str, float], ...]:
        """The stand's phases and their start times (s), in order."""
        t = self.timing
        return (("balance", 0.0), ("shift", t.shift), ("settle", t.settle),
                ("switch", t.switch), ("lift", t.lift), ("hold", t.hold))  # fmt: skip
