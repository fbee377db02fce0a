"""The supervisor: a separate process that stops the robot when the controller dies.

The supervisor: a separate process that stops the robot when the controller dies
(docs/nao-hardware.md §12).

A stiff robot left alone stays stiff (LoLA and the DCM keep the last command, §8). So a run
on a robot starts a supervisor next to it. The supervisor holds the read end of a pipe whose
write end only the controller holds:

- the controller says ``done`` (its robot was stopped: :attr:`SafeRobot.safe_to_leave`):
  the supervisor exits without ever connecting;
- the pipe ends without ``done`` (the controller crashed, was killed, or gave up with the
  robot still stiff): the supervisor waits until the controller process is gone (it never
  connects while the controller lives and may hold the robot's one client slot), then
  connects through the run's backend factory, takes the robot over as it is (no start
  sequence) and runs the stop sequence (upright and stiff) or a ramp-down (stiff, not
  upright), then exits.

The controller is "gone" when the supervisor's parent process changes (it was started by
the controller; an orphan is re-parented at its parent's death, whether or not the death is
reaped). The supervisor runs in its own session, so a Ctrl-C at the terminal reaches the
controller only.

The controller side::

    supervisor = Supervisor(spec).start()
    try:
        ... the run, on a SafeRobot ...
    finally:
        robot.close()
        supervisor.finish(robot.safe_to_leave)
"""

from __future__ import annotations

import argparse
import dataclasses
import importlib
import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from naowbc.errors import NaowbcError

if TYPE_CHECKING:
    from naowbc.backends.base import Backend

#: How long the supervisor keeps trying to connect after the controller died (s), and how
#: often (s): B-Human's crash watchdog reconnects after ~100 ms (Src/Apps/Nao/Main.cpp).
RECONNECT_TIMEOUT_S = 5.0
RECONNECT_INTERVAL_S = 0.1
#: How often the supervisor checks whether the controller is still alive (s).
POLL_S = 0.05
DONE = b"done\n"


@dataclass(frozen=True)
class RobotSpec:
    """What the supervisor needs to reach and stop the robot.

    What the supervisor needs to reach and stop the robot, all JSON values (it crosses a
    process boundary).

    - ``factory``: ``"module:callable"`` returning a :class:`naowbc.backends.base.Backend`
      when called as ``factory(nao, **kwargs)`` with the model below (every real backend
      maps joints by the model's names), e.g. ``"naowbc.backends.lola:LolaBackend"`` with
      ``{"socket_path": "/tmp/robocup"}``.
    - ``urdf``, ``locked_joints``, ``locked_positions``: the controller's model
      (:func:`naowbc.model.load_model`), for the joint order and limits.
    - ``profile``: the robot version ("v4", "v5", "v6"), for the motors' no-load speeds.
    - ``stop_stiffness``, ``crouch_s``, ``stop_ramp_s``: the run's stop settings.
    - ``reset_q``, ``reset_v``: passed to the backend's ``reset`` on reconnection (a real
      robot ignores them); None: the model's neutral state.
    """

    factory: str
    kwargs: Mapping[str, object] = field(default_factory=dict)
    urdf: str = ""
    locked_joints: tuple[str, ...] = ()
    locked_positions: Mapping[str, float] = field(default_factory=dict)
    profile: str = "v5"
    stop_stiffness: float = 0.0
    crouch_s: float = 2.0
    stop_ramp_s: float = 1.0
    reset_q: tuple[float, ...] | None = None
    reset_v: tuple[float, ...] | None = None

    def to_json(self) -> str:
        """This spec as JSON text."""
        return json.dumps(dataclasses.asdict(self))

    @classmethod
    def from_json(cls, text: str) -> RobotSpec:
        """The spec :meth:`to_json` wrote."""
        data = json.loads(text)
        data["locked_joints"] = tuple(data.get("locked_joints", ()))
        for key in ("reset_q", "reset_v"):
            if data.get(key) is not None:
                data[key] = tuple(data[key])
        return cls(**data)


def load_factory(path: str) -> Callable[..., Backend]:
    """The callable ``"module:callable"`` names (a backend factory, see :class:`RobotSpec`)."""
    module, _, name = path.partition(":")
    if not module or not name:
        raise NaowbcError(f"supervisor: factory {path!r}: expected 'module:callable'")
    return getattr(importlib.import_module(module), name)


