"""Stepping the flight software from Python: NavState in, the decision out; a recorded run replayed
frame by frame commands release on the frame the simulation did, with the telemetry it recorded."""
import csv
import math
import os
import subprocess

import pytest

import chutesim

DEG = 180.0 / 3.14159265358979323846  # the recorder's rad -> deg factor (chutesim/math_constants.h)


def frames(run_dir):
    """One NavState per flight-software frame of a run's timeseries.csv, with its row."""
    with open(os.path.join(run_dir, "timeseries.csv"), newline="") as f:
        last = None
        for row in csv.DictReader(f):
            if row["nav_t_s"] == "" or row["nav_t_s"] == last:
                continue
            last = row["nav_t_s"]
            yield chutesim.NavState(
                t_s=float(row["nav_t_s"]), altitude_m=float(row["nav_alt_m"]),
                alpha_rad=float(row["nav_alpha_deg"]) / DEG, beta_rad=float(row["nav_beta_deg"]) / DEG,
                p_radps=float(row["nav_p_dps"]) / DEG, q_radps=float(row["nav_q_dps"]) / DEG,
                r_radps=float(row["nav_r_dps"]) / DEG, qbar_Pa=float(row["nav_qbar_Pa"]),
                vinf_mps=float(row["nav_speed_mps"]), window_open=row["nav_window_open"] == "1",
                time_since_open_s=float(row["nav_window_elapsed_s"]),
                time_to_close_s=float(row["nav_window_left_s"])), row


@pytest.mark.parametrize("strategy", ["baseline", "modified", "predictor", "robust"])
def test_a_recorded_run_replays_to_its_release(cli, scenes, tmp_path, strategy):
    out = tmp_path / strategy
    subprocess.run([cli, "run", os.path.join(scenes, "drogue_failure.xml"), "--strategy", strategy, "--out", str(out)],
                   check=True, capture_output=True, timeout=600)
    with open(out / "events.csv", newline="") as f:
        command = next(e for e in csv.DictReader(f) if e["event"] == "release_command")
    s = chutesim.Strategy.from_run(out)
    assert s.name == strategy
    released = None
    for nav, row in frames(out):
        d = s.step(nav)
        # The telemetry the run recorded for the frame (the first row after it).
        if strategy == "predictor" and d["t_go_s"] is not None and row["sdr_t_go_s"] != "":
            assert d["t_go_s"] == float(row["sdr_t_go_s"])
            # The CSV holds the navigated angles and rates in degrees: rad -> deg -> rad is not an
            # identity in floating point (at most an ulp), so an energy agrees to round-off only.
            assert d["energy_min_J"] == pytest.approx(float(row["sdr_energy_min_J"]), rel=1e-12)
        if d["release"] and nav.window_open:
            released = (nav.t_s, d["reason"])
            break
    assert released is not None
    assert released[0] == pytest.approx(float(command["t_s"]), abs=1e-9)
    assert command["detail"] == f"{strategy}: {released[1]}"
    # reset(): a new flight, the same answers.
    s.reset()
    again = next((nav.t_s for nav, _ in frames(out) if s.step(nav)["release"] and nav.window_open), None)
    assert again == released[0]


def test_a_strategy_from_plain_numbers():
    alpha = [math.radians(a) for a in range(0, 360, 5)]
    beta = [math.radians(b) for b in range(-90, 91, 5)]
    vehicle = {
        "reference_area_m2": 19.87, "reference_length_m": 5.03, "ixx_kgm2": 24000, "iyy_kgm2": 21000,
        "izz_kgm2": 20500, "drogue_drag_area_m2": 21.0, "drogue_attach_arm_m": [2.43, 0.0, -1.75],
        "cm_alpha": (alpha, [-0.111 * math.sin(a - math.radians(165)) for a in alpha]),
        "cn_beta": (beta, [-0.107 * math.sin(b) for b in beta]),
        "alpha_trim_rad": math.radians(165), "beta_trim_rad": 0.0, "cm_alpha_per_rad": -0.111, "cn_beta_per_rad": -0.107,
    }
    for name in ("time", "baseline", "modified", "predictor"):
        s = chutesim.Strategy(name, vehicle, {"trigger_pct": 30})
        d = s.step(chutesim.NavState(t_s=1.0, alpha_rad=math.radians(150), q_radps=0.2, qbar_Pa=2300, vinf_mps=65,
                                     window_open=True, time_since_open_s=0.5, time_to_close_s=4.5))
        assert set(d) >= {"release", "reason", "events", "t_go_s", "rss_pct"}
    assert chutesim.Strategy("time", vehicle).step(chutesim.NavState(window_open=True, qbar_Pa=1, vinf_mps=1))["release"]
    p = chutesim.Strategy("predictor", vehicle)
    d = p.step(chutesim.NavState(t_s=1.0, alpha_rad=math.radians(150), q_radps=0.2, qbar_Pa=2300, vinf_mps=65,
                                 window_open=True, time_to_close_s=4.5))
    assert d["t_go_s"] is not None and d["t_go_s"] >= 0 and d["energy_min_J"] <= d["energy_now_J"]
    # A NaN input is an event, never a release by itself.
    d = p.step(chutesim.NavState(t_s=1.025, alpha_rad=float("nan"), qbar_Pa=2300, vinf_mps=65, window_open=True,
                                 time_to_close_s=4.0))
    assert d["events"] & 1 and not d["release"]


def test_a_navstate_takes_its_fields_by_name():
    n = chutesim.NavState(t_s=2.0, q_radps=0.1, window_open=True)
    assert (n.t_s, n.q_radps, n.window_open, n.alpha_rad) == (2.0, 0.1, True, 0.0)
    with pytest.raises(TypeError, match="alpha_deg"):
        chutesim.NavState(alpha_deg=150)


def test_bad_parameters_name_their_field(scenes):
    s = chutesim.Strategy.from_scene(os.path.join(scenes, "drogue_failure.xml"), "predictor")
    assert s.name == "predictor"
    with pytest.raises(ValueError, match="settings.rate_hz"):
        chutesim.Strategy("baseline", {}, {"rate_hz": 0})
    with pytest.raises(KeyError, match="trigger"):
        chutesim.Strategy("baseline", {}, {"trigger": 30})
    with pytest.raises(KeyError, match="mass"):
        chutesim.Strategy("baseline", {"mass_kg": 9000})
    with pytest.raises(ValueError, match="vehicle.reference_area_m2"):
        chutesim.Strategy("predictor", {})
    with pytest.raises(ValueError, match="unknown strategy"):
        chutesim.Strategy.from_scene(os.path.join(scenes, "drogue_failure.xml"), "oracle")
