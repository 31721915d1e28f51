#!/usr/bin/env python3
"""The first hour of a new user (issue 17), run by ctest: the command line helps and refuses bad
options before it works. A mistyped verb or option gets "did you mean"; mc without --cases, with a
bad --render-worst, or on a scene with no dispersions says so up front; render checks its output
path, its container and its time range before anything is flown or drawn (exit 2, one line, no
file), and writes the container its extension names (.mkv, .webm, .mov besides .mp4).

Usage: check_first_hour.py CHUTESIM_BINARY SOURCE_DIR WORK_DIR
Every program is started with an argument vector (never a shell string).
"""
import csv
import os
import pty
import re
import shutil
import subprocess
import sys

from harness import Checks

chutesim, source, work = (os.path.abspath(p) for p in sys.argv[1:4])
check = Checks(work)
nominal = os.path.join(source, "scenes", "nominal.xml")
campaign = os.path.join(source, "scenes", "campaigns", "drogue_failure.xml")


def run(*args):
    return subprocess.run([chutesim, *args], capture_output=True, text=True, timeout=600, cwd=work)


def refused(r, *needles):
    """Exit 2 with one line on stderr holding every needle."""
    lines = r.stderr.strip().splitlines()
    return r.returncode == 2 and len(lines) == 1 and all(n in lines[0] for n in needles)


# Did you mean.
r = run("rn", nominal)
check(refused(r, "unknown verb 'rn'", "did you mean 'run'"), "a mistyped verb: " + r.stderr.strip())
r = run("xyzzy")
check(r.returncode == 2 and "unknown verb 'xyzzy'" in r.stderr and "verbs:" in r.stderr,
      "a verb near none lists the verbs")
r = run("run", nominal, "--stratgy", "baseline")
check(refused(r, "unknown option --stratgy", "did you mean --strategy?"), "a mistyped option: " + r.stderr.strip())
r = run("mc", campaign, "--case", "3")
check(refused(r, "unknown option --case", "did you mean --cases?"), "mc --case: " + r.stderr.strip())
r = run("mc", campaign, "--thr", "2", "--cases", "1")
check(refused(r, "did you mean --threads?"), "the start of one option: " + r.stderr.strip())

# mc: --cases, --render-worst and dispersions, before any case flies.
r = run("mc", campaign)
check(refused(r, "needs --cases N"), "mc without --cases: " + r.stderr.strip())
out = os.path.join(work, "worst")
r = run("mc", campaign, "--cases", "2", "--render-worst", "abc", "--out", out)
check(refused(r, "--render-worst", "'abc'") and not os.path.exists(out),
      "mc --render-worst abc refused before the campaign (no folder made): " + r.stderr.strip())
r = run("mc", nominal, "--cases", "1", "--strategies", "time", "--threads", "1", "--out", os.path.join(work, "same"))
check(r.returncode == 0 and "has no <dispersion>: every case flies the same" in r.stderr,
      "mc on a scene without dispersions warns: " + r.stderr.strip()[-200:])

# render: the output and the range checked before flying.
for args, needles, what in (
        (["--out", "/missing/dir/x.mp4"], ["--out: no folder '/missing/dir'"], "a missing folder"),
        (["--out", os.path.join(work, "x.avi")], ["--out: a video is .mp4, .mkv, .mov or .webm"], "an unknown container"),
        (["--out", os.path.join(work, "x.mp4"), "--start", "10", "--end", "5"], ["--end 5 s comes before --start 10 s"],
         "an end before the start")):
    r = run("render", nominal, *args)
    check(refused(r, *needles) and "flying" not in r.stdout, f"render refuses {what} before flying: {r.stderr.strip()}")
video = os.path.join(work, "late.mp4")
r = run("render", nominal, "--out", video, "--start", "500", "--end", "600", "--width", "160", "--height", "90")
check(refused(r, "--start 500 s is after the run", "recorded from") and not os.path.exists(video),
      "render refuses a range past the run, no one-frame video: " + r.stderr.strip())

# An output folder no file can go to is refused in one line before any work, for every verb that
# writes one; merge refuses a shard given twice and an --out that is one of its shards (with
# --force it would clear that shard).
stress_apex = os.path.join(source, "scenes", "stress", "apex_forward_bag_extraction.xml")
with open(os.path.join(work, "a_file"), "w") as f:
    f.write("not a folder\n")
