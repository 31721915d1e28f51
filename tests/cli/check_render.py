#!/usr/bin/env python3
"""`chutesim render` end to end, run by ctest: a case to MP4 (codec, size, frame count, duration
checked with ffprobe), PNG frames, two strategies side by side, a recorded run rendered later, a
hostile output name, and bad options.

Usage: check_render.py CHUTESIM_BINARY SOURCE_DIR WORK_DIR
Every program is started with an argument vector (never a shell string).
"""
import os
import shutil
import struct
import subprocess
import sys

chutesim, source, work = sys.argv[1], sys.argv[2], sys.argv[3]
# The work folder is this test's own: cleared first, since output folders are never reused silently.
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
scene = os.path.join(source, "scenes", "drogue_failure.xml")
campaign = os.path.join(source, "scenes", "campaigns", "drogue_failure.xml")
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def run(*args, cwd=None):
    return subprocess.run([chutesim, *args], capture_output=True, text=True, timeout=900, cwd=cwd)


def fresh(name):
    path = os.path.join(work, name)
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def probe(path):
    out = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
                          "stream=codec_name,width,height,nb_read_frames:format=duration", "-of",
                          "default=noprint_wrappers=1", "file:" + path], capture_output=True, text=True).stdout
    return dict(line.split("=", 1) for line in out.splitlines() if "=" in line)


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    return struct.unpack(">II", head[16:24]) if head[:8] == b"\x89PNG\r\n\x1a\n" else None


# One case, 2 s at 10 fps from 59 s: 21 frames; the output name has spaces, quotes and ';'.
d = fresh("one")
name = "it's a \"clip\"; touch pwned.mp4"
r = run("render", scene, "--strategy", "baseline", "--out", name, "--width", "320", "--height", "180", "--fps", "10",
        "--start", "59", "--end", "61", "--frames", "frames", cwd=d)
check(r.returncode == 0, "render of one case: " + (r.stderr.strip()[-200:] or r.stdout.strip().splitlines()[-1]))
video = os.path.join(d, name)
p = probe(video) if os.path.exists(video) else {}
check(p.get("codec_name") == "h264" and p.get("width") == "320" and p.get("height") == "180",
      f"H.264 at 320x180: {p}")
check(p.get("nb_read_frames") == "21", f"21 frames ({p.get('nb_read_frames')})")
check(abs(float(p.get("duration", "0")) - 2.1) < 0.05, f"2.1 s of video ({p.get('duration')})")
check(not os.path.exists(os.path.join(d, "pwned")) and sorted(os.listdir(d)) == sorted([name, "frames"]),
      "the hostile name gave exactly that file and ran nothing")
frames = sorted(os.listdir(os.path.join(d, "frames")))
check(len(frames) == 21 and png_size(os.path.join(d, "frames", frames[0])) == (320, 180), "--frames wrote 21 PNGs of 320x180")

# Two strategies side by side on a common clock.
d = fresh("compare")
r = run("render", "--compare", campaign, "--case", "3", "--strategies", "baseline,predictor", "--out",
        os.path.join(d, "compare.mp4"), "--width", "640", "--height", "180", "--fps", "5", "--camera", "wide")
p = probe(os.path.join(d, "compare.mp4")) if r.returncode == 0 else {}
check(r.returncode == 0 and p.get("width") == "640" and int(p.get("nb_read_frames", "0")) > 10,
      "--compare renders two strategies side by side: " + (r.stderr.strip()[-200:] or str(p)))

# A recorded run rendered later.
d = fresh("from")
r1 = run("run", scene, "--strategy", "predictor", "--snapshots", "--out", os.path.join(d, "run"))
check(r1.returncode == 0 and os.path.exists(os.path.join(d, "run", "snapshots.csv")), "run --snapshots writes snapshots.csv")
r2 = run("render", "--from", os.path.join(d, "run"), "--out", os.path.join(d, "later.mp4"), "--width", "320",
         "--height", "180", "--fps", "5", "--camera", "side")
p = probe(os.path.join(d, "later.mp4")) if r2.returncode == 0 else {}
check(r2.returncode == 0 and p.get("codec_name") == "h264", "render --from a recorded run: " + (r2.stderr.strip()[-200:] or str(p)))

# A campaign's worst row rendered after the campaign (1280x720, the default span).
d = fresh("worst")
w = run("mc", campaign, "--cases", "1", "--strategies", "time,baseline", "--threads", "1", "--out", d, "--render-worst", "1")
videos = sorted(os.listdir(os.path.join(d, "render"))) if os.path.isdir(os.path.join(d, "render")) else []
p = probe(os.path.join(d, "render", videos[0])) if len(videos) == 1 else {}
check(w.returncode == 0 and len(videos) == 1 and videos[0].startswith("case_0_")
      and p.get("width") == "1280" and int(p.get("nb_read_frames", "0")) > 100,
      f"mc --render-worst 1 renders the worst row: {videos} {p} " + w.stderr.strip()[-150:])
with open(os.path.join(d, "cases.csv")) as f:
    rows = [line.split(",") for line in f.read().splitlines()[1:]]
header = open(os.path.join(d, "cases.csv")).readline().strip().split(",")
im = header.index("min_alpha_total_deg")
worst = min(rows, key=lambda r: float(r[im]))
check(videos == [f"case_{worst[0]}_{worst[1]}.mp4"], f"it is the row of lowest min total AoA ({worst[0]} {worst[1]})")

# Bad options are usage errors (exit 2), before anything is flown.
for args, what in ((["render", scene, "--out", "x.mp4", "--width", "321"], "an odd width"),
                   (["render", scene, "--out", "x.mp4", "--camera", "top"], "an unknown camera"),
                   (["render", scene], "no --out"),
                   (["render", "--compare", scene, "--strategies", "baseline", "--out", "x.mp4"], "one strategy to compare")):
    b = run(*args, cwd=fresh("bad"))
    check(b.returncode == 2, f"{what} exits 2 ({b.returncode}): {b.stderr.strip()[:100]}")
missing = run("render", "--from", os.path.join(work, "no_such_run"), "--out", "x.mp4", cwd=fresh("bad"))
check(missing.returncode != 0 and "no_such_run" in missing.stderr, "a missing run folder is named: " + missing.stderr.strip()[:100])

print(f"render: {len(failures)} failed" if failures else "render: all checks passed")
sys.exit(1 if failures else 0)