def watch(fd: int, controller_alive: Callable[[], bool], poll_s: float = POLL_S) -> str:
    """Block on the pipe ``fd`` until the controller says done or has died.

    Block on the pipe ``fd`` until the controller says done (``"done"``) or has died
    (``"died"``: the pipe ended without ``done`` and ``controller_alive()`` turned False;
    while it is True after the end of the pipe, keep waiting).
    """
    received = b""
    while True:
        chunk = os.read(fd, 64)
        if not chunk:
            break
        received += chunk
        if DONE in received:
            return "done"
    while controller_alive():
        time.sleep(poll_s)
    return "died"


def stop_robot(spec: RobotSpec, log: Callable[[str], None] = print) -> bool:
    """Connect through ``spec``, take the robot over as it is and stop it.

    Connect through ``spec``, take the robot over as it is and stop it. True when the
    robot was left stopped (or was not stiff).
    """
    from naowbc.model import load_model
    from naowbc.robot_description import joint_motors, profile_with_overrides
    from naowbc.safety.config import SafetyConfig
    from naowbc.safety.robot import SafeRobot

    nao = load_model(spec.urdf, spec.locked_joints, dict(spec.locked_positions) or None)
    motors = joint_motors(profile_with_overrides(spec.profile), nao.joint_names)
    config = SafetyConfig(
        crouch_s=spec.crouch_s, stop_stiffness=spec.stop_stiffness, stop_ramp_s=spec.stop_ramp_s
    )
    q = nao.neutral() if spec.reset_q is None else np.array(spec.reset_q)
    v = np.zeros(nao.nv) if spec.reset_v is None else np.array(spec.reset_v)
    factory = load_factory(spec.factory)
    deadline = time.monotonic() + RECONNECT_TIMEOUT_S
    while True:
        try:
            backend = factory(nao, **dict(spec.kwargs))
            robot = SafeRobot(
                backend, nao, motors, config=config,
                on_event=lambda e: log(f"supervisor: {e.kind}: {e.message}"),
            )  # fmt: skip
            robot.reset(q, v, start=False)
            break
        except (OSError, NaowbcError) as exc:
            if time.monotonic() > deadline:
                log(f"supervisor: could not reach the robot: {exc}")
                return False
            time.sleep(RECONNECT_INTERVAL_S)
    robot.close()
    return robot.safe_to_leave


class Supervisor:
    """The controller's handle on its supervisor process (see the module docstring)."""

    def __init__(self, spec: RobotSpec) -> None:
        self.spec = spec
        self.process: subprocess.Popen | None = None
        self._write: int | None = None

    @property
    def pid(self) -> int | None:
        """The supervisor's process id, or None before it is started."""
        return None if self.process is None else self.process.pid

    def start(self) -> Supervisor:
        """Start the supervisor process (before connecting to the robot)."""
        read, write = os.pipe()  # not inheritable: no other child holds the write end
        try:
            self.process = subprocess.Popen(
                [sys.executable, "-m", "naowbc.safety.supervisor",
                 "--fd", str(read), "--controller-pid", str(os.getpid())],
                pass_fds=(read,), stdin=subprocess.PIPE, start_new_session=True,
            )  # fmt: skip
            assert self.process.stdin is not None  # stdin=PIPE
            self.process.stdin.write(self.spec.to_json().encode())
            self.process.stdin.close()
        finally:
            os.close(read)
        self._write = write
        return self

    def finish(self, robot_safe: bool, timeout_s: float = 10.0) -> None:
        """End of the run.

        End of the run. ``robot_safe`` (the robot was stopped): say done and wait for the
        supervisor to exit. Otherwise close the pipe without done: the supervisor stops the
        robot once this process has exited.
        """
        if self._write is None:
            return
        try:
            if robot_safe:
                os.write(self._write, DONE)
        finally:
            os.close(self._write)
            self._write = None
        if robot_safe and self.process is not None:
            self.process.wait(timeout_s)

    def __enter__(self) -> Supervisor:
        return self.start()

    def __exit__(self, *exc_info: object) -> None:
        self.finish(False)


def main(argv: list[str] | None = None) -> int:
    """The supervisor process's entry point (``python -m naowbc.safety.supervisor``)."""
    parser = argparse.ArgumentParser(prog="python -m naowbc.safety.supervisor")
    parser.add_argument("--fd", type=int, required=True)
    parser.add_argument("--controller-pid", type=int, required=True)
    args = parser.parse_args(argv)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    spec = RobotSpec.from_json(sys.stdin.read())

    def alive() -> bool:
        return os.getppid() == args.controller_pid

    if watch(args.fd, alive) == "done":
        return 0
    print("supervisor: the controller died; stopping the robot", file=sys.stderr, flush=True)
    ok = stop_robot(spec, log=lambda m: print(m, file=sys.stderr, flush=True))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