for args in (["run", nominal], ["mc", campaign, "--cases", "1"], ["stress", stress_apex, "--grid", "alpha_deg=160"],
             ["render", nominal, "--out", os.path.join(work, "f.mp4"), "--frames"]):
    for bad, needle in (("/proc/no_such_folder", "cannot make the folder /proc/no_such_folder"),
                        (os.path.join(work, "a_file"), "a_file is not a folder")):
        r = run(*args, *([] if args[-1] == "--frames" else ["--out"]), bad)
        check(refused(r, needle) and "flying" not in r.stdout, f"{args[0]} --out {os.path.basename(bad)}: {r.stderr.strip()}")
for k in (0, 1):
    run("mc", campaign, "--cases", "2", "--shard", f"{k}/2", "--strategies", "baseline", "--threads", "1",
        "--out", f"shard_{k}", "--quiet")
r = run("merge", "shard_0", "./shard_0", "shard_1", "--out", "merged")
check(refused(r, "the shard ./shard_0 is given twice"), "merge refuses a shard given twice: " + r.stderr.strip())
r = run("merge", "shard_0", "shard_1", "--out", "shard_1", "--force")
check(refused(r, "--out shard_1 is one of the shards") and os.path.exists(os.path.join(work, "shard_1", "cases.csv")),
      "merge --force refuses to write over a shard, which stays: " + r.stderr.strip())
r = run("merge", "shard_0", "shard_1", "--out", "/proc/no_such_folder")
check(refused(r, "cannot make the folder /proc/no_such_folder"), "merge to a folder it cannot make: " + r.stderr.strip())
r = run("merge", "shard_0", "shard_1", "--out", "merged")
check(r.returncode == 0 and os.path.exists(os.path.join(work, "merged", "summary.json")), "the shards merge")

# The container follows the extension.
probe = shutil.which("ffprobe")
for ext, container, codec in (("mkv", "matroska", "h264"), ("webm", "webm", "vp9"), ("mov", "mov", "h264")):
    video = os.path.join(work, "clip." + ext)
    r = run("render", nominal, "--out", video, "--width", "160", "--height", "90", "--start", "60", "--end", "61")
    check(r.returncode == 0 and os.path.getsize(video) > 0 if os.path.exists(video) else False,
          f"render --out clip.{ext}" + ("" if r.returncode == 0 else ": " + r.stderr.strip()[-200:]))
    if probe and os.path.exists(video):
        p = subprocess.run([probe, "-v", "error", "-show_entries", "format=format_name:stream=codec_name", "-of",
                            "default=noprint_wrappers=1", video], capture_output=True, text=True, timeout=60)
        check(f"codec_name={codec}" in p.stdout and container in p.stdout,
              f"clip.{ext} is {codec} in {container}: {' '.join(p.stdout.split())}")

# Units on every column (issue 17): a dimensional value's column ends in its unit, every angle in
# degrees (never rad), from the headers of a run, a dispersed campaign and a stress sweep.
UNITS = ("s", "m", "kg", "N", "Pa", "J", "deg", "dps", "mps", "mps2", "m2", "m3", "kgm2", "Npm", "Nspm", "kgpm3",
         "kgpm", "K", "Hz", "pct")
# Columns that hold no dimensional value: names, flags, counts, ratios and factors.
NO_UNIT = {"case", "strategy", "seed_key", "outcome", "release_reason", "apex_forward", "riser_contact", "contact_zones",
           "phase", "mach", "quat_w", "quat_x", "quat_y", "quat_z", "nav_window_open", "point", "cases", "failed_cases",
           "contact_cases", "steps", "diagnostic", "riser", "node", "zone", "sdr_window_frames", "sdr_rss_frames",
           "sdr_pitch_frames", "sdr_both_frames"}
FACTORS = ("_factor", "_scale", ".fill_constant")


def header(path):
    with open(path) as f:
        return f.readline().strip().split(",")


