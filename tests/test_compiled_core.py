"""The compiled core (naowbc._core) against the Python reference, and the held-set update.

The two cores compute the same quantities by the same formulas in a different order of
floating-point operations (Eigen's kernels against numpy's BLAS and LAPACK), so they agree
to round-off, not bit for bit. Each comparison is relative to the quantity's own scale
(its largest entry): :data:`STATE_RTOL` for the rigid-body quantities and task terms (one
pass of Pinocchio's recursions and a 3×3 inverse; measured ≤ 9e-15, the CAM drift),
:data:`TICK_RTOL` for the contact model and the torque (Cholesky and eigen-decompositions
of Φ, whose condition number of ~1e4-1e6 multiplies the round-off; measured ≤ 3e-13, the
torque with held joints in double support). Both leave a factor of 100 or more for
another BLAS kernel's rounding.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
import pytest

import naowbc.errors
from naowbc.control.compiled import CORE_ENV, CompiledCore, default_core
from naowbc.control.contact import contact_dynamics, hold_joints
from naowbc.control.controller import WboscController
from naowbc.control.references import FootPoseTarget, PostureTarget, Targets
from naowbc.control.robot_state import compute_robot_state
from naowbc.control.stance import standing_configuration
from naowbc.control.tasks import (
    CamTask,
    CapturePointTarget,
    CapturePointTask,
    ComHeightTarget,
    ComHeightTask,
    FlywheelCamTask,
    FootPoseTask,
    PostureTask,
    TaskTerms,
)
from naowbc.control.wbosc import wbosc_torque
from tests.test_dynamics import kkt_acceleration

STATE_RTOL = 1e-12  # rigid-body quantities and task terms, of each quantity's scale
TICK_RTOL = 1e-10  # contact model and torque, of each quantity's scale
ACC_TOL = 1e-7  # m/s², rad/s²: the KKT check of tests/test_wbosc.py
N_STATES = 12  # random states per support

STATE_FIELDS = (
    "mass_matrix_inv", "bias", "com_world", "com_velocity_world", "centroidal_map",
    "centroidal_map_dot_v", "centroidal_inertia", "centroidal_inertia_dot_ang",
    "torso_rotation_world",
)  # fmt: skip
FRAME_FIELDS = ("rotation_world", "position_world", "jacobian_local", "drift_local")
TERM_FIELDS = ("jacobian", "drift", "desired_acceleration", "actual", "desired", "error")


def assert_close(actual, expected, rtol, what):
    scale = max(float(np.abs(expected).max(initial=0.0)), 1e-300)
    err = float(np.abs(np.asarray(actual) - expected).max(initial=0.0))
    assert err <= rtol * scale, f"{what}: {err:.3g} > {rtol:g} × {scale:.3g}"


def random_state(nao, rng, support, speed=0.5):
    q = standing_configuration(nao, support)
    q = pin.integrate(nao.model, q, 0.1 * rng.standard_normal(nao.nv))
    return q, speed * rng.standard_normal(nao.nv)


def stack(feet):
    tasks = [ComHeightTask(100.0, 20.0), CapturePointTask(2.0), CamTask(20.0)]
    if len(feet) == 1:
        tasks.append(FootPoseTask("right", 200.0, 30.0, yaw=False))
    return [*tasks, PostureTask(50.0, 10.0)]


def targets(s, rng):
    right = s.feet["right"]
    return Targets(
        com_height=ComHeightTarget(float(s.com_world[2]) - 0.01, 0.02, 0.1),
        capture_point=CapturePointTarget(s.com_world[:2] + 0.01 * rng.standard_normal(2),
                                         float(s.feet["left"].position_world[2])),
        posture=PostureTarget(s.q[7:] + 0.1 * rng.standard_normal(s.nv - 6),
                              0.1 * rng.standard_normal(s.nv - 6)),
        foot_pose={"right": FootPoseTarget(
            right.position_world + [0.02, -0.01, 0.01],
            pin.utils.rotate("y", 0.1) @ right.rotation_world,
            rng.standard_normal(6), rng.standard_normal(6),
        )},
    )  # fmt: skip


def assert_same_tick(nao, python, compiled, rtol=TICK_RTOL):
    for name in STATE_FIELDS:
        assert_close(getattr(compiled.state, name), getattr(python.state, name), STATE_RTOL, name)
    for side in ("left", "right"):
        for name in FRAME_FIELDS:
            expected = getattr(python.state.feet[side], name)
            actual = getattr(compiled.state.feet[side], name)
            assert_close(actual, expected, STATE_RTOL, f"{side} {name}")
    for t_p, t_c in zip(python.terms, compiled.terms, strict=True):
        assert (t_c.name, t_c.joint_space) == (t_p.name, t_p.joint_space)
        for name in TERM_FIELDS:
            assert_close(getattr(t_c, name), getattr(t_p, name), STATE_RTOL, f"{t_p.name} {name}")
    c_p, c_c = python.contact, compiled.contact
    assert c_c.held_joints == c_p.held_joints
    assert c_c.feet == c_p.feet
    for name in ("jacobian", "drift", "projected_inv_mass", "free_acceleration", "phi",
                 "inertia", "jacobian_dyn_inv"):  # fmt: skip
        assert_close(getattr(c_c, name), getattr(c_p, name), rtol, name)
    # B is unique only up to an orthogonal factor in double support: compare B Bᵀ = Φ and
    # K Kᵀ = P Uᵀ Φ⁺ U P, which are not
    assert_close(c_c.phi_factor @ c_c.phi_factor.T, c_p.phi, rtol, "B Bᵀ")
    assert_close(c_c.whitening @ c_c.whitening.T, c_p.whitening @ c_p.whitening.T, rtol, "K Kᵀ")
    assert_close(compiled.torque, python.torque, rtol, "torque")


@pytest.mark.parametrize("support, feet", [("left", ("left",)), ("right", ("right",)),
                                           ("double", ("left", "right"))])  # fmt: skip
def test_compiled_tick_equals_the_python_tick_on_random_states(nao, rng, support, feet):
    tasks = stack(feet) if support != "right" else stack(("left", "right"))
    python = WboscController(nao, tasks, core="python")
    compiled = WboscController(nao, tasks, core="compiled")
    for _ in range(N_STATES):
        q, v = random_state(nao, rng, support)
        s = compute_robot_state(nao, nao.create_data(), q, v)
        tg = targets(s, rng)
        assert_same_tick(nao, python.tick(q, v, feet, tg), compiled.tick(q, v, feet, tg))


def at_limits(nao, rng, support, joints):
    """A random state with ``joints`` at a limit and a posture target 0.3 rad beyond it."""
    q, v = random_state(nao, rng, support, speed=0.0)
    lower, upper = nao.position_limits
    beyond = q[7:].copy()
    for k, name in enumerate(joints):
        i = nao.joint_index(name)
        q[7 + i] = lower[i] if k % 2 == 0 else upper[i]
        beyond[i] = q[7 + i] + (-0.3 if k % 2 == 0 else 0.3)
    return q, v, beyond


HELD = ("LShoulderPitch", "RElbowRoll", "HeadYaw", "RShoulderRoll")


@pytest.mark.parametrize("support, feet", [("left", ("left",)), ("double", ("left", "right"))])
@pytest.mark.parametrize("include_bias", [True, False])
def test_compiled_tick_equals_the_python_tick_with_held_joints(
    nao, rng, support, feet, include_bias
):
    tasks = stack(feet)
    python = WboscController(nao, tasks, include_bias=include_bias, core="python")
    compiled = WboscController(nao, tasks, include_bias=include_bias, core="compiled")
    held = 0
    for _ in range(4):
        q, v, beyond = at_limits(nao, rng, support, HELD)
        s = compute_robot_state(nao, nao.create_data(), q, v)
        tg = targets(s, rng)
        tg = Targets(tg.com_height, tg.capture_point, PostureTarget(beyond), tg.foot_pose)
        tick_p, tick_c = python.tick(q, v, feet, tg), compiled.tick(q, v, feet, tg)
        held += len(tick_p.contact.held_joints)
        assert_same_tick(nao, tick_p, tick_c)
    assert held >= 4  # the limits were reached: joints were held, the update path ran


class TorsoPitchTask:
    """A task written in Python (no compiled counterpart): the torso's pitch rate, damped.

    Row: ω_y of the torso in its own frame (v[4]), J = e₄ᵀ, zero drift; u = −k_d ω_y.
    """

    name = "torso_pitch"

    def __init__(self, kd: float) -> None:
        self.kd = kd

    def target(self, targets, feet):
        return None

    def evaluate(self, s, target):
        jac = np.zeros((1, s.nv))
        jac[0, 4] = 1.0
        omega = s.v[4:5]
        return TaskTerms(self.name, jac, np.zeros(1), -self.kd * omega, omega, np.zeros(1), -omega)


@dataclass(frozen=True)
class MyComHeight(ComHeightTask):
    """A subclass of a built-in task is a Python task: it may evaluate differently.

    In the stack below it repeats the CoM-height row, a conflict: the level-by-level path.
    """

    name: str = "my_com_height"


@pytest.mark.parametrize("python_task", ["torso_pitch", "flywheel", "subclass"])
def test_a_python_task_works_in_the_compiled_stack_with_the_same_torques(nao, rng, python_task):
    feet = ("left",)
    extra = {
        "torso_pitch": TorsoPitchTask(5.0),
        "flywheel": FlywheelCamTask(2.0, 20.0, 2.0, 0.3, 0.005),
        "subclass": MyComHeight(80.0, 15.0),
    }[python_task]
    tasks = [ComHeightTask(100.0, 20.0), CapturePointTask(2.0), extra,
             FootPoseTask("right", 200.0, 30.0, yaw=False), PostureTask(50.0, 10.0)]  # fmt: skip
    python = WboscController(nao, tasks, core="python")
    compiled = WboscController(nao, tasks, core="compiled")
    for _ in range(3):
        q, v, beyond = at_limits(nao, rng, "left", HELD[:2])
        v = 0.3 * rng.standard_normal(nao.nv)
        s = compute_robot_state(nao, nao.create_data(), q, v)
        tg = targets(s, rng)
        tick_p, tick_c = python.tick(q, v, feet, tg), compiled.tick(q, v, feet, tg)
        assert_same_tick(nao, tick_p, tick_c)
        # and the Python task is served: met exactly (it is compatible with the others)
        # through the independent KKT forward dynamics
        c = tick_c.contact
        vdot = kkt_acceleration(tick_c.state.mass_matrix, tick_c.state.bias, c.jacobian,
                                c.drift, tick_c.torque)  # fmt: skip
        terms = next(t for t in tick_c.terms if t.name == extra.name)
        if python_task == "torso_pitch":
            np.testing.assert_allclose(terms.jacobian @ vdot + terms.drift,
                                       terms.desired_acceleration, atol=ACC_TOL)  # fmt: skip


def test_the_compiled_state_keeps_its_arrays_read_only_and_alive(nao, rng):
    core = CompiledCore(nao)
    q, v = random_state(nao, rng, "left")
    s = core.robot_state(q, v)
    minv = s.mass_matrix_inv
    assert not minv.flags.writeable and minv.flags.c_contiguous
    expected = minv.copy()
    core.robot_state(q + 0.0, -v)  # a later state does not overwrite this one's arrays
    del s
    np.testing.assert_array_equal(minv, expected)  # the view keeps its owner alive


def test_the_compiled_capture_point_raises_the_python_divergence(nao):
    q = standing_configuration(nao, "left")
    controller = WboscController(nao, [CapturePointTask(2.0)], core="compiled")
    below = Targets(capture_point=CapturePointTarget(np.zeros(2), ground_height_m=1.0))
    with pytest.raises(naowbc.errors.DivergenceError, match="from the support surface"):
        controller.tick(q, np.zeros(nao.nv), ("left",), below)


def test_the_core_is_chosen_by_argument_or_environment(nao, monkeypatch):
    monkeypatch.delenv(CORE_ENV, raising=False)
    assert default_core() == "compiled"
    assert WboscController(nao, []).core == "compiled"
    monkeypatch.setenv(CORE_ENV, "python")
    assert WboscController(nao, []).core == "python"
    assert WboscController(nao, [], core="compiled").core == "compiled"
    monkeypatch.setenv(CORE_ENV, "fortran")
    with pytest.raises(ValueError, match="allowed are compiled, python"):
        WboscController(nao, [])
    with pytest.raises(ValueError, match="allowed are compiled, python"):
        WboscController(nao, [], core="fast")


# --------------------------------------------------------------- held set, by updates
@pytest.mark.parametrize("support, feet", [("left", ("left",)), ("double", ("left", "right"))])
def test_holding_joints_by_updates_equals_the_rebuild(nao, rng, support, feet):
    """hold_joints (rank-one updates, one joint at a time, in any order) = contact_dynamics."""
    for _ in range(3):
        q, v = random_state(nao, rng, support)
        s = compute_robot_state(nao, nao.create_data(), q, v)
        joints = [nao.joint_index(n) for n in HELD]
        rebuilt = contact_dynamics(s, feet, tuple(joints))
        # two growths, the second adding joints below and above the first's
        updated = hold_joints(s, contact_dynamics(s, feet), (joints[1], joints[3]))
        updated = hold_joints(s, updated, (joints[0], joints[2], joints[1]))
        assert updated.held_joints == rebuilt.held_joints == tuple(sorted(joints))
        for name in ("jacobian", "drift", "projected_inv_mass", "free_acceleration", "phi",
                     "inertia", "jacobian_dyn_inv"):  # fmt: skip
            assert_close(getattr(updated, name), getattr(rebuilt, name), TICK_RTOL, name)
        terms = [t.evaluate(s, t.target(targets(s, rng), feet)) for t in stack(feet)]
        tau = wbosc_torque(updated, terms).torque
        assert_close(tau, wbosc_torque(rebuilt, terms).torque, TICK_RTOL, "torque")
        # the held joints get no torque and do not move, through the KKT forward dynamics
        np.testing.assert_allclose(tau[joints], 0.0, atol=1e-9)  # N·m, round-off
        vdot = kkt_acceleration(s.mass_matrix, s.bias, updated.jacobian, updated.drift, tau)
        np.testing.assert_allclose(vdot[6 + np.array(joints)], 0.0, atol=ACC_TOL)
        np.testing.assert_allclose(updated.acceleration(tau), vdot, atol=ACC_TOL)


@pytest.mark.parametrize("support, feet", [("left", ("left",)), ("double", ("left", "right"))])
def test_the_controller_holds_no_joint_into_its_limit_and_matches_the_rebuild(
    nao, rng, core, support, feet
):
    """The tick's held set: none of the joints at a limit accelerates through it.

    The held joints' accelerations are zero, the free joints at a limit move away from it
    (or stay), and the torque is the from-scratch solve's for the same held set.
    """
    controller = WboscController(nao, stack(feet))
    lower, upper = nao.position_limits
    for _ in range(4):
        q, v, beyond = at_limits(nao, rng, support, HELD)
        s = compute_robot_state(nao, nao.create_data(), q, v)
        tg = targets(s, rng)
        tg = Targets(tg.com_height, tg.capture_point, PostureTarget(beyond), tg.foot_pose)
        tick = controller.tick(q, v, feet, tg)
        c = tick.contact
        vdot = kkt_acceleration(s.mass_matrix, s.bias, c.jacobian, c.drift, tick.torque)
        acc = vdot[6:]
        held = list(c.held_joints)
        np.testing.assert_allclose(acc[held], 0.0, atol=ACC_TOL)
        joints = q[7:]
        at_lower = joints <= lower + 1e-3
        at_upper = joints >= upper - 1e-3
        assert (acc[at_lower] >= -ACC_TOL).all() and (acc[at_upper] <= ACC_TOL).all()
        rebuilt = contact_dynamics(s, feet, c.held_joints)
        terms = [t.evaluate(s, t.target(tg, feet)) for t in controller.tasks]
        assert_close(tick.torque, wbosc_torque(rebuilt, terms).torque, TICK_RTOL, "torque")


def test_a_state_the_compiled_core_did_not_compute_is_used_as_it_is(nao, rng):
    """A changed copy of a compiled state loses its handle and runs on the Python core."""
    feet = ("left",)
    q, v = random_state(nao, rng, "left")
    controller = WboscController(nao, stack(feet), core="compiled")
    s = CompiledCore.of(nao).robot_state(q, v)  # the core the controller shares
    tg = targets(s, rng)
    moved = dataclasses.replace(s, com_world=s.com_world + [0.0, 0.0, 0.01])
    assert moved.compiled is None
    tick = controller.tick(q, v, feet, tg, state=moved)
    assert tick.state is moved
    reference = WboscController(nao, stack(feet), core="python").tick(q, v, feet, tg, state=moved)
    np.testing.assert_array_equal(tick.torque, reference.torque)
    assert not np.allclose(tick.torque, controller.tick(q, v, feet, tg).torque)


def test_one_compiled_core_per_model_shared_without_carrying_state(nao, nao_full, rng):
    """``CompiledCore.of``: one core per model, whose calls carry nothing between them.

    The controller, its virtual robot and its loop share the core of their model. That is
    safe only if each call computes from its arguments alone: a state computed after the
    other calls (a sync and the sole kinematics at another configuration) is bit for bit
    the one a fresh core computes.
    """
    shared = CompiledCore.of(nao)
    assert CompiledCore.of(nao) is shared and CompiledCore.of(nao_full) is not shared
    q, v = random_state(nao, rng, "left")
    other_q, other_v = random_state(nao, rng, "double")
    anchor = pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, 0.3), np.array([0.1, 0.05, 0.0]))
    shared.sync(other_q, other_v, np.eye(3), "right", anchor)
    shared.sole_rotation_in_base(other_q[7:], "left")
    after, fresh = shared.robot_state(q, v), CompiledCore(nao).robot_state(q, v)
    for name in STATE_FIELDS:
        np.testing.assert_array_equal(getattr(after, name), getattr(fresh, name), name)
    for side in ("left", "right"):
        for name in FRAME_FIELDS:
            np.testing.assert_array_equal(
                getattr(after.feet[side], name), getattr(fresh.feet[side], name), name
            )


# NAO as the emulated kick locks it: 5-joint legs, no head or elbows (na = 14). Its two
# flat feet are a stiff contact (Λ_c up to ~1e5): Φ's six structural zero eigenvalues
# come out of the round-off at up to ~3e-9 of the largest, either sign.
KICK_LOCK = ("LWristYaw", "RWristYaw", "HeadYaw", "HeadPitch", "LElbowYaw", "LElbowRoll",
             "RElbowYaw", "RElbowRoll", "LHipYawPitch", "RHipYawPitch")  # fmt: skip


def test_phi_keeps_no_more_eigenvalues_than_the_contacts_leave():
    """Φ's factor has at most nv − rank J_c columns, whatever the round-off of its zeros."""
    from naowbc.control.contact import PHI_RANK_RTOL, _factor_phi

    rng = np.random.default_rng(3)
    na, rank = 14, 8
    basis = np.linalg.qr(rng.standard_normal((na, na)))[0]
    zeros = 1e-6 * np.array([1.0, -1.0, 2.0, -2.0, 0.5, -0.5])
    values = np.concatenate((zeros, np.geomspace(1.0, 200.0, rank)))
    phi = (basis * values) @ basis.T  # six "zeros" at ±1e-6, above 1e-9 × 200
    assert (values[: na - rank] > PHI_RANK_RTOL * values.max()).any()
    factor, factor_pinv = _factor_phi(phi, 2, (), rank)
    assert factor.shape == (na, rank) and factor_pinv.shape == (rank, na)
    kept = basis[:, na - rank :]
    np.testing.assert_allclose(factor @ factor.T, (kept * values[na - rank :]) @ kept.T,
                               atol=1e-12 * values.max())  # fmt: skip


def test_both_cores_agree_on_a_stiff_double_support():
    from naowbc.experiment.runner import build_model
    from naowbc.paths import scenarios_dir
    from naowbc.scenario import load_scenario

    nao = build_model(load_scenario(scenarios_dir() / "emulated_kick.yaml", "ekf"))
    assert set(KICK_LOCK) == set(nao.locked_joints)
    rng = np.random.default_rng(7)
    feet = ("left", "right")
    tasks = [ComHeightTask(100.0, 20.0), CapturePointTask(1.0), PostureTask(50.0, 10.0)]
    python = WboscController(nao, tasks, include_bias=False, core="python")
    compiled = WboscController(nao, tasks, include_bias=False, core="compiled")
    for _ in range(N_STATES):
        q, v = random_state(nao, rng, "double", speed=0.1)
        s = compute_robot_state(nao, nao.create_data(), q, v)
        tg = targets(s, rng)
        tick_p, tick_c = python.tick(q, v, feet, tg), compiled.tick(q, v, feet, tg)
        assert (
            tick_c.contact.phi_factor.shape[1] == tick_p.contact.phi_factor.shape[1] <= nao.na - 6
        )
        assert_same_tick(nao, tick_p, tick_c)
