"""The flywheel CAM task (naowbc.control.flywheel).

The flywheel CAM task (naowbc.control.flywheel): on the linear inverted pendulum with a
flywheel (Pratt et al., Humanoids 2006) in closed form, and on the NAO through the
independent KKT forward dynamics of tests/test_dynamics.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from naowbc.control.contact import contact_dynamics
from naowbc.control.flywheel import (
    closest_point_in_polygon,
    cmp_offset,
    flywheel_moment,
    support_polygon_world,
)
from naowbc.control.robot_state import compute_robot_state
from naowbc.control.stance import support_centre_world
from naowbc.control.tasks import (
    CamTarget,
    CapturePointTarget,
    CapturePointTask,
    ComHeightTarget,
    ComHeightTask,
    FlywheelCamTask,
    PostureTarget,
    PostureTask,
)
from naowbc.control.wbosc import wbosc_torque
from naowbc.model import GRAVITY_MPS2, SOLE_HALF_LENGTH_M, SOLE_HALF_WIDTH_M
from tests.test_dynamics import kkt_acceleration, random_state

# --- the pendulum-plus-flywheel model -----------------------------------------------------
MASS_KG = 5.3  # the NAO's
HEIGHT_M = 0.26  # its CoM height
OMEGA = math.sqrt(GRAVITY_MPS2 / HEIGHT_M)
WEIGHT_N = MASS_KG * GRAVITY_MPS2
HALF_WIDTH_M = SOLE_HALF_WIDTH_M  # the sole's half-width: a lateral push
K_GAIN = 0.5  # the Fig. 4 scenario's CP gain
KD = 20.0  # and its CAM gain
SQUARE = np.array([[1.0, -1.0], [1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0]]) * HALF_WIDTH_M
DT = 1e-4
# The closed-form LIP below is exact for a CMP held over a step; the only error is
# round-off (~1e-16 per step, amplified by e^{ω t} ≈ 1e4 over 1.5 s).
EXACT_RTOL = 1e-9


def simulate_lip(xi0: float, flywheel: bool, t_end: float, max_moment=2.0, max_momentum=1e9):
    """The LIP with a flywheel along y (a lateral push).

    The LIP with a flywheel along y (a lateral push: CP ξ0 beyond the sole edge at
    +HALF_WIDTH_M, CoM at rest on the sole centre line).

    Per step: the CP law's CMP r (eq. 25, target 0) and the moment k̇ (0 for the CP law
    alone, else :func:`flywheel_moment`) ask for the CoP r − δ(k̇). The ground gives the
    point of the sole closest to it, and the CMP is that CoP + δ(k̇). The LIP is
    integrated exactly with the CMP held over the step; the momentum k_x by k̇ dt.
    Returns rows (ξ, CoP asked for, k, k̇).
    """
    y, yd, k = 0.0, xi0 * OMEGA, 0.0
    trace = []
    for _ in range(round(t_end / DT)):
        xi = y + yd / OMEGA
        r = xi + K_GAIN * xi
        moment = (
            flywheel_moment(
                np.array([0.0, r]),
                np.array([k, 0.0]),
                np.array([-KD * k, 0.0]),
                SQUARE,
                WEIGHT_N,
                max_moment,
                max_momentum,
            )  # fmt: skip
            if flywheel
            else np.zeros(2)
        )
        offset = cmp_offset(moment, WEIGHT_N)[1]
        asked = r - offset
        cmp = float(np.clip(asked, -HALF_WIDTH_M, HALF_WIDTH_M)) + offset
        trace.append((xi, asked, k, moment[0]))
        ch, sh = math.cosh(OMEGA * DT), math.sinh(OMEGA * DT)
        y, yd = cmp + (y - cmp) * ch + yd / OMEGA * sh, (y - cmp) * OMEGA * sh + yd * ch
        k += moment[0] * DT
    return np.array(trace)


def test_cp_law_alone_falls_in_closed_form_when_the_cp_leaves_the_sole():
    """With ξ0 > a and no flywheel, the pendulum falls.

    With ξ0 > a the CP law asks for r > ξ0 > a; the ground can give a at most, so
    ξ − a = (ξ0 − a) e^{ω t}: the pendulum falls, however small the excess.
    """
    xi0 = HALF_WIDTH_M + 0.005
    trace = simulate_lip(xi0, flywheel=False, t_end=1.5)
    t = np.arange(len(trace)) * DT
    np.testing.assert_allclose(trace[:, 0] - HALF_WIDTH_M, 0.005 * np.exp(OMEGA * t),
                               rtol=EXACT_RTOL)  # fmt: skip
    assert trace[-1, 0] > 0.5  # half a metre off: fallen


def test_flywheel_recovers_the_same_push_and_returns_the_momentum():
    """The same push with the flywheel: the CP converges.

    The same push with the flywheel: the CMP is the CP law's, so ξ̇ = −K ω ξ (eq. 24-25)
    and the CP converges; the CoP never leaves the sole; once the CP is back the momentum
    returns to zero.
    """
    xi0 = HALF_WIDTH_M + 0.005
    trace = simulate_lip(xi0, flywheel=True, t_end=4.0)
    xi, asked_cop, k, kdot = trace.T
    # the controller never asks the ground for a CoP outside the sole (1e-12: round-off of
    # the projection and of δ)
    assert np.all(np.abs(asked_cop) <= HALF_WIDTH_M + 1e-12)
    assert np.all(np.abs(kdot) <= 2.0 + 1e-12)
    # while the CP law's CMP is outside the sole the CoP is held at its edge, and the
    # moment (k̇_x < 0 moves the CMP to +y) makes up the rest
    outside = xi * (1 + K_GAIN) > HALF_WIDTH_M
    assert outside[:100].all()
    np.testing.assert_allclose(asked_cop[outside], HALF_WIDTH_M, atol=1e-12)
    assert np.all(kdot[outside] < 0.0)
    peak = np.abs(k).max()
    assert peak > 0.01  # the flywheel did store momentum (kg·m²/s)
    assert abs(xi[-1]) < 1e-3 * xi0  # captured: the CP back at its target
    assert abs(k[-1]) < 1e-3 * peak  # and the momentum returned


@pytest.mark.parametrize("max_moment", [0.5, 1.0])
def test_capture_limit_is_pratts_flywheel_bound(max_moment):
    """Pratt et al. (2006, Sec. IV): the flywheel's capture limit.

    Pratt et al. (2006, Sec. IV): a flywheel of torque τ that may act indefinitely
    (T → ∞) moves the CMP at most τ/(m g) beyond the edge, so it captures a CP up to
    a + τ/(m g) and no further. 5 % inside that bound the pendulum recovers, 5 % outside
    it falls (the margin is far above the exact integration's round-off).
    """
    bound = HALF_WIDTH_M + max_moment / WEIGHT_N
    inside = simulate_lip(HALF_WIDTH_M + 0.95 * (bound - HALF_WIDTH_M), True, 4.0, max_moment)
    outside = simulate_lip(HALF_WIDTH_M + 1.05 * (bound - HALF_WIDTH_M), True, 2.0, max_moment)
    assert abs(inside[-1, 0]) < 1e-3
    assert outside[-1, 0] > 0.5


def test_no_moment_inside_the_support_at_rest():
    """Inside the support with no momentum the task asks for nothing.

    Inside the support with no momentum the task asks for nothing (the flywheel mode
    then behaves as the CP law alone).
    """
    for r in ([0.0, 0.0], [0.04, -0.04], [-0.044, 0.0]):
        moment = flywheel_moment(np.array(r), np.zeros(2), np.zeros(2), SQUARE, WEIGHT_N, 2.0, 0.3)
        np.testing.assert_array_equal(moment, 0.0)


def test_momentum_cap_only_cuts_the_storing_part():
    """At the momentum cap a moment that would store more is cut.

    At the momentum cap a moment that would store more is cut to its component
    across the momentum; one that returns it is left whole.
    """
    far = np.array([0.0, 0.2])  # CMP far outside: a large storing moment (k̇_x < 0)
    stored = np.array([-0.3, 0.0])
    moment = flywheel_moment(far, stored, np.zeros(2), SQUARE, WEIGHT_N, 10.0, 0.3)
    np.testing.assert_allclose(moment, 0.0, atol=1e-12)
    back = flywheel_moment(np.zeros(2), stored, -KD * stored, SQUARE, WEIGHT_N, 10.0, 0.3)
    assert back[0] > 0.0


def test_support_polygon_and_projection():
    """The support polygon of one flat sole and the projection onto it.

    A sole at the origin, flat: the hull is its rectangle (shrunk by the margin); the
    projection of an outside point is the closest boundary point.
    """
    rot = np.eye(3)
    poly = support_polygon_world({"left": np.zeros(3)}, {"left": rot}, ("left",), 0.003)
    hx, hy = SOLE_HALF_LENGTH_M - 0.003, SOLE_HALF_WIDTH_M - 0.003
    centre = support_centre_world({"left": np.zeros(3)}, {"left": rot}, ("left",))
    np.testing.assert_allclose(np.sort(poly[:, 0]), np.sort(centre[0] + [-hx, -hx, hx, hx]))
    np.testing.assert_allclose(np.sort(poly[:, 1]), np.sort(centre[1] + [-hy, -hy, hy, hy]))
    out = centre + np.array([0.0, 0.2])
    np.testing.assert_allclose(closest_point_in_polygon(out, poly), centre + [0.0, hy])
    np.testing.assert_array_equal(closest_point_in_polygon(centre, poly), centre)
    both = support_polygon_world(
        {"left": np.array([0.0, 0.05, 0.0]), "right": np.array([0.0, -0.05, 0.0])},
        {"left": rot, "right": rot}, ("left", "right"),
    )  # fmt: skip
    assert len(both) == 4  # the hull of two side-by-side rectangles is one rectangle


# --- the NAO: the moment the WBOSC produces --------------------------------------------
# As in tests/test_wbosc.py: task accelerations match the KKT solve to ~1e-12 relative; a
# moment is an average angular acceleration times I_G (~0.1 kg·m²).
MOMENT_TOL_NM = 1e-7


@pytest.mark.parametrize("support, feet, pull_m", [("left", ("left",), 0.08),
                                                  ("double", ("left", "right"), 0.3)])  # fmt: skip
def test_wbosc_produces_exactly_the_requested_moment(nao, rng, support, feet, pull_m):
    """The WBOSC torque produces the flywheel task's requested moment.

    On random states with the CP target pulled sideways (8 cm on one foot, 30 cm on two,
    so the CP law's CMP leaves the support and the task asks for a real moment), the KKT
    forward dynamics of the WBOSC torque gives k̇_G = A_G v̇ + Ȧ_G v equal to the requested
    moment, while the higher CP and CoM-height tasks stay met.
    """
    task = FlywheelCamTask(0.5, 20.0, max_moment_nm=50.0, max_momentum=1e3, cop_margin_m=0.003)
    for _ in range(3):
        q, v = random_state(nao, rng, support)
        v *= 0.3
        s = compute_robot_state(nao, nao.create_data(), q, v)
        positions = {f: s.feet[f].position_world for f in feet}
        centre = support_centre_world(positions, {f: s.feet[f].rotation_world for f in feet}, feet)
        cp_target = CapturePointTarget(centre + np.array([0.0, pull_m]))
        terms = [
            ComHeightTask(100.0, 20.0).evaluate(s, ComHeightTarget(0.25)),
            CapturePointTask(0.5).evaluate(s, cp_target),
            task.evaluate(s, CamTarget(cp_target, feet)),
            PostureTask(50.0, 10.0).evaluate(s, PostureTarget(q[7:])),
        ]
        requested = task.requested_moment(s, CamTarget(cp_target, feet))
        assert np.linalg.norm(requested[:2]) > 0.5  # N·m: the CMP is well outside
        c = contact_dynamics(s, feet)
        tau = wbosc_torque(c, terms).torque
        vdot = kkt_acceleration(s.mass_matrix, s.bias, c.jacobian, c.drift, tau)
        produced = s.centroidal_map[3:] @ vdot + s.centroidal_map_dot_v[3:]
        np.testing.assert_allclose(produced, requested, atol=MOMENT_TOL_NM)
        for t in terms[:2]:
            np.testing.assert_allclose(t.jacobian @ vdot + t.drift, t.desired_acceleration,
                                       atol=1e-7, err_msg=t.name)  # fmt: skip
