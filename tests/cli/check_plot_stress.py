#!/usr/bin/env python3
"""The stress-sweep figures end to end, run by ctest: tools/plot_stress.py on synthetic sweep folders
(a 2-D grid with contacts and failed points, the same grid without any contact, a 1-D grid, a 3-D grid,
a large 2-D grid), each figure checked to be a real PNG of some size, and malformed folders refused
with one `plot_stress: FILE:LINE: what` line.

Usage: check_plot_stress.py WORK_DIR
The script is found beside this file at ../../tools/plot_stress.py and run with Debian's
/usr/bin/python3 (CHUTESIM_PYTHON overrides), by an argument vector (never a shell string).
"""
import csv
import itertools
import json
import math
import os
import random
import shutil
import subprocess
import sys

work = os.path.abspath(sys.argv[1])
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "plot_stress.py")
python = os.environ.get("CHUTESIM_PYTHON", "/usr/bin/python3")
failures = []

RISERS = ["drogue 1", "drogue 2", "main 1", "main 2", "main 3"]
SURFACE = {"meridian_max_m": 6.4,
           "bands": [{"zone": "heat_shield", "from_m": 0.0, "to_m": 2.57},
                     {"zone": "backshell", "from_m": 2.57, "to_m": 5.4},
                     {"zone": "forward_bay_cover", "from_m": 5.4, "to_m": 6.0},
                     {"zone": "tunnel_hatch", "from_m": 6.0, "to_m": 6.4}],
           "features": [{"zone": "rcs_pitch", "azimuth_deg": 90.0, "meridian_m": 4.9, "half_width_deg": 4.0,
                         "half_height_m": 0.1},
                        {"zone": "rcs_pitch", "azimuth_deg": -90.0, "meridian_m": 4.9, "half_width_deg": 4.0,
                         "half_height_m": 0.1},
                        {"zone": "rcs_yaw", "azimuth_deg": 180.0, "meridian_m": 4.9, "half_width_deg": 4.0,
                         "half_height_m": 0.1},
                        {"zone": "attach_fittings", "azimuth_deg": -75.0, "meridian_m": 5.2, "half_width_deg": 3.0,
                         "half_height_m": 0.08}]}
CONTACT_HEADER = ["point", "case", "riser", "node", "zone", "t_start_s", "t_end_s", "x_m", "y_m", "z_m",
                  "azimuth_deg", "meridian_m", "peak_normal_N", "slide_m", "damage_J"]


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def number(v):
    """As the C++ writes a double: shortest round trip, whole numbers without a point."""
    if isinstance(v, str):
        return v
    if isinstance(v, int) or (math.isfinite(v) and v == int(v) and abs(v) < 1e15):
        return str(int(v))
    return repr(float(v))


def zone_at(meridian):
    for b in SURFACE["bands"]:
        if b["from_m"] <= meridian < b["to_m"]:
            return b["zone"]
    return SURFACE["bands"][-1]["zone"]


def synthetic_contacts(rng, point, case, severity):
    """Riser contacts of one case: none when calm, more and harder when the attitude is apex forward."""
    rows = []
    if severity <= 0.15 or rng.random() > severity + 0.2:
        return rows
    for k in range(rng.randint(1, 1 + int(6 * severity))):
        riser = rng.choice(RISERS[2:] if rng.random() < 0.75 else RISERS[:2])
        if rng.random() < 0.3:  # a line draped over the attach fittings
            azimuth, meridian, zone = rng.gauss(-75, 3), rng.gauss(5.2, 0.06), "attach_fittings"
        else:
            azimuth = rng.gauss(-60 if riser.startswith("main") else 120, 35)
            azimuth = (azimuth + 180) % 360 - 180
            meridian = min(6.38, max(3.0, rng.gauss(5.6 - 1.2 * (1 - severity), 0.5)))
            zone = zone_at(meridian)
        force = 200 + 30000 * severity ** 2 * rng.random()
        slide = 0.5 * rng.random() * severity
        damage = 0.0 if rng.random() < 0.15 else force * slide * rng.uniform(0.001, 0.05)
        t0 = 0.2 + rng.random()
        phi = math.radians(azimuth)
        r = 2.0 if meridian < 5.4 else 1.0
        rows.append([point, case, riser, rng.randint(0, 40), zone, round(t0, 4), round(t0 + rng.uniform(0.01, 0.4), 4),
                     round(2.5 + 0.15 * meridian, 4), round(r * math.cos(phi), 4), round(r * math.sin(phi), 4),
                     round(azimuth, 3), round(meridian, 4), round(force, 2), round(slide, 4), round(damage, 4)])
    return rows


