#!/usr/bin/env python3
"""End-to-end checks of the chutesim command line, run by ctest.

Usage: check_cli.py CHUTESIM_BINARY SOURCE_DIR WORK_DIR
Every program is started with an argument vector (never a shell string).
"""
import csv
import json
import shutil
import os
import subprocess
import sys

chutesim, source, work = sys.argv[1], sys.argv[2], sys.argv[3]
# The work folder is this test's own: cleared first, since output folders are never reused silently.
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def run(*args):
    return subprocess.run([chutesim, *args], cwd=source, capture_output=True, text=True, timeout=300)


# The "done when" figures from chutesim info --json on the drogue-failure scene
# (targets from vehicle.md and the paper: trim 165 +- 1, hang 147 +- 2, Mach 0.15-0.25, T 1.8-2.6 s).
info = run("info", "--json", "scenes/drogue_failure.xml")
check(info.returncode == 0, "info --json exits 0")
d = json.loads(info.stdout)
check(abs(d["trim_alpha_deg"] - 165.0) <= 1.0, f"trim_alpha_deg {d['trim_alpha_deg']:.3f} within 165 +- 1")
check(abs(d["hang_alpha_deg"] - 147.0) <= 2.0, f"hang_alpha_deg {d['hang_alpha_deg']:.3f} within 147 +- 2")
check(0.15 <= d["mach"] <= 0.25, f"mach {d['mach']:.3f} in 0.15-0.25")
check(1.8 <= d["period_alpha_s"] <= 2.6, f"period_alpha_s {d['period_alpha_s']:.3f} in 1.8-2.6")
for key in ("trim_beta_deg", "stability_limit_low_deg", "stability_limit_high_deg", "descent_speed_mps",
            "qbar_Pa", "period_beta_s", "period_free_alpha_s"):
    check(key in d, f"info reports {key}")

# chutesim run writes the three files with the required columns and keys, into a path with spaces.
out = os.path.join(work, "run out; with spaces")
r = run("run", "scenes/drogue_failure.xml", "--out", out, "--seed", "3")
check(r.returncode == 0, "run exits 0")
check("release (physical)" in r.stdout and "min total AoA" in r.stdout, "run prints its summary table")
with open(os.path.join(out, "timeseries.csv"), newline="") as f:
    header = next(csv.reader(f))
for col in ("t_s", "alt_m", "speed_mps", "mach", "qbar_Pa", "alpha_deg", "beta_deg", "alpha_total_deg",
            "p_dps", "q_dps", "r_dps", "phase", "T_drogue_1_N", "T_main_1_N"):
    check(col in header, f"timeseries.csv has {col}")
with open(os.path.join(out, "events.csv"), newline="") as f:
    events = [row["event"] for row in csv.DictReader(f)]
for ev in ("mortar_fire", "line_stretch", "window_open", "release_command", "release", "bag_extraction", "disreef", "end"):
    check(ev in events, f"events.csv has {ev}")
with open(os.path.join(out, "summary.json")) as f:
    s = json.load(f)
for key in ("release_time_s", "min_alpha_total_deg", "apex_forward", "alpha_at_bag_extraction_deg",
            "beta_at_bag_extraction_deg", "peak_riser_tension_N", "energy_at_release_J"):
    check(key in s, f"summary.json has {key}")
check(s["energy_at_release_J"] >= 0, "energy at release is not negative (eq. 30 sign)")
check(abs(s["release_time_s"] - s["window_open_time_s"] - 0.07) < 1e-9, "time strategy releases at window open + latency")

# Every strategy, through the command line, releases inside the window (issue: end to end).
for strategy in ("time", "baseline", "modified", "predictor"):
    sout = os.path.join(work, "strategy_" + strategy)
    rs = run("run", "scenes/drogue_failure.xml", "--strategy", strategy, "--out", sout)
    with open(os.path.join(sout, "summary.json")) as f:
        sj = json.load(f)
    inside = sj["window_open_time_s"] <= sj["release_command_time_s"] <= sj["window_open_time_s"] + 5.0
    check(rs.returncode == 0 and sj["strategy"] == strategy and inside,
          f"run --strategy {strategy} releases inside the window ({sj['release_reason']} at "
          f"+{sj['release_command_time_s'] - sj['window_open_time_s']:.3f} s)")
