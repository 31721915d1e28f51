#!/usr/bin/env python3
"""What chutesim reads back (issue 13), run by ctest: campaign identity by content, and the checked
reading of every file it reads back.

- Identity: a campaign is what it flies. The same scene from another folder (another checkout) is
  the same campaign: its shards merge and --resume continues it. A scene, an included file or a table
  edited between shards is another campaign: merge, --resume, plot and stress --resume refuse it and
  name what differs.
- Numbers: a bad number in a shard, a resume file, a campaign.json or a recorded run is refused with
  its file, line and column, exit 2; a case index of 999999999999 is refused before it sizes anything.
- JSON: every JSON file the commands wrote parses with a strict parser (no NaN, no Infinity).

Usage: check_campaign_inputs.py CHUTESIM_BINARY SOURCE_DIR WORK_DIR
Every program is started with an argument vector (never a shell string).
"""
import json
import os
import re
import shutil
import subprocess
import sys

from harness import Checks

chutesim, source, work = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
check = Checks(work)


def run(args):
    return subprocess.run([chutesim, *args], capture_output=True, text=True, timeout=1800)


def first_line(r):
    lines = [line for line in r.stderr.splitlines() if line.strip()]
    return lines[0] if lines else ""


def checkout(name):
    """A copy of the scenes and assets, as another checkout of the project would hold them."""
    root = os.path.join(work, name)
    for part in ("scenes", "assets"):
        shutil.copytree(os.path.join(source, part), os.path.join(root, part))
    return root


def edit(path, old, new):
    """Replaces old by new in the file; returns what the file held, for restore()."""
    with open(path) as f:
        text = f.read()
    assert old in text, f"{old!r} not in {path}"
    with open(path, "w") as f:
        f.write(text.replace(old, new, 1))
    return text


def restore(path, text):
    with open(path, "w") as f:
        f.write(text)


def rewrite_line(path, number, change):
    """Line `number` (1-based) of a file replaced by change(line)."""
    with open(path) as f:
        lines = f.read().splitlines(True)
    lines[number - 1] = change(lines[number - 1])
    with open(path, "w") as f:
        f.writelines(lines)


def copy(folder, name):
    d = os.path.join(work, name)
    shutil.copytree(folder, d)
    lock = os.path.join(d, ".chutesim.lock")
    if os.path.exists(lock):
        os.remove(lock)
    return d


def strict_json(path):
    """The file parsed as JSON, refusing NaN and Infinity (which Python's json accepts by default)."""
    def refuse(name):
        raise ValueError(f"{name} is not JSON")
    with open(path) as f:
        return json.load(f, parse_constant=refuse)


a, b = checkout("checkout_a"), checkout("checkout_b")
scene_in = lambda root: os.path.join(root, "scenes", "campaigns", "drogue_failure.xml")
mc = ["--cases", "4", "--strategies", "time,baseline"]

# --- identity: the same content from another path is one campaign.
shard0 = os.path.join(work, "shard_0")
shard1_b = os.path.join(work, "shard_1_b")
check(run(["mc", scene_in(a), *mc, "--shard", "0/2", "--out", shard0]).returncode == 0, "shard 0/2 from checkout a")
check(run(["mc", scene_in(b), *mc, "--shard", "1/2", "--out", shard1_b]).returncode == 0, "shard 1/2 from checkout b")
manifest = strict_json(os.path.join(shard0, "campaign.json"))
check(re.fullmatch(r"[0-9a-f]{64}", manifest.get("digest", "")) is not None
      and set(manifest.get("inputs", {})) >= {"scene", "static_alpha table", "static_beta table", "damping table"}
      and manifest.get("program", "").startswith("chutesim "),
      f"campaign.json holds the digest, the inputs' digests and the program: {sorted(manifest)}")
r = run(["merge", shard0, shard1_b, "--out", os.path.join(work, "merged_ab")])
check(r.returncode == 0, f"shards of one scene from two checkouts merge: exit {r.returncode}, {first_line(r)[:160]}")
resumed = copy(shard0, "resume_from_b")
r = run(["mc", scene_in(b), *mc, "--shard", "0/2", "--out", resumed, "--resume"])
check(r.returncode == 0, f"--resume of the same content from another path continues: exit {r.returncode}, {first_line(r)[:160]}")

# --- identity: an edited dispersion (in an included file) is another campaign.
dispersions = os.path.join(b, "scenes", "campaigns", "base", "dispersions.xml")
with open(dispersions) as f:
    text = f.read()
