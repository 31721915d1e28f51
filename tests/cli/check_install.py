#!/usr/bin/env python3
"""The installed tree (issue 16), run by ctest: `cmake --install` to a prefix, the prefix moved, and
the moved install flying an installed scene from another working directory (its files identical to
the build's), plotting a campaign and rendering; `--version` naming the data folder in use;
CHUTESIM_DATA_DIR overriding it; a missing data folder a one-line error; and no source-tree or
build-tree path inside the installed binary.

Usage: check_install.py CMAKE BUILD_DIR SOURCE_DIR WORK_DIR release|sanitized
Every program is started with an argument vector (never a shell string).
"""
import filecmp
import os
import shutil
import subprocess
import sys

from harness import Checks

cmake, build, source, work, flavour = sys.argv[1:6]
check = Checks(work)


def run(program, *args, cwd=None, env=None):
    return subprocess.run([program, *args], capture_output=True, text=True, timeout=900, cwd=cwd, env=env)


def tail(r):
    return (r.stderr.strip() or r.stdout.strip())[-300:]


# Install, then move the prefix: nothing may point back at where it was installed.
first = os.path.join(work, "first")
r = run(cmake, "--install", build, "--prefix", first)
check(r.returncode == 0, "cmake --install: " + tail(r))
prefix = os.path.join(work, "moved", "prefix")
os.makedirs(os.path.dirname(prefix))
shutil.move(first, prefix)
binary = os.path.join(prefix, "bin", "chutesim")
share = os.path.join(prefix, "share", "chutesim")
for needed in ("scenes/nominal.xml", "scenes/campaigns/drogue_failure.xml", "assets/mesh/capsule.obj",
               "assets/aero/static_alpha.csv", "tools/plot_campaign.py", "tools/plot_stress.py"):
    check(os.path.isfile(os.path.join(share, needed)), "installed: share/chutesim/" + needed)

# No path of the source or build tree compiled into the installed binary. A sanitizer build (never
# installed for use) keeps its sources' absolute names in the sanitizers' own diagnostics, which
# -ffile-prefix-map does not reach in GCC 12: there the check is reported, not applied.
with open(binary, "rb") as f:
    image = f.read()
for tree in (os.path.realpath(source), os.path.realpath(build)):
    if flavour == "release":
        check(tree.encode() not in image, "the installed binary holds no path of " + tree)
    else:
        print("skip the installed binary's paths in a sanitizer build (" + str(image.count(tree.encode())) + " of " + tree + ")")

# --version: the version and the data folder in use.
env = {k: v for k, v in os.environ.items() if k != "CHUTESIM_DATA_DIR"}
r = run(binary, "--version", env=env)
check(r.returncode == 0 and r.stdout.startswith("chutesim "), "--version: " + tail(r))
check("data: " + os.path.realpath(share) + " (installed)" in r.stdout, "--version names the moved data folder: " + r.stdout.strip())

# An installed scene flown from another working directory, identical to the build's binary on the source scene.
elsewhere = os.path.join(work, "elsewhere")
os.makedirs(elsewhere)
r = run(binary, "run", os.path.join(share, "scenes", "nominal.xml"), "--out", "run", cwd=elsewhere, env=env)
check(r.returncode == 0, "installed run of an installed scene: " + tail(r))
r = run(os.path.join(build, "chutesim"), "run", os.path.join(source, "scenes", "nominal.xml"), "--out",
        os.path.join(work, "build_run"), env=env)
check(r.returncode == 0, "build run of the source scene: " + tail(r))
for name in ("timeseries.csv", "events.csv"):
    check(filecmp.cmp(os.path.join(elsewhere, "run", name), os.path.join(work, "build_run", name), shallow=False),
          "installed and build runs give the same " + name)

# A campaign plotted with the installed script, and a render with the installed mesh.
r = run(binary, "mc", os.path.join(share, "scenes", "campaigns", "drogue_failure.xml"), "--cases", "2",
        "--strategies", "baseline,predictor", "--threads", "1", "--out", "camp", cwd=elsewhere, env=env)
check(r.returncode == 0, "installed mc: " + tail(r))
r = run(binary, "plot", "camp", cwd=elsewhere, env=env)
check(r.returncode == 0 and os.path.isfile(os.path.join(elsewhere, "camp", "plots", "min_total_aoa.png")),
      "installed plot: " + tail(r))
r = run(binary, "render", os.path.join(share, "scenes", "nominal.xml"), "--out", "clip.mp4", "--width", "160",
        "--height", "96", "--fps", "10", "--msaa", "0", "--start", "60", "--end", "60.5", cwd=elsewhere, env=env)
check(r.returncode == 0 and os.path.getsize(os.path.join(elsewhere, "clip.mp4")) > 0, "installed render: " + tail(r))

# CHUTESIM_DATA_DIR overrides the folder beside the binary.
other = os.path.join(work, "other_data")
shutil.copytree(share, other, symlinks=True)
r = run(binary, "--version", env={**env, "CHUTESIM_DATA_DIR": other})
check("data: " + other + " (CHUTESIM_DATA_DIR)" in r.stdout, "CHUTESIM_DATA_DIR overrides: " + r.stdout.strip())

# Without a data folder: --version says so, and a verb that needs it fails in one line naming the fix
# (a campaign of the source tree's scene, so that only the plot script is missing).
r = run(binary, "mc", os.path.join(source, "scenes", "campaigns", "drogue_failure.xml"), "--cases", "1",
        "--strategies", "baseline", "--threads", "1", "--out", "camp_source", cwd=elsewhere, env=env)
check(r.returncode == 0, "installed mc of a source scene: " + tail(r))
shutil.move(share, share + ".away")
r = run(binary, "--version", env=env)
check(r.returncode == 0 and "data: not found" in r.stdout and "CHUTESIM_DATA_DIR" in r.stdout,
      "--version without data: " + r.stdout.strip())
r = run(binary, "plot", "camp_source", cwd=elsewhere, env=env)
lines = r.stderr.strip().splitlines()
check(r.returncode != 0 and len(lines) == 1 and "no chutesim data folder" in lines[0] and "CHUTESIM_DATA_DIR" in lines[0],
      "plot without data: one line naming the fix: " + r.stderr.strip())
shutil.move(share + ".away", share)

check.finish("install")