files = {}
r = run("run", nominal, "--out", "units_run")
files["timeseries.csv"] = os.path.join(work, "units_run", "timeseries.csv")
r2 = run("mc", campaign, "--cases", "1", "--strategies", "baseline", "--threads", "1", "--out", "units_mc")
files["cases.csv"] = os.path.join(work, "units_mc", "cases.csv")
stress_scene = os.path.join(work, "short_stress.xml")
with open(stress_scene, "w") as f:
    f.write('<?xml version="1.0"?>\n<scene title="CDT-2-like, 4 s">\n'
            f'  <include file="{os.path.join(source, "scenes", "stress", "cdt2_like.xml")}"/>\n'
            '  <sequence max_time="4 s"/>\n</scene>\n')
r3 = run("stress", stress_scene, "--grid", "alpha_deg=160", "--grid", "q_dps=-50", "--event", "drogue_mortar",
         "--threads", "1", "--out", "units_stress", "--no-plots")
for name in ("runs.csv", "grid.csv", "contacts.csv"):
    files[name] = os.path.join(work, "units_stress", name)
check(r.returncode == 0 and r2.returncode == 0 and r3.returncode == 0, "a run, a campaign and a stress sweep for the headers")
check("stress: 1/1 runs (100 %)" in r3.stderr and "\r" not in r3.stderr,
      f"stress's progress off a terminal, plain lines: {r3.stderr.strip().splitlines()[-1:] if r3.stderr.strip() else ''}")
for name, path in files.items():
    if not os.path.exists(path):
        check(False, name + " written")
        continue
    columns = header(path)
    bare = [c for c in columns if c not in NO_UNIT and not c.endswith(FACTORS) and c.rpartition("_")[2] not in UNITS]
    radians = [c for c in columns if c.endswith(("_rad", "_radps"))]
    check(not bare and not radians, f"{name}: every dimensional column ends in its unit, angles in deg "
                                    f"({len(columns)} columns; without a unit: {bare}; in radians: {radians})")
with open(files["cases.csv"]) as f:
    row = next(csv.DictReader(f))
check(140 < float(row["initial.alpha_deg"]) < 190 and "initial.alpha" not in row,
      f"cases.csv writes a dispersed angle in degrees: initial.alpha_deg = {row.get('initial.alpha_deg')}")

# The same for every number of the JSON files: its key, or the key of an object holding it, ends in
# its unit ("peak_riser_tension_N": {"drogue_1": ...}, "min_alpha_total_percentiles_deg": {"1": ...}),
# or it is a count, an index, a seed, a factor or a probability, by name. The campaign's interval is
# in percent (apex_forward_ci95_pct), never a fraction beside a count.
JSON_UNITS = UNITS + ("hz", "N_per_m")
JSON_PLAIN = {"cases", "n", "failed", "seed", "steps", "sdr_frames", "sdr_invalid_frames", "apex_forward_cases",
              "only_a_apex_forward", "only_b_apex_forward", "p_exact", "load_factor", "stage", "cases_per_point",
              "riser_contact", "landed", "values", "count", "mesh_scale"}


def json_numbers(node, path=()):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from json_numbers(v, path + (k,))
    elif isinstance(node, list):
        for v in node:
            yield from json_numbers(v, path + ("[]",))
    elif isinstance(node, (int, float)) and not isinstance(node, bool):
        yield path


def unit_of(path):
    for key in reversed(path):
        if key.rpartition("_")[2] in JSON_UNITS:
            return key.rpartition("_")[2]
    return None


import json  # noqa: E402
json_files = {"run summary.json": os.path.join(work, "units_run", "summary.json"),
              "campaign summary.json": os.path.join(work, "units_mc", "summary.json"),
              "campaign.json": os.path.join(work, "units_mc", "campaign.json"),
              "stress.json": os.path.join(work, "units_stress", "stress.json")}
for name, path in json_files.items():
    if not os.path.exists(path):
        check(False, name + " written")
        continue
    with open(path) as f:
        doc = json.load(f)
    paths = {p for p in json_numbers(doc)}
    keys = {p: [k for k in p if k != "[]"] for p in paths}  # a list's numbers are named by the list's key
    bare = sorted(".".join(p) for p in paths if unit_of(p) is None and keys[p][-1] not in JSON_PLAIN
                  and not (len(keys[p]) > 1 and keys[p][-2] == "contact_zones"))
    radians = sorted(".".join(p) for p in paths if any(k.endswith(("_rad", "_radps")) for k in p))
    check(len(paths) > 2 and not bare and not radians,
          f"{name}: every number carries its unit ({len(paths)} numbers; without one: {bare[:6]}; in radians: {radians})")