m = re.search(r'(min|low|sigma|max|high)="([0-9.]+)', text)
unedited = edit(dispersions, m.group(0), f'{m.group(1)}="{float(m.group(2)) * 1.5 + 0.01:g}')
shard1_edited = os.path.join(work, "shard_1_edited")
check(run(["mc", scene_in(b), *mc, "--shard", "1/2", "--out", shard1_edited]).returncode == 0, "shard 1/2 after the edit")
r = run(["merge", shard0, shard1_edited, "--out", os.path.join(work, "merged_edited")])
check(r.returncode != 0 and "the content of the scene differs" in first_line(r)
      and not os.path.exists(os.path.join(work, "merged_edited", "cases.csv")),
      f"merge refuses a shard flown after a dispersion was edited: {first_line(r)[:200]}")
r = run(["mc", scene_in(b), *mc, "--shard", "0/2", "--out", copy(shard0, "resume_edited"), "--resume"])
check(r.returncode != 0 and "holds another campaign (the content of the scene differs" in first_line(r),
      f"--resume after the edit is refused: {first_line(r)[:200]}")

restore(dispersions, unedited)

# --- identity: an edited table is another campaign, named as such; plot refuses a stale campaign.
damping = os.path.join(a, "assets", "aero", "damping.csv")
unedited = edit(damping, "\n", "\n# edited after the campaign\n")
r = run(["mc", scene_in(a), *mc, "--shard", "0/2", "--out", copy(shard0, "resume_table"), "--resume"])
check(r.returncode != 0 and "the content of the damping table differs" in first_line(r),
      f"--resume after a table was edited is refused, naming it: {first_line(r)[:200]}")
r = run(["plot", copy(shard0, "plot_stale"), "--case", "0"])
check(r.returncode != 0 and "no longer flies the campaign" in first_line(r) and "damping table" in first_line(r),
      f"plot refuses to fly a case of a campaign whose table was edited: {first_line(r)[:200]}")
restore(damping, unedited)

# --- identity: a stress sweep is identified the same way.
short = os.path.join(b, "scenes", "stress", "short.xml")
with open(short, "w") as f:
    f.write('<?xml version="1.0"?>\n<scene title="CDT-2-like, 3 s">\n  <include file="cdt2_like.xml"/>\n'
            '  <sequence max_time="3 s"/>\n</scene>\n')
sweep = ["--grid", "alpha_deg=180", "--event", "drogue_mortar", "--threads", "1", "--no-plots"]
sweep_dir = os.path.join(work, "sweep")
check(run(["stress", short, *sweep, "--out", sweep_dir]).returncode == 0, "a one-point sweep")
unedited = edit(short, 'max_time="3 s"', 'max_time="3.5 s"')
r = run(["stress", short, *sweep, "--out", sweep_dir, "--resume"])
check(r.returncode != 0 and "holds another sweep (the content of the scene differs)" in first_line(r),
      f"stress --resume after the scene was edited is refused: {first_line(r)[:200]}")
restore(short, unedited)

# --- numbers read back: file, line and column; nothing sized by a number from a file.
def merge_with_row(name, change, line=2):
    d = copy(shard0, name)
    rewrite_line(os.path.join(d, "cases.csv"), line, change)
    return run(["merge", d, shard1_b, "--out", os.path.join(work, name + "_merged")])

cases0 = os.path.join(shard0, "cases.csv")
r = merge_with_row("bad_case", lambda l: "x1" + l[l.index(","):])
check(r.returncode == 2 and re.search(r"bad_case/cases\.csv:2:1: <case>: 'x1' is not an integer", first_line(r)),
      f"a case that is no integer in a shard: file, line and column: {first_line(r)[:200]}")
r = merge_with_row("huge_case", lambda l: "999999999999" + l[l.index(","):])
check(r.returncode == 2 and "huge_case/cases.csv:2:1: <case>: '999999999999' is out of range [0, 3]" in first_line(r),
      f"a case index of 999999999999 is refused before it sizes anything: {first_line(r)[:200]}")
r = merge_with_row("other_shard", lambda l: "1" + l[l.index(","):])
check(r.returncode == 2 and "case 1 is not of shard 0/2" in first_line(r), f"a row of another shard: {first_line(r)[:200]}")
d = copy(shard0, "bad_resume")
rewrite_line(os.path.join(d, "cases.csv"), 3, lambda l: "2e0" + l[l.index(","):])
r = run(["mc", scene_in(b), *mc, "--shard", "0/2", "--out", d, "--resume"])
check(r.returncode == 2 and "bad_resume/cases.csv:3:1: <case>: '2e0' is not an integer" in first_line(r),
      f"a bad number in the file to resume: {first_line(r)[:200]}")
d = copy(shard0, "torn_manifest")
with open(os.path.join(d, "campaign.json")) as f:
    text = f.read()
