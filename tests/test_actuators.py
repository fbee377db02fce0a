"""NAO's DC motors: envelope, gearbox friction, motor tables, a joint at its speed limit.

NAO's DC motors: the torque-speed envelope, gearbox friction in DART, the motor tables of
the profiles, and the controller holding a joint at its speed limit.
"""

from __future__ import annotations

import math

import dartpy as dart
import numpy as np
import pytest

from naowbc.actuators import JointMotors
from naowbc.backends.base import TorqueCommand
from naowbc.backends.dart import DartBackend
from naowbc.control.controller import WboscController, speed_hold_torque
from naowbc.control.references import Targets
from naowbc.control.robot_state import compute_robot_state
from naowbc.control.stance import standing_configuration
from naowbc.control.tasks import ComHeightTarget, ComHeightTask, PostureTarget, PostureTask
from naowbc.model import load_model
from naowbc.robot_description import COULOMB_FRACTION_OF_STALL, PROFILES, joint_motors
from tests.conftest import URDF
from tests.test_dynamics import kkt_acceleration

DT = 0.001


def one_motor(stall=2.0, no_load=5.0, coulomb=0.0, viscous=0.0) -> JointMotors:
    return JointMotors(*(np.array([x]) for x in (no_load, stall, coulomb, viscous)))


def test_the_envelope_is_the_band_between_the_lines_through_stall_and_no_load():
    """The torque-speed envelope of a motor with τ_s = 2 N·m, ω_0 = 5 rad/s, exactly.

    τ_s = 2 N·m, ω_0 = 5 rad/s: upper(ω) = 2 − 0.4 ω at every speed (stall at rest, 0 at
    the no-load speed, more than stall against the motion: no current limit); lower(ω) is
    its mirror image, so the band is 2 τ_s wide everywhere. The numbers are exact
    (binary-exact inputs).
    """
    m = one_motor()
    speeds = np.array([-20.0, -10.0, -5.0, 0.0, 2.5, 5.0, 10.0, 20.0])
    lower, upper = m.torque_bounds(speeds)
    np.testing.assert_allclose(upper, [10.0, 6.0, 4.0, 2.0, 1.0, 0.0, -2.0, -6.0], atol=1e-15)
    np.testing.assert_allclose(lower, -m.torque_bounds(-speeds)[1], atol=1e-15)
    np.testing.assert_allclose(upper - lower, 4.0, atol=1e-15)
    assert m.clip(np.array([5.0]), np.array([2.5]))[0] == pytest.approx(1.0)
    assert m.clip(np.array([-5.0]), np.array([2.5]))[0] == pytest.approx(-3.0)  # −2 − 0.4·2.5
    assert m.speed_ratio(np.array([-6.0])) == pytest.approx(1.2)
    # a torque held over a step from 2.5 to 3 rad/s is inside if inside at either speed
    assert m.envelope_excess_nm(np.array([1.0]), np.array([2.5]), np.array([3.0])) == 0.0
    excess = m.envelope_excess_nm(np.array([1.5]), np.array([2.5]), np.array([3.0]))
    assert excess == pytest.approx(0.5)
    ideal = m.ideal()
    np.testing.assert_allclose(ideal.torque_bounds(np.array([100.0])), [[-2.0], [2.0]])
    assert ideal.speed_ratio(np.array([100.0])) == 0.0


