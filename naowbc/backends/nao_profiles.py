"""Moved: the robot description is :mod:`naowbc.robot_description` (docs/design.md §6: the
description the controller uses is kept apart from any backend). Re-exported here so that
older imports keep working."""

from naowbc.robot_description import (  # noqa: F401
    COULOMB_FRACTION_OF_STALL,
    PROFILES,
    Motor,
    NaoProfile,
    ProfileError,
    PT2Target,
    joint_motors,
    profile_with_overrides,
    servo_delays_s,
)
