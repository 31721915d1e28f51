#!/usr/bin/env python3
"""Figures and report of one chutesim run folder; started by `chutesim plot RUN_DIR`.

Usage: plot_run.py RUN_DIR

Reads RUN_DIR/timeseries.csv, events.csv, summary.json and sdr_parameters.txt (the flight software's
trim and triggers) as `chutesim run` wrote them. Writes PNGs into RUN_DIR/plots/ and
RUN_DIR/report.md: altitude, speed, Mach and dynamic pressure; alpha, beta and total AoA with the
trim and the 90 deg line; the body rates; riser tensions and drag areas; the pitch and yaw phase
planes with the release; and the strategy's own view where it has one (the RSS-rate and pitch-rate
percentages against their triggers, the predictor's energy and time to go, the robust strategy's
predicted outcomes). Every time axis marks the run's events.
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_campaign as pc  # noqa: E402  (the campaign's figure helpers and readers)

plt = pc.plt
np = pc.np

# The events marked on time axes: the first of each kind, with a short label.
MARKED = [("mortar_fire", "mortar"), ("line_stretch", "line stretch"), ("window_open", "window open"),
          ("release_command", "release cmd"), ("release", "release"), ("bag_extraction", "bag extraction"),
          ("window_close", "window close"), ("landing", "landing")]


def read_events(run_dir):
    path = os.path.join(run_dir, "events.csv")
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_parameters(run_dir):
    """sdr_parameters.txt's scalars (vehicle.* and settings.*) as floats; {} when the run has none."""
    path = os.path.join(run_dir, "sdr_parameters.txt")
    out = {}
    if not os.path.exists(path):
        return out
    with open(path) as f:
        for line in f:
            key, _, rest = line.strip().partition(" ")
            if key.startswith(("vehicle.", "settings.")) and rest and " " not in rest:
                try:
                    out[key] = float(rest)
                except ValueError:
                    sys.exit(f"plot: {path}: {key}: {rest!r} is not a number")
    return out


def mark_events(ax, events, label=False):
    """Vertical lines at the first event of each marked kind; with `label`, their names along the
    top, events closer than 2 % of the time axis sharing one label. Returns the labels, for
    stack_labels once the layout is final."""
    first = {}
    for e in events:
        for name, text in MARKED:
            if e["event"] == name and name not in first:
                first[name] = (float(e["t_s"]), text)
    marks = sorted(first.items(), key=lambda item: item[1][0])
    for name, (t, _) in marks:
        ax.axvline(t, color="k", linestyle="--" if name.startswith("release") else ":", linewidth=0.8, alpha=0.7)
    if not label or not marks:
        return []
    lo, hi = ax.get_xlim()
    near = 0.02 * (hi - lo)
    groups = []
    for _, (t, text) in marks:
        if groups and t - groups[-1][0] < near:
            groups[-1][1].append(text)
        else:
            groups.append((t, [text]))
    return [ax.text(t, 1.02, ", ".join(texts), transform=ax.get_xaxis_transform(), fontsize=7, ha="left",
                    va="bottom", bbox=dict(boxstyle="round,pad=0.15", facecolor="white", edgecolor="none", alpha=0.8))
            for t, texts in groups]


def stack_labels(ax, labels):
    """The event labels level along the top of the axes, each in the first row where it overlaps no
    label before it (rows upward), and right-aligned on its line where it would run off the axes.
    (Rotated at 45 deg they took a third of the figure's height.)"""
    if not labels:
        return
    renderer = ax.figure.canvas.get_renderer()
    right = ax.get_window_extent(renderer).x1
    rows = []  # per row, the boxes placed in it
    for text in labels:
        if text.get_window_extent(renderer).x1 > right:
            text.set_ha("right")
        box = text.get_window_extent(renderer)
        row = next((k for k, boxes in enumerate(rows) if not any(box.overlaps(b) for b in boxes)), len(rows))
        if row == len(rows):
            rows.append([])
        height = box.height / ax.get_window_extent(renderer).height
        text.set_y(1.02 + row * 1.15 * height)
        rows[row].append(text.get_window_extent(renderer))


