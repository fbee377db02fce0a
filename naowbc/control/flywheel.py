"""Angular momentum as a resource: the centroidal moment that keeps the CoP in the support.

The linear inverted pendulum with a flywheel (Pratt, Carff, Drakunov and Goswami,
"Capture Point: A Step toward Humanoid Push Recovery", Humanoids 2006, Sec. IV) is, per
horizontal axis, with a CoM at height h, ω₀ = √(g/h) and a rate of centroidal angular
momentum k̇ (the flywheel's torque on the body):

    ẍ = ω₀² (x − r_cmp),   r_cmp = r_cop + δ,   δ = (k̇_y, −k̇_x) / (m g)

(the moment balance about the CoM with F_z = m g; r_cmp is the centroidal moment pivot of
Goswami and Kallem, ICRA 2004). The capture point ξ = x + ẋ/ω₀ then moves as
ξ̇ = ω₀ (ξ − r_cmp) (eq. 24 with the CMP in place of the CoP). The CP law (eq. 25) asks
for r_cmp = ξ + K (ξ − ξ^d), and the CP task realises exactly that CoM acceleration
(eq. 28). Which CoP the ground then supplies depends on k̇ alone:

    r_cop = r_cmp − δ(k̇).

A damping CAM task (k̇ → −k_d k) puts r_cop at r_cmp. When r_cmp leaves the support
polygon S the ground cannot provide it: the foot rolls about its edge and the robot falls
however well the CP is tracked. Here instead (Hofmann, Popovic and Herr, "Exploiting
angular momentum to enable bipedal center-of-mass control", ICRA 2009: let the CMP leave
the support, bring the momentum back once the CoM is in control again):

    r_cop = Π_S(r_cmp − δ(k̇_ret)),   k̇_xy = m g (−δ_y, δ_x),   δ = r_cmp − r_cop,

with Π_S the closest point of S (shrunk by a margin, so the foot is not left on its edge)
and k̇_ret = −k_d k the moment that returns the momentum k to zero. Inside the support,
with no momentum, δ = 0: the task asks for no moment and changes nothing. Outside, the
CoP is held at the edge and the rest of the CP law is produced as a centroidal moment.
Once the CP is back, the return moment acts as far as it keeps the CoP in S.

**Bounds.** A real body is a flywheel of limited torque and travel (Pratt et al.: the
flywheel's torque and angle limits bound the extra capture region by
τ_max/(m g) (1 − e^{−ω₀ T})², T the time the torque may act). |k̇_xy| is capped at
``max_moment_nm``, and a moment that would add to the momentum beyond ``max_momentum``
is cut to the part that does not: the limbs' joint travel bounds how much angular
velocity the body can store and still return. The joints themselves never leave their
limits: the controller holds a joint at its limit as a constraint (Sentis), and what the
other joints cannot produce the CAM task, below the CP task, does not get.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence

import numpy as np

from naowbc.model import SOLE_CENTRE_OFFSET_M, SOLE_HALF_LENGTH_M, SOLE_HALF_WIDTH_M


def support_polygon_world(
    foot_positions: Mapping[str, np.ndarray],
    foot_rotations: Mapping[str, np.ndarray],
    feet: Sequence[str],
    margin_m: float = 0.0,
) -> np.ndarray:
    """The convex hull of the shrunk sole rectangles of ``feet``, world xy.

    The convex hull (world xy, counter-clockwise, (n, 2)) of the sole rectangles of
    ``feet``, each shrunk by ``margin_m`` on every side.
    """
    half = np.array([SOLE_HALF_LENGTH_M - margin_m, SOLE_HALF_WIDTH_M - margin_m])
    if not (half > 0.0).all():
        raise ValueError(f"a margin of {margin_m} m leaves no sole")
    corners = []
    for foot in feet:
        rot = np.asarray(foot_rotations[foot])[:2, :2]
        centre = np.asarray(foot_positions[foot])[:2] + rot @ SOLE_CENTRE_OFFSET_M[foot]
        for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
            corners.append(centre + rot @ (half * (sx, sy)))
    return _convex_hull(np.array(corners))


def _convex_hull(points: np.ndarray) -> np.ndarray:
    """Andrew's monotone chain: hull vertices counter-clockwise, no collinear ones."""
    pts = sorted(map(tuple, points))

    def half_hull(seq: Iterable[tuple[float, float]]) -> list[tuple[float, float]]:
        out: list[tuple[float, float]] = []
        for p in seq:
            while len(out) >= 2 and _cross(out[-2], out[-1], p) <= 0.0:
                out.pop()
            out.append(p)
        return out[:-1]

    return np.array(half_hull(pts) + half_hull(reversed(pts)))


def _cross(o: Sequence[float], a: Sequence[float], b: Sequence[float]) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def closest_point_in_polygon(point: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Π_S: the projection of ``point`` onto a convex polygon.

    Π_S: ``point`` itself if it lies in the convex counter-clockwise ``polygon``, else
    the nearest point of its boundary.
    """
    edges = np.roll(polygon, -1, axis=0) - polygon
    rel = point - polygon
    if (edges[:, 0] * rel[:, 1] - edges[:, 1] * rel[:, 0] >= 0.0).all():
        return np.array(point, dtype=float)
    t = np.clip((rel * edges).sum(axis=1) / (edges * edges).sum(axis=1), 0.0, 1.0)
    candidates = polygon + t[:, None] * edges
    return candidates[np.argmin(((candidates - point) ** 2).sum(axis=1))]


def cmp_offset(moment_xy: np.ndarray, weight_n: float) -> np.ndarray:
    """δ = r_cmp − r_cop = (k̇_y, −k̇_x) / (m g) for a horizontal centroidal moment k̇_xy."""
    return np.array([moment_xy[1], -moment_xy[0]]) / weight_n


def moment_for_offset(offset_xy: np.ndarray, weight_n: float) -> np.ndarray:
    """The inverse of :func:`cmp_offset`: k̇_xy = m g (−δ_y, δ_x)."""
    return weight_n * np.array([-offset_xy[1], offset_xy[0]])


def flywheel_moment(
    cmp_xy: np.ndarray,
    momentum_xy: np.ndarray,
    return_moment_xy: np.ndarray,
    polygon: np.ndarray,
    weight_n: float,
    max_moment_nm: float,
    max_momentum: float,
) -> np.ndarray:
    """The horizontal centroidal moment k̇_xy (N·m) for the CMP the CP law asks for (eq. 25).

    The horizontal centroidal moment k̇_xy (N·m) for the CMP ``cmp_xy`` the CP law asks
    for (eq. 25), the momentum ``momentum_xy`` (kg·m²/s), the moment that would return it
    ``return_moment_xy`` and the support ``polygon``: the CoP Π_S(r_cmp − δ(k̇_ret)) and
    the rest of the CMP as a moment, capped (module doc).
    """
    wanted_cop = cmp_xy - cmp_offset(return_moment_xy, weight_n)
    cop = closest_point_in_polygon(wanted_cop, polygon)
    moment = moment_for_offset(cmp_xy - cop, weight_n)
    size = float(np.linalg.norm(moment))
    if size > max_moment_nm:
        moment *= max_moment_nm / size
    size_k = float(np.linalg.norm(momentum_xy))
    if size_k >= max_momentum:
        along = momentum_xy / size_k
        adding = float(moment @ along)
        if adding > 0.0:  # only the part that would store more momentum is cut
            moment = moment - adding * along
    return moment
