"""The emulated NAO: a position-controlled robot with NAO timing, servos and sensors.

Statistical tolerances are derived from the sample size: a mean of N readings with noise σ
is off by more than 4 σ / √N with probability 6e-5, a sample standard deviation is off by
more than 4 / √(2N) of σ with about the same probability. Physics tolerances say where they
come from. Most tests use a "bench": the torso welded 0.5 m up (``fixed_base``), the joints
at the standing posture, gravity optionally off (an unloaded joint).
"""

from __future__ import annotations

import math
import time

import dartpy as dart
import numpy as np
import pinocchio as pin
import pytest
from scipy.integrate import solve_ivp

from naowbc.backends.base import (
    EmulatedObservation,
    ExternalForce,
    NaoSensors,
    PositionCommand,
    TorqueCommand,
)
from naowbc.backends.emulated import EmulatedBackend, PlantError
from naowbc.backends.nao_sensors import FsrCells, fsr_cell_positions, quantize_angle
from naowbc.backends.servos import (
    joint_servos,
    pt2_step_metrics,
    pt2_step_response,
    pt2_transition,
    step_response_metrics,
)
from naowbc.control.stance import standing_configuration
from naowbc.errors import ModelError, NaowbcError
from naowbc.model import FOOT_FRAMES, GRAVITY_MPS2, load_model
from naowbc.paths import models_dir
from naowbc.robot_description import (
    PROFILES,
    SERVO_LAWS,
    NaoProfile,
    ProfileError,
    PT2Target,
    joint_motors,
    profile_with_overrides,
)

URDF = models_dir() / "nao_h25_v50.urdf"
REDUCED_LOCK_NAMES = ("LWristYaw", "RWristYaw")  # as tests/conftest.py
RESOLUTION = 2 * math.pi / 4096


@pytest.fixture(scope="module")
def q_stand(nao):
    return standing_configuration(nao, "double")


def make(nao, q_stand, profile="v5", seed=0, fixed_base=False, **overrides):
    profile = profile_with_overrides(profile, overrides) if isinstance(profile, str) else profile
    return EmulatedBackend(nao, profile, seed=seed, fixed_base=fixed_base)


def bench(nao, q_stand, gravity=True, torso_rpy=(0.0, 0.0, 0.0), **kwargs):
    """A robot on a stand: torso welded 0.5 m above its standing height."""
    backend = make(nao, q_stand, fixed_base=True, **kwargs)
    if not gravity:
        backend.world.setGravity(np.zeros(3))
    q = q_stand.copy()
    q[2] += 0.5
    q[3:7] = pin.Quaternion(pin.rpy.rpyToMatrix(*torso_rpy)).coeffs()
    obs = backend.reset(q, np.zeros(nao.nv))
    return backend, q, obs


def command(nao, q, stiffness=1.0, **angles):
    positions = q[7:].copy()
    for name, delta in angles.items():
        positions[nao.joint_index(name)] += delta
    return PositionCommand(positions, np.full(nao.na, float(stiffness)))


def run(backend, cmd, cycles):
    return [backend.step(cmd) for _ in range(cycles)]


def stance_statics_nm(nao, q: np.ndarray, foot: str) -> np.ndarray:
    """The joint torques that hold a robot at rest at ``q`` on ``foot`` alone.

    The foot's wrench balances gravity on the floating base (the first 6 rows of g(q)),
    then τ = g_j − J_jᵀ f.
    """
    model, data = nao.model, nao.create_data()
    g = pin.computeGeneralizedGravity(model, data, q)
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    jac = pin.getFrameJacobian(model, data, nao.frame_id(FOOT_FRAMES[foot]), pin.LOCAL)
    wrench = np.linalg.solve(jac[:, :6].T, g[:6])
    return g[6:] - jac[:, 6:].T @ wrench


# --- profiles -------------------------------------------------------------------------


def test_profiles_carry_the_fact_sheet_values():
    assert set(PROFILES) == {"v4", "v5", "v6"}
    assert PROFILES["v4"].cycle_s == PROFILES["v5"].cycle_s == 0.010
    assert PROFILES["v6"].cycle_s == 0.012
    assert not PROFILES["v4"].has_yaw_gyro and PROFILES["v5"].has_yaw_gyro
    v5 = PROFILES["v5"]
    assert v5.latency_cycles == 1 and v5.encoder_bits == 12
    assert v5.pt2["LKneePitch"] == PT2Target(0.020888, 0.785481, 1.0, 7.251227)
    assert v5.pt2["RHipYawPitch"] == v5.pt2["LHipYawPitch"]
    assert v5.fsr_range_kg == pytest.approx(25.0 / 9.81)
    assert v5.gyro_range == pytest.approx(math.radians(500))
    assert v5.servo_tracking_time_s == 0.005


def test_profile_overrides():
    p = profile_with_overrides(
        "v6", {"cycle_s": 0.01, "gyro_noise": 0, "pt2": {"LHipYawPitch": {"T": 0.03}}}
    )
    assert isinstance(p, NaoProfile) and p.name == "v6"
    assert p.cycle_s == 0.01 and p.gyro_noise == 0.0 and isinstance(p.gyro_noise, float)
    # One motor: the override of one hip yaw-pitch fit is the fit of both.
    assert p.pt2["LHipYawPitch"].T == p.pt2["RHipYawPitch"].T == 0.03
    assert p.pt2["LHipYawPitch"].D == PROFILES["v6"].pt2["LHipYawPitch"].D
    assert PROFILES["v6"].pt2["LHipYawPitch"].T == 0.027061  # the table is untouched


@pytest.mark.parametrize(
    "name, overrides, key_path, allowed",
    [
        ("v7", {}, "", "one of v4, v5, v6"),
        ("v5", {"cycle": 0.01}, "cycle", "allowed: cycle_s, latency_cycles"),
        ("v5", {"cycle_s": -0.01}, "cycle_s", "positive number of seconds"),
        ("v5", {"latency_cycles": 1.5}, "latency_cycles", "integer >= 0"),
        ("v5", {"has_yaw_gyro": 1}, "has_yaw_gyro", "true or false"),
        ("v5", {"servo_tracking_time_s": 0}, "servo_tracking_time_s", "positive number"),
        ("v5", {"pt2": {"LKnee": {"T": 0.02}}}, "pt2.LKnee", "allowed: LHipYawPitch"),
        ("v5", {"pt2": {"LKneePitch": {"tau": 0.02}}}, "pt2.LKneePitch.tau", "T, D, K, V"),
        ("v5", {"pt2": {"LKneePitch": {"D": 0}}}, "pt2.LKneePitch.D", "positive"),
    ],
)
def test_profile_errors_name_the_key_and_what_is_allowed(name, overrides, key_path, allowed):
    with pytest.raises(ProfileError) as err:
        profile_with_overrides(name, overrides)
    assert err.value.key_path == key_path
    assert allowed in err.value.allowed
    assert isinstance(err.value, NaowbcError) and allowed in str(err.value)


# --- timing and latency ---------------------------------------------------------------


@pytest.mark.parametrize("name, cycle, steps", [("v5", 0.010, 10), ("v6", 0.012, 12)])
def test_one_command_is_one_cycle(nao, q_stand, name, cycle, steps):
    backend, q, obs0 = bench(nao, q_stand, profile=name)
    assert backend.info.control_period_s == cycle
    assert isinstance(obs0, EmulatedObservation) and isinstance(obs0.sensors, NaoSensors)
    times = [obs.time_s for obs in run(backend, command(nao, q), 3)]
    np.testing.assert_allclose(times, [cycle, 2 * cycle, 3 * cycle], atol=1e-12)
    assert backend.last_cycle.time_s.shape == (steps,)
    np.testing.assert_allclose(np.diff(backend.last_cycle.time_s), 0.001, atol=1e-12)
    assert backend.last_cycle.time_s[-1] == pytest.approx(3 * cycle, abs=1e-12)


def test_cycle_must_be_whole_physics_steps(nao, q_stand):
    with pytest.raises(NaowbcError, match="whole number of physics steps"):
        EmulatedBackend(nao, "v6", physics_dt=0.005)


