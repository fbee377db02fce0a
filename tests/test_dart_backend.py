"""The DART backend: physics that could go wrong (gravity, contact, pushes, limits, ball).

DART integrates with semi-implicit Euler: each physics step first updates the generalized
velocities with the accelerations at the current state, ``V+ = V + dt a(q, V)``, then the
positions with ``V+``. Tests either compare against that discrete solution exactly or give
a tolerance derived from it. The ``nao`` fixture (tests/conftest.py) is the reduced model the
controller uses (wrists locked), so DART's LOCKED joints take part in every test with it.
"""

from __future__ import annotations

import math
import time

import numpy as np
import pinocchio as pin
import pytest

from naowbc.backends.base import ExternalForce, Observation, TorqueCommand
from naowbc.backends.dart import COLLISION_DETECTORS, DartBackend, damping_rate
from naowbc.errors import DivergenceError, ModelError, NaowbcError
from naowbc.model import FOOT_FRAMES, GRAVITY_MPS2, load_model
from naowbc.paths import models_dir

URDF = models_dir() / "nao_h25_v50.urdf"
DT = 0.001
G = np.array([0.0, 0.0, -GRAVITY_MPS2])


def standing_angles(one_foot: bool = False) -> dict[str, float]:
    """Knees bent, soles flat and parallel to the torso.

    Knees bent, soles flat and parallel to the torso; one_foot lifts the right foot and
    rolls both legs so the CoM is over the left sole.
    """
    angles = {}
    for s in "LR":
        angles.update({f"{s}HipPitch": -0.4, f"{s}KneePitch": 0.8, f"{s}AnklePitch": -0.4})
    if one_foot:
        angles.update({"RHipPitch": -1.3, "RKneePitch": 2.0})
        for s in "LR":
            angles.update({f"{s}HipRoll": -0.25, f"{s}AnkleRoll": 0.25})
    return angles


def configuration(nao, angles, sole_height=0.0):
    """A configuration with ``angles`` on the joints and the left sole at ``sole_height``.

    Upright torso, ``angles`` on the joints (others at 0 clipped into their limits: the
    elbow rolls exclude 0), base height putting the left sole at ``sole_height`` (computed
    with Pinocchio frame placements).
    """
    q = nao.neutral()
    lower, upper = nao.position_limits
    q[7:] = np.clip(q[7:], lower, upper)
    for name, angle in angles.items():
        if name in nao.joint_names:
            q[7 + nao.joint_index(name)] = angle
    data = nao.create_data()
    pin.framesForwardKinematics(nao.model, data, q)
    q[2] += sole_height - data.oMf[nao.frame_id(FOOT_FRAMES["left"])].translation[2]
    return q


def statue(angles):
    """A model with every joint locked at ``angles``: one rigid body.

    A model with every joint locked at ``angles`` (others at 0 clipped into their
    limits): the robot is one rigid body.
    """
    full = load_model(URDF)
    lower, upper = full.position_limits
    locked = {
        name: float(np.clip(angles.get(name, 0.0), lo, hi))
        for name, lo, hi in zip(full.joint_names, lower, upper, strict=True)
    }
    return load_model(URDF, locked_joints=full.joint_names, locked_positions=locked)


def in_air(nao, seed=0, height=1.0):
    rng = np.random.default_rng(seed)
    lower, upper = nao.position_limits
    q = nao.neutral()
    q[2] = height
    q[3:7] = pin.Quaternion(pin.rpy.rpyToMatrix(0.3, -0.5, 1.0)).coeffs()
    q[7:] = rng.uniform(lower + 0.2 * (upper - lower), upper - 0.2 * (upper - lower))
    v = np.concatenate([0.5 * rng.normal(size=6), 0.5 * rng.normal(size=nao.na)])
    return q, v


