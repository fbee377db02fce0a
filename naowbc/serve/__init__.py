"""Robots served on loopback: real low-level protocols in front of the emulated NAO.

For testing hardware backends without hardware (docs/design.md §6): ``naowbc serve lola``,
``naowbc serve naoqi``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, cast

if TYPE_CHECKING:
    from naowbc.backends.base import EmulatedObservation, PositionCommand
    from naowbc.backends.emulated import EmulatedBackend


def emulated_cycle(backend: EmulatedBackend, command: PositionCommand) -> EmulatedObservation:
    """One cycle of a served robot's emulated NAO under ``command``."""
    # a served robot keeps its ground truth: its steps return EmulatedObservation
    return cast("EmulatedObservation", backend.step(command, backend.info.control_period_s))