@pytest.mark.parametrize("latency", [1, 2])
def test_a_command_acts_after_the_latency(nao, q_stand, latency):
    """A command acts exactly ``latency`` cycles later.

    Two identical robots; one gets a knee step at cycle k. Physics is deterministic, so
    the two are bit-identical until the step acts, from cycle k + latency on.
    """
    robots = [bench(nao, q_stand, gravity=False, latency_cycles=latency) for _ in range(2)]
    hold = command(nao, robots[0][1])
    step = command(nao, robots[0][1], LKneePitch=0.1)
    knee = nao.joint_index("LKneePitch")
    for _ in range(3):
        for backend, _, _ in robots:
            backend.step(hold)
    traces = []
    for k in range(latency + 1):
        robots[0][0].step(hold)
        robots[1][0].step(step if k == 0 else hold)
        traces.append([b.last_cycle.joint_positions[:, knee] for b, _, _ in robots])
    for k in range(latency):  # cycles k .. k + latency - 1: no difference at all
        np.testing.assert_array_equal(traces[k][0], traces[k][1])
    moved = np.abs(traces[latency][1] - traces[latency][0]).max()
    assert moved > 1e-3, f"the step had not moved the knee in the cycle it acts: {moved}"
    assert robots[1][0].applied_command.positions[knee] == pytest.approx(step.positions[knee])


# --- servos ---------------------------------------------------------------------------


def sampled_step(backend, q, joint, delta, cycles=20, stiffness=1.0):
    """Command a step on ``joint`` and return (t since the step acts, angle) at 1 ms."""
    index = backend.nao.joint_index(joint)
    cmd = command(backend.nao, q, **{joint: delta})
    if stiffness != 1.0:
        cmd.stiffness[index] = stiffness
    t0 = backend.step(cmd).time_s  # the step acts from the next cycle
    t, y = [0.0], [q[7 + index]]
    for _ in range(cycles):
        backend.step(cmd)
        t.extend(backend.last_cycle.time_s - t0)
        y.extend(backend.last_cycle.joint_positions[:, index])
    return np.array(t), np.array(y)


@pytest.mark.parametrize("joint", ["LKneePitch", "RHipRoll", "LHipPitch", "HeadYaw"])
def test_unloaded_joint_follows_its_pt2_fit(nao, q_stand, joint):
    """A 0.05 rad step of an unloaded joint against its continuous PT2.

    A 0.05 rad step of an unloaded joint (torso welded, no gravity, other joints held)
    against the continuous PT2 it was fitted with (docs/nao-hardware.md §5.2). The reference is
    stepped exactly; what remains is the tracking error from the coupling with the other held
    joints (finite holding stiffness): 0.9 ms at most on t63, 0.3 points of overshoot.
    """
    backend, q, _ = bench(nao, q_stand, gravity=False, servo_law="constraint")
    fit = backend.profile.pt2[joint]
    t, y = sampled_step(backend, q, joint, 0.05)
    start = q[7 + nao.joint_index(joint)]
    t63, overshoot = step_response_metrics(t, y, start, start + 0.05)
    t63_fit, overshoot_fit = pt2_step_metrics(fit)
    assert abs(t63 - t63_fit) < 1.5e-3, (t63, t63_fit)
    assert abs(overshoot - overshoot_fit) < 0.005, (overshoot, overshoot_fit)
    expected = start + 0.05 * pt2_step_response(fit, t)
    assert np.abs(y - expected).max() < 0.03 * 0.05


def test_pt2_helpers_against_numerical_integration():
    for fit in [PT2Target(0.02, 0.64), PT2Target(0.025, 0.94), PT2Target(0.03, 1.0, 0.99)]:
        sol = solve_ivp(
            lambda _, x, f=fit: [x[1], (f.K - x[0] - 2 * f.D * f.T * x[1]) / f.T**2],
            (0.0, 0.3),
            [0.0, 0.0],
            dense_output=True,
            rtol=1e-11,
            atol=1e-13,
        )
        t = np.linspace(0.0, 0.3, 30001)
        y = sol.sol(t)[0]
        np.testing.assert_allclose(pt2_step_response(fit, t), y, atol=1e-8)
        t63, overshoot = pt2_step_metrics(fit)
        measured = step_response_metrics(t, y, 0.0, fit.K)
        assert t63 == pytest.approx(measured[0], abs=1e-7)
        assert overshoot == pytest.approx(measured[1], abs=1e-6)
        # The exact one-step map reproduces the response at every step.
        phi = pt2_transition(fit.T, fit.D, 0.001)[..., 0]
        x = np.array([-fit.K, 0.0])
        for _ in range(50):
            x = phi @ x
        assert x[0] + fit.K == pytest.approx(sol.sol(0.05)[0], abs=1e-9)


def test_a_long_step_cruises_at_the_motor_s_free_speed(nao, q_stand):
    """A 1.2 rad knee step: the joint cruises at its motor's speed.

    A 1.2 rad knee step: the PT2 alone would peak near 30 rad/s; its reference is capped
    at B-Human's V (7.25 rad/s), but the V5 knee motor's no-load speed is only 6.64 rad/s
    (facts §7.2 [U]): the servo's torque meets its envelope and the joint cruises at the
    free speed (τ_s − τ_c) / (b + d) = 6.51 rad/s where motor and friction balance (to
    0.5 %: the envelope is applied at each step's start speed), never above the no-load
    speed, and gets to the target once the reference does. The rigid servos: under the
    torque law the held neighbours are compliant too, and the knee peaked at 6.83 rad/s
    (its motor stays inside the envelope: test_servo_torques_stay_inside_the_motor_envelope).
    """
    backend, q, _ = bench(nao, q_stand, gravity=False, servo_law="constraint")
    index = nao.joint_index("LKneePitch")
    motors = backend.servos.motors
    b, d = motors.back_emf_damping_nms[index], motors.viscous_friction_nms[index]
    free = (motors.stall_torque_nm[index] - motors.coulomb_friction_nm[index]) / (b + d)
    assert free < 0.95 * backend.profile.pt2["LKneePitch"].V
    cmd = command(nao, q, LKneePitch=1.2)
    backend.step(cmd)
    speeds = []
    for _ in range(30):
        backend.step(cmd)
        speeds.append(np.abs(backend.last_cycle.joint_velocities[:, index]))
    cruise = np.concatenate(speeds[1:])
    assert cruise.max() == pytest.approx(free, rel=0.005)
    assert cruise.max() < motors.no_load_speed_rad_s[index]
    final = backend.last_cycle.joint_positions[-1, index]
    assert final == pytest.approx(q[7 + index] + 1.2, abs=1e-3)


@pytest.mark.parametrize("law", SERVO_LAWS)
def test_stiffness_is_a_torque_limit(law, nao, q_stand):
    """A 0.3 rad hip-roll step at stiffness 0.3: the torque saturates.

    A 0.3 rad hip-roll step at stiffness 0.3: the drive train's torque saturates at
    exactly 0.3 τ_stall plus the gearbox's Coulomb friction the moving joint drags (never
    more), and the joint gets there later than at stiffness 1. (The step stays clear of
    the −0.79 rad end stop: a joint at its stop records the stop's reaction too.)
    """
    index = nao.joint_index("RHipRoll")
    servos = joint_servos(PROFILES["v5"], nao.joint_names)
    motors = servos.motors
    times = {}
    for stiffness in (0.3, 1.0):
        backend, q, _ = bench(nao, q_stand, gravity=False, servo_law=law)
        cmd = command(nao, q, RHipRoll=-0.3)
        cmd.stiffness[index] = stiffness
        torques, speeds = [], [0.0]
        backend.step(cmd)
        t, y = [], []
        for _ in range(30):
            backend.step(cmd)
            torques.extend(backend.last_cycle.torques[:, index])
            speeds.extend(backend.last_cycle.joint_velocities[:, index])
            t.extend(backend.last_cycle.time_s)
            y.extend(backend.last_cycle.joint_positions[:, index])
        times[stiffness] = step_response_metrics(t, y, q[7 + index], q[7 + index] - 0.3)[0]
        torques = np.abs(torques)
        # each step's bound: the current limit plus the friction at the step's start speed
        start = np.abs(np.array(speeds[-len(torques) - 1 : -1]))
        friction = motors.coulomb_friction_nm[index] + motors.viscous_friction_nms[index] * start
        limit = 0.3 * servos.stall[index] + friction
        if stiffness == 0.3:
            assert np.isclose(torques, limit, rtol=1e-12).any()
            assert np.all(torques <= limit * (1 + 1e-12))
        else:
            assert torques.max() > 1.5 * limit.max()
    assert times[0.3] > times[1.0] + 0.005