def time_panels(series, events, panels, title, folder, name, who):
    """Stacked panels against time: each a list of (column, label) with its y label."""
    t = series["t_s"]
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 2.3 * len(panels) + 0.8), sharex=True, squeeze=False)
    labels = []
    for k, (ax, (ylabel, lines, extra)) in enumerate(zip(axes[:, 0], panels)):
        for column, label, scale in lines:
            if column in series:
                ax.plot(t, series[column] / scale, linewidth=1, label=label)
        if extra:
            extra(ax)
        ax.set_ylabel(ylabel, fontsize=8)
        ax.grid(alpha=0.3)
        if len(lines) > 4:  # many curves: the legend beside the panel, off the data
            ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
        elif len(lines) > 1 or extra:
            ax.legend(fontsize=7, loc="best")
        labels += mark_events(ax, events, label=k == 0)
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle(f"{who}: {title}", fontsize=10)
    fig.tight_layout()
    stack_labels(axes[0, 0], labels)
    fig.tight_layout()
    return pc.save(fig, folder, name)


def flight_figure(series, events, folder, who):
    return time_panels(series, events, [
        ("altitude (m)", [("alt_m", "altitude", 1.0)], None),
        ("airspeed (m/s)", [("speed_mps", "airspeed", 1.0)], None),
        ("Mach", [("mach", "Mach", 1.0)], None),
        ("dynamic pressure (Pa)", [("qbar_Pa", "q", 1.0)], None),
    ], "altitude, speed, Mach and dynamic pressure", folder, "flight.png", who)


def attitude_figure(series, events, parameters, folder, who):
    trim = parameters.get("vehicle.alpha_trim_rad")

    def trim_line(ax):
        if trim is not None:
            ax.axhline(math.degrees(trim), color="g", linestyle="--", linewidth=0.8, label="trim alpha")

    def ninety(ax):
        ax.axhline(90, color="r", linestyle="-", linewidth=0.8, label="90 deg: apex forward below")
        if trim is not None:
            # The total AoA of the trim attitude (beta = 0): 180 deg less its distance from heat shield forward.
            ax.axhline(180 - abs(180 - math.degrees(trim)), color="g", linestyle="--", linewidth=0.8, label="trim")

    return time_panels(series, events, [
        ("alpha (deg)", [("alpha_deg", "alpha", 1.0)], trim_line),
        ("beta (deg)", [("beta_deg", "beta", 1.0)], None),
        ("total AoA (deg)", [("alpha_total_deg", "total AoA", 1.0)], ninety),
    ], "angles of attack (180 deg: heat shield forward)", folder, "attitude.png", who)


def rates_figure(series, events, folder, who):
    return time_panels(series, events, [
        ("p (deg/s)", [("p_dps", "roll rate p", 1.0)], None),
        ("q (deg/s)", [("q_dps", "pitch rate q", 1.0)], None),
        ("r (deg/s)", [("r_dps", "yaw rate r", 1.0)], None),
    ], "body rates", folder, "rates.png", who)


def risers_figure(series, events, folder, who):
    tensions = [(c, c[2:-2], 1e3) for c in series if c.startswith("T_") and c.endswith("_N")]
    areas = [(c, c[4:-3], 1.0) for c in series if c.startswith("CdS_") and c.endswith("_m2")]
    def log_area(ax):
        # Drogues of tens of m^2 beside mains of hundreds: a log axis shows both (zero, not out yet, is left off).
        ax.set_yscale("log")
        ax.set_ylim(bottom=0.5)

    return time_panels(series, events, [
        ("riser tension (kN)", tensions, None),
        ("drag area CdS (m$^2$), log scale", areas, log_area),
    ], "riser tensions and canopy drag areas", folder, "risers.png", who)


def phase_figure(series, folder, who):
    """Pitch and yaw phase planes over the whole run, the release state marked."""
    summary = series["summary"]
    t = series["t_s"]
    release = summary.get("release_time_s", -1)
    before = t < release if release >= 0 else np.ones_like(t, dtype=bool)
    fig, (pitch, yaw) = plt.subplots(1, 2, figsize=(11, 4.6))
    pitch.plot(series["alpha_deg"][before], series["q_dps"][before], color="0.6", linewidth=0.8, label="before release")
    yaw.plot(series["beta_deg"][before], series["r_dps"][before], color="0.6", linewidth=0.8)
    strategy = summary.get("strategy", "")
    if release >= 0:
        after = ~before
        pitch.plot(series["alpha_deg"][after], series["q_dps"][after], color=pc.colour(strategy), linewidth=0.8,
                   label="after release")
        yaw.plot(series["beta_deg"][after], series["r_dps"][after], color=pc.colour(strategy), linewidth=0.8)
        state = summary.get("release_state")
        if state:
            pitch.plot(state["alpha_deg"], state["q_dps"], "o", color="k", markersize=7, label=f"{strategy} release")
            yaw.plot(state["beta_deg"], state["r_dps"], "o", color="k", markersize=7)
    pc.label_phase_planes(pitch, yaw)
    fig.suptitle(f"{who}: pitch and yaw phase planes (paper figures 9 and 11)")
    return pc.save(fig, folder, "phase_planes.png")


