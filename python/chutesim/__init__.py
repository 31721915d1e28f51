"""chutesim from Python: fly a scene in process, read a campaign, step the drogue release.

    import chutesim
    r = chutesim.run(chutesim.scene("drogue_failure.xml"), strategy="predictor")
    r.timeseries["alpha_total_deg"]     # numpy arrays, one per column of timeseries.csv
    r.events[0]["event"]               # the rows of events.csv, as dicts
    r.summary["min_alpha_total_deg"]   # summary.json, as a dict

    c = chutesim.read_campaign("out/mc")  # cases.csv (a pandas DataFrame when pandas is there) and summary.json

    s = chutesim.Strategy.from_run("out/run")   # the run's flight software, from its sdr_parameters.txt
    d = s.step(chutesim.NavState(t_s=60.0, alpha_rad=2.6, q_radps=0.1, qbar_Pa=2300, vinf_mps=65,
                                 window_open=True, time_to_close_s=5))
    d["release"], d["t_go_s"]

The results are those of the command line, bit for bit: the same code flies them.
"""
import csv
import json
import os
from dataclasses import dataclass, field

import numpy as np

from ._chutesim import _NavState, __version__
from ._chutesim import Strategy as _NativeStrategy
from ._chutesim import _run, _sdr_parameters

__all__ = ["run", "Run", "read_campaign", "Campaign", "Strategy", "NavState", "scene", "data_dir", "__version__"]


class NavState(_NavState):
    """One flight-software frame, the navigated state in SI units and radians: t_s, altitude_m,
    alpha_rad ([0, 2 pi), 180 deg = heat shield forward), beta_rad, p_radps, q_radps, r_radps,
    qbar_Pa, vinf_mps, and the window's window_open, time_since_open_s, time_to_close_s. Every field
    not given is 0 (False)."""

    def __init__(self, **fields):
        super().__init__()
        for name, value in fields.items():
            if name.startswith("_") or not hasattr(self, name):
                raise TypeError(f"NavState has no field {name!r}")
            setattr(self, name, value)


def data_dir():
    """The folder of the shipped scenes, assets and tools: CHUTESIM_DATA_DIR when set, else
    share/chutesim of the prefix this package is installed in (or of the build tree)."""
    env = os.environ.get("CHUTESIM_DATA_DIR")
    if env:
        return env
    here = os.path.dirname(os.path.abspath(__file__))
    # Installed: PREFIX/lib/pythonX.Y/site-packages/chutesim; in the build tree: BUILD/python/chutesim.
    for up in (("..", "..", "..", ".."), ("..", "..")):
        candidate = os.path.normpath(os.path.join(here, *up, "share", "chutesim"))
        if os.path.isdir(os.path.join(candidate, "scenes")):
            return candidate
    raise FileNotFoundError("chutesim: no data folder beside " + here + "; set CHUTESIM_DATA_DIR")


def scene(name):
    """The path of a shipped scene, e.g. scene("nominal.xml") or scene("campaigns/gps_loss.xml")."""
    return os.path.join(data_dir(), "scenes", name)


@dataclass
class Run:
    """One flown case: the time series (column name -> numpy array, the names and units of
    timeseries.csv; "phase" holds strings), the events (dicts with events.csv's keys), the summary
    (summary.json's dict) and the flight software's plain parameters (sdr_parameters.txt's text)."""
    timeseries: dict
    events: list
    summary: dict
    sdr_parameters: str = field(repr=False)
    outcome: str = "completed"
    diagnostic: str = ""


def run(scene, strategy=None, seed=1, case=None):
    """Flies SCENE as `chutesim run SCENE [--strategy S] [--seed N] [--case N]` does.

    A scene error raises ValueError with the command line's one-line message (file, line,
    element). A case that fails numerically is returned with outcome "numeric_fault" and its
    diagnostic, as the command line reports it."""
    native = _run(os.fspath(scene), strategy, seed, case)
    columns = native["columns"]
    series = {}
    for name in native["names"]:
        series[name] = columns[name]
        if name == "t_s":
            series["phase"] = np.array(native["phase"], dtype=object)
    return Run(timeseries=series, events=list(native["events"]), summary=json.loads(native["summary_json"]),
               sdr_parameters=native["sdr_parameters"], outcome=native["outcome"], diagnostic=native["diagnostic"])