@pytest.mark.parametrize("law", SERVO_LAWS)
def test_recorded_torques_are_what_the_physics_applied(law):
    """Inverse dynamics of the recorded motion gives back the recorded servo torques.

    Inverse dynamics of the recorded motion (torso welded, gravity on) gives back the
    recorded servo torques, in linear and saturated steps alike: DART's semi-implicit
    Euler is ``M(q_k) (v_{k+1} − v_k) / h + b(q_k, v_k) = τ_k`` exactly (round-off only,
    1e-7 of the largest torque). On a model that locks no joint: the plant holds locked
    joints by their own servos, which under the torque law deflect (a reduced model's
    inverse dynamics then misses the locked wrists' motion by up to 0.6 N·m).
    """
    nao = load_model(URDF, ())
    backend, q, _ = bench(nao, standing_configuration(nao, "double"), servo_law=law)
    cmd = command(nao, q, LKneePitch=0.4, RHipPitch=-0.3, LShoulderRoll=0.5, HeadYaw=0.8)
    cmd.stiffness[nao.joint_index("RHipPitch")] = 0.1  # saturates
    backend.step(cmd)
    prev_q, prev_v = backend.last_cycle.joint_positions[-1], backend.last_cycle.joint_velocities[-1]
    model, data = nao.model, nao.create_data()
    saturated = 0
    for _ in range(3):
        backend.step(cmd)
        trace = backend.last_cycle
        for k in range(len(trace.time_s)):
            qk = q.copy()
            qk[7:] = prev_q
            vk = np.zeros(nao.nv)
            vk[6:] = prev_v
            mass = pin.crba(model, data, qk)
            mass = np.triu(mass) + np.triu(mass, 1).T
            bias = pin.nonLinearEffects(model, data, qk, vk)
            tau = mass[6:, 6:] @ (trace.joint_velocities[k] - prev_v) / 0.001 + bias[6:]
            np.testing.assert_allclose(tau, trace.torques[k], atol=1e-7 * np.abs(tau).max())
            hip = nao.joint_index("RHipPitch")
            friction = kinetic_friction(backend, prev_v)[hip]  # at the step's start speed
            saturated += abs(trace.torques[k][hip] - friction) == pytest.approx(
                0.1 * backend.servos.stall[hip]
            )
            prev_q, prev_v = trace.joint_positions[k], trace.joint_velocities[k]
    assert saturated > 5


def kinetic_friction(backend, qd):
    """The gearbox friction of the controller's joints moving at ``qd``.

    The gearbox friction −τ_c sign(q̇) − d q̇ of the controller's joints moving at
    ``qd`` (0 at rest), from the profile's motors.
    """
    motors = joint_motors(backend.profile, backend.nao.joint_names)
    kinetic = -motors.coulomb_friction_nm * np.sign(qd) - motors.viscous_friction_nms * qd
    return np.where(np.abs(qd) > 1e-6, kinetic, 0.0)


@pytest.mark.parametrize("law", SERVO_LAWS)
def test_servo_torques_of_a_one_legged_robot_are_its_statics(law, nao):
    """Standing still on the left foot: the servo torques are the static joint torques.

    Standing still on the left foot: the recorded servo torques are the static joint
    torques of the robot on that foot (Pinocchio: the sole wrench from the floating-base
    rows of g(q), then τ = g_j − J_jᵀ f), so they are what the physics applied. Tolerance
    0.05 N·m: the robot is not perfectly still (it sways by ~1e-4 rad), against loads of
    up to 2.9 N·m. (With DART's implicit joint springs, which its contact solver does not
    see, the ankle recorded 3.9 N·m for these 1.4 N·m.)
    """
    q0 = standing_configuration(nao, "left")
    backend = make(nao, q0, servo_law=law)
    backend.reset(q0, np.zeros(nao.nv))
    run(backend, command(nao, q0), 60)
    obs = backend.step(command(nao, q0))
    statics = stance_statics_nm(nao, obs.q, "left")
    assert np.abs(statics).max() > 2.0  # a real load: hip roll ~2.9 N·m
    np.testing.assert_allclose(backend.last_cycle.torques[-1], statics, atol=0.05)


@pytest.mark.parametrize("law", SERVO_LAWS)
def test_an_overloaded_servo_pushes_at_its_limit_and_yields(law, nao, q_stand):
    """An arm held out horizontally, its shoulder's stiffness then cut below its load.

    An arm held out horizontally (torso welded), then its shoulder's stiffness cut to
    half its gravity load: for the next 60 ms (the arm stays within 30° of horizontal, so
    gravity's torque, ∝ cos of that angle, stays above the limit) every physics step
    records exactly the limit plus the gearbox's friction against the sag (Coulomb plus
    viscous at the step's start speed), with no saw-tooth between the limit and zero, and
    the arm sags ever faster, as gravity minus a constant torque makes it.
    """
    index = nao.joint_index("LShoulderPitch")
    horizontal = {"LShoulderPitch": -q_stand[7 + index]}  # ShoulderPitch 0: arm forward
    backend, q, _ = bench(nao, q_stand, servo_law=law)
    run(backend, command(nao, q, **horizontal), 100)
    load = abs(backend.last_cycle.torques[-1, index])
    assert load > 0.3  # N·m: the arm's weight on a ~0.1 m lever
    limit = 0.5 * load
    weak = command(nao, q, **horizontal)
    weak.stiffness[index] = limit / backend.servos.stall[index]

    backend.step(weak)  # the new stiffness acts from the next cycle (latency)
    torques, positions, speeds = [], [], [backend.last_cycle.joint_velocities[-1, index]]
    for _ in range(6):
        backend.step(weak)
        torques.extend(backend.last_cycle.torques[:, index])
        positions.extend(backend.last_cycle.joint_positions[:, index])
        speeds.extend(backend.last_cycle.joint_velocities[:, index])
    assert max(positions) < math.radians(30)
    motors = backend.servos.motors
    start = np.abs(np.array(speeds[:-1]))  # each step's start speed: its friction
    friction = motors.coulomb_friction_nm[index] + motors.viscous_friction_nms[index] * start
    np.testing.assert_allclose(np.abs(torques), limit + friction, rtol=1e-6)
    assert np.all(np.diff(speeds) > 0)  # ShoulderPitch grows downward


@pytest.mark.parametrize("law", SERVO_LAWS)
def test_stiffness_zero_leaves_the_joint_free(law, nao, q_stand):
    """The lower leg hanging from a bent knee, at stiffness 0 and 1.

    The lower leg hangs from a bent knee: at stiffness 0 no servo torque at all, only
    the gearbox's friction (at most its Coulomb friction plus the viscous d ω), and it
    swings down under gravity; at stiffness 1 it holds (within the ~1° sag).
    """
    moved = {}
    knee = nao.joint_index("LKneePitch")
    for stiffness in (0.0, 1.0):
        backend, q, _ = bench(nao, q_stand, servo_law=law)
        cmd = command(nao, q)
        cmd.stiffness[knee] = stiffness
        trace, speed = [], [np.zeros(1)]
        for _ in range(20):
            backend.step(cmd)
            trace.append(backend.last_cycle.torques[:, knee])
            speed.append(backend.last_cycle.joint_velocities[:, knee])
        if stiffness == 0.0:  # from the 2nd cycle (latency): friction at each start speed
            motors = backend.servos.motors
            start = np.abs(np.concatenate(speed)[:-1])[len(trace[0]) :]
            friction = motors.coulomb_friction_nm[knee] + motors.viscous_friction_nms[knee] * start
            assert np.all(np.abs(np.concatenate(trace[1:])) <= friction + 1e-9)
        moved[stiffness] = abs(backend.last_cycle.joint_positions[-1, knee] - q[7 + knee])
    assert moved[0.0] > 0.2 and moved[1.0] < 0.02


@pytest.mark.parametrize("law", SERVO_LAWS)
def test_hip_yaw_pitch_is_one_motor(law, nao, q_stand):
    """Only LHipYawPitch's command counts.

    Only LHipYawPitch's command counts: two robots that differ only in their
    RHipYawPitch command move identically; both joints follow the left command; the right
    encoder reads the left one.
    """
    left, right = nao.joint_index("LHipYawPitch"), nao.joint_index("RHipYawPitch")
    finals = []
    for r_delta in (-0.3, 0.5):
        backend, q, _ = bench(nao, q_stand, servo_law=law)
        cmd = command(nao, q, LHipYawPitch=-0.25, RHipYawPitch=r_delta)
        cmd.stiffness[right] = 0.0  # ignored as well
        observations = run(backend, cmd, 40)
        finals.append(np.array([o.q for o in observations]))
        last = observations[-1]
        assert last.q[7 + left] == pytest.approx(q[7 + left] - 0.25, abs=0.01)
        assert last.q[7 + right] == pytest.approx(q[7 + left] - 0.25, abs=0.01)
        assert last.sensors.joint_positions[right] == last.sensors.joint_positions[left]
        assert last.sensors.stiffness[right] == last.sensors.stiffness[left] == 1.0
    np.testing.assert_array_equal(finals[0], finals[1])
    one = load_model(URDF, ["RHipYawPitch"])
    with pytest.raises(ModelError, match="one motor"):
        EmulatedBackend(one, "v5")


