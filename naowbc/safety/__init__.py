"""The safety layer between every controller and every robot.

The safety layer between every controller and every robot (docs/design.md §6,
docs/nao-hardware.md §12).

- :mod:`~naowbc.safety.config`: the named thresholds and :class:`SafetyConfig`;
- :mod:`~naowbc.safety.sanitize`: what a command may be when it leaves (pure);
- :mod:`~naowbc.safety.checks`: what makes a reading a fault or a warning;
- :mod:`~naowbc.safety.sequences`: start ramp, stop sequence, fall protection, chest button;
- :mod:`~naowbc.safety.robot`: :class:`SafeRobot`, the layer as a backend;
- :mod:`~naowbc.safety.supervisor`: the process that stops the robot if the controller dies
  (import it from there: it also runs as ``python -m naowbc.safety.supervisor``, so the
  package does not import it).
"""

from naowbc.safety.config import JointLimits, SafetyConfig, joint_limits
from naowbc.safety.robot import NonFiniteCommand, SafeRobot, SafetyEvent, StopRequested

__all__ = [
    "JointLimits",
    "NonFiniteCommand",
    "SafeRobot",
    "SafetyConfig",
    "SafetyEvent",
    "StopRequested",
    "joint_limits",
]
