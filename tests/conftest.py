"""Shared fixtures: the committed NAO model, reduced as the controller uses it; both cores."""

from __future__ import annotations

import numpy as np
import pytest

from naowbc.control.compiled import CORE_ENV, CORES, CompiledCore, CompiledStack
from naowbc.control.contact import contact_dynamics
from naowbc.control.robot_state import compute_robot_state
from naowbc.control.wbosc import WboscSolution, wbosc_torque
from naowbc.model import load_model
from naowbc.paths import models_dir

URDF = models_dir() / "nao_h25_v50.urdf"
REDUCED_LOCK = ("LWristYaw", "RWristYaw")


@pytest.fixture(scope="session")
def nao():
    return load_model(URDF, REDUCED_LOCK)


@pytest.fixture(scope="session")
def nao_full():
    return load_model(URDF)


@pytest.fixture
def rng():
    return np.random.default_rng(12345)


# ------------------------------------------------------------------ both controller cores
@pytest.fixture(params=CORES)
def core(request, monkeypatch):
    """The controller's core: a test taking this fixture runs on both (issue 14).

    ``python`` is the reference implementation, ``compiled`` naowbc._core; a
    WboscController built without ``core=`` follows ``$NAOWBC_CORE``, set here.
    """
    monkeypatch.setenv(CORE_ENV, request.param)
    return request.param


def robot_state(nao, q, v, core, include_bias=True):
    """The rigid-body quantities at (q, v), computed by ``core``."""
    if core == "python":
        return compute_robot_state(nao, nao.create_data(), q, v, include_bias)
    return CompiledCore.of(nao).robot_state(q, v, include_bias)


class GivenTerms:
    """A task written in Python whose terms are given (the compiled core takes them as they are)."""

    def __init__(self, terms):
        self.terms = terms
        self.name = terms.name

    def target(self, targets, feet):
        return None

    def evaluate(self, s, target):
        return self.terms


def solve(nao, s, feet, terms, core):
    """(contact model, WBOSC solution) for ``terms`` at ``s``, no joint held, on ``core``.

    On the compiled core ``s`` must be a compiled state (:func:`robot_state`) and the terms
    enter the compiled recursion as a Python task's do.
    """
    if core == "python":
        c = contact_dynamics(s, feet)
        return c, wbosc_torque(c, terms)
    no_limit = np.full(nao.na, np.inf)
    tasks = [GivenTerms(t) for t in terms]
    stack = CompiledStack(CompiledCore.of(nao), tasks, True, False, -no_limit, no_limit, no_limit)
    order = tuple(range(len(tasks)))
    torque, _, c, pending = stack.tick(s.q, s.v, s, feet, order, [None] * len(tasks))
    return c, WboscSolution(torque=torque, contact=c, tasks=stack.terms(pending))
