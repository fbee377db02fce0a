"""Shared fixtures: the committed NAO model, reduced as the controller uses it."""

from __future__ import annotations

import numpy as np
import pytest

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
