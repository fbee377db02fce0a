"""Which backend a scenario's ``backend.type`` names (docs/design.md §6): a small registry.

:data:`BACKENDS` maps a type to a factory ``(scenario, nao) -> Backend``. A factory imports
its adapter (and so its SDK) only when called, so this module imports neither dartpy nor a
robot library. A new adapter adds one line to :data:`BACKENDS` (or calls
:func:`register_backend`); :func:`make_backend` refuses an unregistered type with a message
that lists the registered ones.

The scenario is read duck-typed (``scenario.backend.*``, ``scenario.ball``,
``scenario.seed``): the backends layer does not import the experiment layer.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any, TypedDict

import numpy as np

from naowbc.actuators import JointMotors
from naowbc.backends.base import Backend
from naowbc.errors import NaowbcError
from naowbc.model import NaoModel
from naowbc.robot_description import NaoProfile, joint_motors, profile_with_overrides

if TYPE_CHECKING:
    from naowbc.scenario import Scenario

__all__ = [
    "BACKENDS",
    "BackendFactory",
    "actuator_motors",
    "make_backend",
    "plant_profile",
    "reconnection",
    "register_backend",
]

BackendFactory = Callable[[Any, NaoModel], Backend]


def plant_profile(scenario: Scenario) -> NaoProfile:
    """The robot as a simulated backend plays it.

    The robot as a simulated backend plays it: ``backend.profile`` with
    ``backend.profile_overrides`` (the controller does not see these).
    """
    return profile_with_overrides(scenario.backend.profile, scenario.backend.profile_overrides)


def actuator_motors(scenario: Scenario, nao: NaoModel) -> JointMotors:
    """The motors as the torque-controlled simulation plays them.

    The motors as the torque-controlled simulation plays them: the robot version's
    (``backend.actuators: motor``) or ideal sources at their stall torques (``ideal``).
    """
    motors = joint_motors(plant_profile(scenario), nao.joint_names)
    return motors if scenario.backend.actuators == "motor" else motors.ideal()


# Joints whose rotors the dart backend can model (backend.rotor_time_constant_s): the arms
# and the head. On a leg, whose foot's contact impulses DART computes without the rotor
# (the rotor is an implicit damping of the joint, see DartBackend), the rotor becomes a
# pseudo-force: with rotors on every joint the kick falls (README, issue 10).
ROTOR_JOINT_PARTS = ("Head", "Shoulder", "Elbow", "Wrist", "Hand")


def rotor_inertia(scenario: Scenario, nao: NaoModel) -> np.ndarray | None:
    """The rotor inertia at ``nao``'s joints (kg·m², na), or None without rotors.

    The scenario's ``backend.rotor_time_constant_s`` on the dart backend's motors
    (:meth:`~naowbc.actuators.JointMotors.rotor_inertia_kgm2`), on the arm and head joints
    (:data:`ROTOR_JOINT_PARTS`); None on other backends or with no time constant.
    """
    backend = scenario.backend
    if backend.type != "dart" or backend.rotor_time_constant_s == 0.0:
        return None
    inertia = actuator_motors(scenario, nao).rotor_inertia_kgm2(backend.rotor_time_constant_s)
    on_rotor = [any(part in name for part in ROTOR_JOINT_PARTS) for name in nao.joint_names]
    return np.where(on_rotor, inertia, 0.0)


def _ball(
    scenario: Scenario,
) -> tuple[tuple[float, float, tuple[float, ...]] | None, tuple[float, float]]:
    ball = scenario.ball
    if ball is None:
        return None, (0.0, 0.0)
    return (ball.mass, ball.radius, tuple(ball.position)), (
        ball.linear_damping,
        ball.angular_damping,
    )


def _dart(scenario: Scenario, nao: NaoModel) -> Backend:
    from naowbc.backends.dart import DartBackend

    ball, damping = _ball(scenario)
    return DartBackend(
        nao,
        physics_dt=scenario.backend.physics_dt,
        ground_friction=scenario.backend.ground_friction,
        ball=ball,
        ball_damping=damping,
        motors=actuator_motors(scenario, nao),
        rotor_inertia=rotor_inertia(scenario, nao),
    )


def _emulated(scenario: Scenario, nao: NaoModel) -> Backend:
    from naowbc.backends.emulated import EmulatedBackend, PlantError

    ball, damping = _ball(scenario)
    error = scenario.backend.plant_error
    return EmulatedBackend(
        nao,
        profile=plant_profile(scenario),
        seed=scenario.seed,
        physics_dt=scenario.backend.physics_dt,
        ground_friction=scenario.backend.ground_friction,
        ball=ball,
        ball_damping=damping,
        plant_error=PlantError(error.mass_fraction, error.com_offset_m, error.encoder_offset_rad),
        ground_truth=scenario.backend.ground_truth,
    )


class _LolaKwargs(TypedDict):
    socket_path: str
    watchdog_s: float
    accel_sign: float


class _NaoqiKwargs(TypedDict):
    url: str
    version: str
    watchdog_s: float


def _lola_kwargs(scenario: Scenario) -> _LolaKwargs:
    b = scenario.backend
    return {"socket_path": b.socket, "watchdog_s": b.watchdog_s, "accel_sign": float(b.accel_sign)}


def _lola(scenario: Scenario, nao: NaoModel) -> Backend:
    from naowbc.backends.lola import LolaBackend

    return LolaBackend(nao, **_lola_kwargs(scenario))


def _naoqi_kwargs(scenario: Scenario) -> _NaoqiKwargs:
    b = scenario.backend
    return {"url": b.url, "version": b.profile, "watchdog_s": b.watchdog_s}


def _naoqi(scenario: Scenario, nao: NaoModel) -> Backend:
    from naowbc.backends.naoqi import NaoqiBackend

    return NaoqiBackend(nao, **_naoqi_kwargs(scenario))


#: ``backend.type`` → factory. One line per adapter.
BACKENDS: dict[str, BackendFactory] = {
    "dart": _dart,
    "emulated": _emulated,
    "lola": _lola,
    "naoqi": _naoqi,
}


#: Robots another process can reach again (a supervisor stops them if the controller dies):
#: ``backend.type`` → (``"module:class"`` called as ``class(nao, **kwargs)``, kwargs from the
#: scenario, JSON values).
RECONNECTABLE: dict[str, tuple[str, Callable[[Scenario], Mapping[str, object]]]] = {
    "lola": ("naowbc.backends.lola:LolaBackend", _lola_kwargs),
    "naoqi": ("naowbc.backends.naoqi:NaoqiBackend", _naoqi_kwargs),
}


def reconnection(scenario: Scenario) -> tuple[str, Mapping[str, object]] | None:
    """How another process reaches the scenario's robot again, or None (a simulation)."""
    entry = RECONNECTABLE.get(scenario.backend.type)
    return None if entry is None else (entry[0], entry[1](scenario))


def register_backend(kind: str, factory: BackendFactory) -> None:
    """Make ``backend.type: kind`` build its backend with ``factory(scenario, nao)``."""
    BACKENDS[kind] = factory


def make_backend(scenario: Scenario, nao: NaoModel) -> Backend:
    """The backend ``scenario.backend.type`` names, for the controller's model ``nao``."""
    kind = scenario.backend.type
    factory = BACKENDS.get(kind)
    if factory is not None:
        return factory(scenario, nao)
    raise NaowbcError(f"backend {kind!r}: unknown; registered: " + ", ".join(BACKENDS))