with open(json_files["campaign summary.json"]) as f:
    strategy = json.load(f)["strategies"][0]
lo, hi = strategy.get("apex_forward_ci95_pct", [None, None])
check(lo is not None and 0 <= lo <= hi <= 100 and hi > 1 and "below_90_ci95" not in strategy,
      f"the campaign's 95 % interval is in percent: {strategy.get('apex_forward_ci95_pct')}")

# A run names its vehicle for a later render --from (issue 18): the mesh as placed, the hang and the
# trim the dial marks; render --distance is checked up front.
with open(json_files["run summary.json"]) as f:
    vehicle = json.load(f).get("vehicle", {})
mesh = vehicle.get("mesh_file", "")
check(os.path.isabs(mesh) and os.path.realpath(mesh) == os.path.realpath(os.path.join(source, "assets", "mesh", "capsule.obj"))
      and vehicle.get("mesh_axes") == "x y z" and 160 < vehicle.get("trim_alpha_deg", 0) < 170
      and 140 < (vehicle.get("hang_alpha_deg") or 0) < 150, f"summary.json names the vehicle: {vehicle}")
r = run("render", nominal, "--out", os.path.join(work, "d.mp4"), "--distance", "0.5")
check(refused(r, "--distance wants metres from 1 to 100000, got '0.5'"), "render --distance out of range: " + r.stderr.strip())

# plot RUN_DIR: one run's figures and report, for a nominal and an apex-forward run.
apex = os.path.join(source, "scenes", "stress", "apex_forward_bag_extraction.xml")
r = run("run", apex, "--out", "apex_run")
check(r.returncode == 0, "an apex-forward run" + ("" if r.returncode == 0 else ": " + r.stderr.strip()[-200:]))
r = run("run", os.path.join(source, "scenes", "drogue_failure.xml"), "--strategy", "predictor", "--out", "predictor_run")
for folder, extra in (("units_run", []), ("apex_run", []), ("predictor_run", ["run_predictor.png"])):
    r = run("plot", folder)
    plots = os.path.join(work, folder, "plots")
    want = ["attitude.png", "flight.png", "phase_planes.png", "rates.png", "risers.png"] + extra
    have = sorted(os.listdir(plots)) if os.path.isdir(plots) else []
    report = os.path.join(work, folder, "report.md")
    text = open(report).read() if os.path.exists(report) else ""
    check(r.returncode == 0 and all(w in have for w in want) and all(f"(plots/{w})" in text for w in want)
          and "min total AoA (deg)" in text,
          f"plot {folder}: {have}" + ("" if r.returncode == 0 else ": " + r.stderr.strip()[-300:]))
with open(os.path.join(work, "apex_run", "report.md")) as f:
    check("| apex forward | yes |" in f.read(), "the apex-forward run's report says so")
r = run("plot", "apex_run", "--case", "3")
check(refused(r, "--case picks a case of a campaign"), "plot RUN_DIR --case refused: " + r.stderr.strip())
os.makedirs(os.path.join(work, "empty"), exist_ok=True)
r = run("plot", "empty")
check(refused(r, "is neither a campaign folder", "nor a run folder"), "plot of an empty folder: " + r.stderr.strip())

# Progress: plain lines every 10 % off a terminal, a bar on one, nothing with --quiet.
r = run("mc", campaign, "--cases", "10", "--strategies", "baseline", "--threads", "2", "--out", "progress_lines")
lines = [l for l in r.stderr.splitlines() if l.startswith("mc: ")]
check(r.returncode == 0 and len(lines) == 10 and "\r" not in r.stderr and lines[-1].startswith("mc: 10/10 rows (100 %)")
      and all(re.match(r"mc: \d+/10 rows \(\d+ %\), [0-9.]+ rows/s", l) for l in lines),
      f"mc off a terminal: one line per 10 % ({len(lines)}): {lines[-1] if lines else r.stderr[-200:]}")