p = run("predict", "scenes/drogue_failure.xml", "--alpha", "150", "--beta", "2", "--rates", "5,-10,8",
        "--qbar", "2200", "--vinf", "68", "--window", "5", "--curve", os.path.join(work, "curve.csv"))
pj = json.loads(p.stdout)
check(p.returncode == 0 and 0 <= pj["t_go_s"] <= 5 and pj["energy_min_J"] <= pj["energy_now_J"] and pj["steps"] > 0,
      "predict prints t_go_s, energy_now_J >= energy_min_J, steps")
with open(os.path.join(work, "curve.csv")) as f:
    curve = list(csv.DictReader(f))
# The t = 0 point and one point per 25 ms predictor step across the 5 s window.
check(len(curve) == round(5.0 / 0.025) + 1 and list(curve[0].keys()) == ["t_s", "alpha_deg", "beta_deg", "p_dps", "q_dps", "r_dps", "energy_J"],
      f"predict --curve writes the trajectory ({len(curve)} points)")

# Determinism through the real file writer: the same seed gives a byte-identical timeseries.csv.
out2 = os.path.join(work, "run2")
run("run", "scenes/drogue_failure.xml", "--out", out2, "--seed", "3")
with open(os.path.join(out, "timeseries.csv"), "rb") as a, open(os.path.join(out2, "timeseries.csv"), "rb") as b:
    check(a.read() == b.read(), "same scene and seed: byte-identical timeseries.csv")

# Bad input: one line naming file and line, exit code 2, no crash.
bad = os.path.join(work, "bad.xml")
with open(bad, "w") as f:
    f.write('<scene>\n  <include file="%s"/>\n  <vehicle><mass value="-5" unit="kg"/></vehicle>\n</scene>\n'
            % os.path.join(source, "scenes", "drogue_failure.xml"))
b = run("validate", bad)
lines = [l for l in b.stderr.splitlines() if l.strip()]
check(b.returncode == 2, "validate of a negative mass exits 2")
check(len(lines) == 1 and "bad.xml:3" in lines[0] and "<mass>" in lines[0], "the error is one line naming file:line and <mass>: " + (lines[0] if lines else ""))
missing = run("run", os.path.join(work, "no such scene.xml"))
check(missing.returncode == 2, "a missing scene exits 2")
check(run("run", "scenes/drogue_failure.xml", "--bogus").returncode == 2, "an unknown option exits 2")
# A NaN injected in an aero-table entry stops the run before it starts, naming the table and line.
tables = os.path.join(work, "nan tables")
os.makedirs(tables, exist_ok=True)
for name in ("static_alpha.csv", "static_beta.csv", "damping.csv"):
    shutil.copy(os.path.join(source, "assets", "aero", name), tables)
with open(os.path.join(tables, "damping.csv")) as f:
    rows = f.read().splitlines()
data_lines = [i for i, l in enumerate(rows) if l and not l.startswith("#")]
bad_line = data_lines[40]  # a data row well inside the table
rows[bad_line] = rows[bad_line].split(",")[0] + ",nan"
with open(os.path.join(tables, "damping.csv"), "w") as f:
    f.write("\n".join(rows) + "\n")
nan_scene = os.path.join(work, "nan_table.xml")
with open(nan_scene, "w") as f:
    f.write('<scene>\n  <include file="%s"/>\n  <vehicle><aero static_alpha="%s" static_beta="%s" damping="%s"/></vehicle>\n</scene>\n'
            % (os.path.join(source, "scenes", "drogue_failure.xml"), os.path.join(tables, "static_alpha.csv"),
               os.path.join(tables, "static_beta.csv"), os.path.join(tables, "damping.csv")))
n = run("run", nan_scene, "--out", os.path.join(work, "nan_run"))
err = [l for l in n.stderr.splitlines() if l.strip()]
check(n.returncode == 2, f"a NaN table entry exits 2 (got {n.returncode})")
check(len(err) == 1 and "damping.csv:%d" % (bad_line + 1) in err[0], "the NaN is reported at the table's file and line: " + (err[0] if err else ""))

# A numerical fault (here an absurd mortar speed flings the drogue beyond any physical speed) stops
# the case with a diagnostic naming the body, records it in summary.json, and exits 3.
fault_scene = os.path.join(work, "fault.xml")
with open(fault_scene, "w") as f:
    f.write('<scene>\n  <include file="%s"/>\n  <parachute name="drogue"><deploy mortar_speed="1e5 m/s"/></parachute>\n</scene>\n'
            % os.path.join(source, "scenes", "drogue_failure.xml"))
