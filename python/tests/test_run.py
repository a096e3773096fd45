"""atb.run and atb.load_result against the atb command's own files."""

import json
import os

import numpy as np
import pytest

import atb
from conftest import (ELBOW_SET, EXPERIMENTS, LATERAL_SET, format_like_csv, read_csv_fields,
                      run_cli, set_arguments)


def assert_series_equal_to_csv(table, csv_path):
    header, rows = read_csv_fields(csv_path)
    assert table.columns == header
    for i, column in enumerate(header):
        values = table[column]
        assert [format_like_csv(v) for v in values] == [row[i] for row in rows], column


def test_time_series_equal_the_cli_csv_to_the_last_digit(lateral_cli, lateral_run):
    assert lateral_run.status == "completed"
    assert_series_equal_to_csv(lateral_run.timeseries, lateral_cli / "timeseries.csv")
    assert_series_equal_to_csv(lateral_run.control.timeseries, lateral_cli / "control" / "timeseries.csv")


def test_metrics_and_comparisons_equal_the_cli_summary(lateral_cli, lateral_run):
    summary = json.loads((lateral_cli / "summary.json").read_text())
    assert lateral_run.metrics.keys() == summary["metrics"].keys()
    for name, metric in lateral_run.metrics.items():
        written = summary["metrics"][name]
        if written["value"] is None:
            assert np.isnan(metric.value), name
        else:
            assert "%.10g" % metric.value == "%.10g" % written["value"], name
        assert metric.reference == written.get("reference"), name
        assert metric.unit == written["unit"] and metric.unit, name
    assert lateral_run.comparisons.keys() == summary["comparisons"].keys()
    for name, metric in lateral_run.comparisons.items():
        assert metric.unit == summary["comparisons"][name]["unit"], name
    assert lateral_run.control.experiment == summary["control"]["experiment"]
    assert lateral_run.warnings == summary["warnings"]


def test_arrays_are_float64_one_value_per_output_row(lateral_run):
    series = lateral_run.timeseries
    rows = round(0.06 / 0.001) + 1  # every 1 ms output interval from 0 to 60 ms
    assert series.rows == rows
    for column in series:
        assert series[column].dtype == np.float64 and series[column].shape == (rows,), column
    assert series["time"][0] == 0 and series["time"][-1] == pytest.approx(0.06)
    assert "segment.UT.roll_deg" in series
    statistics = lateral_run.statistics
    assert statistics["steps"] > 0 and statistics["realizations"] >= statistics["steps"]
    assert statistics["simulated_time_s"] == pytest.approx(0.06)


