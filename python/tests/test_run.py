"""chutesim.run against `chutesim run`: the same arrays, events and summary, bit for bit."""
import csv
import json
import os
import subprocess

import numpy as np
import pytest

import chutesim

CASES = [
    ("drogue_failure.xml", "predictor", None, 1),
    ("nominal.xml", None, None, 1),
    ("campaigns/most_undamped.xml", "robust", 11, 4),
    ("campaigns/rate_5hz.xml", "modified", 5, 1),
    ("splashdown.xml", None, None, 3),
]


def fly_cli(cli, scene, strategy, case, seed, out):
    args = [cli, "run", scene, "--out", str(out), "--seed", str(seed)]
    if strategy:
        args += ["--strategy", strategy]
    if case is not None:
        args += ["--case", str(case)]
    subprocess.run(args, check=True, capture_output=True, text=True, timeout=600)
    with open(out / "timeseries.csv", newline="") as f:
        rows = list(csv.reader(f))
    with open(out / "events.csv", newline="") as f:
        events = list(csv.DictReader(f))
    with open(out / "summary.json") as f:
        summary = json.load(f)
    return rows, events, summary


def without_wall_time(d):
    return {k: v for k, v in d.items() if "wall" not in k}


@pytest.mark.parametrize("scene,strategy,case,seed", CASES)
def test_run_equals_the_command_line(cli, scenes, tmp_path, scene, strategy, case, seed):
    path = os.path.join(scenes, scene)
    rows, events, summary = fly_cli(cli, path, strategy, case, seed, tmp_path / "cli")
    r = chutesim.run(path, strategy=strategy, seed=seed, case=case)
    header, body = rows[0], rows[1:]
    assert list(r.timeseries) == header
    for i, name in enumerate(header):
        column = r.timeseries[name]
        assert len(column) == len(body), name
        if name == "phase":
            assert list(column) == [row[i] for row in body]
            continue
        expected = np.array([float(row[i]) if row[i] != "" else np.nan for row in body])
        assert column.dtype == np.float64
        # Bit for bit: the CSV holds each double in its shortest exact form.
        assert np.array_equal(column, expected, equal_nan=True), name
    assert len(r.events) == len(events)
    for mine, theirs in zip(r.events, events):
        assert mine["t_s"] == float(theirs["t_s"]) and mine["alt_m"] == float(theirs["alt_m"])
        assert (mine["event"], mine["subject"], mine["detail"]) == (theirs["event"], theirs["subject"], theirs["detail"])
    assert without_wall_time(r.summary) == without_wall_time(summary)
    assert r.outcome == "completed"
    with open(tmp_path / "cli" / "sdr_parameters.txt") as f:
        assert r.sdr_parameters == f.read()


def test_the_time_series_carries_units_and_events_mark_the_release(scenes):
    r = chutesim.run(os.path.join(scenes, "drogue_failure.xml"), strategy="baseline")
    assert {"t_s", "alt_m", "alpha_total_deg", "q_dps", "nav_t_s", "sdr_rss_pct"} <= set(r.timeseries)
    assert [e["event"] for e in r.events].count("release_command") == 1
    assert r.summary["strategy"] == "baseline"
    t = r.timeseries["t_s"]
    assert np.all(np.diff(t) > 0)


def test_bad_input_is_a_value_error_naming_the_file(scenes, tmp_path):
    with pytest.raises(ValueError, match="missing.xml"):
        chutesim.run(str(tmp_path / "missing.xml"))
    bad = tmp_path / "bad.xml"
    bad.write_text("<scene><vehicle mass='-5 kg'/></scene>")
    with pytest.raises(ValueError, match="bad.xml:1"):
        chutesim.run(str(bad))
    with pytest.raises(ValueError, match="unknown strategy"):
        chutesim.run(os.path.join(scenes, "nominal.xml"), strategy="../evil")
    with pytest.raises(ValueError, match="case"):
        chutesim.run(os.path.join(scenes, "campaigns/drogue_failure.xml"), case=-1)


def test_the_version_is_the_command_lines(cli):
    out = subprocess.run([cli, "--version"], check=True, capture_output=True, text=True).stdout
    assert out.split()[1] == chutesim.__version__


def test_the_shipped_scenes_are_found():
    assert os.path.isfile(chutesim.scene("nominal.xml"))
