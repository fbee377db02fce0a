"""Balance-region maps (naowbc.experiment.balance_map).

Balance-region maps (naowbc.experiment.balance_map): the bisection on synthetic
thresholds, the push each run gets, resumption from runs.jsonl, the command line, and the
local and Ray engines agreeing on a small real map.
"""

from __future__ import annotations

import importlib.util
import json
import math

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

from naowbc.cli import main
from naowbc.experiment.balance_map import (
    GROWTH,
    Bisection,
    MapSpec,
    RunStore,
    directions_deg,
    make_map,
    pushed_scenario,
    region_area_n2,
)
from naowbc.experiment.engines import LocalEngine, RayEngine
from naowbc.paths import scenarios_dir
from naowbc.scenario import load_scenario_file

FIG4 = scenarios_dir() / "push_15N_20N.yaml"


def search(threshold_n: float, start_n=25.0, tolerance_n=0.5, max_n=150.0):
    """A bisection against a robot that falls exactly above ``threshold_n``."""
    b = Bisection(start_n, tolerance_n, max_n)
    tried = []
    while (force := b.next_force()) is not None:
        tried.append(force)
        b.record(force, force > threshold_n)
    return b, tried


@pytest.mark.parametrize("threshold_n", [0.3, 7.0, 24.99, 25.0, 31.0, 60.0, 149.9])
def test_bisection_brackets_a_synthetic_threshold(threshold_n):
    """The bisection brackets the threshold within the tolerance, in few runs.

    Survived ≤ threshold < fell, bracket within the tolerance, and no more runs than
    the growth steps to the first fall plus log2(bracket / tolerance) halvings.
    """
    b, tried = search(threshold_n)
    assert b.survived_n <= threshold_n < b.fell_n
    assert b.fell_n - b.survived_n <= 0.5
    growth = 1 + max(0, math.ceil(math.log(max(threshold_n, 25.0) / 25.0, GROWTH)))
    first_bracket = min(25.0 * GROWTH ** (growth - 1), 150.0) * (1 - 1 / GROWTH)
    halvings = math.ceil(math.log2(max(first_bracket, 25.0) / 0.5))
    assert len(tried) <= growth + halvings
    assert len(set(tried)) == len(tried)  # no run twice


def test_bisection_stops_at_the_cap_and_reports_no_fall():
    b, tried = search(1e6, max_n=60.0)
    assert b.survived_n == 60.0 and b.fell_n is None
    assert tried == [25.0, 37.5, 56.25, 60.0]


def test_region_area_of_a_circle_polygon():
    """N equal radii r: the regular n-gon's area n r² sin(2π/n) / 2."""
    assert region_area_n2([10.0] * 16) == pytest.approx(8 * 100 * math.sin(math.pi / 8))


def test_pushed_scenario_turns_and_scales_the_first_push():
    sc = load_scenario_file(FIG4).resolve("cp")
    own = math.degrees(math.atan2(15.0, 20.0))
    np.testing.assert_allclose(pushed_scenario(sc, own, 25.0).pushes[0].force,
                               sc.pushes[0].force, atol=1e-12)  # fmt: skip
    for direction in directions_deg(16):
        push = pushed_scenario(sc, direction, 40.0).pushes[0]
        f = np.asarray(push.force)
        assert np.linalg.norm(f) == pytest.approx(40.0)
        assert f[2] == 0.0
        assert math.degrees(math.atan2(f[1], f[0])) % 360 == pytest.approx(direction, abs=1e-9)
        assert (push.body, push.start, push.duration, push.point) == ("torso", 1.0, 0.1, None)


# --- real maps: a tiny scenario (push at 0.2 s, 1.2 s runs) ------------------------------
TINY_SPEC = MapSpec(("cp",), directions=2, tolerance_n=10.0, max_force_n=80.0)


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    text = FIG4.read_text().replace("start: 1.0, duration: 0.1}", "start: 0.2, duration: 0.1}")
    path = tmp_path_factory.mktemp("tiny") / "tiny.yaml"
    path.write_text(text.replace("duration: 4.0", "duration: 1.2"))
    return load_scenario_file(path)