def test_profile_motors_are_the_fact_sheet_figures():
    """The joint-side motor figures of NAO6 and V5, as the fact sheet rounds them.

    NAO6 (docs/nao-hardware.md §4.2): legs 4.53 / 6.96 rad/s and 13.08 / 8.51 N·m; V5 (§4.3 [U]):
    4.32 / 6.64 rad/s and 13.69 / 8.90 N·m; friction 1 % of stall, as much again
    viscously at the no-load speed [U]. Rounded as the fact sheet rounds (0.01).
    """
    for name, (speed_a, speed_b, stall_a, stall_b) in {
        "v6": (4.53, 6.96, 13.08, 8.51),
        "v5": (4.32, 6.64, 13.69, 8.90),
        "v4": (4.32, 6.64, 13.69, 8.90),
    }.items():
        m = joint_motors(PROFILES[name], ("LHipRoll", "RKneePitch"))
        np.testing.assert_allclose(m.no_load_speed_rad_s, [speed_a, speed_b], atol=0.005)
        np.testing.assert_allclose(m.stall_torque_nm, [stall_a, stall_b], atol=0.005)
        coulomb = m.coulomb_friction_nm
        np.testing.assert_allclose(coulomb, COULOMB_FRACTION_OF_STALL * m.stall_torque_nm)
        np.testing.assert_allclose(m.viscous_friction_nms * m.no_load_speed_rad_s, coulomb)
    shoulder = {n: PROFILES[n].motors["LShoulderPitch"].stall_torque_nm for n in ("v5", "v6")}
    assert shoulder["v6"] == pytest.approx(3.37, abs=0.005)  # type 4 (DCX 16S), NAO6 only
    assert shoulder["v5"] == pytest.approx(2.15, abs=0.005)  # type 3A


@pytest.fixture(scope="module")
def head():
    """A NAO with every joint locked but HeadYaw (vertical axis: no gravity torque)."""
    return only_joint("HeadYaw")


def only_joint(name: str):
    """A NAO with every joint locked at 0 (within its limits) but ``name``."""
    full = load_model(URDF)
    lower, upper = full.position_limits
    angles = np.clip(0.0, lower, upper)  # the elbow rolls exclude 0
    locked = {n: float(a) for n, a in zip(full.joint_names, angles, strict=True) if n != name}
    return load_model(URDF, locked, locked)


def stand(
    nao, motors: JointMotors | None, joint_speed: float = 0.0, joint_angle: float | None = None
) -> DartBackend:
    """The NAO on a stand: torso welded 0.5 m up, gravity on, its joints at ``joint_speed``.

    Its joints at 0, or at ``joint_angle`` (rad) if given.
    """
    backend = DartBackend(nao, motors=motors)
    q = nao.neutral()
    q[2] += 0.5
    if joint_angle is not None:
        q[7:] = joint_angle
    v = np.zeros(nao.nv)
    v[6:] = joint_speed
    backend.skeleton.getRootJoint().setActuatorType(dart.dynamics.ActuatorType.LOCKED)
    backend.reset(q, v)
    return backend


def joint_inertia(nao) -> float:
    """The inertia about a one-joint model's axis: the mass matrix's joint entry."""
    s = compute_robot_state(nao, nao.create_data(), nao.neutral(), np.zeros(nao.nv))
    return float(s.mass_matrix[6, 6])


def test_a_motor_spins_its_joint_up_to_the_envelope_s_free_speed(head):
    """HeadYaw commanded far beyond its stall torque spins up to its free speed.

    HeadYaw commanded far beyond its stall torque: the motor gives τ_s − b ω, friction
    takes τ_c + d ω, so the head spins up with time constant I / (b + d) (~4 ms) to the
    free speed (τ_s − τ_c) / (b + d) = 7.31 rad/s for V5, 0.98 of the no-load speed.
    The motor's law is backward Euler: its torque τ_s − b ω' at the step's end speed ω'
    predicted from the dynamics (naowbc.backends.motor_step); DART's step then has the
    viscous d implicit and the friction impulse, up to τ_c dt, on the damped velocity, so
    its fixed point is ω = (τ_s − (1 + c k) τ_c) / (b + d) with k = dt d / I and c of
    order 1 (friction counts 1 + c k ≈ 1.005 times on this light head, an artefact of the
    1 ms step we accept; c ≤ 2 asserted). After 100 ms (> 20 time constants) the recorded
    motor torque is τ_s − b ω to within b times that artefact. An ideal source at the same
    stall torque accelerates at τ_s / I
    all along instead, past 5 times the no-load speed in 20 ms (to 1e-6: no friction, one
    rigid body about a fixed axis).
    """
    motors = joint_motors(PROFILES["v5"], head.joint_names)
    inertia = joint_inertia(head)
    assert inertia / (motors.back_emf_damping_nms[0] + motors.viscous_friction_nms[0]) < 0.005
    for kind in ("motor", "ideal"):
        m = motors if kind == "motor" else motors.ideal()
        backend = stand(head, m)
        steps = 100 if kind == "motor" else 20  # ideal: 20 ms, before its ±2.09 rad stops
        for _ in range(steps):
            # N·m: far outside the envelope
            obs = backend.step(TorqueCommand(np.array([100.0])), DT)
        speed = obs.v[6]
        b, d = m.back_emf_damping_nms[0], m.viscous_friction_nms[0]
        if kind == "motor":
            k = DT * d / inertia
            plain = (m.stall_torque_nm[0] - m.coulomb_friction_nm[0]) / (b + d)
            # friction counts 1 + O(k) times: at most 1 + 2k (the damped impulse, and the
            # prediction's use of the last step's impulse; measured 1 + 1.3 k)
            assert plain - 2.0 * k * m.coulomb_friction_nm[0] / (b + d) <= speed <= plain
            assert speed < motors.no_load_speed_rad_s[0]
            torque = obs.physics_steps.joint_torques[-1, 0]
            # the law's torque is at the predicted end speed, which misses the real one by
            # at most the friction artefact above
            miss = b * 2.0 * k * m.coulomb_friction_nm[0] / (b + d)
            assert abs(torque - (m.stall_torque_nm[0] - b * speed)) <= miss
        else:
            assert speed == pytest.approx(m.stall_torque_nm[0] / inertia * 0.02, rel=1e-6)
            assert speed > 5.0 * motors.no_load_speed_rad_s[0]


