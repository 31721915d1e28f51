#!/usr/bin/env python3
"""`chutesim stress` end to end, run by ctest: a 2x2 sweep of the CDT-2-like scene (cut to 8 s) at
the drogue mortar, its files (stress.json, runs.csv, grid.csv, contacts.csv, the two figures), the
same results on 1 and 2 threads, a resume after a torn run, and bad options.

Usage: check_stress.py CHUTESIM_BINARY SOURCE_DIR WORK_DIR
Every program is started with an argument vector (never a shell string).
"""
import csv
import json
import os
import shutil
import subprocess
import sys

chutesim, source, work = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
# The work folder is this test's own: cleared first, since output folders are never reused silently.
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def run(*args):
    env = dict(os.environ, MPLCONFIGDIR=os.path.join(work, "mpl"))
    return subprocess.run([chutesim, *args], capture_output=True, text=True, timeout=900, env=env)


def fresh(name):
    path = os.path.join(work, name)
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def sorted_lines(path):
    with open(path) as f:
        lines = f.read().splitlines()
    return lines[0], sorted(lines[1:])


os.makedirs(work, exist_ok=True)
# The CDT-2-like scene, cut to 8 s: the drogue risers' wrap happens in the first 4 s.
scene = os.path.join(work, "cdt2_short.xml")
with open(scene, "w") as f:
    f.write('<?xml version="1.0"?>\n<scene title="CDT-2-like, 8 s">\n'
            f'  <include file="{os.path.join(source, "scenes", "stress", "cdt2_like.xml")}"/>\n'
            '  <sequence max_time="8 s"/>\n</scene>\n')
grid = ["--grid", "alpha_deg=140,180", "--grid", "q_dps=-300,0", "--event", "drogue_mortar"]

d2 = fresh("two_threads")
r = run("stress", scene, *grid, "--threads", "2", "--out", d2)
check(r.returncode == 0, "stress sweep on 2 threads: " + (r.stderr.strip()[-300:] or "exit 0"))
manifest = json.load(open(os.path.join(d2, "stress.json")))
check([a["name"] for a in manifest["grid"]] == ["alpha_deg", "q_dps"] and manifest["event"] == "drogue_mortar",
      "stress.json holds the grid and the event")
zones = [b["zone"] for b in manifest["surface"]["bands"]] + [f["zone"] for f in manifest["surface"]["features"]]
check({"heat_shield", "backshell", "forward_bay_cover", "tunnel_hatch", "rcs_pitch", "rcs_yaw",
       "attach_fittings"} <= set(zones), f"stress.json maps every zone of the capsule: {sorted(set(zones))}")
runs = rows(os.path.join(d2, "runs.csv"))
check(len(runs) == 4, f"runs.csv: one row per point and case ({len(runs)})")
g = rows(os.path.join(d2, "grid.csv"))
check([(row["alpha_deg"], row["q_dps"]) for row in g] == [("140", "-300"), ("180", "-300"), ("140", "0"), ("180", "0")],
      "grid.csv: the points in order, the first axis fastest")
tumbling = g[0]
check(tumbling["contact_cases"] == "1" and "heat_shield" in tumbling["contact_zones"] and
      float(tumbling["peak_contact_force_N"]) > 1e4,
      f"the tumbling point (140 deg, -300 deg/s) wraps the drogue risers on the heat shield: {tumbling}")
check(g[3]["contact_cases"] == "0" and float(g[3]["riser_damage_J"]) == 0.0,
      f"the upright point without rates has no contact: {g[3]}")
contacts = rows(os.path.join(d2, "contacts.csv"))
check(len(contacts) > 0 and all(c["zone"] in zones for c in contacts), f"contacts.csv: {len(contacts)} intervals on known zones")
check(all(c["riser"].startswith("drogue_") for c in contacts), "every contact is a drogue riser's")
check(all(float(c["t_end_s"]) >= float(c["t_start_s"]) and float(c["damage_J"]) >= 0 for c in contacts),
      "intervals end after they start; damage is not negative")