def test_position_commands_are_clipped_to_the_joint_limits(nao, q_stand):
    backend, q, _ = bench(nao, q_stand, gravity=False)
    elbow = nao.joint_index("LElbowRoll")
    lower, upper = nao.position_limits
    cmd = command(nao, q, LElbowRoll=+3.0)
    obs = run(backend, cmd, 30)[-1]
    assert backend.applied_command.positions[elbow] == upper[elbow]
    assert obs.q[7 + elbow] <= upper[elbow] + 1e-3


def test_bad_commands(nao, q_stand):
    backend = make(nao, q_stand)
    with pytest.raises(NaowbcError, match="reset"):
        backend.step(command(nao, q_stand))
    backend.reset(q_stand, np.zeros(nao.nv))
    with pytest.raises(NaowbcError, match="position controlled"):
        backend.step(TorqueCommand(np.zeros(nao.na)), 0.01)
    with pytest.raises(NaowbcError, match="shape"):
        backend.step(PositionCommand(np.zeros(3), np.ones(3)))
    bad = command(nao, q_stand, stiffness=1.0)
    bad.stiffness[nao.joint_index("HeadYaw")] = 1.5
    with pytest.raises(NaowbcError, match="HeadYaw = 1.5"):
        backend.step(bad)
    bad = command(nao, q_stand)
    bad.positions[0] = np.nan
    with pytest.raises(NaowbcError, match="non-finite position command on HeadYaw"):
        backend.step(bad)


# --- encoders -------------------------------------------------------------------------


def test_encoders_are_quantized_truth(nao, q_stand):
    backend, q, _ = bench(nao, q_stand)
    cmd = command(nao, q, LKneePitch=0.3, RShoulderPitch=-0.4, HeadYaw=0.2)
    left, right = nao.joint_index("LHipYawPitch"), nao.joint_index("RHipYawPitch")
    for obs in run(backend, cmd, 15):
        reading = obs.sensors.joint_positions
        counts = reading / RESOLUTION
        np.testing.assert_allclose(counts, np.round(counts), atol=1e-9)
        truth = obs.q[7:].copy()
        truth[right] = truth[left]
        assert np.abs(reading - truth).max() <= RESOLUTION / 2 + 1e-12
        assert reading[right] == reading[left]
    np.testing.assert_array_equal(
        quantize_angle([RESOLUTION * 0.49, -RESOLUTION * 0.51], 12), [0.0, -RESOLUTION]
    )


# --- inertial unit --------------------------------------------------------------------


def test_gyro_at_rest_reads_bias_plus_noise(nao, q_stand):
    n = 1000
    backend, q, _ = bench(nao, q_stand, gyro_bias_walk=0.0, seed=3)
    sigma = backend.profile.gyro_noise
    bias = backend.gyro_bias
    readings = np.array([o.sensors.gyro_rad_s for o in run(backend, command(nao, q), n)])
    assert np.abs(bias).max() > 4 * sigma / math.sqrt(n)  # the bias is there to see
    np.testing.assert_array_less(np.abs(readings.mean(axis=0) - bias), 4 * sigma / math.sqrt(n))
    np.testing.assert_array_less(np.abs(readings.std(axis=0) / sigma - 1), 4 / math.sqrt(2 * n))


def test_gyro_bias_random_walk(nao, q_stand):
    """The bias increments per cycle have standard deviation walk · √cycle."""
    n, walk = 400, 0.01
    backend, q, _ = bench(nao, q_stand, gyro_bias_walk=walk)
    biases = [backend.gyro_bias]
    for _ in range(n):
        backend.step(command(nao, q))
        biases.append(backend.gyro_bias)
    increments = np.diff(biases, axis=0).ravel()
    expected = walk * math.sqrt(backend.profile.cycle_s)
    assert abs(increments.std() / expected - 1) < 4 / math.sqrt(2 * increments.size)


def test_v4_has_no_yaw_gyro(nao, q_stand):
    for name, has_z in (("v4", False), ("v5", True), ("v6", True)):
        backend, q, obs = bench(nao, q_stand, profile=name)
        gyro = backend.step(command(nao, q)).sensors.gyro_rad_s
        assert np.isfinite(gyro[:2]).all()
        assert np.isfinite(gyro[2]) == has_z and np.isfinite(obs.sensors.gyro_rad_s[2]) == has_z


def test_gyro_reads_the_body_rate_of_a_tumbling_robot(nao, q_stand):
    """Free fall with an initial spin: the gyro follows the body rate.

    Free fall with an initial spin about a non-principal axis: the body rate changes
    (Euler's equations), the gyro follows it within 5 σ (no bias here).
    """
    backend = make(nao, q_stand, gyro_bias_initial_sigma=0.0, gyro_bias_walk=0.0)
    q = q_stand.copy()
    q[2] = 1.5
    v = np.zeros(nao.nv)
    v[3:6] = [1.5, -1.0, 2.0]
    backend.reset(q, v)
    sigma = backend.profile.gyro_noise
    rates = []
    for obs in run(backend, command(nao, q), 25):
        np.testing.assert_array_less(np.abs(obs.sensors.gyro_rad_s - obs.v[3:6]), 5 * sigma)
        rates.append(obs.v[3:6])
    assert np.abs(rates[-1] - rates[0]).max() > 0.05


@pytest.mark.parametrize("rpy", [(0.0, 0.0, 0.0), (0.2, 0.3, 0.5)])
def test_accelerometer_and_angles_at_rest(nao, q_stand, rpy):
    """A welded torso, upright or tilted: the accelerometer and AngleX/AngleY.

    A welded torso, upright or tilted: the accelerometer's mean is Rᵀ (0, 0, +g) (the
    specific force; +9.81 on z upright); AngleX/AngleY are the roll and pitch (within
    0.005 rad: the filter averages the accelerometer noise over its 1 s).
    """
    n = 200
    backend, q, _ = bench(nao, q_stand, torso_rpy=rpy, gyro_bias_initial_sigma=0.0)
    sigma = backend.profile.accel_noise
    observations = run(backend, command(nao, q), n)
    readings = np.array([o.sensors.accel_mps2 for o in observations])
    rotation = pin.rpy.rpyToMatrix(*rpy)
    expected = rotation.T @ np.array([0.0, 0.0, GRAVITY_MPS2])
    np.testing.assert_array_less(np.abs(readings.mean(axis=0) - expected), 4 * sigma / math.sqrt(n))
    if rpy == (0.0, 0.0, 0.0):
        assert readings.mean(axis=0)[2] == pytest.approx(9.81, abs=0.05)
    np.testing.assert_allclose(observations[-1].sensors.angle_xy_rad, rpy[:2], atol=0.005)


def test_accelerometer_in_free_fall_reads_zero(nao, q_stand):
    backend = make(nao, q_stand)
    q = q_stand.copy()
    q[2] = 1.5
    obs0 = backend.reset(q, np.zeros(nao.nv))
    sigma = backend.profile.accel_noise
    assert obs0.sensors.accel_mps2[2] == pytest.approx(9.81, abs=5 * sigma)  # reset: a = 0
    for obs in run(backend, command(nao, q), 20):
        assert not any(obs.foot_contact.values())
        np.testing.assert_array_less(np.abs(obs.sensors.accel_mps2), 5 * sigma)


def test_angle_filter_drifts_by_time_constant_times_bias(nao, q_stand):
    """The complementary filter's steady error under a constant gyro bias b is exactly τ b.

    The complementary filter's steady error under a constant gyro bias b is exactly τ b
    (e = α (e + dt b) → e = α dt b / (1 − α) = τ b); noise off to see it alone.
    """
    tau = 0.2
    backend, q, _ = bench(
        nao,
        q_stand,
        gyro_noise=0.0,
        accel_noise=0.0,
        gyro_bias_initial_sigma=0.05,
        gyro_bias_walk=0.0,
        angle_filter_time_constant_s=tau,
        seed=5,
    )
    bias = backend.gyro_bias
    angles = run(backend, command(nao, q), 300)[-1].sensors.angle_xy_rad  # 15 τ
    np.testing.assert_allclose(angles, tau * bias[:2], rtol=0.01)


# --- foot force sensors ---------------------------------------------------------------