def test_gearbox_friction_holds_a_joint_below_coulomb_and_takes_its_share_above(head):
    """HeadYaw from rest under a constant torque: gearbox friction in DART.

    HeadYaw from rest under a constant torque τ. At τ = τ_c / 2 it does not move
    (< 1e-4 rad in 0.2 s: DART's friction constraint starts once the joint has moved, one
    step of τ dt² / I ≈ 1e-5 rad), where without friction it would turn by τ t² / (2 I).
    At τ = 2 τ_c it turns as I θ̈ = τ − τ_c − d θ̇ says: θ = ω∞ (t − T (1 − e^(−t/T)))
    with ω∞ = (τ − τ_c) / d and T = I / d, to 1 % (implicit Euler's lag over a time
    constant of ~0.4 s in steps of 1 ms: 0.1-0.3 %).
    """
    motors = joint_motors(PROFILES["v5"], head.joint_names)
    coulomb, viscous = motors.coulomb_friction_nm[0], motors.viscous_friction_nms[0]
    inertia = joint_inertia(head)
    t = 0.2
    for factor in (0.5, 2.0):
        backend = stand(head, motors)
        tau = factor * coulomb
        for _ in range(200):
            obs = backend.step(TorqueCommand(np.array([tau])), DT)
        turned = obs.q[7]
        if factor < 1.0:
            assert abs(turned) < 1e-4
            assert 0.5 * tau / inertia * t**2 > 0.05  # rad: what friction stops
        else:
            free, time_constant = (tau - coulomb) / viscous, inertia / viscous
            expected = free * (t - time_constant * (1.0 - math.exp(-t / time_constant)))
            assert turned == pytest.approx(expected, rel=0.01)


def test_a_link_pulled_off_its_end_stop_after_an_impact_gets_its_motors_full_torque():
    """An end stop is a constraint in the motor law's prediction, not its last impulse.

    RElbowRoll (every other joint locked, torso on a stand) hits its lower stop at −6 and
    −3 rad/s, then is commanded +10 N·m, four times its stall torque, away from the stop.
    The motor gives the most its envelope allows at the step's end speed, every step,
    from the first on: within the Coulomb friction τ_c (at the stop the prediction takes
    no joint constraint force, so it misses the step's friction, at most τ_c; off the stop
    it takes the last step's; measured 0.0055 N·m on the first step, 1.2e-5 after). Taken
    as a force, the impact's stop impulse threw the forearm off the stop in the
    prediction, and the law gave 0.16 and 1.09 N·m on the first step instead of 2.03.
    """
    arm = only_joint("RElbowRoll")
    motors = joint_motors(PROFILES["v5"], arm.joint_names)
    lower = arm.position_limits[0][0]
    for impact_speed in (-6.0, -3.0):
        backend = stand(arm, motors, joint_speed=impact_speed, joint_angle=lower)
        obs = backend.step(TorqueCommand(np.array([0.0])), DT)
        assert abs(obs.v[6]) < 1e-6  # rad/s: the stop took the impact
        for _ in range(4):
            obs = backend.step(TorqueCommand(np.array([10.0])), DT)
            torque = obs.physics_steps.joint_torques[-1, 0]
            _, upper = motors.torque_bounds(obs.v[6:7])
            assert obs.v[6] > 0.0
            assert torque == pytest.approx(upper[0], abs=motors.coulomb_friction_nm[0])


