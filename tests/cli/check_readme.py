#!/usr/bin/env python3
"""The README is a front page that stays true (issue 17), run by ctest as `readme_tour`:

- its quick start has exactly the two bootstrap commands, and CI calls the test one;
- every command of its ten-minute tour runs as written, from a folder laid out as the repository
  (scenes/, assets/ and build/chutesim), each started from an argument vector, never a shell; an
  output block right after a command block holds lines that command printed, in order ("..." skips);
- every `out/tour/...` path the tour names exists afterwards, and each picture of the tour is the
  size of the file the tour made (CHUTESIM_UPDATE_TOUR_IMAGES=1 copies those files over the pictures);
- every relative link of README.md, docs/*.md, scenes/README.md and src/sdr/README.md resolves inside
  the repository, to a file that exists and, with #anchor, to one of its headings.

Usage: check_readme.py CHUTESIM_BINARY SOURCE_DIR WORK_DIR
"""
import os
import re
import shlex
import shutil
import struct
import subprocess
import sys

from harness import Checks

chutesim, source, work = (os.path.abspath(p) for p in sys.argv[1:4])
check = Checks(work)
readme_path = os.path.join(source, "README.md")
readme = open(readme_path, encoding="utf-8").read()

# The tour's pictures and the files the tour makes them from.
PICTURES = {"docs/images/tour_compare.png": "out/tour/still/frame_00000.png",
            "docs/images/tour_attitude.png": "out/tour/run/plots/attitude.png",
            "docs/images/tour_min_total_aoa.png": "out/tour/mc/plots/min_total_aoa.png",
            "docs/images/tour_damage_grid.png": "out/tour/stress/plots/damage_grid.png"}


def section(text, title):
    """The body of the `## title` section, to the next `## ` heading."""
    m = re.search(r"^## " + re.escape(title) + r"\n(.*?)(?=^## |\Z)", text, flags=re.S | re.M)
    return m.group(1) if m else ""


def blocks(text):
    """(language, lines) of each fenced block, in order."""
    return [(m.group(1), m.group(2).split("\n")) for m in re.finditer(r"^```(\w*)\n(.*?)^```\n", text, flags=re.S | re.M)]


def anchor(heading):
    """GitHub's anchor of a heading: lower case, punctuation but - and _ dropped, spaces to -."""
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    return struct.unpack(">II", head[16:24])


# The quick start: two commands, the test one what CI runs.
quick = [line.split("#")[0].strip() for lang, lines in blocks(section(readme, "Quick start")) if lang == "sh"
         for line in lines if line.strip() and line.startswith("bash tools/bootstrap.sh")]
check(quick == ["bash tools/bootstrap.sh run", "bash tools/bootstrap.sh test"],
      f"the quick start's two commands: {quick}")
with open(os.path.join(source, ".ci", "run")) as f:
    check("bash tools/bootstrap.sh test\n" in f.read(), ".ci/run calls the quick start's test command")

# The tour, in a folder laid out as the repository.
for name in ("scenes", "assets"):
    os.symlink(os.path.join(source, name), os.path.join(work, name))
os.makedirs(os.path.join(work, "build"))
os.symlink(chutesim, os.path.join(work, "build", "chutesim"))
tour = section(readme, "A ten-minute tour")
check(tour.count("```sh") >= 6, f"the tour has its six steps ({tour.count('```sh')} command blocks)")
commands = 0
last_output = None
for lang, lines in blocks(tour):
    if lang == "sh":
        for line in lines:
            argv = shlex.split(line, comments=True)
            if not argv:
                continue
            commands += 1
            ok = argv[0] == "./build/chutesim"
            r = subprocess.run(argv, capture_output=True, text=True, timeout=1800, cwd=work) if ok else None
            check(ok and r.returncode == 0,
                  f"tour: {line}" + ("" if ok else " (not the built binary)") +
                  ("" if not ok or r.returncode == 0 else f": exit {r.returncode}: {r.stderr.strip()[-400:]}"))
            last_output = r.stdout if r else ""
    elif lang == "" and last_output is not None:
        # Lines the command printed, in order; "..." stands for lines left out.
        printed = [l.rstrip() for l in last_output.split("\n")]
        at, missing = 0, None
        for want in (l.rstrip() for l in lines if l.strip() and l.strip() != "..."):
            while at < len(printed) and printed[at] != want:
                at += 1
            if at == len(printed):
                missing = want
                break
            at += 1
        check(missing is None, "the tour's output block is what the command printed" +
              ("" if missing is None else f": not printed (in order): {missing!r}"))
        last_output = None
check(commands >= 7, f"{commands} tour commands run")
named = sorted(set(re.findall(r"`(out/tour/[^`\s]+)`", tour)))
for path in named:
    check(os.path.exists(os.path.join(work, path)), f"the tour's {path} exists")

# The pictures: what the tour made, the same size; refreshed on request.
update = os.environ.get("CHUTESIM_UPDATE_TOUR_IMAGES") == "1"
for picture, made in PICTURES.items():
    check(f"]({picture})" in readme, f"the README shows {picture}")
    produced = os.path.join(work, made)
    committed = os.path.join(source, picture)
    if update and os.path.exists(produced):
        os.makedirs(os.path.dirname(committed), exist_ok=True)
        shutil.copyfile(produced, committed)
    a = png_size(produced) if os.path.exists(produced) else None
    b = png_size(committed) if os.path.exists(committed) else None
    check(a is not None and a == b, f"{picture} is the size of the tour's {made}: {b} against {a}")

# Links: inside the repository, to files that exist and headings they have.
pages = [readme_path, os.path.join(source, "scenes", "README.md"), os.path.join(source, "src", "sdr", "README.md")]
pages += sorted(os.path.join(source, "docs", f) for f in os.listdir(os.path.join(source, "docs")) if f.endswith(".md"))
headings = {}


def anchors_of(path):
    if path not in headings:
        text = open(path, encoding="utf-8").read()
        text = re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)  # a '#' in a code block is no heading
        headings[path] = {anchor(h) for h in re.findall(r"^#+ (.*)$", text, flags=re.M)}
    return headings[path]


links = bad = 0
root = os.path.realpath(source) + os.sep
for page in pages:
    text = open(page, encoding="utf-8").read()
    text = re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)
    for target in re.findall(r"\]\(([^)\s]+)\)", text):
        if re.match(r"[a-z]+:", target):  # a web address: not checked here (no network)
            continue
        links += 1
        file_part, _, frag = target.partition("#")
        resolved = os.path.realpath(os.path.join(os.path.dirname(page), file_part)) if file_part else page
        where = os.path.relpath(page, source)
        if not (resolved + os.sep).startswith(root) and resolved != root.rstrip(os.sep):
            check(False, f"{where}: link {target} points outside the repository")
            bad += 1
        elif not os.path.exists(resolved):
            check(False, f"{where}: link {target}: no such file")
            bad += 1
        elif frag and resolved.endswith(".md") and frag not in anchors_of(resolved):
            check(False, f"{where}: link {target}: no heading #{frag}")
            bad += 1
check(links > 30 and bad == 0, f"{links} relative links in {len(pages)} pages resolve inside the repository")

check.finish("README")