def test_reset_reports_the_state(nao):
    backend = DartBackend(nao)
    q, v = in_air(nao)
    obs = backend.reset(q, v)
    assert isinstance(obs, Observation)
    assert obs.time_s == 0.0
    assert np.abs(pin.difference(nao.model, q, obs.q)).max() < 1e-12  # pure mapping round-off
    assert np.abs(obs.v - v).max() < 1e-12
    assert obs.foot_contact == {"left": False, "right": False}
    assert np.isnan(obs.cop_world).all()
    assert obs.non_foot_ground_contact == ()
    assert obs.ball_position is None


def test_free_fall_matches_the_integrator(nao):
    """Zero torque, 1 m up, joints at rest: the robot falls as one body, joints stay still.

    Semi-implicit Euler gives z_n = z0 - g dt² n(n+1)/2 exactly (round-off only, 1e-12);
    this differs from the continuous z0 - g t²/2 by g t dt/2 (4.9e-4 m at t = 0.1 s), the
    integrator's first-order error, which is the tolerance against the continuous law.
    """
    backend = DartBackend(nao, physics_dt=DT)
    q = configuration(nao, standing_angles(), sole_height=1.0)
    backend.reset(q, np.zeros(nao.nv))
    n = 100
    for _ in range(n):
        obs = backend.step(TorqueCommand(np.zeros(nao.na)), DT)
    t = obs.time_s
    assert t == pytest.approx(0.1, abs=1e-12)
    assert obs.q[2] == pytest.approx(q[2] - GRAVITY_MPS2 * DT**2 * n * (n + 1) / 2, abs=1e-12)
    assert abs(obs.q[2] - (q[2] - GRAVITY_MPS2 * t**2 / 2)) <= GRAVITY_MPS2 * t * DT / 2 + 1e-12
    # In free fall gravity produces no joint torques; a mapping or gravity error would.
    assert np.abs(obs.v[6:]).max() < 1e-12
    assert np.abs(obs.v[3:6]).max() < 1e-12
    assert not any(obs.foot_contact.values())


def momentum_identity_run(nao, q, v, steps, torques, push_body=None, push=None, point=None):
    """DART's velocity update obeys the centroidal momentum balance.

    Step one physics step at a time and check DART's velocity update against the
    centroidal momentum balance, computed with Pinocchio from the mapped state.

    For one step, at fixed positions q_k: ``h(q_k, V+) - h(q_k, V) = dt (ḣ - drift)``,
    where ``ḣ = [F_ext, Σ (r - c) × F_ext]`` (gravity at the CoM, the push at the body CoM
    or at ``point`` in the torso's frame)
    and ``drift = Ȧ v`` evaluated for *zero DART acceleration*. Internal joint torques and
    joint-limit impulses do not appear: that is momentum conservation. The identity holds
    to round-off whatever the step size; the plain difference h(q_N, V_N) - h(q_0, V_0)
    does not (semi-implicit Euler drifts by O(dt)).

    DART 6.20's FreeJoint velocities are the world-frame twist (tests/test_dart_state.py),
    so zero DART acceleration is, in Pinocchio's local coordinates, a base acceleration
    ``[-ω × v_lin, 0]`` (a constant world twist seen from the moving torso frame).
    """
    push = np.zeros(3) if push is None else push
    backend = DartBackend(nao, physics_dt=DT)
    backend.reset(q, v)
    skeleton, state_map = backend.skeleton, backend.state_map
    model, data = nao.model, nao.create_data()
    torso = model.getJointId("root_joint")
    measured = np.zeros(6)
    expected = np.zeros(6)
    for k in range(steps):
        positions, velocities = skeleton.getPositions(), skeleton.getVelocities()
        q_k, v_k = state_map.from_dart(positions, velocities)
        h_before = pin.computeCentroidalMomentum(model, data, q_k, v_k).np.copy()
        a_zero = np.zeros(nao.nv)
        a_zero[:3] = -np.cross(v_k[3:6], v_k[:3])
        pin.computeCentroidalMomentumTimeVariation(model, data, q_k, v_k, a_zero)
        drift = data.dhg.np.copy()
        com = data.com[0].copy()
        lever = model.inertias[torso].lever if point is None else point
        body_com = data.oMi[torso].act(lever)
        external = () if push_body is None else [ExternalForce(push_body, push, point)]
        backend.step(TorqueCommand(torques[k]), DT, external)
        _, v_plus = state_map.from_dart(positions, skeleton.getVelocities())
        h_after = pin.computeCentroidalMomentum(model, data, q_k, v_plus).np
        measured += h_after - h_before + DT * drift
        expected += DT * np.concatenate(
            [push + nao.total_mass_kg * G, np.cross(body_com - com, push)]
        )
    return measured, expected


