"""The prioritized closed-form WBOSC torque (Sentis 2007; paper eq. 4-6; DESIGN §5).

With G_k = J_k P Uᵀ (so a task's acceleration is ẍ_k = G_k τ + a_k, a_k = J̇_k v − J_k w),
the contact-consistent Jacobian is J*_k = G_k Φ⁺ and the recursion of DESIGN §5 is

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
    task_gains: tuple[np.ndarray, ...]  # G_k = J_k P Uᵀ
    task_offsets: tuple[np.ndarray, ...]  # a_k = J̇_k v − J_k w

    @property
    def predicted_accelerations(self) -> tuple[np.ndarray, ...]:
        return tuple(g @ self.torque + a for g, a in zip(self.task_gains, self.task_offsets, strict=False))


def _whitened_level(
    h_p: np.ndarray, residual: np.ndarray, scale: float
) -> tuple[np.ndarray, np.ndarray]:
    """For one level with whitened, projected rows ``h_p``: the step ``h_pᵀ Λ r`` and the
    projector decrement ``h_pᵀ Λ h_p`` with Λ = (h_p h_pᵀ)⁺. ``scale`` is the size of the
    unprojected rows, against which lost rank is judged."""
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


def wbosc_torque(contact: ContactDynamics, tasks: Sequence[TaskTerms]) -> WboscSolution:
    """Torque for ``tasks`` (highest priority first) under ``contact``."""
    p_tau = contact.projected_inv_mass[:, 6:]  # v̇ = P Uᵀ τ − w
    w = contact.free_acceleration
    b_pinv = contact.phi_factor_pinv  # (r, na)
    rank = b_pinv.shape[0]
    s = np.zeros(rank)
    null_s: np.ndarray | None = None  # None stands for the identity (nothing used yet)
    gains, offsets = [], []
    for terms in tasks:
        if terms.joint_space:  # J = U: G = Φ, a = −w_joints, whitened rows = I
            g, a = contact.phi, terms.drift - w[6:]
            residual = terms.desired_acceleration - a - g @ (b_pinv.T @ s)
            step = b_pinv @ residual
            s = s + (step if null_s is None else null_s @ step)
            null_s = np.zeros((rank, rank))  # it uses every freedom left
        else:
            g = terms.jacobian @ p_tau
            a = terms.drift - terms.jacobian @ w
            h = g @ b_pinv.T
            residual = terms.desired_acceleration - a - h @ s
            h_p = h if null_s is None else h @ null_s
            step, used = _whitened_level(h_p, residual, (h * h).sum())
            s = s + step
            null_s = (np.eye(rank) if null_s is None else null_s) - used
        gains.append(g)
        offsets.append(a)
    return WboscSolution(torque=b_pinv.T @ s, task_gains=tuple(gains), task_offsets=tuple(offsets))