def test_fsr_distribution_is_the_minimum_norm_non_negative_one(nao):
    cells = FsrCells(fsr_cell_positions(nao)["left"])
    rows = np.vstack([np.ones(4), cells.positions.T])
    null = np.linalg.svd(rows)[2][-1]  # forces = min-norm + t · null, one free parameter
    rng = np.random.default_rng(0)
    x0, x1 = cells.positions[:, 0].min(), cells.positions[:, 0].max()
    y0, y1 = cells.positions[:, 1].min(), cells.positions[:, 1].max()
    inside = 0
    for _ in range(300):
        cop = rng.uniform([x0 - 0.02, y0 - 0.02], [x1 + 0.02, y1 + 0.02])
        forces = cells.forces(30.0, cop)
        assert np.all(forces >= 0.0) and forces.sum() == pytest.approx(30.0, rel=1e-12)
        base = np.linalg.pinv(rows) @ (30.0 * np.array([1.0, *cop]))
        # the feasible t-interval of base + t null (all forces >= 0)
        with np.errstate(divide="ignore"):
            bounds = -base / null
        lo = bounds[null > 0].max() if np.any(null > 0) else -np.inf
        hi = bounds[null < 0].min() if np.any(null < 0) else np.inf
        if lo <= hi:  # CoP inside the cells' quadrilateral: reproduced, at minimum norm
            inside += 1
            np.testing.assert_allclose(cells.cop(forces), cop, atol=1e-12)
            np.testing.assert_allclose(forces, base + np.clip(0.0, lo, hi) * null, atol=1e-9)
        else:  # outside: the nearest boundary point instead
            ring = cells.positions[[0, 1, 3, 2, 0]]
            samples = np.concatenate(
                [np.linspace(a, b, 200) for a, b in zip(ring[:-1], ring[1:], strict=True)]
            )
            nearest = np.linalg.norm(samples - cop, axis=1).min()
            assert np.linalg.norm(cells.cop(forces) - cop) <= nearest + 1e-9
    assert 50 < inside < 290
    assert np.all(cells.forces(0.0, np.zeros(2)) == 0.0)


def sole_frame_cop(nao, obs, side):
    """The ground-truth CoP of one foot in its sole frame, from the observed wrench."""
    data = nao.create_data()
    pin.framesForwardKinematics(nao.model, data, obs.q)
    rotation = data.oMf[nao.frame_id(FOOT_FRAMES[side])].rotation
    wrench = obs.foot_wrench_world[side]
    force, moment = rotation.T @ wrench[:3], rotation.T @ wrench[3:]
    return np.array([-moment[1] / force[2], moment[0] / force[2]]), force[2]


@pytest.mark.parametrize("support", ["double", "left"])
def test_fsr_of_a_standing_robot(nao, q_stand, support):
    """Standing still on the servos: the FSR cells give each foot's load and CoP.

    Standing still on the servos: each foot's cells sum to its vertical load / g and
    their CoP is the foot's CoP, within the noise of four cells (σ_total = 2 σ; CoP noise
    about σ · 5 cm / 2.6 kg ≈ 0.2 mm) on one foot, where every cell carries load. With both
    feet down only the loads are checked: the rigid servos leave the split of the load
    statically indeterminate and each foot bears on one edge, outside the cells' reach
    (the module docstring's known limit).
    """
    q0 = q_stand if support == "double" else standing_configuration(nao, "left")
    backend = make(nao, q_stand, seed=2)
    backend.reset(q0, np.zeros(nao.nv))
    sigma = backend.profile.fsr_noise_kg
    cells = fsr_cell_positions(nao)
    observations = run(backend, command(nao, q0), 150)[-30:]
    feet = ("left", "right") if support == "double" else ("left",)
    for obs in observations:
        for side in feet:
            reading = obs.sensors.fsr_kg[side]
            cop, fz = sole_frame_cop(nao, obs, side)
            assert reading.sum() == pytest.approx(fz / GRAVITY_MPS2, abs=5 * 2 * sigma)
            if support == "left":
                assert reading.min() > 2 * backend.profile.fsr_zero_threshold  # none cut to 0
                np.testing.assert_allclose(FsrCells(cells[side]).cop(reading), cop, atol=0.002)
        total = sum(r.sum() for r in obs.sensors.fsr_kg.values())
        assert total == pytest.approx(nao.total_mass_kg, abs=0.15)


def test_fsr_of_feet_in_the_air_read_zero(nao, q_stand):
    backend, q, _ = bench(nao, q_stand)
    profile = backend.profile
    readings = np.array(
        [
            [o.sensors.fsr_kg[s] for s in ("left", "right")]
            for o in run(backend, command(nao, q), 50)
        ]
    )
    assert readings.mean() < 0.005
    assert readings.max() < profile.fsr_zero_threshold + 5 * profile.fsr_noise_kg


def test_fsr_saturate_at_their_range(nao, q_stand):
    """Pressed down by 400 N the cells would carry ~10 kg each: they read their 25 N range."""
    backend = make(nao, q_stand)
    backend.reset(q_stand, np.zeros(nao.nv))
    cmd = command(nao, q_stand)
    run(backend, cmd, 20)
    obs = backend.step(cmd, external_forces=[ExternalForce("torso", np.array([0.0, 0.0, -400.0]))])
    obs = backend.step(cmd, external_forces=[ExternalForce("torso", np.array([0.0, 0.0, -400.0]))])
    readings = np.concatenate([obs.sensors.fsr_kg[s] for s in ("left", "right")])
    assert np.all(readings <= backend.profile.fsr_range_kg)
    assert np.sum(readings == backend.profile.fsr_range_kg) >= 4


# --- determinism and standing ---------------------------------------------------------


def sensor_stream(backend, nao, q, cycles=50):
    cmd = command(nao, q, LKneePitch=0.2, HeadYaw=0.3)
    stream = []
    for obs in run(backend, cmd, cycles):
        s = obs.sensors
        stream.append(
            np.concatenate(
                [
                    s.joint_positions,
                    s.gyro_rad_s,
                    s.accel_mps2,
                    s.angle_xy_rad,
                    s.fsr_kg["left"],
                    s.fsr_kg["right"],
                ]
            )
        )
    return np.array(stream)


def test_same_seed_same_sensors(nao, q_stand):
    backend = make(nao, q_stand, seed=7)
    backend.reset(q_stand, np.zeros(nao.nv))
    first = sensor_stream(backend, nao, q_stand)
    twin = make(nao, q_stand, seed=7)
    twin.reset(q_stand, np.zeros(nao.nv))
    np.testing.assert_array_equal(sensor_stream(twin, nao, q_stand), first)
    backend.reset(q_stand, np.zeros(nao.nv))  # a reset re-seeds
    np.testing.assert_array_equal(sensor_stream(backend, nao, q_stand), first)
    other = make(nao, q_stand, seed=8)
    other.reset(q_stand, np.zeros(nao.nv))
    different = sensor_stream(other, nao, q_stand)
    assert not np.array_equal(different[:, nao.na : nao.na + 3], first[:, nao.na : nao.na + 3])


@pytest.mark.parametrize("name", ["v5", "v6"])
def test_servos_hold_a_standing_robot(nao, q_stand, name, capsys):
    """The standing posture commanded at stiffness 1 for 2 s: the robot stays up.

    The standing posture commanded at stiffness 1 for 2 s: the robot stays up, its
    torso within 1 cm of its height and 3° of upright, the joints within their ~1.5° sag.
    """
    backend = make(nao, q_stand, profile=name)
    backend.reset(q_stand, np.zeros(nao.nv))
    cmd = command(nao, q_stand)
    cycles = math.ceil(2.0 / backend.profile.cycle_s - 1e-9)
    start = time.perf_counter()
    observations = run(backend, cmd, cycles)
    wall = (time.perf_counter() - start) / cycles
    assert not any(o.fell for o in observations)
    last = observations[-1]
    assert 2.0 <= last.time_s + 1e-9 < 2.0 + backend.profile.cycle_s
    assert last.foot_contact == {"left": True, "right": True}
    assert abs(last.q[2] - q_stand[2]) < 0.01
    tilt = pin.log3(pin.Quaternion(last.q[3:7]).toRotationMatrix())
    assert np.linalg.norm(tilt) < math.radians(3)
    assert np.abs(last.q[7:] - q_stand[7:]).max() < math.radians(2)
    with capsys.disabled():
        print(
            f"\nEmulatedBackend.step ({name}, standing, {backend.profile.cycle_s * 1e3:.0f}"
            f" ms cycle): {wall * 1e3:.2f} ms wall per cycle"
        )