@dataclass
class Campaign:
    """A campaign folder: cases (a pandas DataFrame when pandas is installed, else a dict of numpy
    arrays, numbers as float and the rest as str), its summary.json and campaign.json."""
    cases: object
    summary: dict
    manifest: dict


def _read_cases(path):
    try:
        import pandas
    except ImportError:
        pandas = None
    if pandas is not None:
        return pandas.read_csv(path)
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    out = {}
    for i, name in enumerate(header):
        cells = [r[i] if i < len(r) else "" for r in body]
        try:
            out[name] = np.array([float(c) if c != "" else np.nan for c in cells])
        except ValueError:
            out[name] = np.array(cells, dtype=object)
    return out


def read_campaign(folder):
    """Loads a campaign folder written by `chutesim mc` (or merged by `chutesim merge`)."""
    folder = os.fspath(folder)
    cases = os.path.join(folder, "cases.csv")
    if not os.path.isfile(cases):
        raise FileNotFoundError(cases + ": no such file (not a campaign folder?)")

    def optional_json(name):
        path = os.path.join(folder, name)
        if not os.path.isfile(path):
            return {}
        with open(path) as f:
            return json.load(f)

    return Campaign(cases=_read_cases(cases), summary=optional_json("summary.json"),
                    manifest=optional_json("campaign.json"))


def _read_sdr_parameters(text, origin):
    """sdr_parameters.txt (src/sim/flight_software_file.h) into the strategy name, the vehicle and
    the settings dicts of Strategy()."""
    strategy, vehicle, settings = None, {}, {}
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i].strip()
        i += 1
        if not line or line.startswith("#"):
            continue
        key, _, rest = line.partition(" ")
        if key == "strategy":
            strategy = rest.strip()
        elif key == "table":
            name, count = rest.split()
            rows = [lines[i + k].split() for k in range(int(count))]
            i += int(count)
            vehicle[name.split(".", 1)[1]] = ([float(r[0]) for r in rows], [float(r[1]) for r in rows])
        elif key == "vehicle.drogue_attach_arm_m":
            vehicle["drogue_attach_arm_m"] = [float(x) for x in rest.split()]
        elif key.startswith("vehicle."):
            vehicle[key[len("vehicle."):]] = float(rest)
        elif key.startswith("settings."):
            value = float(rest)
            settings[key[len("settings."):]] = int(value) if value.is_integer() and key.endswith(
                ("_steps", "_candidates", "_increasing")) else value
        else:
            raise ValueError(f"{origin}:{i}: unknown name {key!r}")
    return strategy, vehicle, settings


class Strategy(_NativeStrategy):
    """A release strategy of the flight software (time, baseline, modified, predictor, robust),
    stepped frame by frame: step(NavState) returns the frame's decision as a dict (release, reason,
    events, and the telemetry: rss_pct, pitch_pct, t_go_s, energy_now_J, energy_min_J, score_now_deg,
    score_best_deg, None when the frame did not compute them).

    Strategy(name, vehicle, settings) takes the plain parameters of chutesim/sdr.h as dicts with the
    C fields' names (tables as (x_rad, y) pairs); from_run and from_scene build them for you."""

    @staticmethod
    def from_run(folder, strategy=None):
        """The flight software of a recorded run (its sdr_parameters.txt); the run's own strategy
        unless another is named."""
        path = os.path.join(os.fspath(folder), "sdr_parameters.txt")
        with open(path) as f:
            recorded, vehicle, settings = _read_sdr_parameters(f.read(), path)
        return Strategy(strategy or recorded, vehicle, settings)

    @staticmethod
    def from_scene(scene, strategy=None, seed=1, case=None):
        """The flight software a run of SCENE would fly (the scene's strategy unless another is
        named; the dispersed vehicle of a campaign's case with case=N)."""
        text = _sdr_parameters(os.fspath(scene), strategy, seed, case)
        recorded, vehicle, settings = _read_sdr_parameters(text, os.fspath(scene))
        return Strategy(recorded, vehicle, settings)
