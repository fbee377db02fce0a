"""Scenario regression in CI.

Scenario regression in CI: the committed suite must match its baseline on any CPU; a
moved metric, and a deliberately changed controller, must be caught and reported.
"""

from __future__ import annotations

import json
from pathlib import Path

import yaml
from click.testing import CliRunner

from naowbc.cli import main
from naowbc.experiment.regress import compare, write_spread
from naowbc.paths import scenarios_dir

BASELINE = Path(__file__).parent / "regression_baseline.yaml"
DEFAULT = {"default": {"abs": 1e-4, "rel": 0.02}}


def test_committed_suite_matches_its_baseline():
    res = CliRunner().invoke(main, ["regress", "--baseline", str(BASELINE)])
    assert res.exit_code == 0, res.output
    assert "no regression: 14 runs" in res.output


def test_the_committed_spread_was_measured_on_at_least_four_kernels_for_every_entry():
    data = yaml.safe_load(BASELINE.read_text())
    # OpenBLAS reports OPENBLAS_CORETYPE=Prescott as its Katmai kernel
    assert {"Haswell", "SkylakeX", "Katmai", "Sandybridge"} <= set(data["spread"]["kernels"])
    assert set(data["spread"]["runs"]) == set(data["results"])


def test_a_chaotic_metric_passes_inside_the_kernel_spread_and_fails_outside():
    """A stored fall time with its kernel spread.

    Stored 2.23 s, measured 2.09-2.27 s across kernels (width 0.18, margin 1 → allowed
    [1.91, 2.45]); status seen as fell or ok.
    """
    old = {"status": "fell", "fall_time_s": 2.23}
    spread = {"margin": 1.0, "runs": {"e": {"status": ["fell", "ok"],
                                            "fall_time_s": [None, 2.09, 2.27]}}}  # fmt: skip
    assert compare("e", {"status": "ok", "fall_time_s": None}, old, DEFAULT, spread) == []
    assert compare("e", {"status": "fell", "fall_time_s": 2.44}, old, DEFAULT, spread) == []
    moved = compare("e", {"status": "diverged", "fall_time_s": 1.80}, old, DEFAULT, spread)
    assert [m.metric for m in moved] == ["status", "fall_time_s"]
    assert "across kernels" in moved[1].allowed and "1.91" in moved[1].allowed


def test_the_pre_push_window_is_held_to_the_tolerance_whatever_its_spread():
    old = {"pre_push.max_cp_error_m": 0.0765}
    spread = {"runs": {"e": {"pre_push.max_cp_error_m": [0.05, 0.10]}}}
    moved = compare("e", {"pre_push.max_cp_error_m": 0.0800}, old, DEFAULT, spread)
    assert [m.metric for m in moved] == ["pre_push.max_cp_error_m"]  # 4.6 % > 2 %


def test_spread_from_saved_runs_under_two_kernels(tmp_path):
    runs = tmp_path / "runs"
    runs.mkdir()
    for kernel, t, status in (("Haswell", 2.23, "fell"), ("Sandybridge", None, "ok"),
                              ("SkylakeX", 2.107, "fell")):  # fmt: skip
        result = {"e:cp": {"status": status, "fell": status == "fell", "fall_time_s": t}}
        (runs / f"{kernel}.json").write_text(json.dumps({"kernel": kernel, "results": result}))
    path = tmp_path / "b.yaml"
    data = {"suite": [{"scenario": "x.yaml"}], "results": {"e:cp": {"status": "fell"}}}
    spread = write_spread(path, data, sorted(runs.glob("*.json")))
    assert spread["kernels"] == ["Haswell", "Sandybridge", "SkylakeX"]
    assert spread["runs"]["e:cp"] == {"status": ["fell", "ok"], "fell": [False, True],
                                      "fall_time_s": [None, 2.107, 2.23]}  # fmt: skip
    assert yaml.safe_load(path.read_text())["spread"] == spread
    one = tmp_path / "one"
    one.mkdir()
    (one / "a.json").write_text((runs / "Haswell.json").read_text())
    res = CliRunner().invoke(main, ["regress", "--baseline", str(path), "--spread", str(one)])
    assert res.exit_code == 2 and "two different OpenBLAS kernels" in res.output


def test_a_20_percent_cp_gain_change_is_caught_by_metrics_round_off_cannot_move(tmp_path):
    """A copy of the suite's Fig. 3 entry with the CP gain K 0.5 → 0.6.

    push_cp_20N stands, and its runs under five OpenBLAS kernels agree to round-off (the stored
    spread), so what the change moves is caught on any machine: the RMS CP error by 10 % and the CoM
    height error by 9 % (measured on the motor plant), 3.7 and 1.9 times their tolerance (2 % +
    1e-4).
    """
    scenario = yaml.safe_load((scenarios_dir() / "push_cp_20N.yaml").read_text())
    cp = next(t for t in scenario["controller"]["tasks"] if t["type"] == "capture_point")
    cp["k"] *= 1.2
    (tmp_path / "push_cp_20N.yaml").write_text(yaml.safe_dump(scenario))
    committed = yaml.safe_load(BASELINE.read_text())
    entry = next(e for e in committed["suite"] if e["scenario"].endswith("push_cp_20N.yaml"))
    copy = {**committed, "suite": [{**entry, "scenario": "push_cp_20N.yaml"}]}
    path = tmp_path / "baseline.yaml"
    path.write_text(yaml.safe_dump(copy))
    res = CliRunner().invoke(main, ["regress", "--baseline", str(path)])
    assert res.exit_code == 1, res.output
    assert "push_cp_20n:base" in res.output
    assert "rms_cp_error_m" in res.output and "max_com_height_error_m" in res.output


def test_a_moved_metric_fails_with_a_table_and_update_fixes_it(tmp_path):
    scenario = str(scenarios_dir() / "balance_left.yaml")
    path = tmp_path / "baseline.yaml"
    path.write_text(yaml.safe_dump({"suite": [{"scenario": scenario, "duration": 0.3}]}))
    runner = CliRunner()
    assert runner.invoke(main, ["regress", "--baseline", str(path), "--update"]).exit_code == 0
    data = yaml.safe_load(path.read_text())
    data["results"]["balance_left:base"]["max_cp_error_m"] = 0.05  # pretend it was 5 cm
    data["results"]["balance_left:base"]["status"] = "fell"
    path.write_text(yaml.safe_dump(data))
    res = runner.invoke(main, ["regress", "--baseline", str(path)])
    assert res.exit_code == 1
    assert "max_cp_error_m" in res.output and "status" in res.output and "fell" in res.output
    assert runner.invoke(main, ["regress", "--baseline", str(path), "--update"]).exit_code == 0
    assert runner.invoke(main, ["regress", "--baseline", str(path)]).exit_code == 0


def test_unknown_scenario_or_bad_baseline_is_input_error(tmp_path):
    res = CliRunner().invoke(main, ["regress", "nope.yaml", "--baseline", str(BASELINE)])
    assert res.exit_code == 2 and "nope.yaml" in res.output
    bad = tmp_path / "b.yaml"
    bad.write_text("suite: 3\n")
    res = CliRunner().invoke(main, ["regress", "--baseline", str(bad)])
    assert res.exit_code == 2 and "suite" in res.output and "Traceback" not in res.output
