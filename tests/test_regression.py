"""Scenario regression in CI: the committed suite must match its baseline; a moved metric
must be caught and reported."""

from __future__ import annotations

from pathlib import Path

import yaml
from click.testing import CliRunner

from naowbc.cli import main
from naowbc.paths import scenarios_dir

BASELINE = Path(__file__).parent / "regression_baseline.yaml"


def test_committed_suite_matches_its_baseline():
    res = CliRunner().invoke(main, ["regress", "--baseline", str(BASELINE)])
    assert res.exit_code == 0, res.output
    assert "no regression: 10 runs" in res.output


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