r = run("mc", campaign, "--cases", "3", "--strategies", "baseline", "--threads", "2", "--out", "progress_quiet", "--quiet")
check(r.returncode == 0 and r.stderr == "", "mc --quiet: nothing on stderr: " + repr(r.stderr[-200:]))
r = run("render", nominal, "--out", "progress.mp4", "--width", "160", "--height", "90", "--start", "60", "--end", "63")
frames = [l for l in r.stderr.splitlines() if l.startswith("render: ")]
check(r.returncode == 0 and frames and "91/91 frames (100 %)" in frames[-1], f"render's progress: {frames[-1:] or r.stderr[-200:]}")
master, slave = pty.openpty()
p = subprocess.Popen([chutesim, "mc", campaign, "--cases", "4", "--strategies", "baseline", "--threads", "2", "--out",
                      os.path.join(work, "progress_bar")], stdout=subprocess.DEVNULL, stderr=slave, cwd=work)
os.close(slave)
seen = b""
while True:
    try:
        chunk = os.read(master, 4096)
    except OSError:  # the child closed its side
        break
    if not chunk:
        break
    seen += chunk
p.wait(timeout=600)
os.close(master)
check(p.returncode == 0 and b"\rmc [" in seen and b"4/4 rows (100 %)" in seen and seen.endswith(b"\n"),
      f"mc on a terminal: a bar redrawn in place, its line ended: {seen[-120:]!r}")

# Help with value names and examples, each example a command the parser takes; the manual page
# from the same tables.
verbs = [l.split()[0] for l in run("--help").stdout.split("verbs:")[1].splitlines() if l.strip()]
manual = run("man")
check(manual.returncode == 0 and manual.stdout.startswith(".TH CHUTESIM 1"), "chutesim man writes a roff page")
examples = 0
for verb in verbs:
    h = run(verb, "--help")
    text = h.stdout
    check(h.returncode == 0 and f"usage: chutesim {verb}" in text, f"{verb} --help")
    check(f".SS {verb}\n" in manual.stdout, f"the manual page has {verb}")
    for option in re.findall(r"^  --([a-z-]+)", text, flags=re.M):
        if option != "help" and "\\-\\-" + option.replace("-", "\\-") not in manual.stdout:
            check(False, f"the manual page has {verb} --{option}")
    if "examples:" not in text:
        continue
    for line in text.split("examples:")[1].strip().splitlines():
        command = line.strip()
        if not command.startswith("chutesim ") or any(op in command for op in ("&&", "|", "<(", ">")):
            continue
        examples += 1
        args = command.split()[1:]
        r = run(*args, "--help")  # the parser checks every option of the example, then answers --help
        check(r.returncode == 0 and f"usage: chutesim {args[0]}" in r.stdout, f"the example parses: {command}: {r.stderr.strip()}")
check(examples >= 15, f"{examples} examples in the verbs' help")
r = run("render", "--help")
check("--out FILE.mp4" in r.stdout and "--width W" in r.stdout and ".webm" in r.stdout,
      "render --help names its values (FILE.mp4, W) and its containers")

# snapshots.csv at a coarser interval: the file shrinks in proportion and still renders.
sizes = {}
for label, extra in (("fine", []), ("coarse", ["--snapshot-every", "0.1"])):
    r = run("run", nominal, "--snapshots", *extra, "--out", "snap_" + label)
    path = os.path.join(work, "snap_" + label, "snapshots.csv")
    sizes[label] = os.path.getsize(path) if r.returncode == 0 and os.path.exists(path) else 0
check(sizes["coarse"] > 0 and 8 < sizes["fine"] / sizes["coarse"] < 12,
      f"--snapshot-every 0.1 s against the default 0.01 s: {sizes['fine']} -> {sizes['coarse']} bytes")
r = run("render", "--from", "snap_coarse", "--out", "coarse.mp4", "--width", "160", "--height", "90", "--quiet")
check(r.returncode == 0 and os.path.getsize(os.path.join(work, "coarse.mp4")) > 0, "a coarse run renders" +
      ("" if r.returncode == 0 else ": " + r.stderr.strip()[-200:]))
r = run("run", nominal, "--snapshot-every", "0.1", "--out", "snap_refused")
check(refused(r, "--snapshot-every needs --snapshots"), "--snapshot-every alone is refused: " + r.stderr.strip())

check.finish("first hour")