fault_out = os.path.join(work, "fault_run")
fr = run("run", fault_scene, "--out", fault_out)
check(fr.returncode == 3, f"a numerical fault exits 3 (got {fr.returncode})")
check("drogue_1" in fr.stderr and "speed" in fr.stderr, "the fault names the body and what went wrong: " + fr.stderr.strip())
with open(os.path.join(fault_out, "summary.json")) as f:
    fs = json.load(f)
check(fs["outcome"] == "numeric_fault" and "drogue_1" in fs["diagnostic"], "summary.json records the fault")

# The campaign benchmark runs (its figures are measurements, printed, never asserted).
bc = run("bench", "--campaign", "scenes/campaigns/drogue_failure.xml", "--cases", "2", "--threads", "1,2")
check(bc.returncode == 0 and "1 thread" in bc.stdout and "speed-up 1 -> 2 threads" in bc.stdout and "us/step" in bc.stdout,
      "bench --campaign prints its per-thread-count lines and the speed-up")
check(run("bench", "--campaign", "scenes/campaigns/drogue_failure.xml", "--threads", "0").returncode == 2,
      "bench --campaign with a bad thread list exits 2")
# The step's breakdown (issue 19): every stage of Simulation::step, and their sum beside the whole.
bs = run("bench", "scenes/drogue_failure.xml", "--repeats", "1")
stages = ("deployment sequence", "navigation and flight software", "recording", "air loads", "physics (risers, Bullet)",
          "contact records", "capsule air data", "fault check, run end", "loads and metrics")
check(bs.returncode == 0 and all(s in bs.stdout for s in stages) and "sum" in bs.stdout and "per clock reading" in bs.stdout,
      "bench prints the step stage by stage: " + bs.stdout[-400:])

# A message quotes at most about 60 characters of the offending input (issue 13: one error line
# repeated a 7 MB attribute value; a table path naming another file printed its first line).
huge = os.path.join(work, "huge_value.xml")
with open(huge, "w") as f:
    f.write('<?xml version="1.0"?>\n<scene title="t">\n  <include file="' + os.path.join(source, "scenes", "drogue_failure.xml")
            + '"/>\n  <release strategy="' + "x" * (7 * 1024 * 1024) + '"/>\n</scene>\n')
h = run("validate", huge)
lines = [line for line in h.stderr.splitlines() if line.strip()]
check(h.returncode == 2 and len(lines) == 1 and len(lines[0]) < 400 and "7340032 bytes" in lines[0],
      f"a 7 MB attribute value is quoted bounded: {len(lines[0]) if lines else 0} chars: {lines[0][:160] if lines else ''}")
not_table = os.path.join(work, "not_a_table")
os.makedirs(not_table, exist_ok=True)
for name in ("static_alpha.csv", "static_beta.csv", "damping.csv"):
    with open(os.path.join(not_table, name), "w") as f:
        f.write("root:" + "x" * 5000 + ",secret\n1,2\n")
nt = os.path.join(work, "not_table.xml")
with open(nt, "w") as f:
    f.write('<scene>\n  <include file="%s"/>\n  <vehicle><aero static_alpha="%s" static_beta="%s" damping="%s"/></vehicle>\n</scene>\n'
            % (os.path.join(source, "scenes", "drogue_failure.xml"), *(os.path.join(not_table, n)
               for n in ("static_alpha.csv", "static_beta.csv", "damping.csv"))))
t = run("validate", nt)
lines = [line for line in t.stderr.splitlines() if line.strip()]
check(t.returncode == 2 and len(lines) == 1 and len(lines[0]) < 600,
      f"a table that is another file is reported bounded: {len(lines[0]) if lines else 0} chars: {lines[0][:160] if lines else ''}")