def test_push_changes_momentum_by_impulse(nao):
    """(d) A push on the torso CoM changes the momentum by its impulse.

    (d) A world-frame push F on the torso CoM for T changes the linear momentum by F·T
    (plus m g T) and the angular momentum about the CoM by Σ (r_torso - c) × F dt.
    """
    q, v = in_air(nao, seed=1)
    push = np.array([20.0, 15.0, -5.0])
    steps = 100  # T = 0.1 s
    measured, expected = momentum_identity_run(
        nao, q, v, steps, np.zeros((steps, nao.na)), "torso", push
    )
    impulse = np.linalg.norm(push) * steps * DT
    # Round-off of ~100 momentum evaluations (~1e-14 each) against an impulse of 2.5 N·s.
    assert np.abs(measured[:3] - expected[:3]).max() < 1e-9 * impulse
    assert np.abs(measured[3:] - expected[3:]).max() < 1e-9 * impulse
    # The push is not silently dropped: the angular impulse is far from zero.
    assert np.linalg.norm(expected[3:]) > 1e-3


@pytest.mark.parametrize("point", [[0.0, 0.0, 0.0], [-0.00413, 0.0, 0.14342]],
                         ids=["torso_origin", "10cm_above_com"])  # fmt: skip
def test_push_at_a_point_adds_its_moment(nao, point):
    """A push at a point of the torso changes the angular momentum by its moment.

    A push at a point p of the torso (its frame) changes the angular momentum by
    Σ (p - c) × F dt: same identity and round-off bound as at the CoM, and the moment
    differs from the push at the CoM's (so the point is not ignored).
    """
    q, v = in_air(nao, seed=1)
    push = np.array([20.0, 15.0, -5.0])
    steps = 100
    zero = np.zeros((steps, nao.na))
    measured, expected = momentum_identity_run(nao, q, v, steps, zero, "torso", push,
                                               np.array(point))  # fmt: skip
    impulse = np.linalg.norm(push) * steps * DT
    assert np.abs(measured - expected).max() < 1e-9 * impulse
    _, at_com = momentum_identity_run(nao, q, v, steps, zero, "torso", push)
    # the lever arms differ by 4-10 cm: the angular impulses by ~0.1 N·m·s
    assert np.linalg.norm(expected[3:] - at_com[3:]) > 0.05


def test_one_long_step_equals_many_physics_steps(nao):
    """step(tau, T, push) holds tau and the push over all its physics steps.

    step(tau, T, push) holds tau and the push over every one of its T/dt physics steps:
    the same as T/dt steps of dt (DART is deterministic: 1e-12 is round-off-free slack).
    """
    q, v = in_air(nao, seed=8)
    tau = np.random.default_rng(9).uniform(-0.2, 0.2, nao.na) * nao.effort_limits
    push = [ExternalForce("torso", np.array([10.0, -5.0, 3.0]))]
    one = DartBackend(nao, physics_dt=DT)
    one.reset(q, v)
    long_obs = one.step(TorqueCommand(tau), 0.05, push)
    many = DartBackend(nao, physics_dt=DT)
    many.reset(q, v)
    for _ in range(50):
        short_obs = many.step(TorqueCommand(tau), DT, push)
    assert long_obs.time_s == pytest.approx(0.05, abs=1e-12)
    assert np.abs(long_obs.q - short_obs.q).max() < 1e-12
    assert np.abs(long_obs.v - short_obs.v).max() < 1e-12
    # ... and the push is over when the step is: the next step feels only gravity.
    after = one.step(TorqueCommand(np.zeros(nao.na)), DT)
    unpushed = DartBackend(nao, physics_dt=DT)
    unpushed.reset(long_obs.q, long_obs.v)
    reference = unpushed.step(TorqueCommand(np.zeros(nao.na)), DT)
    assert np.abs(after.v - reference.v).max() < 1e-9