def test_pushes_and_the_ball_reach_the_world(nao, q_stand):
    backend = EmulatedBackend(nao, "v5", ball=(0.05, 0.05, (1.0, 0.0)))
    backend.reset(q_stand, np.zeros(nao.nv))
    cmd = command(nao, q_stand)
    quiet = run(backend, cmd, 30)[-1]
    pushed = [
        backend.step(cmd, external_forces=[ExternalForce("torso", np.array([4.0, 0.0, 0.0]))])
        for _ in range(30)
    ]
    assert pushed[-1].cop_world[0] > quiet.cop_world[0] + 0.01
    np.testing.assert_allclose(pushed[-1].ball_position, [1.0, 0.0, 0.05], atol=1e-3)


@pytest.mark.parametrize("law", SERVO_LAWS)
def test_servo_delay_is_latency_plus_the_pt2_ramp_lag(law, nao, q_stand):
    """An unloaded knee on a 1 rad/s ramp runs ``servo_delays_s`` behind it.

    An unloaded knee commanded along a 1 rad/s ramp: once the PT2 transient has died
    (0.3 s, > 10 T), the joint runs the ramp ``servo_delays_s`` behind. The command is held
    over each 10 ms cycle (a staircase, on average half a cycle behind the ramp it
    samples), so the lag is compared with that added; 1 ms of tolerance. Without gear
    backlash (its play adds its own lag: ``test_gear_backlash_...``). Measured: pd
    +0.003 ms, constraint −1.0 ms.
    """
    from naowbc.robot_description import servo_delays_s

    backend, q, _ = bench(nao, q_stand, gravity=False, servo_law=law, gear_backlash_rad=0.0)
    index = nao.joint_index("LKneePitch")
    start, rate, cycle = q[7 + index], 1.0, backend.profile.cycle_s
    # the staircase u(t) = rate · cycle · floor(t / cycle) averages rate · (t − cycle / 2)
    lag = _knee_ramp_lag_s(backend, nao, q, start, rate, cycle) - 0.5 * cycle
    expected = servo_delays_s(backend.profile, nao.joint_names)[index]
    assert lag == pytest.approx(expected, abs=1e-3)


@pytest.mark.parametrize("backlash_rad", [0.0, None])
@pytest.mark.parametrize("law", SERVO_LAWS)
def test_servo_torques_stay_inside_the_motor_envelope(law, backlash_rad, nao, q_stand):
    """A fast 1 rad hip-roll step: the motor's torque stays inside its envelope.

    A fast 1 rad hip-roll step (torso welded, gravity on), without gear play and with the
    default 0.1°: at every physics step the motor's share of the recorded torque lies
    inside its envelope at a speed of the step, its start or its end speed (the rigid
    servo bounds it at the start speed, the torque law at the end speed, implicitly;
    ``JointMotors.envelope_excess_nm``'s rule), widened by the gearbox's Coulomb friction
    on a step that starts at rest (whose stiction we cannot tell from the motor's torque),
    and near the top speed the envelope, not the stall torque, is what bounds it. The
    torque law predicts its end speed; where the step's real one puts the torque outside
    (a foot's gear engaging and letting go in its play as the hip swings it), the step is
    taken again with the torque clipped to the envelope there. Without that re-step the
    law was measured up to 0.30 N·m outside with the play and 3.9e-5 N·m without; with it,
    0. Held to 1e-9 N·m (round-off) for both laws.
    """
    slack = 1e-9
    index = nao.joint_index("RHipRoll")
    play = {} if backlash_rad is None else {"gear_backlash_rad": backlash_rad}
    backend, q, _ = bench(nao, q_stand, servo_law=law, **play)
    motors = joint_motors(backend.profile, nao.joint_names)
    obs = run(backend, command(nao, q, RHipRoll=-0.6), 30)
    start = np.zeros(nao.na)
    below_stall = 0
    for o in obs:
        steps = o.physics_steps
        for tau, v in zip(steps.joint_torques, steps.joint_velocities, strict=True):
            (lower_0, upper_0), (lower_1, upper_1) = map(motors.torque_bounds, (start, v))
            lower, upper = np.minimum(lower_0, lower_1), np.maximum(upper_0, upper_1)
            stiction = motors.coulomb_friction_nm if abs(start[index]) <= 1e-6 else 0.0 * start
            lower, upper = lower - stiction, upper + stiction
            assert lower[index] - slack <= tau[index] <= upper[index] + slack
            pushing = upper[index] if start[index] >= 0.0 else -lower[index]  # along the motion
            below_stall += bool(pushing < 0.9 * motors.stall_torque_nm[index])
            start = v
    assert below_stall > 5


def _links(backend):
    return [
        (b.getMass(), np.asarray(b.getLocalCOM()).copy()) for b in backend.skeleton.getBodyNodes()
    ]


def test_plant_error_is_drawn_from_the_seed_within_its_bounds(nao, q_stand):
    """plant_error: the bounds of the perturbed plant, and its seed.

    plant_error: every link's mass within ±5 % and CoM within ±5 mm per axis of the
    nominal model's, every encoder offset within ±0.01 rad; the same seed gives the same
    plant, another seed another; no error leaves the nominal plant. The encoders read
    the truth plus the offset (to the 12-bit rounding, half a count). The controller's
    model is untouched.
    """
    error = PlantError(mass_fraction=0.05, com_offset_m=0.005, encoder_offset_rad=0.01)
    nominal = _links(make(nao, q_stand))
    mass_before = nao.total_mass_kg
    plants = {}
    for seed in (0, 0, 1):
        backend = EmulatedBackend(nao, "v5", seed=seed, plant_error=error)
        links = _links(backend)
        for (m, com), (m0, com0) in zip(links, nominal, strict=True):
            assert abs(m / m0 - 1.0) <= 0.05 and np.abs(com - com0).max() <= 0.005
        assert np.abs(backend._encoder_offsets).max() <= 0.01
        plants.setdefault(seed, []).append((links, backend._encoder_offsets.copy(), backend))
    (a, off_a, _), (b, off_b, _) = plants[0]
    assert all(x[0] == y[0] and np.array_equal(x[1], y[1]) for x, y in zip(a, b, strict=True))
    np.testing.assert_array_equal(off_a, off_b)
    other, off_other, _ = plants[1][0]
    assert all(x[0] != y[0] for x, y in zip(a, other, strict=True))
    assert not np.array_equal(off_a, off_other)
    assert nao.total_mass_kg == mass_before
    backend = plants[0][0][2]
    obs = backend.reset(q_stand, np.zeros(nao.nv))
    reading = obs.sensors.joint_positions
    left, right = nao.joint_index("LHipYawPitch"), nao.joint_index("RHipYawPitch")
    expected = obs.q[7:] + off_a
    expected[right] = expected[left]  # one sensor for the hip yaw-pitch motor
    np.testing.assert_allclose(reading, expected, atol=0.5 * RESOLUTION + 1e-12)
    assert all(x[0] == y[0] for x, y in zip(_links(make(nao, q_stand)), nominal, strict=True))


def test_the_plant_model_carries_the_plant_s_masses(nao, q_stand):
    """Ground truth under plant error: the plant model's inertias are the DART plant's.

    Ground truth under plant error: the plant model's inertias are the DART plant's
    (its total mass and CoM at the reset state are DART's to 1e-12), and without plant
    error it is the nominal model (every joint's inertia to 1e-15).
    """
    error = PlantError(mass_fraction=0.05, com_offset_m=0.005)
    backend = EmulatedBackend(nao, "v5", seed=3, plant_error=error)
    obs = backend.reset(q_stand, np.zeros(nao.nv))
    plant = backend.plant_model()
    assert plant.total_mass_kg == pytest.approx(backend.skeleton.getMass(), abs=1e-12)
    assert abs(plant.total_mass_kg - nao.total_mass_kg) > 1e-3
    data = plant.create_data()
    com = pin.centerOfMass(plant.model, data, obs.q)
    np.testing.assert_allclose(com, backend.skeleton.getCOM(), atol=1e-12)
    nominal = make(nao, q_stand).plant_model()
    for i in range(1, nao.model.njoints):
        np.testing.assert_allclose(
            nominal.model.inertias[i].toDynamicParameters(),
            nao.model.inertias[i].toDynamicParameters(),
            atol=1e-15,
        )


