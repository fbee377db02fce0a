"""The prioritized closed-form WBOSC torque (Sentis 2007; paper eq. 4-6; docs/design.md §5).

With G_k = J_k P Uᵀ (so a task's acceleration is ẍ_k = G_k τ + a_k, a_k = J̇_k v − J_k w),
the contact-consistent Jacobian is J*_k = G_k Φ⁺ and the recursion of docs/design.md §5 is

    τ_k = τ_{k−1} + J*_{k|p}ᵀ Λ*_{k|p} (u_k − a_k − G_k τ_{k−1}),
    J*_{k|p} = J*_k N*_{k−1},  Λ*_{k|p} = (J*_{k|p} Φ J*_{k|p}ᵀ)⁺,
    N*_k = N*_{k−1} (I − Φ J*_{k|p}ᵀ Λ*_{k|p} J*_{k|p}).

It is evaluated in whitened torque coordinates s, τ = B⁺ᵀ s with Φ = B Bᵀ: there
J*_k Φ J*_kᵀ = H_k H_kᵀ with H_k = G_k B⁺ᵀ, N* becomes an orthogonal projector N_s, and
each level is an ordinary least-squares step. The same torques, without forming Φ⁺ or the
nv×nv projectors.

The joint-space posture task (J = U, G = Φ, H = B) has more rows than the freedom left
below the balance tasks, so its Λ* is singular. It is solved in the Φ⁺-weighted sense
(rows premultiplied by B⁺, which turns H into the identity): δs = N_s B⁺ r. When the
posture is achievable this is the exact solution; when it is not, the residual is
minimised in the Φ⁺ metric instead of the Euclidean one, and no pseudo-inverse is needed.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.linalg.lapack import dpotrf, dtrtri

from naowbc.control.contact import ContactDynamics
from naowbc.control.tasks import TaskTerms

# A level whose Λ*⁻¹ has a Cholesky pivot² below this fraction of the task's own scale
# (trace of H Hᵀ before projection) conflicts with the higher tasks (a direction they
# already use); it falls back to an eigen-decomposition and drops those directions instead
# of inverting round-off.
LEVEL_RANK_RTOL = 1e-9


@dataclass(frozen=True, eq=False)
class WboscSolution:
    """The torque and, for checking, each task's acceleration model ẍ_k = G_k τ + a_k."""

    torque: np.ndarray  # (na,)
    contact: ContactDynamics
    tasks: tuple[TaskTerms, ...]

    @property
    def predicted_accelerations(self) -> tuple[np.ndarray, ...]:
        """G_k τ + a_k with G_k = J_k P Uᵀ and a_k = J̇_k v − J_k w (eq. 4-6)."""
        v_dot = self.contact.acceleration(self.torque)
        return tuple(t.jacobian @ v_dot + t.drift for t in self.tasks)


def _whitened_level(
    h_p: np.ndarray, residual: np.ndarray, scale: float
) -> tuple[np.ndarray, np.ndarray]:
    """The step and projector decrement of one priority level.

    For one level with whitened, projected rows ``h_p``: the step ``h_pᵀ Λ r`` and the
    projector decrement ``h_pᵀ Λ h_p`` with Λ = (h_p h_pᵀ)⁺. ``scale`` is the size of the
    unprojected rows, against which lost rank is judged.
    """
    gram = h_p @ h_p.T
    upper, info = dpotrf(gram, lower=0, clean=1)  # gram = Uᵀ U, so Λ = U⁻¹ U⁻ᵀ
    if info == 0 and upper.diagonal().min() ** 2 > LEVEL_RANK_RTOL * scale:
        u_inv_t = dtrtri(upper, lower=0)[0].T
        y = u_inv_t @ h_p
        return y.T @ (u_inv_t @ residual), y.T @ y
    eigval, eigvec = np.linalg.eigh(gram)  # rank-deficient: a conflict with higher tasks
    keep = eigval > LEVEL_RANK_RTOL * scale
    y = (eigvec[:, keep] / np.sqrt(eigval[keep])).T @ h_p
    r = (eigvec[:, keep] / np.sqrt(eigval[keep])).T @ residual
    return y.T @ r, y.T @ y


def _stacked_solution(
    h: np.ndarray, residual: np.ndarray, row_scale: np.ndarray
) -> tuple[np.ndarray, np.ndarray] | None:
    """All levels at once when the stacked whitened rows ``h`` have full row rank.

    Then no task conflicts with a higher one, every level is met exactly and the recursion
    returns the minimum-norm solution of the stacked system, s = Hᵀ (H Hᵀ)⁻¹ r, with
    N_s = I − Hᵀ (H Hᵀ)⁻¹ H. With H Hᵀ = Uᵀ U (Cholesky), the pivot U_kk² is row k's
    squared norm outside the span of the rows above it: a row is in conflict exactly when
    its pivot vanishes. Returns (s, Y) with N_s = I − Yᵀ Y, or None on a conflict.
    """
    gram = h @ h.T
    upper, info = dpotrf(gram, lower=0, clean=1)
    if info != 0 or not (upper.diagonal() ** 2 > LEVEL_RANK_RTOL * row_scale).all():
        return None
    u_inv_t = dtrtri(upper, lower=0)[0].T
    y = u_inv_t @ h
    return y.T @ (u_inv_t @ residual), y


def wbosc_torque(contact: ContactDynamics, tasks: Sequence[TaskTerms]) -> WboscSolution:
    """Torque for ``tasks`` (highest priority first) under ``contact``."""
    whitening = contact.whitening  # H = J K
    w = contact.free_acceleration  # v̇ = P Uᵀ τ − w
    rank = whitening.shape[1]
    operational = [t for t in tasks if not t.joint_space]
    joint_space = [t for t in tasks if t.joint_space]
    if len(joint_space) > 1 or (joint_space and tasks[-1] is not joint_space[0]):
        raise ValueError("a joint-space (posture) task can only be the last task")
    s = np.zeros(rank)
    null_y = np.zeros((0, rank))  # N_s = I − Yᵀ Y (fast path)
    null_s = None  # explicit N_s (level-by-level path)
    if operational:
        jac = np.vstack([t.jacobian for t in operational])
        h = jac @ whitening
        residual = np.concatenate([t.desired_acceleration - t.drift for t in operational]) + jac @ w
        stacked = _stacked_solution(h, residual, (h * h).sum(axis=1))
        if stacked is not None:
            s, null_y = stacked
        else:  # some task conflicts with a higher one: one level at a time
            null_s = np.eye(rank)
            row = 0
            for t in operational:
                rows = slice(row, row + t.dim)
                row += t.dim
                h_k = h[rows]
                step, used = _whitened_level(
                    h_k @ null_s, residual[rows] - h_k @ s, (h_k * h_k).sum()
                )
                s = s + step
                null_s = null_s - used
    for t in joint_space:
        # J = U: G = Φ, a = −w_joints, G τ = Φ B⁺ᵀ s = B s; whitened rows are I.
        residual = t.desired_acceleration - t.drift + w[6:] - contact.phi_factor @ s
        step = contact.phi_factor_pinv @ residual
        s = s + (step - null_y.T @ (null_y @ step) if null_s is None else null_s @ step)
    return WboscSolution(torque=contact.phi_factor_pinv.T @ s, contact=contact, tasks=tuple(tasks))