def test_free_fall_conserves_momentum_with_random_torques(nao):
    """Joint torques are internal: they do not change the momentum.

    Joint torques are internal: linear momentum changes only by m g t, angular momentum
    about the CoM not at all (through the per-step identity above).
    """
    q, v = in_air(nao, seed=2)
    rng = np.random.default_rng(3)
    steps = 100
    effort = nao.effort_limits
    torques = rng.uniform(-0.5, 0.5, (steps, nao.na)) * effort
    measured, expected = momentum_identity_run(nao, q, v, steps, torques)
    weight_impulse = nao.total_mass_kg * GRAVITY_MPS2 * steps * DT
    # Round-off only (see above); the torques change joint rates by O(1) rad/s here.
    assert np.abs(measured[:3] - expected[:3]).max() < 1e-9 * weight_impulse
    assert np.abs(measured[3:]).max() < 1e-10
    assert np.abs(expected[3:]).max() == 0.0


def test_torque_is_applied_unclipped(nao):
    """One step from rest: joint rates = dt · ABA(q, 0, tau).

    One step from rest: joint rates = dt · ABA(q, 0, tau) with tau at 3x the effort
    limits (DART must not clip; respecting limits is the controller's job). 1e-9 relative:
    both engines solve the same dynamics exactly; only round-off differs.
    """
    backend = DartBackend(nao, physics_dt=DT)
    q, _ = in_air(nao, seed=4)
    backend.reset(q, np.zeros(nao.nv))
    tau = 3.0 * nao.effort_limits * np.where(np.arange(nao.na) % 2, 1.0, -1.0)
    obs = backend.step(TorqueCommand(tau), DT)
    accel = pin.aba(nao.model, nao.create_data(), q, np.zeros(nao.nv), np.r_[np.zeros(6), tau])
    expected = DT * accel[6:]
    assert np.abs(obs.v[6:] - expected).max() < 1e-9 * np.abs(expected).max()


def test_rotor_inertia_is_the_models_armature(nao):
    """With rotors, one step from a moving state: joint rates = V + dt · ABA with armature.

    The rotor of each joint (random J_a of 1-10 g·m², every joint) is DART's implicit
    damping J_a/dt with the explicit force J_a q̇/dt beside it, which together are the
    rotor's reaction −J_a q̈: DART then integrates (M + diag J_a) q̈ = τ − h, Pinocchio's
    forward dynamics with ``model.armature``. In the air (no contact impulse, which DART
    computes without the damping). 1e-9 relative, as for the unclipped torques above; the
    same step against the model without armature misses by more than 10 %.
    """
    rng = np.random.default_rng(5)
    rotors = rng.uniform(1e-3, 1e-2, nao.na)
    backend = DartBackend(nao, physics_dt=DT, rotor_inertia=rotors)
    q, v = in_air(nao, seed=6)
    backend.reset(q, v)
    tau = 0.5 * nao.effort_limits * rng.uniform(-1.0, 1.0, nao.na)
    obs = backend.step(TorqueCommand(tau), DT)
    geared = nao.with_armature(rotors)
    for model, close in ((geared, True), (nao, False)):
        accel = pin.aba(model.model, model.create_data(), q, v, np.r_[np.zeros(6), tau])
        expected = v[6:] + DT * accel[6:]
        error = np.abs(obs.v[6:] - expected).max() / np.abs(expected - v[6:]).max()
        assert (error < 1e-9) if close else (error > 0.1), (close, error)
    assert not nao.model.armature.any()  # with_armature copied the model
    with pytest.raises(NaowbcError, match="rotor_inertia"):
        DartBackend(nao, physics_dt=DT, rotor_inertia=-rotors)