@pytest.mark.parametrize("law", SERVO_LAWS)
def test_the_controller_s_locked_joints_are_held_by_their_own_servos(law, q_stand):
    """Joints the controller locks are servos in the plant.

    A controller that locks the hip yaw-pitch joints and the left elbow (as the emulated
    scenarios do): in the plant those joints are servos, not welds. Standing on the stand
    with gravity they hold their locked angles as the PT2 servos do (within 1e-3 rad: the
    elbow carries its forearm), both hip yaw-pitch joints stay one motor (equal angles,
    to their tracking error under the torque law), and a plant whose controller locks
    nothing, commanded the same angles, moves the same way (1e-9 rad: the same physics,
    only the command's source differs). Both servo laws.
    """
    locked = {"LHipYawPitch": 0.0, "RHipYawPitch": 0.0, "LElbowRoll": -0.5}
    names = (*REDUCED_LOCK_NAMES, *locked)
    reduced = load_model(URDF, names, {**dict.fromkeys(REDUCED_LOCK_NAMES, 0.0), **locked})
    full = load_model(URDF, REDUCED_LOCK_NAMES)
    q_full = standing_configuration(full, "double")
    for name, angle in locked.items():
        q_full[7 + full.joint_index(name)] = angle
    q_full[2] += 0.5
    actuator = {
        "constraint": dart.dynamics.ActuatorType.SERVO,
        "pd": dart.dynamics.ActuatorType.FORCE,
    }
    same = {"constraint": 1e-12, "pd": 1e-4}  # as in test_a_left_hip_yaw_pitch_command_...
    finals = []
    for nao in (reduced, full):
        q = np.concatenate([q_full[:7], [q_full[7 + full.joint_index(n)] for n in nao.joint_names]])
        backend = make(nao, q, fixed_base=True, servo_law=law)
        backend.reset(q, np.zeros(nao.nv))
        joints = [backend.skeleton.getJoint(n) for n in locked]
        assert all(j.getActuatorType() == actuator[law] for j in joints)
        run(backend, PositionCommand(q[7:].copy(), np.ones(nao.na)), 50)
        angles = np.array([j.getPosition(0) for j in joints])
        np.testing.assert_allclose(angles, list(locked.values()), atol=1e-3)
        assert angles[0] == pytest.approx(angles[1], abs=same[law])
        finals.append(backend.skeleton.getPositions())
    np.testing.assert_allclose(finals[0], finals[1], atol=1e-9)


# --- the position loop as a torque law (servo_law: pd) --------------------------------

# Tolerances of the torque law's unloaded step against B-Human's fits: the law's
# feedforward moves the joint's nominal unloaded inertia along the PT2 reference and
# carries the gearbox friction of the reference motion, so what remains is the play the
# motor crosses at the start and wherever the torque reverses, the stiction the joint at
# rest must break and the coupling with the other held joints. Measured (0.05 rad steps,
# V5, the profile's gains and its 0.1° of backlash): t63 within 1.02 ms of the fit (the
# knee; the other five within 0.18 ms; all within 0.16 ms without backlash), overshoot
# within 0.0022. Tolerances: 1.5 ms and 0.005, the constraint law's
# (test_unloaded_joint_follows_its_pt2_fit).
PD_T63_TOLERANCE_S = 1.5e-3
PD_OVERSHOOT_TOLERANCE = 0.005


@pytest.mark.parametrize(
    "joint", ["LKneePitch", "RHipRoll", "LHipPitch", "HeadYaw", "LAnkleRoll", "RAnklePitch"]
)
def test_the_torque_law_s_unloaded_step_matches_the_pt2_fit(nao, q_stand, joint):
    backend, q, _ = bench(nao, q_stand, gravity=False, servo_law="pd")
    fit = backend.profile.pt2[joint]
    t, y = sampled_step(backend, q, joint, 0.05)
    start = q[7 + nao.joint_index(joint)]
    t63, overshoot = step_response_metrics(t, y, start, start + 0.05)
    t63_fit, overshoot_fit = pt2_step_metrics(fit)
    assert abs(t63 - t63_fit) < PD_T63_TOLERANCE_S, (t63, t63_fit)
    assert abs(overshoot - overshoot_fit) < PD_OVERSHOOT_TOLERANCE, (overshoot, overshoot_fit)


def test_a_loaded_joint_deflects_by_its_load_over_its_stiffness(nao):
    """Standing still on the left foot under ``servo_law: pd``: the stance joints' offsets.

    Standing still on the left foot under ``servo_law: pd``: each stance joint sits off
    its reference by −τ/K, τ the static joint torque of the robot on that foot (Pinocchio,
    as in the statics test above) and K = τ_s / servo_saturation_error_rad, within the
    Coulomb friction's share (±τ_c / K: a joint at rest may be held partly by stiction)
    plus 0.2 mrad (the sway). The loop closes on the joint-side angle, so the gearbox's
    play adds nothing at rest. Measured (V5, the default 0.1° of play): knee 1.22 mrad
    (0.56 N·m / 445 N·m/rad), ankle pitch 3.30 mrad (1.44 N·m), hip roll 4.14 mrad
    (2.89 N·m / 684 N·m/rad), hip pitch 0.86 mrad (0.34 N·m), ankle roll 0.33 mrad
    (0.28 N·m); ``python tools/stance_deflection.py`` prints them.
    """
    q0 = standing_configuration(nao, "left")
    backend = make(nao, q0, servo_law="pd")
    backend.reset(q0, np.zeros(nao.nv))
    run(backend, command(nao, q0), 150)
    obs = backend.step(command(nao, q0))
    statics = stance_statics_nm(nao, obs.q, "left")
    stiffness = backend.position_loop_stiffness
    motors = backend.servos.motors
    reference = backend.last_cycle.targets[-1]
    for name in ("LKneePitch", "LAnklePitch", "LHipRoll", "LHipPitch", "LAnkleRoll"):
        i = nao.joint_index(name)
        k = stiffness[i]
        deflection = obs.q[7 + i] - reference[i]
        assert deflection == pytest.approx(
            -statics[i] / k, abs=motors.coulomb_friction_nm[i] / k + 2e-4
        ), name
    knee = nao.joint_index("LKneePitch")
    assert abs(obs.q[7 + knee] - q0[7 + knee]) > 5e-4  # the deflection is there to see


def test_the_torque_law_needs_more_than_the_stiction_to_move_a_joint(nao, q_stand):
    """Gearbox friction under ``servo_law: pd``.

    Gearbox friction under ``servo_law: pd`` (DART's Coulomb friction constraint): a
    limp (stiffness 0) shoulder roll on the stand, no gravity, pushed by a torque just below its
    Coulomb friction τ_c (1 % of its stall torque, [U]) does not move in 50 ms, and just
    above it turns (measured: 0 and 0.37 mrad).
    """
    index = nao.joint_index("LShoulderRoll")
    moved = {}
    for factor in (0.9, 1.1):
        backend, q, _ = bench(nao, q_stand, gravity=False, servo_law="pd")
        cmd = command(nao, q)
        cmd.stiffness[index] = 0.0
        backend.step(cmd)  # the limp command acts from the next cycle
        tau_c = backend.servos.motors.coulomb_friction_nm[index]
        for _ in range(5):
            backend.step(cmd)
        joint = backend.skeleton.getJoint("LShoulderRoll")
        start = joint.getPosition(0)
        for _ in range(50):  # 50 ms of a constant push on the limp joint (DART steps)
            joint.setForce(0, factor * tau_c)
            backend.world.step()
        moved[factor] = abs(joint.getPosition(0) - start)
    assert moved[0.9] < 1e-6
    assert moved[1.1] > 1e-4  # ½ (0.1 τ_c / J) t² ≈ 0.37 mrad on the arm's ~0.009 kg·m²


def test_a_left_hip_yaw_pitch_command_moves_both_hips_on_an_unlocked_controller(nao, q_stand):
    """One motor, both laws: the hip yaw-pitch follows LHipYawPitch's command.

    One motor, both laws: on a controller that locks neither hip yaw-pitch joint, a
    LHipYawPitch step moves LHipYawPitch and RHipYawPitch identically, and the
    RHipYawPitch command and stiffness change nothing (bit for bit). The plant drives the
    two joints by two servos on one command, so "identically" is to their tracking error:
    measured 1.4e-9 rad (constraint) and 6.1e-6 rad (pd: each deflects under its own
    inertia), held to 1e-8 and 1e-4.
    """
    same = {"constraint": 1e-8, "pd": 1e-4}
    assert {"LHipYawPitch", "RHipYawPitch"} <= set(nao.joint_names)
    left, right = nao.joint_index("LHipYawPitch"), nao.joint_index("RHipYawPitch")
    for law in ("constraint", "pd"):
        traces = []
        for r_delta, r_stiffness in ((0.0, 1.0), (0.4, 0.0)):
            backend, q, _ = bench(nao, q_stand, gravity=False, servo_law=law)
            cmd = command(nao, q, LHipYawPitch=-0.2, RHipYawPitch=r_delta)
            cmd.stiffness[right] = r_stiffness
            trace = []
            for _ in range(30):
                backend.step(cmd)
                trace.append(backend.last_cycle.joint_positions[:, [left, right]])
            traces.append(np.concatenate(trace))
        np.testing.assert_array_equal(traces[0], traces[1])
        np.testing.assert_allclose(traces[0][:, 0], traces[0][:, 1], atol=same[law])
        assert traces[0][-1, 0] == pytest.approx(q[7 + left] - 0.2, abs=2e-3)


