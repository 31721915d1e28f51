#!/usr/bin/env python3
"""Campaign reliability end to end, run by ctest: threads, kill -9 and resume, shards and merge,
the campaign manifest, one case re-flown by `run --case`, a splashdown campaign's landing columns,
statistics and figure, and the Slurm script's shard logic with a fake SLURM_ARRAY_TASK_ID.

Usage: check_mc.py CHUTESIM_BINARY SOURCE_DIR WORK_DIR
Every program is started with an argument vector (never a shell string).
"""
import csv
import json
import math
import os
import shutil
import signal
import statistics
import subprocess
import sys
import time

chutesim, source, work = sys.argv[1], sys.argv[2], sys.argv[3]
# The work folder is this test's own: cleared first, since output folders are never reused silently.
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
scene = os.path.join(source, "scenes", "campaigns", "drogue_failure.xml")
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def mc(out, *extra):
    return subprocess.run([chutesim, "mc", scene, "--cases", "8", "--strategies", "time,baseline", "--out", out, *extra],
                          capture_output=True, text=True, timeout=600)


def rows(folder):
    """cases.csv rows sorted by (case, strategy), without wall_time_s (the one non-deterministic column)."""
    with open(os.path.join(folder, "cases.csv"), newline="") as f:
        r = list(csv.reader(f))
    header, body = r[0], r[1:]
    wall = header.index("wall_time_s")
    strip = lambda row: row[:wall] + row[wall + 1:]
    return strip(header), sorted((strip(row) for row in body), key=lambda row: (int(row[0]), row[1]))


def fresh(name):
    path = os.path.join(work, name)
    shutil.rmtree(path, ignore_errors=True)
    return path


one = fresh("one_thread")
check(mc(one, "--threads", "1").returncode == 0, "mc with 1 thread")
reference = rows(one)
check(len(reference[1]) == 16, f"8 cases x 2 strategies = 16 rows ({len(reference[1])})")
two = fresh("two_threads")
check(mc(two, "--threads", "2").returncode == 0, "mc with 2 threads")
check(rows(two) == reference, "1 and 2 threads give identical rows")

