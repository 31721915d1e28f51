"""chutesim.read_campaign: a campaign folder's cases and summary, in pandas or in plain numpy."""
import csv
import os
import subprocess
import sys

import pytest

import chutesim


@pytest.fixture(scope="module")
def campaign(cli, scenes, tmp_path_factory):
    out = tmp_path_factory.mktemp("mc") / "camp"
    subprocess.run([cli, "mc", os.path.join(scenes, "campaigns", "drogue_failure.xml"), "--cases", "3",
                    "--strategies", "baseline,predictor", "--threads", "1", "--out", str(out)],
                   check=True, capture_output=True, timeout=900)
    return out


def test_read_campaign_without_pandas(campaign, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas fails
    c = chutesim.read_campaign(campaign)
    with open(campaign / "cases.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert isinstance(c.cases, dict)
    assert len(c.cases["case"]) == len(rows) == 6
    assert list(c.cases["strategy"]) == [r["strategy"] for r in rows]
    assert list(c.cases["min_alpha_total_deg"]) == [float(r["min_alpha_total_deg"]) for r in rows]
    assert c.summary and c.manifest["cases"] == 3


def test_read_campaign_with_pandas(campaign):
    pandas = pytest.importorskip("pandas")
    c = chutesim.read_campaign(campaign)
    assert isinstance(c.cases, pandas.DataFrame)
    assert len(c.cases) == 6 and set(c.cases["strategy"]) == {"baseline", "predictor"}


def test_not_a_campaign(tmp_path):
    with pytest.raises(FileNotFoundError, match="cases.csv"):
        chutesim.read_campaign(tmp_path)