def test_the_controller_holds_a_joint_at_its_speed_limit(nao, core):
    """LShoulderPitch at its speed limit: the controller holds it.

    LShoulderPitch moving at its speed limit with a posture target that would speed it
    up further: the controller holds it (zero acceleration, checked by the independent KKT
    forward dynamics) instead of asking a torque the motor no longer has; moving the other
    way, or below the limit, it is free.
    """
    q = standing_configuration(nao, "left")
    i = nao.joint_index("LShoulderPitch")
    limits = np.full(nao.na, 5.0)
    tasks = [ComHeightTask(100.0, 20.0), PostureTask(50.0, 10.0)]
    for speed, held in ((5.0, True), (-5.0, False), (4.0, False)):
        v = np.zeros(nao.nv)
        v[6 + i] = speed
        s = compute_robot_state(nao, nao.create_data(), q, v)
        posture = q[7:].copy()
        posture[i] += 3.0  # kp 3 − kd v > 0: speeds up a joint moving at +5 rad/s
        targets = Targets(com_height=ComHeightTarget(float(s.com_world[2])),
                          posture=PostureTarget(posture))  # fmt: skip
        tick = WboscController(nao, tasks, speed_limits=limits).tick(q, v, ("left",), targets)
        assert (i in tick.contact.held_joints) is held, speed
        vdot = kkt_acceleration(
            s.mass_matrix, s.bias, tick.contact.jacobian, tick.contact.drift, tick.torque
        )
        if held:
            assert abs(vdot[6 + i]) < 1e-7
        else:
            assert vdot[6 + i] > 1.0


def test_a_joint_held_at_its_speed_limit_gets_the_torque_that_holds_it(nao):
    """The hold's constraint force, added as a torque, holds the joint without the row.

    LShoulderPitch moving at its speed limit with a posture target that would speed it up:
    the controller holds it (a row ``e_iᵀ v̇ = 0`` of J_c, its WBOSC torque 0). Its
    constraint force added as a torque (``speed_hold_torque``) makes the robot with only
    the foot contact (the independent KKT forward dynamics, no held row) accelerate as the
    held solution does: the joint at zero acceleration, every coordinate as planned, to
    1e-7 (rad/s², round-off of two KKT solves of a 28-dof system). Without the hold torque
    the joint speeds up. No other joint gets a torque from it; a joint below its limit
    gets none.
    """
    q = standing_configuration(nao, "left")
    i = nao.joint_index("LShoulderPitch")
    limits = np.full(nao.na, 5.0)
    tasks = [ComHeightTask(100.0, 20.0), PostureTask(50.0, 10.0)]
    for speed, held in ((5.0, True), (4.0, False)):
        v = np.zeros(nao.nv)
        v[6 + i] = speed
        s = compute_robot_state(nao, nao.create_data(), q, v)
        posture = q[7:].copy()
        posture[i] += 3.0
        targets = Targets(com_height=ComHeightTarget(float(s.com_world[2])),
                          posture=PostureTarget(posture))  # fmt: skip
        tick = WboscController(nao, tasks, speed_limits=limits).tick(q, v, ("left",), targets)
        hold = speed_hold_torque(tick, v[6:], limits)
        foot = s.feet["left"]
        planned = tick.contact.acceleration(tick.torque)
        with_hold = kkt_acceleration(
            s.mass_matrix, s.bias, foot.jacobian_local, foot.drift_local, tick.torque + hold
        )
        without = kkt_acceleration(
            s.mass_matrix, s.bias, foot.jacobian_local, foot.drift_local, tick.torque
        )
        assert np.count_nonzero(hold) == (1 if held else 0)
        if held:
            assert hold[i] != 0.0
            np.testing.assert_allclose(with_hold, planned, atol=1e-7)
            assert abs(with_hold[6 + i]) < 1e-7
            assert without[6 + i] > 1.0


