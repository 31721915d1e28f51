#!/usr/bin/env python3
"""The drogue release as a library (issue 16), run by ctest: `cmake --install` to a temporary
prefix; examples/sdr_embed, a separate CMake project, builds against the installed package alone
(find_package(chutesim CONFIG COMPONENTS sdr)), its link lines holding no Eigen, Bullet or other
chutesim library; then its C and C++ programs replay recorded runs frame by frame (every
strategy, a dispersed campaign case, a 5 Hz and a GPS-loss case) and command release on the very
frame the simulation did, with the same reason. A bad parameters file and a missing run are
one-line errors.

Usage: check_sdr_embed.py CMAKE BUILD_DIR SOURCE_DIR WORK_DIR release|sanitized
Every program is started with an argument vector (never a shell string).
"""
import csv
import os
import re
import shutil
import subprocess
import sys

from harness import Checks

cmake, build, source, work, flavour = sys.argv[1:6]
check = Checks(work)


def run(program, *args, cwd=None):
    return subprocess.run([program, *args], capture_output=True, text=True, timeout=900, cwd=cwd)


def tail(r):
    """What a failed program said (nothing for one that succeeded)."""
    return "" if r.returncode == 0 else ": " + (r.stderr.strip() or r.stdout.strip())[-400:]


prefix = os.path.join(work, "prefix")
r = run(cmake, "--install", build, "--prefix", prefix)
check(r.returncode == 0, "cmake --install" + tail(r))
for needed in ("include/chutesim/sdr.h", "include/chutesim/sdr/strategy_factory.h", "include/chutesim/version.h",
               "lib/cmake/chutesim/chutesimConfig.cmake"):
    check(os.path.isfile(os.path.join(prefix, needed)), "installed: " + needed)

# One version: the package's is the program's.
r = run(os.path.join(build, "chutesim"), "--version")
program_version = r.stdout.split()[1] if r.returncode == 0 and len(r.stdout.split()) > 1 else "?"
package = open(os.path.join(prefix, "lib", "cmake", "chutesim", "chutesimConfigVersion.cmake")).read()
check(f'set(PACKAGE_VERSION "{program_version}")' in package, f"the CMake package's version is chutesim --version's ({program_version})")
header = open(os.path.join(prefix, "include", "chutesim", "version.h")).read()
check(f'#define CHUTESIM_VERSION "{program_version}"' in header, "chutesim/version.h says the same version")

# The example, configured against the install only. C is compiled as C99 with every warning an error.
embed = os.path.join(work, "embed")
warnings = "-Wall -Wextra -pedantic -Werror"
sanitize = "-fsanitize=address,undefined -fno-sanitize-recover=all" if flavour == "sanitized" else ""
r = run(cmake, "-S", os.path.join(source, "examples", "sdr_embed"), "-B", embed, "-DCMAKE_PREFIX_PATH=" + prefix,
        "-DCMAKE_BUILD_TYPE=Release", "-DCMAKE_C_FLAGS=" + warnings + " " + sanitize,
        "-DCMAKE_CXX_FLAGS=" + warnings + " " + sanitize, "-DCMAKE_EXE_LINKER_FLAGS=" + sanitize)
check(r.returncode == 0, "configure examples/sdr_embed against the install" + tail(r))
r = run(cmake, "--build", embed, "-j", "2")
check(r.returncode == 0, "build examples/sdr_embed" + tail(r))
for program in ("sdr_replay_c", "sdr_replay_cpp"):
    link = open(os.path.join(embed, "CMakeFiles", program + ".dir", "link.txt")).read()
    libraries = re.findall(r"\S*\.a\b|\S*\.so\b|-l\S+", link)
    foreign = [x for x in libraries if re.search(r"eigen|bullet|Bullet|tinyxml|assimp|json|OSMesa|png|freetype", x)
               or (re.search(r"chutesim_", x) and not x.endswith("libchutesim_sdr.a"))]
    check(any(x.endswith("libchutesim_sdr.a") for x in libraries) and not foreign,
          program + " links chutesim::sdr alone: " + " ".join(libraries))
    ours = [x for x in libraries if x.endswith("libchutesim_sdr.a")]
    check(ours and all(os.path.realpath(x).startswith(os.path.realpath(prefix) + os.sep) for x in ours),
          program + " links the installed library, not the build's: " + " ".join(ours))

binary = os.path.join(build, "chutesim")
replays = [os.path.join(embed, "sdr_replay_c"), os.path.join(embed, "sdr_replay_cpp")]


def release_command(run_dir):
    with open(os.path.join(run_dir, "events.csv")) as f:
        for row in csv.DictReader(f):
            if row["event"] == "release_command":
                return float(row["t_s"]), row["detail"]
    return None, None


flights = [("drogue_failure.xml", s, []) for s in ("time", "baseline", "modified", "predictor", "robust")]
flights += [("campaigns/drogue_failure.xml", "predictor", ["--case", "3", "--seed", "2"]),
            ("campaigns/most_undamped.xml", "robust", ["--case", "11", "--seed", "4"]),
            ("campaigns/rate_5hz.xml", "modified", ["--case", "5"]),
            ("campaigns/gps_loss.xml", "baseline", ["--case", "2", "--seed", "7"])]
for scene, strategy, extra in flights:
    label = f"{scene} {strategy} {' '.join(extra)}".strip()
    out = os.path.join(work, "runs", re.sub(r"\W+", "_", label))
    r = run(binary, "run", os.path.join(source, "scenes", scene), "--strategy", strategy, "--out", out, *extra)
    check(r.returncode == 0, "run " + label + tail(r))
    if r.returncode != 0:
        continue
    t, detail = release_command(out)
    lines = []
    for program in replays:
        r = run(program, out)
        lines.append(r.stdout.strip())
        check(r.returncode == 0, os.path.basename(program) + " " + label + tail(r))
    check(lines[0] == lines[1] and lines[0] != "", f"C and C++ replays agree on {label}: {lines[0]!r}")
    m = re.search(r"release_command at ([0-9.]+) s \((\w+)\)", lines[0])
    check(m is not None and t is not None and abs(float(m.group(1)) - t) < 1e-6 and detail == f"{strategy}: {m.group(2)}",
          f"the replay commands release on the run's frame, {label}: run {t} {detail!r}, replay {lines[0]!r}")

# A bad parameter is refused by creation with its field named; a missing run is an error.
bad = os.path.join(work, "bad_run")
shutil.copytree(os.path.join(work, "runs", "drogue_failure_xml_baseline"), bad)
parameters = os.path.join(bad, "sdr_parameters.txt")
text = open(parameters).read()
open(parameters, "w").write(re.sub(r"^settings\.rate_hz .*$", "settings.rate_hz 0", text, flags=re.M))
for program in replays:
    r = run(program, bad)
    check(r.returncode == 1 and "bad parameter settings.rate_hz" in r.stderr and len(r.stderr.strip().splitlines()) == 1,
          os.path.basename(program) + " refuses a zero rate in one line: " + r.stderr.strip()[-300:])
    r = run(program, os.path.join(work, "no_such_run"))
    check(r.returncode == 1 and "sdr_parameters.txt" in r.stderr, os.path.basename(program) + " on a missing run: " + r.stderr.strip()[-300:])
open(parameters, "w").write(text.replace("settings.trigger_pct 35", "settings.trigger_pct lots"))
r = run(replays[0], bad)
check(r.returncode == 1 and re.search(r"sdr_parameters\.txt:\d+: not a number", r.stderr) is not None,
      "a malformed number names the file and line: " + r.stderr.strip()[-300:])

check.finish("sdr_embed")
