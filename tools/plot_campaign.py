#!/usr/bin/env python3
"""Figures and report of a chutesim campaign folder; started by `chutesim plot DIR`.

Usage: plot_campaign.py DIR --case N

Reads DIR/cases.csv, DIR/summary.json, DIR/campaign.json and the time histories of case N that
`chutesim plot` flew into DIR/case_N/<strategy>/. Writes PNGs into DIR/plots/ and DIR/report.md; with
landing columns in cases.csv (splashdown scenes) also the landing dispersion and its table.
The figure numbers are those of the paper (../shared/reference/sdr-paper.md, section IV).
"""
import argparse
import csv
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")  # offscreen: no display on a compute node
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.stats import gaussian_kde  # noqa: E402

COLOURS = {"time": "#7f7f7f", "baseline": "#d62728", "modified": "#ff7f0e", "predictor": "#1f77b4",
           "robust": "#9467bd", "oracle": "#2ca02c"}
DPI = 110


def colour(strategy):
    return COLOURS.get(strategy, "#9467bd")


class Rows(list):
    """The data rows of a CSV file, with the file's path and each row's line number."""

    def __init__(self, path, rows, lines):
        super().__init__(rows)
        self.path, self.lines = path, lines


def read_csv(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        rows, lines = [], []
        for row in reader:
            rows.append(row)
            lines.append(reader.line_num)
    if not rows:
        sys.exit(f"plot: {path} is empty")
    return rows[0], Rows(path, rows[1:], lines[1:])


# A number as chutesim writes it (std::to_chars): what C++ std::from_chars reads back, and nothing
# Python's float() would also take ("1_000", " 1", "infinity"). An empty cell (a value not computed
# yet) and nan are NaN. Anything else stops the script at its file, line and column (issue 13).
NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|-?inf|nan")


def number(text, path, line, row, k):
    if text == "":
        return math.nan
    if not NUMBER.fullmatch(text):
        column = sum(len(field) + 1 for field in row[:k]) + 1  # exact for unquoted fields, as these are
        sys.exit(f"plot: {path}:{line}:{column}: {text[:60]!r} is not a number")
    return float(text)


def load_json(path):
    """A JSON file chutesim wrote, parsed strictly (no NaN or Infinity), or a message at its place."""
    def refuse(name):
        raise ValueError(f"{name} is not JSON")
    try:
        with open(path) as f:
            return json.load(f, parse_constant=refuse)
    except json.JSONDecodeError as e:
        sys.exit(f"plot: {path}:{e.lineno}:{e.colno}: not valid JSON: {e.msg}")
    except (OSError, ValueError) as e:
        sys.exit(f"plot: {path}: {e}")


def campaign_rows(folder):
    """Per strategy, the completed rows as dicts; and the dispersed input columns."""
    header, body = read_csv(os.path.join(folder, "cases.csv"))
    first_result = header.index("outcome")
    inputs = header[3:first_result]  # case, strategy, seed_key, then one column per dispersion
    by_strategy = {}
    for row, line in zip(body, body.lines):
        if len(row) != len(header):
            continue  # a torn last line of an interrupted campaign
        r = dict(zip(header, row))
        r[PLACE] = (body.path, line, row, header)
        if r["outcome"] != "completed":
            continue
        by_strategy.setdefault(known_strategy(r["strategy"], "cases.csv"), []).append(r)
    return by_strategy, inputs


# The strategy names chutesim flies (src/sdr/strategy_names.h). A name read from a campaign folder
# becomes part of file names, so anything else is refused (issue 13: a name such as ../x wrote
# outside the folder).
KNOWN_STRATEGIES = ("time", "baseline", "modified", "predictor", "robust", "oracle")


def known_strategy(name, where):
    if name not in KNOWN_STRATEGIES:
        sys.exit(f"plot: {where}: unknown strategy {name[:60]!r}")
    return name


PLACE = object()  # the key under which a row dict keeps (path, line, fields, header)


def column(rows, name):
    values = []
    for r in rows:
        path, line, row, header = r[PLACE]
        values.append(number(r[name], path, line, row, header.index(name)))
    return np.array(values)


def save(fig, folder, name):
    path = os.path.join(folder, "plots", name)
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return os.path.join("plots", name)


def min_aoa_figure(by_strategy, folder, title):
    """Figures 16 and 18: histogram and density of the minimum total AoA per strategy."""
    fig, (hist, dens) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    bins = np.arange(0, 182, 4)
    grid = np.linspace(0, 180, 361)
    for s, rows in by_strategy.items():
        x = column(rows, "min_alpha_total_deg")
        x = x[np.isfinite(x)]
        below = int(np.sum(x < 90))
        label = f"{s} ({below} of {len(x)} below 90 deg)"
        hist.hist(x, bins=bins, histtype="step", linewidth=1.6, color=colour(s), label=label)
        if len(x) > 2 and np.std(x) > 0:
            dens.plot(grid, gaussian_kde(x)(grid), color=colour(s), linewidth=1.8, label=s)
    for ax in (hist, dens):
        ax.axvline(90, color="k", linestyle="--", linewidth=1)
        ax.grid(alpha=0.3)
    hist.set_ylabel("cases")
    hist.set_yscale("log")
    hist.legend(loc="upper left", fontsize=8)
    hist.set_title(title)
    dens.set_xlabel("minimum total angle of attack, release to main inflation (deg)")
    dens.set_ylabel("density (Gaussian KDE)")
    dens.set_xlim(0, 180)
    dens.text(88, dens.get_ylim()[1] * 0.9, "apex forward  ", ha="right", fontsize=8)
    return save(fig, folder, "min_total_aoa.png")


def bag_attitude_figure(by_strategy, folder):
    """Figure 17: angle of attack against sideslip at main bag extraction."""
    n = len(by_strategy)
    fig, axes = plt.subplots(1, n, figsize=(3.6 * n, 3.8), sharex=True, sharey=True, squeeze=False)
    for ax, (s, rows) in zip(axes[0], by_strategy.items()):
        a = column(rows, "alpha_at_bag_extraction_deg")
        b = column(rows, "beta_at_bag_extraction_deg")
        ax.scatter(b, a, s=6, alpha=0.5, color=colour(s), edgecolors="none")
        ax.set_title(s)
        ax.set_xlabel("sideslip at bag extraction (deg)")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("angle of attack at bag extraction (deg)")
    return save(fig, folder, "bag_extraction_attitude.png")


# The unit a column name ends in (cases.csv: "initial.alpha_deg"), as an axis shows it.
COLUMN_UNITS = {"deg": "deg", "dps": "deg/s", "m": "m", "kg": "kg", "s": "s", "N": "N", "Pa": "Pa", "J": "J",
                "m2": "m$^2$", "m3": "m$^3$", "mps": "m/s", "mps2": "m/s$^2$", "kgm2": "kg m$^2$", "Npm": "N/m",
                "Nspm": "N s/m", "kgpm3": "kg/m$^3$", "kgpm": "kg/m", "K": "K", "Hz": "Hz"}


def split_unit(name):
    """("initial.alpha", "deg") for "initial.alpha_deg"; (name, "") for a column without a unit."""
    stem, _, unit = name.rpartition("_")
    return (stem, COLUMN_UNITS[unit]) if stem and unit in COLUMN_UNITS else (name, "")


def sensitivity_figure(by_strategy, inputs, folder, strategy):
    """Min total AoA against every dispersed input, for one strategy."""
    rows = by_strategy[strategy]
    y = column(rows, "min_alpha_total_deg")
    n = len(inputs)
    cols = min(4, n)
    lines = math.ceil(n / cols)
    fig, axes = plt.subplots(lines, cols, figsize=(3.4 * cols, 2.7 * lines), sharey=True, squeeze=False)
    for k, name in enumerate(inputs):
        ax = axes[k // cols][k % cols]
        x = column(rows, name)
        ax.scatter(x, y, s=4, alpha=0.4, color=colour(strategy), edgecolors="none")
        ok = np.isfinite(x) & np.isfinite(y)
        stem, unit = split_unit(name)
        if ok.sum() > 2 and np.std(x[ok]) > 0:
            r = np.corrcoef(x[ok], y[ok])[0, 1]
            ax.set_title(f"{stem}\nr = {r:+.2f}", fontsize=8)
        else:
            ax.set_title(stem, fontsize=8)
        ax.set_xlabel(unit if unit else "(no unit)", fontsize=7)
        ax.axhline(90, color="k", linestyle="--", linewidth=0.8)
        ax.tick_params(labelsize=7)
    for k in range(n, lines * cols):
        axes[k // cols][k % cols].axis("off")
    for line in axes:
        line[0].set_ylabel("min total AoA (deg)", fontsize=8)
    fig.suptitle(f"sensitivity of the minimum total AoA to the dispersed inputs ({strategy})")
    fig.tight_layout()
    return save(fig, folder, f"sensitivity_{strategy}.png")


def landing_dispersion_figure(by_strategy, summary, folder):
    """Landing points per strategy, with each strategy's mean and 3-sigma ellipse from summary.json."""
    from matplotlib.patches import Ellipse
    landing = {s["strategy"]: s["landing"] for s in summary["strategies"] if "landing" in s}
    fig, ax = plt.subplots(figsize=(7.5, 7.5))
    for s, rows in by_strategy.items():
        x, y = column(rows, "landing_x_m"), column(rows, "landing_y_m")
        ok = np.isfinite(x) & np.isfinite(y)
        stats = landing.get(s)
        label = f"{s}: {int(ok.sum())} landings"
        e = stats["ellipse_3sigma"] if stats else None
        if e and e["semi_major_m"] is not None:
            label += f", 3 sigma {e['semi_major_m']:.0f} x {e['semi_minor_m']:.0f} m"
        ax.scatter(x[ok], y[ok], s=12, alpha=0.5, color=colour(s), edgecolors="none", label=label)
        if stats is None or stats["mean_m"][0] is None:
            continue
        mx, my = stats["mean_m"]
        ax.plot(mx, my, "+", color=colour(s), markersize=14, markeredgewidth=2)
        if e["semi_major_m"] is not None:
            ax.add_patch(Ellipse((mx, my), 2 * e["semi_major_m"], 2 * e["semi_minor_m"], angle=e["orientation_deg"],
                                 fill=False, color=colour(s), linewidth=1.6))
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.set_xlabel("east of the run's start (m)")
    ax.set_ylabel("north of the run's start (m)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    ax.set_title("landing points; + mean, ellipse 3 sigma (summary.json)")
    return save(fig, folder, "landing_dispersion.png")


def file_tag(who):
    """The file-name prefix of a figure's subject: "case 12" -> "case_12"."""
    return who.replace(" ", "_")


def read_run(run_dir):
    """A run folder's timeseries.csv as arrays by column ("phase" as strings), with its summary.json."""
    path = os.path.join(run_dir, "timeseries.csv")
    header, body = read_csv(path)
    data = {}
    for i, name in enumerate(header):
        if name == "phase":
            data[name] = [row[i] for row in body]
        else:
            data[name] = np.array([number(row[i], path, line, row, i) for row, line in zip(body, body.lines)])
    data["summary"] = load_json(os.path.join(run_dir, "summary.json"))
    return data


def read_series(case_dir, strategy):
    """A strategy's run of the case flown by `chutesim plot`, or None when there is none."""
    run_dir = os.path.join(case_dir, strategy)
    return read_run(run_dir) if os.path.exists(os.path.join(run_dir, "timeseries.csv")) else None


def window(series):
    """Times of window open and release, from the case summary."""
    s = series["summary"]
    return s["window_open_time_s"], s["release_command_time_s"], s["release_time_s"]


def mark_window(ax, series):
    t_open, t_cmd, t_rel = window(series)
    if t_open >= 0:
        ax.axvline(t_open, color="k", linestyle=":", linewidth=1)
    if t_cmd >= 0:
        ax.axvline(t_cmd, color="k", linestyle="--", linewidth=1)


def span(series, before, after):
    """Indices from `before` s before window open to `after` s after the physical release."""
    t_open, _, t_rel = window(series)
    t = series["t_s"]
    lo = (t_open if t_open >= 0 else t[0]) - before
    hi = (t_rel if t_rel >= 0 else t[-1]) + after
    return (t >= lo) & (t <= hi)


def prediction_figure(series, folder, who, strategy, columns, scale, labels, ylabel, t_go_label, title):
    """A predicting strategy's value of a release now and of its best release, and the time to go."""
    keep = span(series, 2, 1)
    t = series["t_s"][keep]
    now = series[columns[0]][keep] / scale
    best = series[columns[1]][keep] / scale
    t_go = series["sdr_t_go_s"][keep]
    valid = np.isfinite(now) & np.isfinite(best) & (now >= 0)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax1.plot(t[valid], now[valid], color=colour(strategy), label=labels[0])
    ax1.plot(t[valid], best[valid], color="k", linestyle="--", label=labels[1])
    ax1.set_ylabel(ylabel)
    ax1.legend(fontsize=8)
    ax2.plot(t[valid], t_go[valid], color=colour(strategy))
    ax2.set_ylabel(t_go_label)
    ax2.set_xlabel("time (s)")
    for ax in (ax1, ax2):
        mark_window(ax, series)
        ax.grid(alpha=0.3)
    ax1.set_title(f"{who}: {title}", fontsize=10)
    ax2.set_title("dotted: window open; dashed: release command", fontsize=8)
    return save(fig, folder, f"{file_tag(who)}_{strategy}.png")


def predictor_figure(series, folder, who):
    """Figure 15: the predictor's energy now and predicted minimum, and the time to go."""
    return prediction_figure(series, folder, who, "predictor", ("sdr_energy_now_J", "sdr_energy_min_J"), 1e3,
                             ("energy of a release now", "predicted minimum in the window"),
                             "rotational energy metric, eq. 31 (kJ)", "time to go to the minimum (s)",
                             "numeric predictor (paper figure 15)")


def robust_figure(series, folder, who):
    """The robust strategy's scores (eq. 32 after each candidate release) and its time to go."""
    return prediction_figure(series, folder, who, "robust", ("sdr_score_now_deg", "sdr_score_best_deg"), 1.0,
                             ("after a release now", "after the best release left in the window"),
                             "predicted min total AoA, eq. 32 (deg)", "time to go to the best release (s)",
                             "robust strategy, the outcome of each reachable release")


def percentages_figure(baseline, modified, folder, who, summary_scene):
    """Figures 10 and 12: the RSS-rate percentage (baseline) and the pitch-rate percentage (modified)."""
    panels = [(s, d) for s, d in (("baseline", baseline), ("modified", modified)) if d is not None]
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 3.2 * len(panels)), squeeze=False)
    for ax, (s, d) in zip(axes[:, 0], panels):
        keep = span(d, 2, 1)
        t = d["t_s"][keep]
        rss = d["sdr_rss_pct"][keep]
        ax.plot(t[rss >= 0], rss[rss >= 0], color=colour(s), label="RSS rate, % of last peak")
        if s == "modified":
            pitch = d["sdr_pitch_pct"][keep]
            ok = pitch > -150
            ax.plot(t[ok], pitch[ok], color="k", linewidth=1, label="pitch rate, % of last peak")
            ax.axhspan(-summary_scene["pitch_band_pct"], summary_scene["pitch_band_pct"], color="k", alpha=0.07)
        ax.axhline(summary_scene["trigger_pct"], color=colour(s), linestyle="--", linewidth=1, label="trigger")
        mark_window(ax, d)
        ax.set_ylabel("percent")
        ax.set_title(f"{who}: {s} (paper figure {'10' if s == 'baseline' else '12'})", fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    axes[-1, 0].set_xlabel("time (s)")
    fig.tight_layout()
    return save(fig, folder, f"{file_tag(who)}_percentages.png")


def label_phase_planes(pitch, yaw):
    """The axes of a pitch (alpha, q) and a yaw (beta, r) phase plane."""
    pitch.set_xlabel("angle of attack (deg)")
    pitch.set_ylabel("pitch rate q (deg/s)")
    yaw.set_xlabel("sideslip (deg)")
    yaw.set_ylabel("yaw rate r (deg/s)")
    for ax in (pitch, yaw):
        ax.grid(alpha=0.3)
    pitch.legend(fontsize=8)


def phase_plane_figure(series_by_strategy, folder, who):
    """Figures 9 and 11: pitch and yaw phase planes under the drogues, with each strategy's release."""
    fig, (pitch, yaw) = plt.subplots(1, 2, figsize=(11, 4.6))
    any_series = next(iter(series_by_strategy.values()))
    ride = span(any_series, 8, 0) & (any_series["t_s"] <= window(any_series)[0] + 5.5)
    pitch.plot(any_series["alpha_deg"][ride], any_series["q_dps"][ride], color="0.6", linewidth=0.8,
               label="ride under the drogues")
    yaw.plot(any_series["beta_deg"][ride], any_series["r_dps"][ride], color="0.6", linewidth=0.8)
    for s, d in series_by_strategy.items():
        rel = d["summary"]["release_state"]
        pitch.plot(rel["alpha_deg"], rel["q_dps"], "o", color=colour(s), markersize=8, label=f"{s} release")
        yaw.plot(rel["beta_deg"], rel["r_dps"], "o", color=colour(s), markersize=8)
    label_phase_planes(pitch, yaw)
    fig.suptitle(f"{who}: phase planes from 8 s before the window to its close (paper figures 9 and 11)")
    return save(fig, folder, f"{file_tag(who)}_phase_planes.png")


def aoa_history_figure(series_by_strategy, folder, who):
    """Total AoA through release and free flight, one line per strategy."""
    fig, ax = plt.subplots(figsize=(8, 4))
    for s, d in series_by_strategy.items():
        keep = span(d, 3, 4)
        ax.plot(d["t_s"][keep], d["alpha_total_deg"][keep], color=colour(s),
                label=f"{s}: min {d['summary']['min_alpha_total_deg']:.1f} deg")
        ax.axvline(d["summary"]["release_time_s"], color=colour(s), linestyle="--", linewidth=0.8)
    ax.axhline(90, color="k", linewidth=0.8)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("total angle of attack (deg)")
    ax.set_title(f"{who}: total AoA (dashed: each strategy's physical release)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return save(fig, folder, f"{file_tag(who)}_total_aoa.png")


def ci(interval):
    return f"{interval[0]:.2f}-{interval[1]:.2f} %"


def fmt(value, digits=2):
    """A summary number, or a dash for JSON null (nothing to compute it from)."""
    return "-" if value is None else f"{value:.{digits}f}"


def summary_table(summary):
    lines = ["| strategy | N | failed | below 90 deg | 95 % interval (Clopper-Pearson) | p0.135 | p1 | p5 | p50 "
             "| alpha at bag (deg) | beta at bag (deg) |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for s in summary["strategies"]:
        p = s["min_alpha_total_percentiles_deg"]
        a, b = s["alpha_at_bag_extraction_deg"], s["beta_at_bag_extraction_deg"]
        lines.append(f"| {s['strategy']} | {s['n']} | {s['failed']} | {s['apex_forward_cases']} | {ci(s['apex_forward_ci95_pct'])} "
                     f"| {p['0.135']:.1f} | {p['1']:.1f} | {p['5']:.1f} | {p['50']:.1f} "
                     f"| {a['mean']:.1f} ± {a['std']:.1f} | {b['mean']:.1f} ± {b['std']:.1f} |")
    landing = [s for s in summary["strategies"] if "landing" in s]
    if landing:
        lines += ["", "Landing (cases that landed): vertical speed down and horizontal speed, percentiles; landing "
                  "point mean and 3-sigma ellipse (semi-axes, major axis from East toward North):", "",
                  "| strategy | landed | vertical p1 / p50 / p99 / max (m/s) | horizontal p50 / p99 / max (m/s) "
                  "| mean east, north (m) | 3-sigma ellipse (m) |", "|---|---|---|---|---|---|"]
        for s in landing:
            g = s["landing"]
            v, h, e = g["vertical_speed_mps"], g["horizontal_speed_mps"], g["ellipse_3sigma"]
            lines.append(f"| {s['strategy']} | {g['landed']} | {fmt(v['1'])} / {fmt(v['50'])} / {fmt(v['99'])} / "
                         f"{fmt(v['max'])} | {fmt(h['50'])} / {fmt(h['99'])} / {fmt(h['max'])} "
                         f"| {fmt(g['mean_m'][0], 0)}, {fmt(g['mean_m'][1], 0)} "
                         f"| {fmt(e['semi_major_m'], 0)} x {fmt(e['semi_minor_m'], 0)} at {fmt(e['orientation_deg'], 1)} deg |")
    lines += ["", "Paired exact McNemar tests (apex forward under one strategy and not the other):", "",
              "| a | b | only a | only b | p |", "|---|---|---|---|---|"]
    for m in summary["mcnemar"]:
        lines.append(f"| {m['a']} | {m['b']} | {m['only_a_apex_forward']} | {m['only_b_apex_forward']} "
                     f"| {m['p_exact']:.4g} |")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder")
    parser.add_argument("--case", type=int, required=True)
    args = parser.parse_args()
    folder, case = args.folder, args.case
    os.makedirs(os.path.join(folder, "plots"), exist_ok=True)
    manifest = load_json(os.path.join(folder, "campaign.json"))
    for s in manifest["strategies"]:
        known_strategy(s, "campaign.json")
    summary = load_json(os.path.join(folder, "summary.json"))
    by_strategy, inputs = campaign_rows(folder)
    if not by_strategy:
        sys.exit("plot: no completed case in cases.csv")
    title = f"{os.path.basename(manifest['scene'])}: {summary['cases']} cases"
    figures = [("Minimum total angle of attack (paper figures 16 and 18)", min_aoa_figure(by_strategy, folder, title)),
               ("Attitude at main bag extraction (paper figure 17)", bag_attitude_figure(by_strategy, folder))]
    if "landing_x_m" in next(iter(by_strategy.values()))[0]:
        figures.append(("Landing dispersion", landing_dispersion_figure(by_strategy, summary, folder)))
    if inputs:
        for s in by_strategy:
            figures.append((f"Sensitivity to the dispersed inputs: {s}", sensitivity_figure(by_strategy, inputs, folder, s)))

    case_dir = os.path.join(folder, f"case_{case}")
    series = {s: d for s in manifest["strategies"] if (d := read_series(case_dir, s)) is not None}
    case_figures = []
    if series:
        release = load_json(os.path.join(case_dir, "release_parameters.json"))
        who = f"case {case}"
        case_figures.append(("Total AoA through release", aoa_history_figure(series, folder, who)))
        case_figures.append(("Phase planes (paper figures 9 and 11)", phase_plane_figure(series, folder, who)))
        if "baseline" in series or "modified" in series:
            case_figures.append(("RSS-rate and pitch-rate percentages (paper figures 10 and 12)",
                                 percentages_figure(series.get("baseline"), series.get("modified"), folder, who,
                                                    release)))
        if "predictor" in series:
            case_figures.append(("Numeric predictor (paper figure 15)", predictor_figure(series["predictor"], folder, who)))
        if "robust" in series and "sdr_score_now_deg" in series["robust"]:
            case_figures.append(("Robust strategy: predicted outcomes", robust_figure(series["robust"], folder, who)))

    report = [f"# Campaign report: {os.path.basename(manifest['scene'])}", "",
              f"Scene `{manifest['scene']}`, seed {manifest['seed']}, {summary['cases']} cases, strategies "
              f"{', '.join(manifest['strategies'])}. Written by `chutesim plot`.", "", "## Summary", "",
              summary_table(summary), ""]
    for caption, path in figures:
        report += [f"## {caption}", "", f"![{caption}]({path})", ""]
    if case_figures:
        report += [f"## Case {case}", "",
                   "| strategy | release command (s) | release reason | min total AoA (deg) |", "|---|---|---|---|"]
        for s, d in series.items():
            sm = d["summary"]
            report.append(f"| {s} | {sm['release_command_time_s']:.3f} | {sm['release_reason']} "
                          f"| {sm['min_alpha_total_deg']:.1f} |")
        report.append("")
        for caption, path in case_figures:
            report += [f"### {caption}", "", f"![{caption}]({path})", ""]
    with open(os.path.join(folder, "report.md"), "w") as f:
        f.write("\n".join(report))
    print(f"plot: {len(figures) + len(case_figures)} figures in {os.path.join(folder, 'plots')}, "
          f"{os.path.join(folder, 'report.md')}")


if __name__ == "__main__":
    main()