point0 = sum(float(c["damage_J"]) for c in contacts if c["point"] == "0" and c["case"] == "0")
check(abs(point0 - float(runs[[i for i, x in enumerate(runs) if x["point"] == "0"][0]]["riser_damage_J"])) <= 1e-6 * max(point0, 1),
      "the point's damage in runs.csv is the sum of its intervals'")
for png in ("contact_map.png", "damage_grid.png"):
    path = os.path.join(d2, "plots", png)
    ok = os.path.exists(path) and open(path, "rb").read(8) == b"\x89PNG\r\n\x1a\n" and os.path.getsize(path) > 10000
    check(ok, f"plots/{png} is a PNG over 10 kB")

# Deterministic: one thread gives the same rows (in another order).
d1 = fresh("one_thread")
r = run("stress", scene, *grid, "--threads", "1", "--out", d1, "--no-plots")
check(r.returncode == 0, "stress sweep on 1 thread")
for name in ("runs.csv", "contacts.csv", "grid.csv"):
    check(sorted_lines(os.path.join(d1, name)) == sorted_lines(os.path.join(d2, name)), f"{name}: 1 and 2 threads agree")

# Resume: a sweep torn after its first two runs (and half a line) flies only the rest.
dr = fresh("resume")
for name in ("stress.json", "runs.csv", "contacts.csv"):
    shutil.copy(os.path.join(d1, name), os.path.join(dr, name))
with open(os.path.join(dr, "runs.csv")) as f:
    lines = f.read().splitlines()
kept = {tuple(l.split(",")[:2]) for l in lines[1:3]}
with open(os.path.join(dr, "runs.csv"), "w") as f:
    f.write("\n".join(lines[:3]) + "\n" + lines[3][:10])
r = run("stress", scene, *grid, "--threads", "2", "--out", dr, "--no-plots", "--resume")
check(r.returncode == 0 and "2 runs flown, 2 resumed" in r.stdout, "resume flies the 2 missing runs: " + r.stdout.strip()[-200:])
for name in ("runs.csv", "contacts.csv", "grid.csv"):
    check(sorted_lines(os.path.join(dr, name)) == sorted_lines(os.path.join(d1, name)), f"{name}: resumed = uninterrupted")
r = run("stress", scene, "--grid", "alpha_deg=150", "--out", dr, "--no-plots", "--resume")
check(r.returncode != 0 and "another sweep" in r.stderr, "resume refuses another sweep: " + r.stderr.strip()[-200:])

# Bad input: a one-line error and exit 2.
bad = [
    (["--grid", "spin_dps=1:2:1"], "spin_dps"),
    (["--grid", "alpha_deg=10:0:5"], "alpha_deg"),
    (["--grid", "alpha_deg=1:x:1"], "not a number"),
    (["--grid", "alpha_deg=90", "--event", "landing"], "landing"),
    ([], "--grid"),
    (["--grid", "alpha_deg=0:99999:1", "--grid", "beta_deg=0:99999:1", "--grid", "p_dps=0:99999:1",
      "--grid", "q_dps=0:99999:1", "--grid", "r_dps=0:99999:1"], "more than 100000 runs"),
]
for extra, named in bad:
    r = run("stress", scene, *extra, "--out", fresh("bad"), "--no-plots")
    check(r.returncode == 2 and named in r.stderr and len(r.stderr.strip().splitlines()) == 1,
          f"stress {' '.join(extra)}: exit 2 naming '{named}': {r.returncode} {r.stderr.strip()[:160]}")
r = run("stress", os.path.join(source, "scenes", "nominal.xml"), "--grid", "alpha_deg=90", "--out", fresh("bad"), "--no-plots")
check(r.returncode == 2 and "<line>" in r.stderr, "a scene without riser lines is refused: " + r.stderr.strip()[:160])

if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("all stress checks passed")