def test_joint_position_limits_are_enforced(nao):
    """DART's limit constraint stops each joint at its limit.

    Constant torques driving every joint towards a limit for 0.3 s in free fall: DART's
    limit constraint stops each joint there. Tolerance 0.01 rad: the constraint corrects
    penetration softly (error reduction over a few steps) after an impact at up to ~20 rad/s
    (20 rad/s · 1 ms = 0.02 rad can be entered in one step).
    """
    backend = DartBackend(nao, physics_dt=DT)
    q, _ = in_air(nao, seed=5)
    backend.reset(q, np.zeros(nao.nv))
    direction = np.where(np.arange(nao.na) % 2, 1.0, -1.0)
    tau = 0.3 * nao.effort_limits * direction
    for _ in range(300):
        obs = backend.step(TorqueCommand(tau), DT)
    lower, upper = nao.position_limits
    joints = obs.q[7:]
    assert np.all(joints >= lower - 0.01) and np.all(joints <= upper + 0.01)
    limit = np.where(direction > 0, upper, lower)
    at_limit = np.abs(joints - limit) < 0.01
    # Most joints get there in 0.3 s (the torso's reaction moves some less).
    assert at_limit.sum() >= 0.75 * nao.na, f"joints at their limit: {at_limit.sum()}"


def test_locked_joints_hold(nao):
    """A reduced model's locked wrists stay at their locked angle under load."""
    locked = {"LWristYaw": 0.5, "RWristYaw": -0.3}
    reduced = load_model(URDF, locked_joints=list(locked), locked_positions=locked)
    backend = DartBackend(reduced, physics_dt=DT)
    q, v = in_air(reduced, seed=6)
    backend.reset(q, v)
    rng = np.random.default_rng(7)
    for _ in range(200):
        tau = rng.uniform(-0.3, 0.3, reduced.na) * reduced.effort_limits
        backend.step(TorqueCommand(tau), DT, [ExternalForce("l_wrist", np.array([0.0, 3.0, 2.0]))])
    skeleton = backend.skeleton
    for name, angle in locked.items():
        joint = skeleton.getJoint(name)
        # LOCKED is a velocity constraint solved by the LCP: exact up to its solver precision.
        assert joint.getPosition(0) == pytest.approx(angle, abs=1e-9)
        assert abs(joint.getVelocity(0)) < 1e-9


def test_landing_flat_contacts_both_feet_and_statics():
    """(c) A rigid NAO dropped flat from 1 cm lands on both feet and stands.

    (c) A rigid NAO dropped flat from 1 cm: both feet touch at the same physics step;
    at rest the feet carry the weight and the CoP is under the CoM (statics of one body).
    """
    nao = statue(standing_angles())
    backend = DartBackend(nao, physics_dt=DT)
    backend.reset(configuration(nao, {}, sole_height=0.01), np.zeros(6))
    first = None
    for _ in range(100):
        obs = backend.step(TorqueCommand(np.zeros(0)), DT)
        if any(obs.foot_contact.values()):
            first = obs
            break
    assert first is not None, "no landing within 0.1 s from 1 cm"
    assert first.foot_contact == {"left": True, "right": True}
    # Free fall over 1 cm takes sqrt(2 h / g) = 45 ms.
    assert first.time_s == pytest.approx(np.sqrt(2 * 0.01 / GRAVITY_MPS2), abs=3 * DT)
    for _ in range(500):
        obs = backend.step(TorqueCommand(np.zeros(0)), DT)
    check_statics(nao, obs)
    assert obs.non_foot_ground_contact == ()
    # Symmetric posture: both feet carry half the weight (1 %: the LCP's split is not unique
    # for a statically indeterminate support, but symmetric data gives a symmetric answer).
    fz = [obs.foot_wrench_world[s][2] for s in ("left", "right")]
    assert fz[0] == pytest.approx(fz[1], rel=0.01)


