"""One exception family. Messages say what was wrong and what is allowed."""

from __future__ import annotations


class NaowbcError(Exception):
    """Base of every error naowbc raises on purpose. Exit code 1 unless a subclass says."""

    exit_code = 1


class ScenarioError(NaowbcError):
    """Bad input in a scenario file: exit code 2, no traceback.

    The message names the file, the key path (``controller.tasks[2].kp``), the bad value
    and what is allowed.
    """

    exit_code = 2

    def __init__(self, file: str, key_path: str, value: object, allowed: str) -> None:
        self.file = file
        self.key_path = key_path
        self.value = value
        self.allowed = allowed
        super().__init__(f"{file}: {key_path or '<root>'} = {value!r}: {allowed}")


class ModelError(NaowbcError):
    """A model file or frame/joint name that cannot be used."""


class DivergenceError(NaowbcError):
    """The simulation produced non-finite or exploding state or torques (exit code 3)."""

    exit_code = 3


class RobotFault(NaowbcError):
    """A real (or served) robot misbehaved.

    A real (or served) robot misbehaved: a sensor value non-finite or out of range, a
    malformed, truncated or incomplete message, no message within the watchdog, frozen
    sensors, a lost connection, a joint's temperature status at 2 or above. Exit code 4;
    the run is kept in a folder labelled ``robot_fault``. ``kind`` names the fault in one
    word (``watchdog``, ``malformed``, ``missing_key``, ``non_finite``, ``out_of_range``,
    ``frozen``, ``connection``, ``temperature``).
    """

    exit_code = 4

    def __init__(self, kind: str, message: str) -> None:
        self.kind = kind
        super().__init__(f"robot fault ({kind}): {message}")