def make_sweep(name, grid, cases=1, contacts=True, failed=(), partly_failed=(), seed=1, last_fastest=True):
    """A sweep folder as `chutesim stress` writes it. `failed` and `partly_failed` are point indices."""
    folder = os.path.join(work, name)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    with open(os.path.join(folder, "stress.json"), "w") as f:
        json.dump({"scene": "scenes/stress/apex_forward_main.xml", "event": "release",
                   "grid": [{"name": n, "values": v} for n, v in grid], "cases_per_point": cases,
                   "risers": RISERS, "surface": SURFACE}, f, indent=1)
    rng = random.Random(seed)
    names = [n for n, _ in grid]
    combos = list(itertools.product(*[v for _, v in grid]))
    if not last_fastest:  # the first parameter varying fastest: the folder's point order is the C++'s choice
        combos = [tuple(reversed(c)) for c in itertools.product(*[v for _, v in reversed(grid)])]
    grid_rows, contact_rows = [], []
    for point, values in enumerate(combos):
        p = dict(zip(names, values))
        alpha = p.get("alpha_deg", 120)
        rate = abs(p.get("q_dps", 0)) + 0.5 * abs(p.get("r_dps", 0))
        severity = max(0.0, min(1.0, (alpha - 100) / 80)) * (0.6 + rate / 75)
        n_failed = cases if point in failed else (1 if point in partly_failed else 0)
        rows = []
        for case in range(cases - n_failed):
            rows += synthetic_contacts(rng, point, case, severity) if contacts else []
        contact_rows += rows
        damage_by_case = {}
        for r in rows:
            damage_by_case[r[1]] = damage_by_case.get(r[1], 0.0) + r[14]
        all_failed = n_failed == cases
        grid_rows.append([point, *values, cases, n_failed, len({r[1] for r in rows}),
                          "nan" if all_failed else max([r[12] for r in rows], default=0),
                          "nan" if all_failed else max(damage_by_case.values(), default=0),
                          ";".join(sorted({r[4] for r in rows}))])
    with open(os.path.join(folder, "grid.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["point", *names, "cases", "failed_cases", "contact_cases", "peak_contact_force_N",
                    "riser_damage_J", "contact_zones"])
        w.writerows([[number(v) for v in row] for row in grid_rows])
    with open(os.path.join(folder, "contacts.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(CONTACT_HEADER)
        w.writerows([[number(v) for v in row] for row in contact_rows])
    return folder


def plot(folder):
    env = dict(os.environ, MPLCONFIGDIR=os.path.join(work, "mplconfig"))  # a writable matplotlib cache
    return subprocess.run([python, script, folder], capture_output=True, text=True, timeout=300, env=env)


def is_png(path):
    try:
        with open(path, "rb") as f:
            head = f.read(8)
        return head == b"\x89PNG\r\n\x1a\n" and os.path.getsize(path) > 10_000
    except OSError:
        return False


def contents(path):
    try:
        with open(path, "rb") as f:
            return f.read()
    except OSError:
        return None


def plots_ok(folder, label):
    r = plot(folder)
    err = r.stderr.strip()
    check(r.returncode == 0, f"{label}: exit 0" + (f" (exit {r.returncode}: {err[-300:]})" if r.returncode else ""))
    check(err == "", f"{label}: nothing on stderr" + (f": {err[:300]}" if err else ""))
    for name in ("contact_map.png", "damage_grid.png"):
        path = os.path.join(folder, "plots", name)
        check(is_png(path), f"{label}: {name} is a PNG over 10 kB"
              + (f" ({os.path.getsize(path)} bytes)" if os.path.exists(path) else " (missing)"))
    lines = r.stdout.split()
    check(all(os.path.exists(p) for p in lines) and len(lines) == 2, f"{label}: stdout is the two output paths")


def refused(folder, label, expect):
    r = plot(folder)
    message = r.stderr.strip()
    check(r.returncode != 0 and expect in message and message.startswith("plot_stress: ")
          and len(message.splitlines()) == 1,
          f"{label}: refused with one line naming {expect!r}: {message[:200]!r}")


def edit(folder, name, line, change):
    """Replaces line `line` (1-based) of folder/name with change(old line)."""
    path = os.path.join(folder, name)
    with open(path) as f:
        lines = f.read().split("\n")
    new = change(lines[line - 1])
    check(new != lines[line - 1], f"(set-up) {name} line {line} edited: {new!r}")
    lines[line - 1] = new
    with open(path, "w") as f:
        f.write("\n".join(lines))


def field(k, text):
    """A change of a CSV line that sets its k-th field to text."""
    return lambda s: ",".join(text if i == k else v for i, v in enumerate(s.split(",")))


def copy(folder, name):
    target = os.path.join(work, name)
    shutil.rmtree(target, ignore_errors=True)
    shutil.copytree(folder, target, ignore=shutil.ignore_patterns("plots"))
    return target


os.makedirs(work, exist_ok=True)
check(os.path.isfile(script), f"the script is at {os.path.normpath(script)}")
alpha = list(range(60, 181, 10))
q = list(range(-30, 31, 10))

two_d = make_sweep("grid_2d", [("alpha_deg", alpha), ("q_dps", q)], cases=2, failed={40}, partly_failed={75, 88})
plots_ok(two_d, "2-D grid with contacts and failed points")
calm = make_sweep("grid_2d_no_contact", [("alpha_deg", alpha), ("q_dps", q)], cases=2, contacts=False)
plots_ok(calm, "2-D grid without any contact")
with open(os.path.join(calm, "contacts.csv")) as f:
    check(len(f.read().strip().splitlines()) == 1, "the contact-free folder's contacts.csv has only its header")

for name in ("contact_map.png", "damage_grid.png"):
    a, b = contents(os.path.join(two_d, "plots", name)), contents(os.path.join(calm, "plots", name))
    check(a is not None and b is not None and a != b, f"{name} differs with and without contacts")

one_d = make_sweep("grid_1d", [("alpha_deg", alpha)], cases=3, failed={2}, partly_failed={9})
plots_ok(one_d, "1-D grid")
three_d = make_sweep("grid_3d", [("alpha_deg", [90, 120, 150, 180]), ("q_dps", [-20, 0, 20]), ("r_dps", [-10, 0, 10])],
                     cases=1, failed={5}, last_fastest=False)
plots_ok(three_d, "3-D grid (first parameter fastest)")
large = make_sweep("grid_large", [("alpha_deg", list(range(60, 181, 5))), ("q_dps", list(range(-40, 41, 4)))])
plots_ok(large, "25 x 21 grid (no cell text)")
single = make_sweep("grid_single_value", [("alpha_deg", [170]), ("q_dps", [-30, 0, 30])], cases=2)
plots_ok(single, "2-D grid with one value of the first parameter")

# Malformed folders: one line naming the file and, where there is one, the line.
bad = copy(calm, "bad_value")
edit(bad, "grid.csv", 3, field(3, "two"))  # cases
refused(bad, "a non-numeric value on line 3 of grid.csv", "grid.csv:3:")
bad = copy(calm, "bad_column")
edit(bad, "grid.csv", 1, lambda s: s.replace("riser_damage_J", "damage"))
refused(bad, "grid.csv without riser_damage_J", "grid.csv:1:")
bad = copy(calm, "bad_point_value")
edit(bad, "grid.csv", 4, field(1, "65"))  # alpha_deg between two grid values
refused(bad, "a grid.csv point that is not on the stress.json grid", "grid.csv:4:")
bad = copy(calm, "bad_missing_point")
edit(bad, "grid.csv", 6, lambda s: "")
refused(bad, "a grid.csv without one of the grid's points", "grid.csv: ")
bad = copy(two_d, "bad_contact")
edit(bad, "contacts.csv", 2, field(12, "x1e3"))  # peak_normal_N
refused(bad, "a non-numeric peak_normal_N on line 2 of contacts.csv", "contacts.csv:2:")
bad = copy(two_d, "bad_contact_point")
edit(bad, "contacts.csv", 2, field(0, "9999"))
refused(bad, "a contact at a point outside the grid", "contacts.csv:2:")
bad = copy(calm, "bad_no_contacts_file")
os.remove(os.path.join(bad, "contacts.csv"))
refused(bad, "a folder without contacts.csv", "contacts.csv: no such file")
bad = copy(calm, "bad_json")
with open(os.path.join(bad, "stress.json"), "a") as f:
    f.write("\n}")
refused(bad, "stress.json with trailing text", "stress.json:")
refused(os.path.join(work, "no_such_folder"), "a folder that does not exist", "no such folder")

# What the figures print, read from their artists (issue 17): the feature labels never overlap (two
# "attach fittings" side by side once printed as "attach fittingsch fittings"; they become one, and a
# label of another name in the way moves up), and a damage-grid cell prints the damage that colours
# it, with the peak contact force below it.
PROBE = r"""
import sys
sys.path.insert(0, sys.argv[1])
import numpy as np
import matplotlib.pyplot as plt
import plot_stress as ps
sweep = {"bands": [{"zone": "backshell", "from_m": 0.0, "to_m": 6.0}],
         "features": [{"zone": "attach_fittings", "azimuth_deg": a, "meridian_m": 5.2, "half_width_deg": 3.0,
                       "half_height_m": 0.08} for a in (-75.0, -105.0)]
                     + [{"zone": "rcs_pitch", "azimuth_deg": -90.0, "meridian_m": 5.1, "half_width_deg": 4.0,
                         "half_height_m": 0.1}]}
fig, ax = plt.subplots(figsize=(11.5, 6.6))
ax.set_xlim(-180, 180)
ax.set_ylim(0, 6.4)
right, labels = ps.draw_surface(ax, sweep, 6.4)
ps.place_labels(ax, labels)
texts = [t for t in ax.texts if t.get_text()]
r = fig.canvas.get_renderer()
boxes = [t.get_window_extent(r) for t in texts]
overlaps = sum(boxes[i].overlaps(boxes[j]) for i in range(len(boxes)) for j in range(i))
merged = [t for t in texts if t.get_text() == "attach fittings"]
print("labels", len(texts), "overlaps", overlaps, "attach_x", round(merged[0].get_position()[0], 3) if merged else None)
fig2, ax2 = plt.subplots()
xs, ys = np.array([0.0, 1.0]), np.array([0.0, 1.0])
damage = np.array([[92914.0, 0.0], [5890.0, np.nan]])
force = np.array([[235637.0, 86200.0], [82500.0, np.nan]])
no = np.zeros((2, 2), dtype=bool)
ps.heat_map(ax2, fig2, xs, ys, damage, force, no, no, "alpha_deg", "q_dps")
print("cells", "|".join(sorted(t.get_text() for t in ax2.texts if t.get_text())))
"""
tools = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools")
probe = subprocess.run([python, "-c", PROBE, tools], capture_output=True, text=True, timeout=300)
words = probe.stdout.split()
labels_ok = probe.returncode == 0 and "overlaps" in words and words[words.index("overlaps") + 1] == "0" \
    and words[words.index("labels") + 1] == "2" and words[words.index("attach_x") + 1] == "-90.0"
if not labels_ok:
    failures.append("feature labels")
    print("FAIL: feature labels: " + (probe.stdout + probe.stderr)[-600:])
else:
    print("ok: two attach fittings side by side become one label over both, the rcs pitch label in the way "
          "moves clear: " + probe.stdout.splitlines()[0])
cells = next((l for l in probe.stdout.splitlines() if l.startswith("cells ")), "")
want = "cells 0 J|236 kN|5.89 kJ|82.5 kN|86.2 kN|92.9 kJ|–"
if cells != want:
    failures.append("damage grid cells")
    print(f"FAIL: damage grid cells print {cells!r}, want {want!r}: {probe.stderr[-400:]}")
else:
    print("ok: a damage-grid cell prints its damage (what colours it) and the peak force below: " + cells)

if failures:
    print(f"{len(failures)} checks failed")
    sys.exit(1)
print("all checks passed")