# Integer options are range-checked, never wrapped (issue 13: --threads 4294967297 ran one thread,
# plot --case 2^64-1 flew case -1); a prediction that is not finite is refused, not printed as nan.
for args, expect in [(("mc", "scenes/campaigns/drogue_failure.xml", "--cases", "2", "--threads", "4294967297"),
                      "option --threads must be 1 to 256, got 4294967297"),
                     (("mc", "scenes/campaigns/drogue_failure.xml", "--cases", "18446744073709551617"),
                      "option --cases wants a whole number"),
                     (("stress", "scenes/stress/cdt2_like.xml", "--grid", "alpha_deg=150", "--threads", "4294967297"),
                      "option --threads must be 1 to 256"),
                     (("run", "scenes/nominal.xml", "--case", "18446744073709551615"), "option --case must be 0 to 9999999"),
                     (("render", "scenes/nominal.xml", "--out", os.path.join(work, "never.mp4"), "--case", "4294967296"),
                      "option --case must be 0 to 9999999")]:
    r = run(*args)
    check(r.returncode == 2 and expect in r.stderr, f"{' '.join(args[:1] + args[-2:])} is refused: {r.stderr.strip()[:120]}")
p = run("predict", "scenes/nominal.xml", "--alpha", "150", "--beta", "0", "--rates", "1e300,0,0", "--qbar", "2000",
        "--vinf", "70", "--window", "3")
check(p.returncode == 1 and "nan" not in p.stdout and "not finite" in p.stderr,
      f"predict with overflowing rates is refused, no nan printed: exit {p.returncode}, {p.stdout.strip()[:80]}")

# Each verb's help comes from its one option table: every option listed below is in the usage
# lines too, with a value name (SCENE, N, HZ), never a bare VALUE.
import re
for verb in ("run", "info", "validate", "bench", "predict", "mc", "merge", "plot", "render", "stress", "completion"):
    h = run(verb, "--help")
    check(h.returncode == 0 and "usage: chutesim " + verb in h.stdout, f"{verb} --help")
    usage, _, rest = h.stdout.partition("\n\n")
    listed = re.findall(r"^  --([a-z-]+)", h.stdout, re.M)
    check("VALUE" not in h.stdout, f"{verb} --help names its values")
    missing = [o for o in listed if o != "help" and "--" + o not in usage]
    check(listed and not missing, f"{verb} --help: every listed option is in the usage lines (missing: {missing})")
# Shell completion comes from the same tables: loaded into bash, it completes verbs, a verb's
# options and an option's choices.
import shlex
script = os.path.join(work, "completion.bash")
comp = run("completion", "bash")
check(comp.returncode == 0 and "_chutesim" in comp.stdout, "completion bash prints a script")
with open(script, "w") as f:
    f.write(comp.stdout)
def complete(words):
    cmd = (f"source {shlex.quote(script)}; COMP_WORDS=({' '.join(shlex.quote(w) for w in words)}); "
           f"COMP_CWORD={len(words) - 1}; _chutesim; printf '%s\\n' \"${{COMPREPLY[@]}}\"")
    r = subprocess.run(["bash", "-c", cmd], capture_output=True, text=True)
    return r.stdout.split()
check(complete(["chutesim", "st"]) == ["stress"], f"completes a verb: {complete(['chutesim', 'st'])}")
check(complete(["chutesim", "run", "--st"]) == ["--strategy"], f"completes an option: {complete(['chutesim', 'run', '--st'])}")
check(complete(["chutesim", "run", "--sn"]) == ["--snapshots", "--snapshot-every"],
      f"offers every option of a shared start: {complete(['chutesim', 'run', '--sn'])}")
check(complete(["chutesim", "render", "--camera", ""]) == ["chase", "side", "wide", "canopies"],
      f"completes an option's choices: {complete(['chutesim', 'render', '--camera', ''])}")
check(run("completion", "zsh").returncode == 2, "completion for an unknown shell is refused")

# A required option is named when it is missing; an operand count is checked.
r = run("mc", "scenes/nominal.xml")
check(r.returncode == 2 and "needs --cases N" in r.stderr, "mc without --cases names it: " + r.stderr.strip())
r = run("bench", "scenes/nominal.xml", "scenes/nominal.xml")
check(r.returncode == 2 and "at most one SCENE" in r.stderr, "bench with two scenes is refused: " + r.stderr.strip())
r = run("render", "--from", work, "--seed", "3", "--out", os.path.join(work, "x.mp4"))
check(r.returncode == 2 and "--seed" in r.stderr, "render --from refuses an option that would fly another run: " + r.stderr.strip())

print(f"cli: {len(failures)} failed" if failures else "cli: all checks passed")
sys.exit(1 if failures else 0)