def fmt(value, digits=1):
    return "-" if value is None or (isinstance(value, float) and not math.isfinite(value)) else f"{value:.{digits}f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder")
    args = parser.parse_args()
    folder = args.folder
    series = pc.read_run(folder)
    summary = series["summary"]
    strategy = summary.get("strategy", "")
    if strategy:
        pc.known_strategy(strategy, "summary.json")
    events = read_events(folder)
    parameters = read_parameters(folder)
    os.makedirs(os.path.join(folder, "plots"), exist_ok=True)
    who = f"{os.path.basename(os.path.normpath(folder))} ({strategy})" if strategy else os.path.basename(folder)
    figures = [("Altitude, speed, Mach and dynamic pressure", flight_figure(series, events, folder, who)),
               ("Alpha, beta and total angle of attack", attitude_figure(series, events, parameters, folder, who)),
               ("Body rates", rates_figure(series, events, folder, who)),
               ("Riser tensions and drag areas", risers_figure(series, events, folder, who)),
               ("Phase planes", phase_figure(series, folder, who))]
    # The strategy's own view of its frames (the recorder fills these columns for it).
    thresholds = {"trigger_pct": parameters.get("settings.trigger_pct", 35.0),
                  "pitch_band_pct": parameters.get("settings.pitch_band_pct", 50.0)}
    if summary.get("window_open_time_s", -1) >= 0:
        if strategy == "baseline":
            figures.append(("RSS-rate percentage (paper figure 10)",
                            pc.percentages_figure(series, None, folder, "run", thresholds)))
        elif strategy == "modified":
            figures.append(("RSS-rate and pitch-rate percentages (paper figure 12)",
                            pc.percentages_figure(None, series, folder, "run", thresholds)))
        elif strategy == "predictor":
            figures.append(("Numeric predictor: energy and time to go (paper figure 15)",
                            pc.predictor_figure(series, folder, "run")))
        elif strategy == "robust" and "sdr_score_now_deg" in series:
            figures.append(("Robust strategy: predicted outcomes and time to go", pc.robust_figure(series, folder, "run")))

    rows = [("strategy", strategy or "-"), ("outcome", summary.get("outcome", "-")),
            ("window open (s)", fmt(summary.get("window_open_time_s"), 3)),
            ("release command (s)", fmt(summary.get("release_command_time_s"), 3)),
            ("release reason", summary.get("release_reason") or "-"),
            ("min total AoA (deg)", fmt(summary.get("min_alpha_total_deg"))),
            ("apex forward", "yes" if summary.get("apex_forward") else "no"),
            ("alpha, beta at bag extraction (deg)",
             f"{fmt(summary.get('alpha_at_bag_extraction_deg'))}, {fmt(summary.get('beta_at_bag_extraction_deg'))}"),
            ("peak riser tension (kN)", ", ".join(f"{name} {value / 1e3:.1f}" for name, value in
                                                 (summary.get("peak_riser_tension_N") or {}).items()) or "-")]
    if summary.get("riser_contact") is not None:
        rows.append(("riser contact", "yes: " + ", ".join(summary.get("contact_zones") or []) if summary["riser_contact"]
                     else "no"))
    if summary.get("landing_time_s") is not None:
        rows.append(("landing time (s)", fmt(summary["landing_time_s"], 2)))
        rows.append(("landing speed, vertical and horizontal (m/s)",
                     f"{fmt(summary.get('landing_vertical_speed_mps'), 2)}, {fmt(summary.get('landing_horizontal_speed_mps'), 2)}"))
    report = [f"# Run report: {os.path.basename(os.path.normpath(folder))}", "",
              f"Scene `{summary.get('scene', '?')}`, seed {summary.get('seed', '?')}. Written by `chutesim plot`.", "",
              "| | |", "|---|---|"] + [f"| {k} | {v} |" for k, v in rows] + [""]
    report += ["Events (dotted lines on every time axis; dashed: release command and release):", ""]
    report += [f"- {float(e['t_s']):.3f} s: {e['event']}" + (f" {e['subject']}" if e["subject"] else "") +
               (f" ({e['detail']})" if e["detail"] else "") for e in events] + [""]
    for caption, path in figures:
        report += [f"## {caption}", "", f"![{caption}]({path})", ""]
    with open(os.path.join(folder, "report.md"), "w") as f:
        f.write("\n".join(report))
    print(f"plot: {len(figures)} figures in {os.path.join(folder, 'plots')}, {os.path.join(folder, 'report.md')}")


if __name__ == "__main__":
    main()
