#!/usr/bin/env python3
"""The module graph of docs/architecture.md, checked on every #include: a file of module M may include
its own module's headers and those of the modules M links (CMakeLists.txt: chutesim_module(M
PUBLIC_DEPS ... PRIVATE_DEPS ...), and render's and the CLI's link lines), directly or through
them. The link step already refuses a missing symbol; this also catches a header-only edge (an
inline function, a struct) that no link would see.

The public headers of include/chutesim/ are their module's: "chutesim/sdr/x.h" is sdr's, and
include/chutesim/sdr/ is checked as part of sdr, and the C interface chutesim/sdr.h is sdr's.
include/chutesim/math_constants.h and the generated chutesim/version.h depend on nothing and belong
to no module: every module may include them.

  python3 tests/cli/check_module_graph.py SOURCE_DIR
"""
import os
import re
import sys

source = sys.argv[1]
cmake = open(os.path.join(source, "CMakeLists.txt")).read()

deps = {}
for m in re.finditer(r"chutesim_module\((\w+)([^)]*)\)", cmake):
    deps[m.group(1)] = set(re.findall(r"chutesim_(\w+)", m.group(2)))
m = re.search(r"target_link_libraries\(chutesim_render([^)]*)\)", cmake)
deps["render"] = set(re.findall(r"chutesim_(\w+)", m.group(1)))
m = re.search(r"target_link_libraries\(chutesim PRIVATE([^)]*)\)", cmake)
deps["cli"] = set(re.findall(r"chutesim_(\w+)", m.group(1)))


def reachable(module):
    seen, todo = set(), [module]
    while todo:
        for d in deps.get(todo.pop(), ()):
            if d not in seen:
                seen.add(d)
                todo.append(d)
    return seen | {module}


failures = []
checked = 0
folders = [(os.path.join(source, "src", m), m) for m in deps if m not in ("render",)] + [(os.path.join(source, "render"), "render")]
folders += [(os.path.join(source, "include", "chutesim", m), m) for m in deps if m not in ("render", "cli")]
for folder, module in folders:
    if not os.path.isdir(folder):
        continue
    allowed = reachable(module)
    for name in sorted(os.listdir(folder)):
        if not name.endswith((".h", ".cpp")):
            continue
        path = os.path.join(folder, name)
        for n, line in enumerate(open(path, encoding="utf-8"), 1):
            if re.match(r'\s*#\s*include\s+"chutesim/(math_constants|version)\.h"', line):
                checked += 1
                continue
            if folder.startswith(os.path.join(source, "include")) and re.match(r'\s*#\s*include\s+"(?!chutesim/)', line):
                # An installed header can reach only installed headers.
                failures.append(f"{os.path.relpath(path, source)}:{n}: a public header includes a private one: {line.strip()}")
            # "chutesim/sdr.h", the C interface, is sdr's; "chutesim/sdr/x.h" and "sdr/x.h" too.
            inc = re.match(r'\s*#\s*include\s+"(?:chutesim/)?([a-z_]+)(?:/|\.h")', line)
            if not inc:
                continue
            checked += 1
            target = inc.group(1)
            if target not in allowed:
                failures.append(f"{os.path.relpath(path, source)}:{n}: {module} includes {target}/ "
                                f"but links only {', '.join(sorted(allowed - {module})) or 'nothing'}")

# The checker must see the graph it checks: every module of src/ is in it.
for entry in sorted(os.listdir(os.path.join(source, "src"))):
    if os.path.isdir(os.path.join(source, "src", entry)) and entry not in deps:
        failures.append(f"src/{entry}/ is no module of CMakeLists.txt")
if checked < 100:
    failures.append(f"only {checked} includes seen: the checker is not reading the tree")

for f in failures:
    print("FAIL " + f)
print(f"module graph: {checked} includes in {len(folders)} modules: " + ("ok" if not failures else f"{len(failures)} failed"))
sys.exit(1 if failures else 0)
