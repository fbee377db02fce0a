"""Where the repository's data folders are (models, scenarios)."""

from __future__ import annotations

from pathlib import Path

__all__ = ["models_dir", "repo_root", "scenarios_dir"]


def repo_root() -> Path:
    """The repository root: the folder holding ``naowbc/``, ``models/`` and ``scenarios/``."""
    return Path(__file__).resolve().parent.parent


def models_dir() -> Path:
    """``<repo>/models``: robot models; ``model: NAME`` in a scenario means ``NAME.urdf`` here."""
    return repo_root() / "models"


def scenarios_dir() -> Path:
    """``<repo>/scenarios``: the scenario files shipped with naowbc."""
    return repo_root() / "scenarios"