def test_standing_on_one_foot_statics():
    nao = statue(standing_angles(one_foot=True))
    backend = DartBackend(nao, physics_dt=DT)
    backend.reset(configuration(nao, {}, sole_height=0.0), np.zeros(6))
    for _ in range(500):
        obs = backend.step(TorqueCommand(np.zeros(0)), DT)
    assert obs.foot_contact == {"left": True, "right": False}
    assert np.all(obs.foot_wrench_world["right"] == 0.0)
    check_statics(nao, obs)
    check_cop_x = obs.cop_world[0]
    # Now lean on it: a steady 5 N forward push on the torso, held by static friction.
    push = np.array([5.0, 0.0, 0.0])
    for _ in range(300):
        obs = backend.step(TorqueCommand(np.zeros(0)), DT, [ExternalForce("torso", push)])
    assert np.abs(obs.v).max() < 1e-3
    wrench = obs.foot_wrench_world["left"]
    weight = nao.total_mass_kg * GRAVITY_MPS2
    np.testing.assert_allclose(wrench[:3], [-5.0, 0.0, weight], atol=1e-4 * weight)
    # The moment is about the sole-frame origin (Pinocchio's l_sole): its x, y parts are
    # those of the whole force acting at the CoP (z adds the free torsional friction
    # moment). With a horizontal force this tells the sole origin from the ankle 45 mm
    # above it (0.2 N·m). 1e-3 N·m: contact points sit ~1e-5 m below z = 0.
    data = nao.create_data()
    pin.framesForwardKinematics(nao.model, data, obs.q)
    sole = data.oMf[nao.frame_id(FOOT_FRAMES["left"])].translation
    expected = np.cross(obs.cop_world - sole, wrench[:3])
    assert np.abs(wrench[3:5] - expected[:2]).max() < 1e-3
    assert obs.cop_world[0] > check_cop_x + 0.01  # the push moved the CoP forward


def check_statics(nao, obs):
    """A body at rest on the ground: ΣF_z = m g, CoP under the CoM, no vertical torque.

    A body at rest on the ground: ΣF_z = m g, CoP = CoM ground projection, no torque
    about the vertical. 1e-4 relative / 0.1 mm: DART's contact error reduction leaves
    ~1e-5 m/s of residual velocity; the static balance is otherwise exact.
    """
    data = nao.create_data()
    com = pin.centerOfMass(nao.model, data, obs.q)
    weight = nao.total_mass_kg * GRAVITY_MPS2
    total = obs.foot_wrench_world["left"] + obs.foot_wrench_world["right"]
    assert np.abs(obs.v).max() < 1e-3
    assert total[2] == pytest.approx(weight, rel=1e-4)
    assert np.abs(total[:2]).max() < 1e-4 * weight
    assert np.abs(obs.cop_world[:2] - com[:2]).max() < 1e-4
    assert obs.cop_world[2] == 0.0


@pytest.mark.parametrize("detector", sorted(COLLISION_DETECTORS))
def test_contact_forces_with_every_detector(detector):
    """The contact classification and force sign do not depend on DART's order.

    The contact classification and force sign hold whichever object DART lists first
    (the detectors differ in that): a rigid NAO at rest on two feet is in static balance.
    """
    nao = statue(standing_angles())
    backend = DartBackend(nao, physics_dt=DT, collision_detector=detector)
    backend.reset(configuration(nao, {}), np.zeros(6))
    for _ in range(300):
        obs = backend.step(TorqueCommand(np.zeros(0)), DT)
    assert obs.foot_contact == {"left": True, "right": True}
    check_statics(nao, obs)