with open(os.path.join(d, "campaign.json"), "w") as f:
    f.write(text[: len(text) // 2])
r = run(["merge", d, shard1_b, "--out", os.path.join(work, "torn_manifest_merged")])
check(r.returncode == 2 and re.search(r"torn_manifest/campaign\.json:\d+:\d+: not valid JSON", first_line(r)),
      f"a torn campaign.json: its line and column: {first_line(r)[:200]}")
d = copy(shard0, "huge_manifest")
edit(os.path.join(d, "campaign.json"), '"cases": 4', '"cases": 999999999999')
r = run(["merge", d, shard1_b, "--out", os.path.join(work, "huge_manifest_merged")])
check(r.returncode == 2 and '"cases" is out of range [1, 10000000]' in first_line(r),
      f"campaign.json cases out of range: {first_line(r)[:200]}")
d = copy(shard0, "hand_edited_manifest")
edit(os.path.join(d, "campaign.json"), '"seed": 1', '"seed": 2')
r = run(["merge", d, os.path.join(work, "merged_ab"), "--out", os.path.join(work, "hand_edited_merged")])
check(r.returncode == 2 and "the digest does not match the fields" in first_line(r),
      f"a campaign.json edited by hand: {first_line(r)[:200]}")
d = copy(sweep_dir, "bad_sweep_point")
rewrite_line(os.path.join(d, "runs.csv"), 2, lambda l: "99999999" + l[l.index(","):])
r = run(["stress", short, *sweep, "--out", d, "--resume"])
check(r.returncode == 2 and "bad_sweep_point/runs.csv:2:1: <point>: '99999999' is out of range [0, 0]" in first_line(r),
      f"a sweep point out of the grid on resume: {first_line(r)[:200]}")

# --- the plot script reads numbers as strictly (what Python's float() would also take is refused).
plot_python = os.environ.get("CHUTESIM_PYTHON") or ("/usr/bin/python3" if os.path.exists("/usr/bin/python3") else "python3")
merged = os.path.join(work, "merged_ab")
check(os.path.isfile(os.path.join(merged, "cases.csv")), "the merged campaign for the plot checks")
for bad in ("1_0", "abc") if os.path.isfile(os.path.join(merged, "cases.csv")) else ():
    d = copy(merged, f"plot_bad_{bad}")
    path = os.path.join(d, "cases.csv")
    with open(path) as f:
        lines = f.read().splitlines(True)
    header = lines[0].rstrip("\n").split(",")
    k = header.index("min_alpha_total_deg")
    row = lines[1].rstrip("\n").split(",")
    column = sum(len(field) + 1 for field in row[:k]) + 1
    row[k] = bad
    lines[1] = ",".join(row) + "\n"
    with open(path, "w") as f:
        f.writelines(lines)
    p = subprocess.run([plot_python, os.path.join(source, "tools", "plot_campaign.py"), d, "--case", "0"],
                       capture_output=True, text=True, timeout=600)
    check(p.returncode != 0 and f"plot: {path}:2:{column}: '{bad}' is not a number" in p.stderr,
          f"the plot script refuses a min total AoA of {bad!r} at its place: {p.stderr.strip()[-160:]}")

# --- a recorded run read back (render --from): its summary.json and events.csv.
recorded = os.path.join(work, "recorded")
nominal = os.path.join(source, "scenes", "nominal.xml")
check(run(["run", nominal, "--out", recorded, "--snapshots"]).returncode == 0, "a recorded run")
torn_run = copy(recorded, "torn_summary")
with open(os.path.join(torn_run, "summary.json")) as f:
    text = f.read()
with open(os.path.join(torn_run, "summary.json"), "w") as f:
    f.write(text[: len(text) // 3])
r = run(["render", "--from", torn_run, "--out", os.path.join(work, "torn.mp4")])
check(r.returncode == 2 and re.search(r"torn_summary/summary\.json:\d+:\d+: not valid JSON", first_line(r)),
      f"render --from a torn summary.json: {first_line(r)[:200]}")
bad_events = copy(recorded, "bad_events")
events = os.path.join(bad_events, "events.csv")
with open(events) as f:
    lines = f.read().splitlines(True)
k = next(i for i, l in enumerate(lines) if ",window_close," in l)
lines[k] = "1.5.2" + lines[k][lines[k].index(","):]
with open(events, "w") as f:
    f.writelines(lines)
r = run(["render", "--from", bad_events, "--out", os.path.join(work, "bad_events.mp4")])
check(r.returncode == 2 and f"bad_events/events.csv:{k + 1}:1: <t_s>: '1.5.2' is not a number" in first_line(r),
      f"render --from an events.csv with a bad time: {first_line(r)[:200]}")

# --- every JSON file written above is valid JSON (a strict parser: no NaN, no Infinity).
written = [os.path.join(d, f) for d, _, files in os.walk(work) for f in files if f.endswith(".json")
           and not any(part in d for part in ("torn_", "huge_", "hand_edited", "checkout_"))]
bad = []
for path in written:
    try:
        strict_json(path)
    except ValueError as e:
        bad.append(f"{os.path.relpath(path, work)}: {e}")
check(len(written) >= 8 and not bad, f"{len(written)} JSON files written, all strict JSON: {bad[:3]}")

check.finish("campaign-input")