def test_files_are_written_only_when_output_dir_is_given(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    kept = atb.run(EXPERIMENTS / "elbow_isometric.yaml", set=ELBOW_SET)
    assert kept.path is None and os.listdir(tmp_path) == []
    written = atb.run(EXPERIMENTS / "elbow_isometric.yaml", set=ELBOW_SET, output_dir=tmp_path / "out")
    assert written.path == str(tmp_path / "out" / "elbow_isometric")
    assert_series_equal_to_csv(kept.timeseries, tmp_path / "out" / "elbow_isometric" / "timeseries.csv")


def test_load_result_reads_the_cli_folder(lateral_cli, lateral_run):
    loaded = atb.load_result(lateral_cli)
    assert loaded.status == "completed" and loaded.experiment == "lateral_2gy"
    assert loaded.timeseries.columns == lateral_run.timeseries.columns
    assert [format_like_csv(v) for v in loaded.timeseries["segment.UT.roll_deg"]] == \
           [format_like_csv(v) for v in lateral_run.timeseries["segment.UT.roll_deg"]]
    assert loaded.control is not None and loaded.control.timeseries.rows == lateral_run.control.timeseries.rows
    assert loaded.metrics.keys() == lateral_run.metrics.keys()
    assert [m.unit for m in loaded.metrics.values()] == [m.unit for m in lateral_run.metrics.values()]
    assert loaded.statistics["steps"] == lateral_run.statistics["steps"]
    assert loaded.statistics["integrator_work"] == lateral_run.statistics["integrator_work"]


IMPLICIT_DAMPING_WORK = {"realizations_by_purpose", "partial_realizations_by_purpose",
                         "corner_steps", "force_jacobian_refreshes", "mass_matrix_refreshes",
                         "events"}


@pytest.mark.parametrize("integrator", ["implicit_damping", "rk_merson"])
def test_integrator_work_accounts_for_the_steps_and_realizations(integrator):
    result = atb.run(EXPERIMENTS / "elbow_isometric.yaml",
                     set={**ELBOW_SET, "simulation.integrator": integrator})
    statistics = result.statistics
    work = statistics["integrator_work"]
    assert work == result.summary["integrator_work"]
    assert work["attempts"] >= statistics["steps"] > 0
    assert work["rejected_attempts"] == work["attempts"] - statistics["steps"]
    assert 0 <= work["error_test_failures"] <= work["rejected_attempts"]
    if integrator == "implicit_damping":
        assert IMPLICIT_DAMPING_WORK <= work.keys() and "projections" not in work
        assert sum(work["realizations_by_purpose"].values()) == statistics["realizations"]
        # Three stages an accepted attempt (docs/outputs-summary.md).
        assert work["realizations_by_purpose"]["accepted_stages"] == 3 * statistics["steps"]
    else:
        assert not IMPLICIT_DAMPING_WORK & work.keys() and work["projections"] >= 0


def test_an_input_error_raises_with_the_cli_file_line_message(tmp_path):
    text = (EXPERIMENTS / "elbow_isometric.yaml").read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("duration: 0.5 s", "duration: -0.5 s").replace(
        "../bodies/", str(EXPERIMENTS.parent / "bodies") + "/").replace(
        "../muscles/", str(EXPERIMENTS.parent / "muscles") + "/"))
    with pytest.raises(atb.InputError, match=r"bad\.yaml:\d+:\d+: .*duration") as raised:
        atb.run(bad)
    cli = run_cli("run", str(bad), "-o", str(tmp_path / "out"))
    assert cli.returncode == 2
    assert str(raised.value) in cli.stderr
    with pytest.raises(atb.InputError, match="simulation.duration"):
        atb.run(EXPERIMENTS / "elbow_isometric.yaml", set={"simulation.duration": "[1, 2"})
    with pytest.raises(atb.InputError, match="missing.yaml"):
        atb.run(tmp_path / "missing.yaml")


def test_set_values_are_the_cli_set(tmp_path):
    python = atb.run(EXPERIMENTS / "elbow_isometric.yaml",
                     set={**ELBOW_SET, "muscle_parameters.all.fmu": 80})
    cli = run_cli("run", str(EXPERIMENTS / "elbow_isometric.yaml"),
                  *set_arguments({**ELBOW_SET, "muscle_parameters.all.fmu": 80}),
                  "-o", str(tmp_path), "--no-plots")
    assert cli.returncode == 0, cli.stderr
    assert_series_equal_to_csv(python.timeseries, tmp_path / "elbow_isometric" / "timeseries.csv")


def test_version_matches_the_command():
    line = run_cli("--version").stdout.strip()
    assert line == atb.version_line
    assert line.startswith("atb " + atb.__version__ + " (git ")


def test_to_pandas_needs_pandas_only_when_called(lateral_run):
    try:
        import pandas
    except ImportError:
        with pytest.raises(ImportError):
            lateral_run.timeseries.to_pandas()
        return
    frame = lateral_run.timeseries.to_pandas()
    assert list(frame.columns) == lateral_run.timeseries.columns and len(frame) == lateral_run.timeseries.rows


def test_references_are_rated_as_the_cli_rates_them(tmp_path):
    yaml = (EXPERIMENTS / "elbow_isometric.yaml").read_text()
    for folder in ("bodies", "muscles"):
        yaml = yaml.replace(f"../{folder}/", f"{EXPERIMENTS.parent / folder}/")
    (tmp_path / "flexors.csv").write_text("time_ms,flexors_N\n0,0\n50,600\n")
    experiment = tmp_path / "elbow.yaml"
    experiment.write_text(yaml + "\nreferences:\n  - file: flexors.csv\n"
                          "    map: {group.elbow_flexors.force: flexors_N}\n")
    done = run_cli("run", str(experiment), *set_arguments(ELBOW_SET), "-o", str(tmp_path / "cli"),
                   "--no-plots")
    assert done.returncode == 0, done.stderr
    written = json.loads((tmp_path / "cli" / "elbow_isometric" / "summary.json").read_text())
    r = atb.run(experiment, set=ELBOW_SET)
    assert len(r.references) == 1
    assert r.references == written["references"]
    pair = r.references[0]["pairs"][0]
    assert pair["reference_column"] == "flexors_N" and 0 < pair["rating"] <= 1
    assert atb.load_result(tmp_path / "cli" / "elbow_isometric").references == written["references"]