def test_unactuated_robot_falls(nao):
    """(b) Zero torque standing: the robot collapses.

    (b) Zero torque standing: the knees fold, and a body other than a foot hits the
    ground within 2 s.
    """
    backend = DartBackend(nao, physics_dt=DT)
    backend.reset(configuration(nao, standing_angles()), np.zeros(nao.nv))
    fell_at = None
    for _ in range(200):
        obs = backend.step(TorqueCommand(np.zeros(nao.na)), 0.01)
        if obs.fell:
            fell_at = obs.time_s
            break
    assert fell_at is not None and fell_at < 2.0
    assert not {"l_ankle", "r_ankle"} & set(obs.non_foot_ground_contact)


def test_divergence_is_reported(nao):
    """(e) A non-finite torque, or a state that blows up, raises DivergenceError."""
    backend = DartBackend(nao, physics_dt=DT)
    backend.reset(configuration(nao, standing_angles(), sole_height=1.0), np.zeros(nao.nv))
    tau = np.zeros(nao.na)
    tau[nao.joint_index("LKneePitch")] = np.nan
    with pytest.raises(DivergenceError, match="non-finite joint torque.*LKneePitch"):
        backend.step(TorqueCommand(tau), DT)
    tau[:] = 0.0
    tau[nao.joint_index("HeadYaw")] = 1e4  # ~1e7 rad/s² on the head: 1e4 rad/s in 1 ms
    with pytest.raises(DivergenceError, match="speed"):
        backend.step(TorqueCommand(tau), 0.01)


def test_bad_arguments(nao):
    backend = DartBackend(nao, physics_dt=DT)
    backend.reset(configuration(nao, standing_angles(), sole_height=1.0), np.zeros(nao.nv))
    with pytest.raises(NaowbcError, match="multiple of physics_dt"):
        backend.step(TorqueCommand(np.zeros(nao.na)), 0.0015)
    with pytest.raises(ModelError, match="cannot push 'pelvis'"):
        backend.step(TorqueCommand(np.zeros(nao.na)), DT, [ExternalForce("pelvis", np.zeros(3))])
    with pytest.raises(NaowbcError, match="collision_detector"):
        DartBackend(nao, collision_detector="havok")


@pytest.mark.parametrize("friction", [0.7, 0.2])
def test_ball_slides_then_rolls_at_five_sevenths(nao, friction):
    """A ball launched sliding without spin ends rolling at 5/7 v0.

    A solid ball launched sliding at v0 without spin: friction μ m g decelerates it until
    it rolls, then v = 5/7 v0 whatever μ (I = 2/5 m r²), reached after 2 v0 / (7 μ g).
    Tolerance 1 %: the slide-to-roll switch happens within one step (μ g dt = 7 mm/s at
    μ = 0.7), and a hollow shell (3/5 v0) would be off by 16 %.
    """
    mass, radius = 0.07, 0.05
    backend = DartBackend(nao, ground_friction=friction, ball=(mass, radius, (2.0, 0.0)))
    obs = backend.reset(configuration(nao, standing_angles(), sole_height=1.0), np.zeros(nao.nv))
    np.testing.assert_allclose(obs.ball_position, [2.0, 0.0, radius], atol=1e-12)
    ball = backend.ball.getBodyNode(0)
    v0 = 1.0
    backend.ball.setVelocities(np.array([0.0, 0.0, 0.0, v0, 0.0, 0.0]))
    t_roll = 2 * v0 / (7 * friction * GRAVITY_MPS2)
    while backend.time_s < t_roll + 0.05:
        obs = backend.step(TorqueCommand(np.zeros(nao.na)), DT)
    speed = np.linalg.norm(ball.getLinearVelocity())
    assert speed == pytest.approx(5 / 7 * v0, rel=0.01)
    # Rolling without slipping: ω r = v.
    assert np.linalg.norm(ball.getAngularVelocity()) * radius == pytest.approx(speed, rel=0.01)
    assert obs.ball_position[2] == pytest.approx(radius, abs=1e-4)  # resting, not sinking
    assert obs.ball_position[0] > 2.0


