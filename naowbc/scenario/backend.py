"""The ``backend`` mapping of a scenario.

The ``backend`` mapping of a scenario: which world or robot the controller runs on,
the emulated plant's errors, and the real robots' link and safety settings.

The profile checks (:func:`profile_for`, :func:`check_cycle`) are shared with
``controller.robot_overrides`` (:mod:`naowbc.scenario.schema`): both override mappings
have the shape of :func:`naowbc.robot_description.profile_with_overrides`.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Annotated, Any

from pydantic import BeforeValidator, Field

from naowbc.robot_description import NaoProfile, ProfileError, profile_with_overrides
from naowbc.scenario.fields import Bool, Spec, choice, err, fmt, number

#: The NAO versions each real-robot backend talks to (docs/nao-hardware.md §8): LoLA runs on
#: the NAO6, the DCM through NAOqi on V4/V5.
ROBOT_PROFILES: Mapping[str, tuple[str, ...]] = {"lola": ("v6",), "naoqi": ("v4", "v5")}
_ROBOT_LINKS = {"lola": "a NAO6 through LoLA", "naoqi": "a NAO V4/V5 through the DCM (NAOqi)"}
#: Backends whose controller.dt must be the robot's low-level cycle (docs/nao-hardware.md §6).
CYCLE_BACKENDS = ("emulated", "lola", "naoqi")
_URL_RE = re.compile(r"^tcp://(?P<host>[^\s:/]+):(?P<port>[0-9]{1,5})$")
_URL_ALLOWED = "a NAOqi address tcp://HOST:PORT (port 1-65535), e.g. tcp://127.0.0.1:9559"


def _check_socket(value: Any) -> Any:
    if not isinstance(value, str) or not value.strip():
        raise err("a path of LoLA's UNIX socket (a non-empty string), e.g. /tmp/robocup")
    return value


def _check_url(value: Any) -> Any:
    match = _URL_RE.match(value) if isinstance(value, str) else None
    if match is None or not 1 <= int(match["port"]) <= 65535:
        raise err(_URL_ALLOWED)
    return value


def _check_sign(value: Any) -> Any:
    if isinstance(value, bool) or value not in (-1, 1) or not isinstance(value, (int, float)):
        raise err("-1 or 1 (the factor on LoLA's raw accelerometer; B-Human negates it: -1)")
    return int(value)


class PlantErrorSpec(Spec):
    """Emulated backend: how far the plant differs from the controller's nominal model.

    Each link's mass and CoM and each joint's encoder offset are drawn uniformly within these bounds
    from the run's seed; the controller keeps the nominal model.
    """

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
    rotor_time_constant_s: number(ge=0, le=0.05, unit="s") = Field(
        0.0,
        description="dart backend with actuators: motor: the rotor inertia of the arm and "
        "head motors seen at their joints, J_a = t_m stall_torque / no_load_speed, from "
        "this mechanical time constant t_m in s (0: none; 0..0.05; an assumption, no NAO "
        "value is published); the controller's model carries the same armature",
    )
    plant_error: PlantErrorSpec = Field(
        default_factory=PlantErrorSpec,
        description="emulated backend: the plant's masses, CoMs and encoder offsets "
        "perturbed from the seed (mass_fraction, com_offset_m, encoder_offset_rad)",
    )
    profile_overrides: dict[str, Any] = Field(
        default_factory=dict,
        description="emulated backend: profile parameters to override, e.g. "
        "{gyro_noise: 0.004, latency_cycles: 2} (see naowbc.robot_description); they "
        "change only the plant (what the controller believes is controller.robot_overrides)",
    )
    ground_truth: Bool = Field(
        True,
        description="emulated backend: false reports only the sensors, as a real robot does "
        "(metrics then come from the controller's estimate, metrics_source: estimate)",
    )
    socket: Annotated[str, BeforeValidator(_check_socket)] = Field(
        "/tmp/robocup",
        description="lola backend: path of LoLA's UNIX socket (docs/nao-hardware.md §8.2)",
    )
    url: Annotated[str, BeforeValidator(_check_url)] = Field(
        "tcp://127.0.0.1:9559",
        description="naoqi backend: NAOqi's address, tcp://HOST:PORT",
        json_schema_extra={"pattern": _URL_RE.pattern},
    )
    accel_sign: Annotated[int, BeforeValidator(_check_sign)] = Field(
        -1,
        description="lola backend: -1 or 1, the factor on LoLA's raw accelerometer vector "
        "(its sign is disputed; B-Human negates it: -1; docs/nao-hardware.md §7.2)",
        json_schema_extra={"enum": [-1, 1]},
    )
    start_ramp_s: number(ge=0, unit="s") = Field(
        1.0,
        description="robot backends: stiffness ramp from 0 up at the start, s (>= 0), from "
        "the measured positions",
    )
    stop_stiffness: number(ge=0, le=1) = Field(
        0.0, description="robot backends: stiffness ramped to at the stop, in [0, 1]"
    )
    stop_ramp_s: number(ge=0, unit="s") = Field(
        1.0, description="robot backends: duration of the stiffness ramp at the stop, s (>= 0)"
    )
    watchdog_s: number(gt=0, unit="s") = Field(
        0.1,
        description="robot backends: longest time without a sensor frame before the link "
        "counts as lost (a robot fault), s (> 0; docs/nao-hardware.md §8.2)",
    )


def profile_for(profile: str, overrides: Mapping[str, Any], at: tuple[str, ...]) -> NaoProfile:
    """The profile with ``overrides`` applied.

    The profile with ``overrides`` applied; a bad override is a validation error at
    ``at`` + the override's key path.
    """
    try:
        return profile_with_overrides(profile, overrides)
    except ProfileError as exc:
        raise err(exc.allowed, at=(*at, *exc.key_path.split(".")), value=exc.value) from None


def check_cycle(backend: BackendSpec, dt: float) -> None:
    """Check that a robot's controller.dt is its profile's cycle.

    A robot (emulated or real) takes one command per low-level cycle: controller.dt
    must be the cycle of the backend's profile (with its profile_overrides), and a real
    robot's profile must be one its link talks to.
    """
    if backend.type not in CYCLE_BACKENDS:
        return
    if backend.type in ROBOT_PROFILES and backend.profile not in ROBOT_PROFILES[backend.type]:
        raise err(
            f"one of: {', '.join(ROBOT_PROFILES[backend.type])}: the {backend.type} backend "
            f"talks to {_ROBOT_LINKS[backend.type]}",
            at=("backend", "profile"),
            value=backend.profile,
        )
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