def test_rotors_are_the_arm_and_head_motors_inertia_in_plant_and_controller():
    """``backend.rotor_time_constant_s``: J_a = τ_m τ_s / ω_0 on the arm and head joints.

    The same inertia goes to the DART plant and, as Pinocchio's armature, to the
    controller's model; none without the key, on ideal sources (ω_0 = ∞) or on another
    backend.
    """
    from naowbc.backends.registry import ROTOR_JOINT_PARTS, rotor_inertia
    from naowbc.experiment.runner import build_model
    from naowbc.paths import scenarios_dir
    from naowbc.scenario import load_scenario

    motor = one_motor(stall=2.0, no_load=5.0)
    assert motor.rotor_inertia_kgm2(0.008)[0] == pytest.approx(0.008 * 2.0 / 5.0, rel=1e-15)
    assert motor.ideal().rotor_inertia_kgm2(0.008)[0] == 0.0

    kick = scenarios_dir() / "kick.yaml"
    scenario = load_scenario(kick, "rotors")
    nao = build_model(scenario)
    rotors = rotor_inertia(scenario, nao)
    assert rotors is not None
    on_rotor = np.array([any(p in n for p in ROTOR_JOINT_PARTS) for n in nao.joint_names])
    assert on_rotor.any() and not on_rotor.all()  # the arms and head, not the legs
    assert np.all(rotors[on_rotor] > 0.0) and np.all(rotors[~on_rotor] == 0.0)
    np.testing.assert_array_equal(nao.model.armature[6:], rotors)
    assert np.all(nao.model.armature[:6] == 0.0)
    assert rotor_inertia(load_scenario(kick), nao) is None
    assert not build_model(load_scenario(kick)).model.armature.any()
    emulated = load_scenario(scenarios_dir() / "emulated_kick.yaml")
    assert rotor_inertia(emulated.model_copy(update={"backend": emulated.backend.model_copy(
        update={"rotor_time_constant_s": 0.008})}), nao) is None  # fmt: skip


def test_a_light_link_reversed_at_stall_does_not_overshoot_its_no_load_speed():
    """The forearm, turning at −3 rad/s and commanded far the other way, stops at ω_0.

    RElbowYaw turns the forearm about its own axis (every other joint locked, torso on a
    stand): its back-EMF time constant I / b is below the 1 ms step, where a bound taken
    at the step's start speed overshoots (the kick's elbow yaw went from −2.9 to +18 rad/s
    in one step and back). Backward Euler gives each step the envelope at its end speed,
    so the forearm reverses and approaches the free speed (τ_s − τ_c) / (b + d) from below,
    never passing the no-load speed, and every recorded torque lies inside the envelope
    at the step's end speed (to 1e-9 N·m: the law's prediction meets DART's step to
    round-off when only friction acts, which the clip at the end takes up).
    """
    arm = only_joint("RElbowYaw")
    motors = joint_motors(PROFILES["v5"], arm.joint_names)
    assert joint_inertia(arm) / motors.back_emf_damping_nms[0] < DT  # the stiff case
    backend = stand(arm, motors, joint_speed=-3.0)
    speeds, torques = [], []
    for _ in range(60):
        obs = backend.step(TorqueCommand(np.array([100.0])), DT)
        speeds.append(obs.v[6])
        torques.append(obs.physics_steps.joint_torques[-1, 0])
    speeds, torques = np.array(speeds), np.array(torques)
    assert speeds.max() <= motors.no_load_speed_rad_s[0]
    lo, up = motors.torque_bounds(speeds)
    assert (torques <= up + 1e-9).all() and (torques >= lo - 1e-9).all()
    free = (motors.stall_torque_nm[0] - motors.coulomb_friction_nm[0]) / (
        motors.back_emf_damping_nms[0] + motors.viscous_friction_nms[0]
    )
    assert speeds[-1] == pytest.approx(free, rel=0.01)  # 60 ms: > 100 time constants