class StopAfter(LocalEngine):
    """A local engine that is 'interrupted' (Ctrl-C) after ``n`` finished runs."""

    def __init__(self, workers, n):
        super().__init__(workers)
        self.left = n

    def next_done(self):
        if self.left == 0:
            raise KeyboardInterrupt
        self.left -= 1
        return super().next_done()


def test_interrupted_map_resumes_from_its_runs(tiny, tmp_path):
    """Interrupted after 2 runs: they are stored, the manifest says so.

    The rerun reuses them and finishes; a third run of the same map runs nothing and gives the same
    table.
    """
    folder = tmp_path / "map"
    engine = StopAfter(1, 2)
    try:
        first, _ = make_map(tiny, TINY_SPEC, folder, engine)
    finally:
        engine.close()
    assert first.interrupted
    assert json.loads((folder / "manifest.json").read_text())["status"] == "interrupted"
    assert len(RunStore(folder / "runs.jsonl").records) == 2
    engine = LocalEngine(1)
    try:
        second, files = make_map(tiny, TINY_SPEC, folder, engine)
        third, _ = make_map(tiny, TINY_SPEC, folder, engine)
    finally:
        engine.close()
    assert not second.interrupted and second.progress.runs_reused == 2
    assert second.progress.runs_new == second.table.runs.sum() - 2
    assert third.progress.runs_new == 0
    assert third.table.equals(second.table)
    assert (second.table.min_fall_force_n > second.table.max_force_n).all()  # real falls
    table = pd.read_csv(files["csv"])
    assert list(table.columns) == ["variant", "direction_deg", "max_force_n",
                                   "min_fall_force_n", "runs"]  # fmt: skip
    assert files["png"].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    manifest = json.loads(files["manifest"].read_text())
    assert manifest["status"] == "ok" and manifest["runs_new"] == 0


@pytest.mark.skipif(importlib.util.find_spec("ray") is None,
                    reason="ray is not installed (pip install -e '.[ray]')")  # fmt: skip
def test_ray_and_local_engines_give_the_same_map(tiny, tmp_path):
    """The same tiny map on a local Ray and on a 2-process pool.

    The same tiny map on a local Ray (2 CPUs, loopback) and on a 2-process pool: the
    same tables and the same per-run records (the runs are deterministic; only the
    order they finish in differs).
    """
    tables, records = {}, {}
    for name in ("local", "ray"):
        engine = LocalEngine(2) if name == "local" else RayEngine(2)
        try:
            result, files = make_map(tiny, TINY_SPEC, tmp_path / name, engine)
        finally:
            engine.close()
        tables[name] = result.table
        records[name] = {k: {f: r[f] for f in ("status", "fall_time_s", "max_torso_tilt_deg")}
                         for k, r in RunStore(files["runs"]).records.items()}  # fmt: skip
    assert tables["ray"].equals(tables["local"])
    assert records["ray"] == records["local"]


def test_map_command_bad_arguments_exit_2(tmp_path):
    cases = [
        (["--directions", "0"], "--directions"),
        (["--tolerance-n", "-1"], "--tolerance-n"),
        (["--workers", "0"], "--workers"),
        (["--variant", "cp+windmill"], "variants"),
        (["--ray-address", "localhost:6379"], "--ray-address needs --engine ray"),
    ]
    for args, shown in cases:
        res = CliRunner().invoke(main, ["map", str(FIG4), "--out", str(tmp_path), *args])
        assert res.exit_code == 2, (args, res.output)
        assert shown in res.output and "Traceback" not in res.output


def test_map_command_without_a_push_is_a_scenario_error(tmp_path):
    path = tmp_path / "nopush.yaml"
    path.write_text((scenarios_dir() / "balance_left.yaml").read_text())
    res = CliRunner().invoke(main, ["map", str(path), "--out", str(tmp_path / "m")])
    assert res.exit_code == 2
    assert "pushes" in res.output and "at least one push" in res.output


def test_ray_engine_without_ray_says_how_to_install(tmp_path, monkeypatch):
    import builtins

    real_import = builtins.__import__

    def no_ray(name, *args, **kwargs):
        if name == "ray":
            raise ImportError("No module named 'ray'")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_ray)
    res = CliRunner().invoke(main, ["map", str(FIG4), "--engine", "ray", "--out", str(tmp_path)])
    assert res.exit_code == 2
    assert "pip install 'naowbc[ray]'" in res.output and "Traceback" not in res.output
