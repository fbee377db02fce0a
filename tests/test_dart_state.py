"""Pinocchio <-> DART state mapping: both engines must describe the same robot.

For random states (base pose with any orientation, joints within limits, random
velocities) the mapped DART skeleton must have Pinocchio's mass matrix, kinetic energy,
centre of mass and sole poses, for the full and for a reduced (locked-joint) model.

Tolerance: 1e-9 everywhere. Both sides are exact recursive algorithms in double precision
on quantities of order 1e-5..5 (SI units), so their round-off is ~1e-15 relative; the rotation
log/exp of the FreeJoint loses up to ~eps/sin(θ) near θ = π. 1e-9 is far above that and far
below any real modelling difference (a 0.1 g mass or 0.01 mm offset error shows as >1e-5).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin
import pytest

from naowbc.backends.dart_state import DartStateMap, load_dart_skeleton
from naowbc.model import FOOT_BODIES, FOOT_FRAMES, load_model
from naowbc.paths import models_dir

URDF = models_dir() / "nao_h25_v50.urdf"
TOL = 1e-9  # see the module docstring
N_STATES = 20
SOLE_OFFSET_IN_ANKLE = np.array([0.0, 0.0, -0.04511])  # l_sole/r_sole fixed joints in the URDF
LOCKED = {"LWristYaw": 0.5, "RWristYaw": -0.3}  # non-zero so a wrong locked angle shows


@pytest.fixture(scope="module", params=["full", "reduced"])
def setup(request):
    if request.param == "full":
        nao = load_model(URDF)
    else:
        nao = load_model(URDF, locked_joints=list(LOCKED), locked_positions=LOCKED)
    skeleton = load_dart_skeleton(URDF)
    return nao, skeleton, DartStateMap(nao, skeleton)


def random_states(nao, seed=0):
    """Random base pose (uniform orientation), joints uniform within limits, v ~ N(0, 1)."""
    rng = np.random.default_rng(seed)
    lower, upper = nao.position_limits
    for _ in range(N_STATES):
        q = np.empty(nao.nq)
        q[:3] = rng.uniform(-1.0, 1.0, 3)
        quat = rng.normal(size=4)
        q[3:7] = quat / np.linalg.norm(quat)  # either sign of w occurs
        q[7:] = rng.uniform(lower, upper)
        v = rng.normal(size=nao.nv)
        yield q, v


def set_state(skeleton, state_map, q, v):
    positions, velocities = state_map.to_dart(q, v)
    skeleton.setPositions(positions)
    skeleton.setVelocities(velocities)
    return positions, velocities


def test_massless_frames_are_not_dart_bodies():
    nao = load_model(URDF)
    skeleton = load_dart_skeleton(URDF)
    names = {skeleton.getBodyNode(i).getName() for i in range(skeleton.getNumBodyNodes())}
    massive = {
        link.get("name")
        for link in ET.parse(URDF).getroot().findall("link")
        if link.find("inertial") is not None
    }
    assert names == massive
    assert len(names) == 25
    # Masses agree to round-off (DART would add 1 kg per massless link it kept).
    assert abs(skeleton.getMass() - nao.total_mass_kg) < 1e-12


def test_round_trip(setup):
    nao, _, state_map = setup
    for q, v in random_states(nao):
        positions, velocities = state_map.to_dart(q, v)
        assert positions.shape == velocities.shape == (state_map.ndofs,)
        np.testing.assert_allclose(
            positions[state_map.locked_dart_indices], state_map.locked_positions
        )
        assert np.all(velocities[state_map.locked_dart_indices] == 0.0)
        q2, v2 = state_map.from_dart(positions, velocities)
        # Quaternions q and -q are the same rotation: compare on the manifold.
        assert np.abs(pin.difference(nao.model, q, q2)).max() < TOL
        assert np.abs(v2 - v).max() < TOL


def test_base_velocity_convention(setup):
    """Independently of the FreeJoint Jacobian: DART's torso twist is Pinocchio's."""
    nao, skeleton, state_map = setup
    torso = skeleton.getRootBodyNode()
    for q, v in random_states(nao, seed=1):
        set_state(skeleton, state_map, q, v)
        rotation = pin.Quaternion(q[3:7]).normalized().toRotationMatrix()
        transform = torso.getTransform()
        assert np.abs(transform.translation() - q[:3]).max() < TOL
        assert np.abs(transform.rotation() - rotation).max() < TOL
        # Pinocchio v[:3], v[3:6] are the torso-origin velocity and ω in torso axes.
        assert np.abs(torso.getLinearVelocity() - rotation @ v[:3]).max() < TOL
        assert np.abs(torso.getAngularVelocity() - rotation @ v[3:6]).max() < TOL


def test_mass_matrix_kinetic_energy_com(setup):
    nao, skeleton, state_map = setup
    data = nao.create_data()
    for q, v in random_states(nao, seed=2):
        set_state(skeleton, state_map, q, v)
        mass = pin.crba(nao.model, data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T  # crba fills the upper triangle
        s = state_map.velocity_map(q)
        # Locked dofs have zero velocity, so S restricts DART's matrix to unlocked dofs.
        mass_dart = s.T @ skeleton.getMassMatrix() @ s
        assert np.abs(mass_dart - mass).max() < TOL
        energy = pin.computeKineticEnergy(nao.model, data, q, v)
        assert abs(skeleton.computeKineticEnergy() - energy) < TOL
        com = pin.centerOfMass(nao.model, data, q)
        assert np.abs(skeleton.getCOM() - com).max() < TOL


def test_mass_matrix_joint_block_is_a_restriction(setup):
    """Joint-joint block: the reduced model is DART's matrix with the locked rows removed."""
    nao, skeleton, state_map = setup
    data = nao.create_data()
    for q, v in random_states(nao, seed=3):
        set_state(skeleton, state_map, q, v)
        mass = pin.crba(nao.model, data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        idx = state_map.dart_joint_indices
        block = skeleton.getMassMatrix()[np.ix_(idx, idx)]
        assert np.abs(block - mass[6:, 6:]).max() < TOL


def test_sole_poses(setup):
    nao, skeleton, state_map = setup
    data = nao.create_data()
    offset = pin.SE3(np.eye(3), SOLE_OFFSET_IN_ANKLE)
    for q, v in random_states(nao, seed=4):
        set_state(skeleton, state_map, q, v)
        pin.framesForwardKinematics(nao.model, data, q)
        for side, body in FOOT_BODIES.items():
            ankle = skeleton.getBodyNode(body).getTransform().matrix()
            sole_dart = pin.SE3(ankle) * offset
            sole_pin = data.oMf[nao.frame_id(FOOT_FRAMES[side])]
            assert np.abs(sole_dart.homogeneous - sole_pin.homogeneous).max() < TOL


def test_torque_to_dart_is_power_consistent(setup):
    """tau_dart·v_dart = tau·v_joints (zero on the base and locked joints)."""
    nao, _, state_map = setup
    rng = np.random.default_rng(5)
    for q, v in random_states(nao, seed=5):
        tau = rng.normal(size=nao.na)
        forces = state_map.torque_to_dart(tau)
        _, velocities = state_map.to_dart(q, v)
        assert np.all(forces[:6] == 0.0)
        assert np.all(forces[state_map.locked_dart_indices] == 0.0)
        assert abs(forces @ velocities - tau @ v[6:]) < TOL
        np.testing.assert_array_equal(state_map.velocity_map(q).T @ forces, np.r_[np.zeros(6), tau])
