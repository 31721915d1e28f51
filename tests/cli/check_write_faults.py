#!/usr/bin/env python3
"""Write faults end to end (issue 13), run by ctest: a full disk under run, mc, merge and stress, a
torn failures.csv on resume, and two commands on one folder. A full disk is the LD_PRELOAD shim tests/fault/full_disk_shim.cpp:
past CHUTESIM_FAULT_WRITE_BYTES bytes to regular files, writes fail with ENOSPC. Every failure must
be exit 1 and one line naming the file and the system's reason; a file complete only at the end is
absent or whole, never torn; no temporary file is left; and no finished row is lost (a resume on a
disk with room again gives the uninterrupted campaign's rows).

Usage: check_write_faults.py CHUTESIM_BINARY SOURCE_DIR WORK_DIR SHIM_LIBRARY
Every program is started with an argument vector (never a shell string).
"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import time

from harness import Checks

chutesim, source, work, shim = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3], sys.argv[4]
check = Checks(work)  # the work folder is this test's own: cleared first


def fresh(name):
    path = os.path.join(work, name)
    shutil.rmtree(path, ignore_errors=True)
    return path


def run(args, limit=None, name=None):
    """With a limit, the disk fills after that many bytes (to files whose path ends with name, if given)."""
    env = dict(os.environ)
    if limit is not None:
        env["LD_PRELOAD"] = shim
        env["CHUTESIM_FAULT_WRITE_BYTES"] = str(limit)
        if name:
            env["CHUTESIM_FAULT_WRITE_NAME"] = name
        # The shim is preloaded ahead of a sanitizer build's runtime.
        env["ASAN_OPTIONS"] = (env.get("ASAN_OPTIONS", "") + ":verify_asan_link_order=0").lstrip(":")
    return subprocess.run([chutesim, *args], capture_output=True, text=True, timeout=1800, env=env)


PROGRESS = re.compile(r"^[a-z][\w :]*: \d+/\d+ \w+ \(\d+ %\), ")


def write_error(r, verb, folder, what):
    """Exit 1 and exactly one line: 'chutesim VERB: cannot write <a file in folder>: No space left on device'
    (the progress lines written off a terminal, "mc: 4/12 rows (33 %), ...", are not errors)."""
    lines = [line for line in r.stderr.splitlines() if line.strip() and not PROGRESS.match(line)]
    one = lines[0] if lines else ""
    check(r.returncode == 1 and len(lines) == 1 and one.startswith(f"chutesim {verb}: cannot write {folder}")
          and one.endswith("No space left on device"), f"{what}: exit {r.returncode}, {lines[:2]}")


def whole_or_absent(folder, names, what):
    """Files complete only at the end are whole JSON/CSV or absent; no temporary file is left."""
    left = [f for _, _, files in os.walk(folder) for f in files if f.endswith(".partial")]
    check(not left, f"{what}: no temporary file left ({left})")
    for name in names:
        path = os.path.join(folder, name)
        if not os.path.exists(path):
            continue
        with open(path) as f:
            text = f.read()
        if name.endswith(".json"):
            try:
                json.loads(text)
                ok = True
            except ValueError:
                ok = False
        else:
            ok = text.endswith("\n")
        check(ok, f"{what}: {name} is whole ({len(text)} bytes)")


def folder_bytes(folder):
    """The bytes the outputs take (the folder's lock file is not an output)."""
    return sum(os.path.getsize(os.path.join(d, f)) for d, _, files in os.walk(folder) for f in files
               if f != ".chutesim.lock")


def rows(folder):
    """cases.csv rows sorted by (case, strategy), without wall_time_s."""
    with open(os.path.join(folder, "cases.csv"), newline="") as f:
        r = list(csv.reader(f))
    header, body = r[0], r[1:]
    wall = header.index("wall_time_s")
    return sorted((row[:wall] + row[wall + 1:] for row in body), key=lambda row: (int(row[0]), row[1]))



# --- run: the disk fills during the time history, and at the very end (summary.json).
nominal = os.path.join(source, "scenes", "nominal.xml")
ok_dir = fresh("run_ok")
check(run(["run", nominal, "--out", ok_dir]).returncode == 0, "run with room on the disk")
total = folder_bytes(ok_dir)
for limit, name, what in [(0, None, "an empty disk"), (total // 2, None, "full mid time history"),
                          (0, "summary.json.partial", "full at summary.json")]:
    d = fresh(f"run_full_{limit}_{name}")
    os.makedirs(d)
    r = run(["run", nominal, "--out", d], limit, name)
    write_error(r, "run", d, f"run, {what}")
    check("wrote" not in r.stdout, f"run, {what}: no 'wrote' line")
    whole_or_absent(d, ["summary.json", "events.csv"], f"run, {what}")

# --- mc: the disk fills mid campaign; a resume with room gives the uninterrupted campaign.
campaign = os.path.join(source, "scenes", "campaigns", "drogue_failure.xml")
mc_args = ["mc", campaign, "--cases", "6", "--strategies", "time,baseline", "--threads", "2"]
reference_dir = fresh("mc_ok")
check(run([*mc_args, "--out", reference_dir]).returncode == 0, "mc with room on the disk")
reference = rows(reference_dir)
cases_bytes = os.path.getsize(os.path.join(reference_dir, "cases.csv"))
full_mc = fresh("mc_full")
r = run([*mc_args, "--out", full_mc], cases_bytes // 2)
write_error(r, "mc", full_mc, "mc, full mid campaign")
whole_or_absent(full_mc, ["summary.json", "campaign.json"], "mc, full mid campaign")
with open(os.path.join(full_mc, "cases.csv")) as f:
    kept = f.read()
check(0 < kept.count("\n") - 1 < len(reference), f"mc, full mid campaign: some rows finished ({kept.count(chr(10)) - 1})")
r = run([*mc_args, "--out", full_mc, "--resume"])
check(r.returncode == 0 and rows(full_mc) == reference,
      "mc --resume with room again: the uninterrupted campaign's rows, none lost, none twice")
full_end = fresh("mc_full_at_summary")
r = run([*mc_args, "--out", full_end], 0, "summary.json.partial")
write_error(r, "mc", full_end, "mc, full at summary.json")
whole_or_absent(full_end, ["summary.json", "campaign.json"], "mc, full at summary.json")
check(rows(full_end) == reference, "mc, full at summary.json: every row was finished and kept")

# --- resume repairs failures.csv: a torn tail is cut, failures of cases flown again are not kept twice.
torn = fresh("mc_torn_failures")
check(run([*mc_args, "--out", torn]).returncode == 0, "mc for the torn failures.csv")
with open(os.path.join(torn, "cases.csv")) as f:
    lines = f.read().splitlines(True)
with open(os.path.join(torn, "cases.csv"), "w") as f:
    f.writelines(line for line in lines if not line.startswith("5,"))  # case 5 to fly again
with open(os.path.join(torn, "failures.csv"), "a") as f:
    f.write('0,time,1,"kept: case 0 is finished"\n5,time,1,"dropped: case 5 flies again"\n3,base')
r = run([*mc_args, "--out", torn, "--resume"])
with open(os.path.join(torn, "failures.csv")) as f:
    failures_text = f.read()
check(r.returncode == 0 and failures_text.endswith("\n") and "kept: case 0" in failures_text
      and "dropped" not in failures_text and "3,base" not in failures_text,
      f"resume repairs failures.csv: {failures_text.splitlines()[1:]}")
check(rows(torn) == reference, "resume after a torn failures.csv: the uninterrupted campaign's rows")

# --- merge: the disk is full from the start.
shards = []
for k in range(2):
    d = fresh(f"shard_{k}")
    check(run(["mc", campaign, "--cases", "6", "--strategies", "time,baseline", "--shard", f"{k}/2", "--out", d]).returncode == 0,
          f"shard {k}/2")
    shards.append(d)
merged = fresh("merged_full")
r = run(["merge", *shards, "--out", merged, "--cases", "6"], 0)
write_error(r, "merge", merged, "merge on a full disk")
whole_or_absent(merged, ["summary.json", "campaign.json", "cases.csv", "failures.csv"], "merge on a full disk")

# --- stress: the disk fills mid sweep.
short = os.path.join(work, "cdt2_short.xml")
with open(short, "w") as f:
    f.write('<?xml version="1.0"?>\n<scene title="CDT-2-like, 4 s">\n'
            f'  <include file="{os.path.join(source, "scenes", "stress", "cdt2_like.xml")}"/>\n'
            '  <sequence max_time="4 s"/>\n</scene>\n')
sweep = ["stress", short, "--grid", "alpha_deg=140,180", "--event", "drogue_mortar", "--threads", "1", "--no-plots"]
sweep_ok = fresh("stress_ok")
check(run([*sweep, "--out", sweep_ok]).returncode == 0, "stress with room on the disk")
sweep_full = fresh("stress_full")
r = run([*sweep, "--out", sweep_full], 0, "grid.csv.partial")
write_error(r, "stress", sweep_full, "stress, full at the end")
whole_or_absent(sweep_full, ["stress.json", "grid.csv"], "stress, full at the end")

# --- one command per folder: a second mc, stress or merge into a held folder is refused at once,
# naming the holder; the lock goes with its process (kill -9), so a resume then proceeds.
held = fresh("held")
first = subprocess.Popen([chutesim, "mc", campaign, "--cases", "100000", "--strategies", "time", "--threads", "1",
                          "--out", held], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
lock_file = os.path.join(held, ".chutesim.lock")
def holder_line():
    try:
        with open(lock_file) as f:
            return f.read()
    except FileNotFoundError:
        return ""
def wait_for_holder(process):
    """Polls a condition, not a time: the lock file names the holder. The bound only ends a wait for
    a lock that is never taken (a build without locks), far beyond any machine's start-up."""
    give_up = time.monotonic() + 600
    while f"pid {process.pid}," not in holder_line() and process.poll() is None and time.monotonic() < give_up:
        time.sleep(0.01)
    return f"pid {process.pid}," in holder_line()


check(wait_for_holder(first), "the first mc holds the folder's lock, naming itself")
for args, verb in [(["mc", campaign, "--cases", "6", "--strategies", "time", "--out", held], "mc"),
                   (["mc", campaign, "--cases", "6", "--strategies", "time", "--out", held, "--resume"], "mc"),
                   ([*sweep, "--out", held], "stress"),
                   (["merge", *shards, "--out", held, "--cases", "6"], "merge")]:
    r = run(args)
    check(r.returncode == 2 and f"chutesim {verb}: {held} is in use by pid {first.pid}, chutesim mc" in r.stderr,
          f"{verb} into a held folder is refused: exit {r.returncode}, {r.stderr.strip()[:160]}")
first.kill()
first.wait()
second = subprocess.Popen([chutesim, "mc", campaign, "--cases", "100000", "--strategies", "time", "--threads", "1",
                           "--out", held, "--resume"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
wait_for_holder(second)
check(second.poll() is None and f"pid {second.pid}," in holder_line(),
      "after kill -9 the folder is free again: a resume takes the lock")
second.kill()
second.wait()

# --- outputs never replace other outputs silently: a folder holding outputs is refused, naming
# them; --force clears the tool's files (stale reports, plots, case folders too) and keeps the rest.
r = run(["run", nominal, "--out", ok_dir])
check(r.returncode == 2 and f"chutesim run: {ok_dir} already holds outputs (events.csv, sdr_parameters.txt, summary.json, timeseries.csv)" in r.stderr,
      f"run into a run's folder is refused: {r.stderr.strip()[:160]}")
done_mc = reference_dir
for stale in ("plots", "case_3"):
    os.makedirs(os.path.join(done_mc, stale), exist_ok=True)
    with open(os.path.join(done_mc, stale, "old.png"), "w") as f:
        f.write("stale")
with open(os.path.join(done_mc, "report.md"), "w") as f:
    f.write("stale report")
with open(os.path.join(done_mc, "my_notes.txt"), "w") as f:
    f.write("the analyst's own file")
r = run([*mc_args, "--out", done_mc])
check(r.returncode == 2 and "already holds outputs" in r.stderr and "--resume to continue" in r.stderr,
      f"mc into a finished campaign is refused: {r.stderr.strip()[:160]}")
r = run([*mc_args, "--out", done_mc, "--force"])
left = sorted(os.listdir(done_mc))
check(r.returncode == 0 and "report.md" not in left and "plots" not in left and "case_3" not in left
      and "my_notes.txt" in left and rows(done_mc) == reference,
      f"mc --force clears the stale report, plots and case folders, keeps other files: {left}")
r = run([*sweep, "--out", sweep_ok])
check(r.returncode == 2 and "already holds outputs" in r.stderr, f"stress into a sweep's folder is refused: {r.stderr.strip()[:120]}")
r = run(["merge", *shards, "--out", shards[0], "--cases", "6"])
check(r.returncode == 2 and "is one of the shards" in r.stderr, f"merge into a shard's folder is refused: {r.stderr.strip()[:120]}")
r = run(["merge", *shards, "--out", done_mc, "--cases", "6"])
check(r.returncode == 2 and "already holds outputs" in r.stderr, f"merge into a used folder is refused: {r.stderr.strip()[:120]}")

# --- names read from a folder never become paths: a crafted campaign.json or cases.csv strategy is
# refused by plot, merge and --resume, and the plot script checks again.
def crafted(name, edit_cases=None):
    d = fresh(name)
    shutil.copytree(reference_dir, d)
    if os.path.exists(os.path.join(d, ".chutesim.lock")):
        os.remove(os.path.join(d, ".chutesim.lock"))
    if edit_cases:
        path = os.path.join(d, "cases.csv")
        with open(path) as f:
            lines = f.read().splitlines(True)
        with open(path, "w") as f:
            f.writelines(edit_cases(lines))
    return d

outside = os.path.join(work, "evil")
bad_manifest = crafted("crafted_manifest")
with open(os.path.join(bad_manifest, "campaign.json")) as f:
    text = f.read()
with open(os.path.join(bad_manifest, "campaign.json"), "w") as f:
    f.write(text.replace('"strategies": ["time", "baseline"]', '"strategies": ["../../evil"]'))
r = run(["plot", bad_manifest, "--case", "0"])
check(r.returncode != 0 and "unknown strategy '../../evil'" in r.stderr and not os.path.exists(outside),
      f"plot refuses a campaign.json strategy that is a path: {r.stderr.strip()[:140]}")
bad_rows = crafted("crafted_cases", edit_cases=lambda lines: lines + ["5,../evil" + lines[1][lines[1].index(",", 2):]])
r = run(["merge", bad_rows, "--out", fresh("crafted_merged"), "--cases", "6"])
check(r.returncode != 0 and "unknown strategy '../evil'" in r.stderr, f"merge refuses a cases.csv strategy that is a path: {r.stderr.strip()[:140]}")
r = run([*mc_args, "--out", bad_rows, "--resume"])
check(r.returncode != 0 and "unknown strategy '../evil'" in r.stderr, f"--resume refuses it: {r.stderr.strip()[:140]}")
plot_python = os.environ.get("CHUTESIM_PYTHON") or ("/usr/bin/python3" if os.path.exists("/usr/bin/python3") else "python3")
p = subprocess.run([plot_python, os.path.join(source, "tools", "plot_campaign.py"), bad_rows, "--case", "0"],
                   capture_output=True, text=True, timeout=600)
check(p.returncode != 0 and "unknown strategy '../evil'" in p.stderr and not os.path.exists(os.path.join(work, "evil.png")),
      f"the plot script refuses it too: {p.stderr.strip()[-140:]}")

check.finish("write-fault")
