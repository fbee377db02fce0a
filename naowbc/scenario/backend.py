"""The ``backend`` mapping of a scenario: which world or robot the controller runs on, and
the emulated plant's errors.

The profile checks (:func:`profile_for`, :func:`check_cycle`) read ``profile_overrides``
with :func:`naowbc.backends.nao_profiles.profile_with_overrides`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from pydantic import Field

from naowbc.backends.nao_profiles import NaoProfile, ProfileError, profile_with_overrides
from naowbc.scenario.fields import Spec, choice, err, fmt, number

#: Backends whose controller.dt must be the robot's low-level cycle (docs/nao-hardware.md §6).
CYCLE_BACKENDS = ("emulated",)


class PlantErrorSpec(Spec):
    """Emulated backend: how far the plant differs from the controller's nominal model. Each
    link's mass and CoM and each joint's encoder offset are drawn uniformly within these
    bounds from the run's seed; the controller keeps the nominal model."""

    mass_fraction: number(ge=0, lt=1) = Field(
        0.0, description="each link's mass is scaled by 1 + u, |u| <= this; 0 <= x < 1"
    )
    com_offset_m: number(ge=0, le=0.05, unit="m") = Field(
        0.0, description="each link's CoM moves by up to this along each axis, m; 0..0.05"
    )
    encoder_offset_rad: number(ge=0, le=0.1, unit="rad") = Field(
        0.0, description="each encoder reads its joint plus a constant offset up to this, rad"
    )


class BackendSpec(Spec):
    """Which world or robot the controller runs on."""

    type: choice("dart", "emulated", "lola", "naoqi") = Field(
        "dart", description="dart | emulated | lola | naoqi"
    )
    physics_dt: number(gt=0, le=0.01, unit="s") = Field(
        0.001, description="simulation step in s; 0 < physics_dt <= 0.01"
    )
    ground_friction: number(gt=0) = Field(
        0.7, description="Coulomb friction coefficient of the ground; a finite number > 0"
    )
    profile: choice("v4", "v5", "v6") = Field(
        "v5",
        description="NAO version: v4 | v5 (10 ms cycle) | v6 (12 ms cycle); its motors on "
        "every backend, its cycle, servos and sensors on the emulated one",
    )
    actuators: choice("motor", "ideal") = Field(
        "motor",
        description="dart backend: motor (each joint inside its DC motor's torque-speed "
        "envelope, with gearbox friction) | ideal (stall torque only: the paper's Sec. VI "
        "fully torque-controllable robot)",
    )
    plant_error: PlantErrorSpec = Field(
        default_factory=PlantErrorSpec,
        description="emulated backend: the plant's masses, CoMs and encoder offsets "
        "perturbed from the seed (mass_fraction, com_offset_m, encoder_offset_rad)",
    )
    profile_overrides: dict[str, Any] = Field(
        default_factory=dict,
        description="emulated backend: profile parameters to override, e.g. "
        "{gyro_noise: 0.004, latency_cycles: 2} (see naowbc.backends.nao_profiles)",
    )


def profile_for(profile: str, overrides: Mapping[str, Any], at: tuple[str, ...]) -> NaoProfile:
    """The profile with ``overrides`` applied; a bad override is a validation error at
    ``at`` + the override's key path."""
    try:
        return profile_with_overrides(profile, overrides)
    except ProfileError as exc:
        raise err(exc.allowed, at=(*at, *exc.key_path.split(".")), value=exc.value) from None


def check_cycle(backend: BackendSpec, dt: float) -> None:
    """A robot (emulated or real) takes one command per low-level cycle: controller.dt
    must be the cycle of the backend's profile (with its profile_overrides)."""
    if backend.type not in CYCLE_BACKENDS:
        return
    profile = profile_for(
        backend.profile, backend.profile_overrides, ("backend", "profile_overrides")
    )
    if abs(dt - profile.cycle_s) > 1e-9:
        robot = "an emulated NAO" if backend.type == "emulated" else "a NAO"
        raise err(
            f"the {backend.profile} cycle, {fmt(profile.cycle_s)} s: {robot} takes one "
            "command per low-level cycle",
            at=("controller", "dt"),
            value=dt,
        )