@pytest.mark.parametrize("c_lin, c_ang", [(0.17, 0.7), (0.5, 0.0), (0.0, 0.5)])
def test_a_rolling_ball_slows_at_the_webots_damping_rate(nao, c_lin, c_ang):
    """Webots' ball damping as a rolling sphere's speed decay.

    Webots' Damping c is the fraction of speed lost per second, v(t + 1 s) = (1 − c) v,
    so its continuous rate is k = −ln(1 − c). A solid sphere rolling without slip under
    F = −k_lin m v and τ = −k_ang I ω (I = 2/5 m r²) obeys 7/5 v̇ = −(k_lin + 2/5 k_ang) v:
    after 1 s, v / v0 = exp(−(k_lin + 2/5 k_ang) / (7/5)) (0.621 for the SPL ball's 0.17,
    0.7). Tolerance 1e-3 relative: DART's implicit damping over 1000 steps of 1 ms is off
    by ~λ² dt t / 2 = 1e-4 (3e-4 seen); using c itself as the rate (the old conversion)
    would be off by 17 %, 46 % and 4 % in the three cases.
    """
    assert math.exp(-damping_rate(c_lin)) == pytest.approx(1.0 - c_lin, rel=1e-12)
    mass, radius, v0 = 0.07, 0.05, 2.0
    backend = DartBackend(nao, ball=(mass, radius, (2.0, 0.0)), ball_damping=(c_lin, c_ang))
    backend.reset(configuration(nao, standing_angles(), sole_height=1.0), np.zeros(nao.nv))
    backend.ball.setVelocities(np.array([0.0, v0 / radius, 0.0, v0, 0.0, 0.0]))  # rolling
    while backend.time_s < 1.0 - 1e-9:
        backend.step(TorqueCommand(np.zeros(nao.na)), DT)
    ball = backend.ball.getBodyNode(0)
    speed = np.linalg.norm(ball.getLinearVelocity())
    rate = (damping_rate(c_lin) + 0.4 * damping_rate(c_ang)) / 1.4
    assert speed / v0 == pytest.approx(math.exp(-rate), rel=1e-3)
    assert np.linalg.norm(ball.getAngularVelocity()) * radius == pytest.approx(speed, rel=1e-3)


def test_ball_damping_must_be_a_fraction_below_one(nao):
    """C = 1 would stop the ball in no time (k = ∞), c > 1 reverse it."""
    for bad in [(1.0, 0.7), (0.17, -0.1), (0.17, 1.5)]:
        with pytest.raises(NaowbcError, match="0 <= c < 1"):
            DartBackend(nao, ball=(0.07, 0.05, (2.0, 0.0)), ball_damping=bad)


def test_step_time(nao, capsys):
    """(f) Per-step cost, printed (no timed assertion: machines differ)."""
    lines = []
    for label, model, angles in [
        ("two feet, torque controlled (zero torque, first 50 ms)", nao, standing_angles()),
        ("two feet, rigid (all joints LOCKED)", statue(standing_angles()), {}),
        ("one foot, rigid (all joints LOCKED)", statue(standing_angles(True)), {}),
    ]:
        backend = DartBackend(model, physics_dt=DT)
        backend.reset(configuration(model, angles), np.zeros(model.nv))
        tau = np.zeros(model.na)
        start = time.perf_counter()
        for _ in range(50):
            backend.step(TorqueCommand(tau), DT)
        lines.append(
            f"DartBackend.step, {label}: {(time.perf_counter() - start) / 50 * 1e3:.3f} ms"
        )
    with capsys.disabled():
        print("\n" + "\n".join(lines))
