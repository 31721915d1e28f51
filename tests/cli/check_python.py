#!/usr/bin/env python3
"""The Python module (issue 16), run by ctest: its pytest suite (python/tests) against the build
tree's package, then against an install moved to another prefix (the package found through that
prefix alone). Each suite compares chutesim.run with `chutesim run` bit for bit, replays recorded
runs into chutesim.Strategy, and reads a campaign.

Usage: check_python.py CMAKE BUILD_DIR SOURCE_DIR WORK_DIR SITE_DIR ASAN_RUNTIME|none
SITE_DIR is where the install puts the package, relative to the prefix. ASAN_RUNTIME (libasan.so
and libstdc++.so, colon-separated) is preloaded in a sanitizer build, as the interpreter itself is
not instrumented; leaks are not checked there, as the interpreter keeps its objects at exit.
Every program is started with an argument vector (never a shell string).
"""
import os
import shutil
import subprocess
import sys

from harness import Checks

cmake, build, source, work, site, asan = sys.argv[1:7]
build, source, work = (os.path.abspath(p) for p in (build, source, work))
check = Checks(work)


def pytest(package_parent, label):
    env = dict(os.environ)
    env.pop("CHUTESIM_DATA_DIR", None)
    env["PYTHONPATH"] = package_parent
    env["CHUTESIM_TEST_BINARY"] = os.path.join(build, "chutesim")
    env["CHUTESIM_TEST_SOURCE"] = source
    if asan != "none":
        env["LD_PRELOAD"] = asan
        env["ASAN_OPTIONS"] = "detect_leaks=0"
    where = subprocess.run([sys.executable, "-c", "import chutesim; print(chutesim.__file__)"], capture_output=True,
                           text=True, env=env, cwd=work, timeout=120)
    check(where.returncode == 0 and where.stdout.strip().startswith(os.path.realpath(package_parent)),
          f"{label}: import chutesim from {package_parent}: {(where.stdout + where.stderr).strip()[-300:]}")
    r = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "--basetemp",
                        os.path.join(work, "pytest_" + label), os.path.join(source, "python", "tests")],
                       capture_output=True, text=True, env=env, cwd=work, timeout=3000)
    print(r.stdout[-3000:])
    check(r.returncode == 0, f"{label}: pytest python/tests: {r.stdout.strip().splitlines()[-1] if r.stdout.strip() else r.stderr[-300:]}")


pytest(os.path.join(build, "python"), "build")

first = os.path.join(work, "first")
r = subprocess.run([cmake, "--install", build, "--prefix", first], capture_output=True, text=True, timeout=600)
check(r.returncode == 0, "cmake --install" + ("" if r.returncode == 0 else ": " + (r.stderr or r.stdout)[-300:]))
prefix = os.path.join(work, "moved", "prefix")
os.makedirs(os.path.dirname(prefix))
shutil.move(first, prefix)
installed = os.path.join(prefix, site)
check(os.path.isfile(os.path.join(installed, "chutesim", "__init__.py")), "installed: " + os.path.join(site, "chutesim"))
pytest(installed, "install")

check.finish("python")
