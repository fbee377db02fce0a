"""Run folders (docs/design.md §3): ``results/<name>/<YYYYmmdd-HHMMSS>-<variant>-<id>/``.

Every file is written atomically (a temporary name in the same folder, then ``os.replace``),
so a reader never sees half a file. The manifest is written first with status ``running``
and rewritten last with the final status (``ok``, ``fell``, ``diverged``, ``interrupted``,
``robot_fault``: a real or served robot misbehaved, the manifest's ``fault`` names it).
"""

from __future__ import annotations

import datetime as dt
import json
import os
import secrets
import subprocess
import sys
from importlib import metadata
from pathlib import Path

from naowbc import __version__
from naowbc.paths import repo_root

PACKAGES = ("pin", "dartpy", "numpy", "scipy", "pandas", "pyarrow", "rerun-sdk", "pydantic")


def atomic_write_bytes(path: Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` through a temporary file and a rename; ``path``."""
    tmp = path.with_name(f".{path.name}.tmp")
    with open(tmp, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    return path


def atomic_write_text(path: Path, text: str) -> Path:
    """Write ``text`` to ``path`` atomically (UTF-8); ``path``."""
    return atomic_write_bytes(path, text.encode())


def new_run_dir(out_root: Path, name: str, variant: str, now: dt.datetime | None = None) -> Path:
    """Create a new run folder ``<out_root>/<name>/<time>-<variant>-<id>``."""
    now = now or dt.datetime.now()
    folder = Path(out_root) / name / f"{now:%Y%m%d-%H%M%S}-{variant}-{secrets.token_hex(3)}"
    folder.mkdir(parents=True, exist_ok=False)
    return folder


def _git_commit() -> str | None:
    try:
        out = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=repo_root(), capture_output=True, text=True,
            timeout=5, check=True,
        )  # fmt: skip
        return out.stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return None


def _versions() -> dict[str, str | None]:
    out: dict[str, str | None] = {}
    for name in PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = None
    return out


class Manifest:
    """``manifest.json``: versions, commit, seed, command line, times and status."""

    def __init__(self, folder: Path, scenario_name: str, variant: str, seed: int) -> None:
        self.folder = folder
        self.data: dict[str, object] = {
            "naowbc_version": __version__,
            "git_commit": _git_commit(),
            "packages": _versions(),
            "python": sys.version.split()[0],
            "scenario": scenario_name,
            "variant": variant,
            "seed": seed,
            "command_line": sys.argv,
            "start_time": dt.datetime.now().astimezone().isoformat(),
            "end_time": None,
            "status": "running",
        }
        self.write()

    def write(self) -> None:
        """Write manifest.json (atomically)."""
        atomic_write_text(self.folder / "manifest.json", json.dumps(self.data, indent=2) + "\n")

    def finish(self, status: str, **extra: object) -> None:
        """Set the final ``status``, the end time and ``extra``; write the manifest."""
        self.data.update(status=status, end_time=dt.datetime.now().astimezone().isoformat())
        self.data.update(extra)
        self.write()