# kill -9 in the middle, then --resume: nothing finished is recomputed and the result is the same.
killed = fresh("killed")
p = subprocess.Popen([chutesim, "mc", scene, "--cases", "8", "--strategies", "time,baseline", "--out", killed,
                      "--threads", "1"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
# Killed once it has finished a row (a condition, not a time: the machine may be loaded).
cases_file = os.path.join(killed, "cases.csv")
def finished_rows():
    try:
        with open(cases_file) as f:
            return sum(1 for line in f if line.endswith("\n")) - 1
    except FileNotFoundError:
        return -1
while finished_rows() < 1 and p.poll() is None:
    time.sleep(0.01)
p.send_signal(signal.SIGKILL)
p.wait()
with open(os.path.join(killed, "cases.csv"), "a") as f:
    f.write("7,time,123,torn")  # a row cut mid-write has no newline
with open(os.path.join(killed, "cases.csv")) as f:
    finished_before = sum(1 for line in f if line.endswith("\n")) - 1
r = mc(killed, "--threads", "2", "--resume")
check(r.returncode == 0, "resume after kill -9")
check(f"{finished_before} resumed" in r.stdout, f"resume keeps the {finished_before} finished rows: " + r.stdout.splitlines()[0])
check(rows(killed) == reference, "the resumed cases.csv equals an uninterrupted run (sorted)")

other = mc(killed, "--threads", "1", "--resume", "--seed", "2")
check(other.returncode != 0 and "another campaign (seed 1 vs 2)" in other.stderr,
      "--resume of another campaign is refused: " + other.stderr.strip()[:120])

# One case of the campaign flown alone by `run --case` gives the campaign's row.
single = fresh("single_case")
rc = subprocess.run([chutesim, "run", scene, "--case", "3", "--strategy", "baseline", "--out", single],
                    capture_output=True, text=True, timeout=600)
with open(os.path.join(single, "summary.json")) as f:
    summary = json.load(f)
header, body = reference
row = next(r for r in body if r[0] == "3" and r[1] == "baseline")
check(rc.returncode == 0 and float(row[header.index("min_alpha_total_deg")]) == summary["min_alpha_total_deg"]
      and float(row[header.index("release_time_s")]) == summary["release_time_s"],
      "run --case 3 flies the campaign's case 3 exactly")

# Shards and merge: any number of shards gives the same result as one run.
shard_dirs = []
for k in range(3):
    d = fresh(f"shard_{k}")
    check(mc(d, "--shard", f"{k}/3").returncode == 0, f"shard {k}/3")
    shard_dirs.append(d)
merged = fresh("merged")
m = subprocess.run([chutesim, "merge", *shard_dirs, "--out", merged, "--cases", "8"], capture_output=True, text=True)
check(m.returncode == 0, "merge of 3 shards")
check(rows(merged) == reference, "merged shards equal one run")
gap = subprocess.run([chutesim, "merge", shard_dirs[0], shard_dirs[1], "--out", fresh("gap"), "--cases", "8"],
                     capture_output=True, text=True)
check(gap.returncode == 1 and "missing" in gap.stderr and "2 time" in gap.stderr, "a missing shard is listed: " + gap.stderr.strip()[:120])
tail = subprocess.run([chutesim, "merge", shard_dirs[0], shard_dirs[2], "--out", fresh("tail")], capture_output=True, text=True)
check(tail.returncode == 1 and "7 time" in tail.stderr, "the last cases missing are listed (cases from campaign.json)")
dup = subprocess.run([chutesim, "merge", shard_dirs[0], shard_dirs[0], "--out", fresh("dup")], capture_output=True, text=True)
check(dup.returncode != 0 and "twice" in dup.stderr, "a case present twice is an error")
alien = fresh("alien")
check(mc(alien, "--shard", "1/3", "--seed", "5").returncode == 0, "a shard of another campaign")
mixed = subprocess.run([chutesim, "merge", shard_dirs[0], alien, "--out", fresh("mixed")], capture_output=True, text=True)
check(mixed.returncode != 0 and "another campaign" in mixed.stderr, "shards of two campaigns do not merge: " + mixed.stderr.strip()[:120])

# Plots and report of a campaign folder: every figure the report names exists and is a PNG.
plot = subprocess.run([chutesim, "plot", one], capture_output=True, text=True, timeout=600)
check(plot.returncode == 0, "plot of a campaign folder: " + (plot.stderr.strip()[-200:] or "ok"))
report_path = os.path.join(one, "report.md")
report = open(report_path).read() if os.path.exists(report_path) else ""
images = [line.split("](")[1].rstrip(")") for line in report.splitlines() if line.startswith("![")]
check("| baseline | 8 |" in report, "report.md has the summary table")
check(len(images) >= 6, f"report.md embeds the figures ({len(images)})")
for name in ("min_total_aoa.png", "bag_extraction_attitude.png", "sensitivity_baseline.png"):
    check(f"plots/{name}" in images, f"report.md embeds {name}")
check(any("phase_planes" in i for i in images) and any("percentages" in i for i in images),
      "report.md embeds the chosen case's phase planes and percentages")
def is_png(path):
    with open(path, "rb") as f:
        return f.read(8) == b"\x89PNG\r\n\x1a\n" and os.path.getsize(path) > 10000
check(all(is_png(os.path.join(one, i)) for i in images), "every embedded figure is a PNG of some substance")
not_campaign = subprocess.run([chutesim, "plot", source], capture_output=True, text=True)
check(not_campaign.returncode != 0 and "campaign.json" in not_campaign.stderr, "plot of a folder that is no campaign: " +
      not_campaign.stderr.strip()[:120])

# A splashdown campaign (a surface 1800 m up keeps it short): landing columns in cases.csv, the
# landing statistics in summary.json against numpy's, one case re-flown alone, and the landing figure.
landing = fresh("splashdown")
sd_scene = os.path.join(source, "tests", "cli", "data", "splashdown_campaign.xml")
sd = subprocess.run([chutesim, "mc", sd_scene, "--cases", "4", "--strategies", "time,baseline", "--threads", "2",
                     "--out", landing], capture_output=True, text=True, timeout=600)
check(sd.returncode == 0, "splashdown campaign: " + (sd.stderr.strip()[-200:] or "ok"))
check("landing" in sd.stdout and "3-sigma ellipse" in sd.stdout, "the printed table has the landing lines")
sd_header, sd_body = rows(landing)
landing_columns = ["landing_time_s", "landing_vertical_speed_mps", "landing_horizontal_speed_mps", "landing_x_m",
                   "landing_y_m"]
condition_columns = ["sdr_window_frames", "sdr_rss_frames", "sdr_pitch_frames", "sdr_both_frames", "sdr_first_both_s"]
check(sd_header[-10:] == landing_columns + condition_columns,
      "cases.csv ends with the landing and release-condition columns (wall_time_s stripped): " + ",".join(sd_header[-10:]))
check("landing_time_s" not in reference[0], "the drogue-failure campaign's cases.csv has no landing columns")
with open(os.path.join(landing, "summary.json")) as f:
    sd_summary = json.load(f)
for s in sd_summary["strategies"]:
    mine = [r for r in sd_body if r[1] == s["strategy"] and r[sd_header.index("outcome")] == "completed"]
    x = [float(r[sd_header.index("landing_x_m")]) for r in mine]
    y = [float(r[sd_header.index("landing_y_m")]) for r in mine]
    vz = [float(r[sd_header.index("landing_vertical_speed_mps")]) for r in mine]
    g = s["landing"]
    check(g["landed"] == len(mine) == 4, f"{s['strategy']}: every case landed ({g['landed']})")
    # Independently of the C++ formulas: the covariance from Python's statistics module, and the
    # ellipse by its definition, C u = (a / 3)^2 u along the major axis u, and C w = (b / 3)^2 w across.
    close = lambda a, b, tol=1e-6: abs(a - b) <= tol * max(1.0, abs(b))
    cxx, cyy, cxy = statistics.variance(x), statistics.variance(y), statistics.covariance(x, y)
    e = g["ellipse_3sigma"]
    th = math.radians(e["orientation_deg"])
    u, w = (math.cos(th), math.sin(th)), (-math.sin(th), math.cos(th))
    cu = (cxx * u[0] + cxy * u[1], cxy * u[0] + cyy * u[1])
    cw = (cxx * w[0] + cxy * w[1], cxy * w[0] + cyy * w[1])
    la, lb = (e["semi_major_m"] / 3) ** 2, (e["semi_minor_m"] / 3) ** 2
    scale = cxx + cyy
    check(close(g["mean_m"][0], statistics.mean(x)) and close(g["mean_m"][1], statistics.mean(y))
          and close(g["covariance_m2"][0][0], cxx) and close(g["covariance_m2"][0][1], cxy)
          and close(g["covariance_m2"][1][1], cyy) and la >= lb >= 0
          and all(abs(c - l * v) <= 1e-9 * scale for c, v, l in ((cu[0], u[0], la), (cu[1], u[1], la),
                                                                (cw[0], w[0], lb), (cw[1], w[1], lb))),
          f"{s['strategy']}: mean, covariance and 3-sigma ellipse agree with Python's statistics ({e})")
    check(close(g["vertical_speed_mps"]["50"], statistics.median(vz)) and close(g["vertical_speed_mps"]["max"], max(vz)),
          f"{s['strategy']}: vertical speed p50 and max agree with Python's")
one_case = fresh("splashdown_case")
rc = subprocess.run([chutesim, "run", sd_scene, "--case", "2", "--strategy", "baseline", "--out", one_case],
                    capture_output=True, text=True, timeout=600)
with open(os.path.join(one_case, "summary.json")) as f:
    sd_run = json.load(f)
row = next(r for r in sd_body if r[0] == "2" and r[1] == "baseline")
check(rc.returncode == 0 and sd_run["landed"] is True and "landing point" in rc.stdout and
      all(float(row[sd_header.index(c)]) == sd_run[c] for c in landing_columns),
      "run --case 2 lands where the campaign's case 2 landed")
sd_plot = subprocess.run([chutesim, "plot", landing], capture_output=True, text=True, timeout=600)
check(sd_plot.returncode == 0, "plot of the splashdown campaign: " + (sd_plot.stderr.strip()[-200:] or "ok"))
sd_report = open(os.path.join(landing, "report.md")).read() if sd_plot.returncode == 0 else ""
check("![Landing dispersion](plots/landing_dispersion.png)" in sd_report, "report.md embeds landing_dispersion.png")
check("| time | 4 |" in sd_report and "3-sigma ellipse (m)" in sd_report, "report.md has the landing table")
check(os.path.exists(os.path.join(landing, "plots", "landing_dispersion.png")) and
      is_png(os.path.join(landing, "plots", "landing_dispersion.png")), "landing_dispersion.png is a PNG of some substance")
check("landing_dispersion.png" not in report, "the drogue-failure report has no landing figure")

# The Slurm script's shard logic, with a fake array task id (no Slurm needed).
root = fresh("slurm")
for k in range(2):
    env = dict(os.environ, SLURM_ARRAY_TASK_ID=str(k), SLURM_ARRAY_TASK_COUNT="2", CHUTESIM=chutesim)
    s = subprocess.run(["bash", os.path.join(source, "tools", "slurm_mc.sh"), scene, "8", root, "time,baseline"],
                       env=env, capture_output=True, text=True, timeout=600)
    check(s.returncode == 0 and f"shard {k}/2" in s.stdout, f"slurm_mc.sh with SLURM_ARRAY_TASK_ID={k}")
m2 = subprocess.run([chutesim, "merge", os.path.join(root, "shard_0"), os.path.join(root, "shard_1"),
                     "--out", os.path.join(root, "merged"), "--cases", "8"], capture_output=True, text=True)
check(m2.returncode == 0 and rows(os.path.join(root, "merged")) == reference, "the Slurm shards merge to one run")

print(f"mc: {len(failures)} failed" if failures else "mc: all checks passed")
sys.exit(1 if failures else 0)