def test_gear_backlash_costs_a_lag_on_a_ramp_and_no_offset_at_rest(nao, q_stand):
    """``gear_backlash_rad``: the play lags a moving joint, and leaves none at rest.

    The unloaded knee on the stand (no gravity) along a 1 rad/s ramp, then held. With a
    dead band the joint trails the ramp by more than without, but by less than the whole
    band (the motor crosses it at each reversal of the torque that the staircase command
    asks within each cycle; measured 1.28 mrad more with 0.1°, 1.75 mrad); once held, it
    settles on its reference as without (the loop closes on the joint-side angle, so the
    play leaves no offset; within 0.1 mrad, the reference's own settling, measured
    0.01 mrad).
    """
    index = nao.joint_index("LKneePitch")
    rate, cycle = 1.0, PROFILES["v5"].cycle_s
    band = PROFILES["v5"].gear_backlash_rad
    assert band > 0.0  # the default robot has play
    lag, offset = {}, {}
    for backlash in (0.0, band):
        backend, q, _ = bench(nao, q_stand, gravity=False, gear_backlash_rad=backlash)
        start = q[7 + index]
        lag[backlash] = _knee_ramp_lag_s(backend, nao, q, start, rate, cycle)
        run(backend, command(nao, q, LKneePitch=rate * 39 * cycle), 30)
        trace = backend.last_cycle
        offset[backlash] = trace.joint_positions[-1, index] - trace.targets[-1, index]
    extra = (lag[band] - lag[0.0]) * rate
    assert 0.25 * band < extra < band
    assert abs(offset[band]) < 1e-4 and abs(offset[0.0]) < 1e-4


def test_contact_constrained_acceleration_holds_pushed_points_and_lets_pulled_ones_go():
    """The backward-Euler prediction's contact model (an active set of point contacts).

    A free rigid body (6 dofs, inertia about its CoM diagonal) resting on two points of
    its underside: pressed down, both points are held (their accelerations are 0 and the
    forces on them push, λ_z >= 0, and balance the body: M a = f + Jᵀ λ); pulled up, both
    are let go and the body accelerates freely (a = M⁻¹ f); tipped by a moment about the
    line between them plus a downward force, the points stay held and the body turns about
    that line only. Identities to round-off (1e-9).
    """
    from naowbc.backends.motor_step import contact_constrained_acceleration

    mass = np.diag([1.0, 1.0, 1.0, 0.01, 0.02, 0.03])  # [linear; angular] of a point frame
    points = np.array([[0.05, 0.0, -0.02], [-0.05, 0.0, -0.02]])
    # a point's linear velocity: v + ω × r = [I, −[r]×] [v; ω]
    jacobian = np.vstack([np.hstack([np.eye(3), -pin.skew(r)]) for r in points])
    down = np.array([0.0, 0.0, -9.81, 0.0, 0.0, 0.0])
    a = contact_constrained_acceleration(mass, down, jacobian)
    np.testing.assert_allclose(jacobian @ a, 0.0, atol=1e-9)
    impulse = np.linalg.lstsq(jacobian.T, mass @ a - down, rcond=None)[0]
    np.testing.assert_allclose(jacobian.T @ impulse, mass @ a - down, atol=1e-9)
    assert np.all(impulse[2::3] >= -1e-9)
    up = -down
    np.testing.assert_allclose(
        contact_constrained_acceleration(mass, up, jacobian), np.linalg.solve(mass, up), atol=1e-9
    )
    tipped = down + np.array([0.0, 0.0, 0.0, 0.5, 0.0, 0.0])  # a moment about x: the line
    a = contact_constrained_acceleration(mass, tipped, jacobian)
    np.testing.assert_allclose(jacobian @ a, 0.0, atol=1e-9)
    assert abs(a[3]) > 1.0 and np.allclose(a[4:], 0.0, atol=1e-9)  # about the line only


def test_compiled_contact_solve_matches_the_closed_form_on_random_systems():
    """The compiled contact solve (cpp/plant.cpp) is the docstring's active set, written out.

    On 200 random systems (M = A Aᵀ + n I of n = 30, up to 8 contact points), against
    that algorithm in numpy here: λ = −(J M⁻¹ Jᵀ + ε I)⁻¹ J M⁻¹ f on the held points, the
    points with λ_z < 0 let go together. 1e-12 relative: the two differ only in the order
    of LAPACK's and Eigen's sums (measured 8e-16), and these systems are well conditioned.
    """
    from naowbc.backends.motor_step import contact_constrained_acceleration

    def closed_form(mass, force, jacobian):
        free = np.linalg.solve(mass, force)
        response = np.linalg.solve(mass, jacobian.T)
        held = np.ones(jacobian.shape[0] // 3, dtype=bool)
        while held.any():
            rows = np.repeat(held, 3)
            delassus = jacobian[rows] @ response[:, rows]
            delassus += 1e-10 * np.trace(delassus) / rows.sum() * np.eye(rows.sum())
            impulse = -np.linalg.solve(delassus, jacobian[rows] @ free)
            pulling = impulse[2::3] < 0.0
            if not pulling.any():
                return free + response[:, rows] @ impulse
            held[np.flatnonzero(held)[pulling]] = False
        return free

    rng = np.random.default_rng(7)
    n = 30
    released = 0
    for _ in range(200):
        a = rng.standard_normal((n, n))
        mass = a @ a.T + n * np.eye(n)
        force = 10.0 * rng.standard_normal(n)
        jacobian = 0.1 * rng.standard_normal((3 * int(rng.integers(0, 9)), n))
        expected = closed_form(mass, force, jacobian)
        got = contact_constrained_acceleration(mass, force, jacobian)
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-12 * np.abs(expected).max())
        released += not np.allclose(jacobian @ got, 0.0, atol=1e-9)
    assert 0 < released < 200  # both branches ran: some points let go, some systems all held


def test_a_pushed_one_legged_robot_on_the_torque_law_comes_to_rest(nao):
    """Constant command, one foot, a 30 N sideways push for 20 ms: the rocking dies out.

    The stance-foot contact is what the torque law's implicit step must predict: with the
    last step's contact forces held fixed instead of the contacts themselves (the former
    prediction), a torque change was predicted to accelerate the foot freely (the ankle
    roll's predicted acceleration ran at −300 to −630 rad/s² while it turned at a steady
    0.28 rad/s), and the same robot pushed with 8 N rocked from sole edge to sole edge in
    a growing limit cycle (torso roll peak to peak 1.6, 2.3, 2.5° in the windows below, at
    ζ = 10). Now the roll's peak to peak shrinks from window to window (0.6-1.0, 1.0-1.5,
    1.5-2.0 s; measured 2.07, 1.10, 0.29°; the rigid servos: 1.67, 1.30, 0.90°) and ends
    below 0.5° (the robot coming to rest; it is still rocking gently on a sole edge).
    """
    q0 = standing_configuration(nao, "left")
    backend = make(nao, q0)
    backend.reset(q0, np.zeros(nao.nv))
    cmd = command(nao, q0)
    roll = []
    for k in range(200):
        push = [ExternalForce("torso", np.array([0.0, 30.0, 0.0]))] if 50 <= k < 52 else []
        obs = backend.step(cmd, external_forces=push)
        roll.append(pin.rpy.matrixToRpy(pin.Quaternion(obs.q[3:7]).toRotationMatrix())[0])
        assert not obs.fell
    roll = np.degrees(roll)
    windows = [np.ptp(roll[60:100]), np.ptp(roll[100:150]), np.ptp(roll[150:])]
    assert windows[0] > windows[1] > windows[2]
    assert windows[2] < 0.5


def _knee_ramp_lag_s(backend, nao, q, start, rate, cycle):
    """LKneePitch commanded up a 40-cycle staircase ramp at ``rate`` rad/s from ``start``.

    Returns the mean time (s) by which the joint trails the ramp ``start + rate t`` after
    0.3 s (the PT2's transient gone).
    """
    index = nao.joint_index("LKneePitch")
    times, angles = [], []
    for k in range(40):
        backend.step(command(nao, q, LKneePitch=rate * k * cycle))
        times.extend(backend.last_cycle.time_s)
        angles.extend(backend.last_cycle.joint_positions[:, index])
    times, angles = np.array(times), np.array(angles)
    late = times > 0.3
    return np.mean(times[late] - (angles[late] - start) / rate)
