"""The scenario's backend, ready to drive (docs/design.md §6).

The scenario's backend, ready to drive: a simulation as it is; a robot (no ground truth)
behind the safety layer, watched by a supervisor process (docs/design.md §6).

On a robot the controller never talks to the backend directly: :class:`SafeRobot` starts
it (upright check, stiffness ramp), sanitizes every command, checks every reading, catches
falls and stops it at the end. A simulation starts in the scenario's state and needs none
of that, and wrapping it would move the stored results (the start ramp adds a second, the
step limit reshapes fast commands), so it is driven as it is.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING

from naowbc.actuators import JointMotors
from naowbc.backends.base import Backend
from naowbc.backends.registry import make_backend, reconnection
from naowbc.model import NaoModel
from naowbc.safety import SafeRobot, SafetyConfig
from naowbc.safety.robot import SafetyEvent
from naowbc.safety.supervisor import RobotSpec, Supervisor

if TYPE_CHECKING:
    from naowbc.scenario import Scenario


def safety_config(scenario: Scenario) -> SafetyConfig:
    """The start and stop settings of ``scenario.backend``."""
    b = scenario.backend
    return SafetyConfig(
        start_ramp_s=b.start_ramp_s, stop_stiffness=b.stop_stiffness, stop_ramp_s=b.stop_ramp_s
    )


def supervisor_spec(scenario: Scenario, nao: NaoModel) -> RobotSpec | None:
    """What a supervisor needs to reach and stop the scenario's robot, or None.

    What a supervisor needs to reach and stop the scenario's robot, or None when no other
    process can reach it (an in-process emulated robot).
    """
    link = reconnection(scenario)
    if link is None:
        return None
    factory, kwargs = link
    b = scenario.backend
    return RobotSpec(
        factory=factory,
        kwargs=kwargs,
        urdf=str(nao.urdf_path),
        locked_joints=tuple(nao.locked_joints),
        locked_positions=dict(nao.locked_joints),
        profile=b.profile,
        stop_stiffness=b.stop_stiffness,
        stop_ramp_s=b.stop_ramp_s,
    )


@contextmanager
def connected(
    scenario: Scenario,
    nao: NaoModel,
    motors: JointMotors,
    on_event: Callable[[SafetyEvent], None] | None = None,
) -> Iterator[Backend]:
    """Yield the scenario's backend; on leaving, stop a robot safely.

    Yield the scenario's backend; on leaving, a robot is stopped (stop sequence) and its
    supervisor told whether it is safe (if not, the supervisor stops it once this process
    has gone).
    """
    backend = make_backend(scenario, nao)
    if backend.info.has_ground_truth:
        with backend:
            yield backend
        return
    spec = supervisor_spec(scenario, nao)
    supervisor = None if spec is None else Supervisor(spec).start()
    robot = SafeRobot(
        backend,
        nao,
        motors,
        target_stiffness=scenario.controller.stiffness,
        config=safety_config(scenario),
        on_event=on_event,
    )
    try:
        with robot:
            yield robot
    finally:
        if supervisor is not None:
            supervisor.finish(robot.safe_to_leave)
