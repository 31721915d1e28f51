#!/usr/bin/env python3
"""Reference check cases (in the manner of JSBSim's RunCheckCases.py): a few shipped scenes are flown
and their time series compared, column by column, with reference CSV files committed in
tests/reference/, and their event logs event by event.

  python3 tools/reference_cases.py BUILD/chutesim                 check (what ctest runs)
  python3 tools/reference_cases.py BUILD/chutesim --regenerate    rewrite the references

Regenerate only when a change moves the physics on purpose, and give the reason in the commit; the
check then shows, per column, how far the old references were off.

Tolerances. A value passes when |value - reference| <= REL * |reference| + ABS[unit]. On the
project's platform (x86-64, no FMA contraction, no fast-math) a run is bit-identical and every
difference is 0; the tolerances exist so that a last-digit difference (another libm) passes while
any change to the physics fails. Measured on the nominal scene and on drogue_failure with the
predictor, sampled every second: a 1-ulp change of the initial speed moves no column by more than
1e-12 relative (tensions 4e-8 N, energy 2e-9 J), while a change of the capsule's mass by 0.01 %
moves altitude by 0.24 m, the angles by 0.02-0.2 deg, tensions by 4-120 N and the quaternion by
2e-4. REL = 1e-8 sits four orders above the first and three below the second. A strategy's
release falls on a flight-software frame, so a difference that moves it by a frame shows as a
large difference after the release: that is a change of behaviour, and it fails.
"""
import csv
import math
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REFERENCE_DIR = os.path.join(ROOT, "tests", "reference")

# name, scene, extra arguments of `chutesim run`, sampling interval of the reference rows (s).
CASES = [
    ("nominal", "scenes/nominal.xml", [], 1.0),
    ("drogue_failure_predictor", "scenes/drogue_failure.xml", ["--strategy", "predictor"], 1.0),
    ("splashdown", "scenes/splashdown.xml", [], 5.0),
]

REL = 1e-8
# Absolute floors by the unit at the end of a column's name (a value near zero has no relative
# scale): 1e-9 of a typical magnitude of each.
ABS = {"m": 1e-6, "mps": 1e-8, "Pa": 1e-6, "deg": 1e-8, "dps": 1e-8, "J": 1e-6, "N": 1e-4, "m2": 1e-9,
       "pct": 1e-7, "s": 1e-9}
ABS_UNITLESS = 1e-10  # mach, quaternion
EVENT_TIME_S = 1e-9   # event times fall on ticks: a different tick is a different event


def unit_of(column):
    tail = column.rsplit("_", 1)
    return tail[1] if len(tail) == 2 and tail[1] in ABS else None


def tolerance(column, reference):
    unit = unit_of(column)
    return REL * abs(reference) + (ABS[unit] if unit else ABS_UNITLESS)


def fly(binary, scene, extra, out):
    r = subprocess.run([binary, "run", os.path.join(ROOT, scene), "--out", out, "--force", *extra],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"reference_cases: {scene} did not fly (exit {r.returncode}): {r.stderr.strip()}")


def sampled_rows(path, interval):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, out = rows[0], [rows[0]]
    for r in rows[1:]:
        k = float(r[0]) / interval
        if abs(k - round(k)) < 1e-9:
            out.append(r)
    return header, out


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows(rows)


def compare_series(name, ref, now):
    problems = []
    if ref[0] != now[0]:
        return [f"{name}: columns differ: reference {ref[0]} vs now {now[0]}"]
    if len(ref) != len(now):
        problems.append(f"{name}: {len(ref) - 1} reference rows, {len(now) - 1} now")
    header = ref[0]
    worst = {}
    for r, n in zip(ref[1:], now[1:]):
        if r[0] != n[0]:
            return problems + [f"{name}: row times differ ({r[0]} s vs {n[0]} s)"]
        for i, column in enumerate(header):
            if column == "phase":
                if r[i] != n[i]:
                    worst.setdefault(column, (math.inf, r[0], r[i], n[i]))
                continue
            if r[i] == "" or n[i] == "":
                if r[i] != n[i]:
                    worst.setdefault(column, (math.inf, r[0], r[i], n[i]))
                continue
            a, b = float(r[i]), float(n[i])
            excess = abs(a - b) / tolerance(column, a)
            if excess > 1 and excess > worst.get(column, (0,))[0]:
                worst[column] = (excess, r[0], r[i], n[i])
    for column, (excess, t, a, b) in worst.items():
        problems.append(f"{name}: column {column} off by {excess:.3g} times its tolerance, worst at t = {t} s "
                        f"(reference {a}, now {b})")
    return problems


def compare_events(name, ref, now):
    problems = []
    for k, (r, n) in enumerate(zip(ref[1:], now[1:])):
        same_event = r[1:3] == n[1:3]
        if not same_event or abs(float(r[0]) - float(n[0])) > EVENT_TIME_S:
            return [f"{name}: event {k + 1} differs: reference {r[:3]}, now {n[:3]}"]
    if len(ref) != len(now):
        problems.append(f"{name}: {len(ref) - 1} reference events, {len(now) - 1} now")
    return problems


def main():
    if len(sys.argv) not in (2, 3) or (len(sys.argv) == 3 and sys.argv[2] != "--regenerate"):
        raise SystemExit(__doc__)
    binary, regenerate = sys.argv[1], len(sys.argv) == 3
    problems = []
    with tempfile.TemporaryDirectory(prefix="chutesim_reference_") as work:
        for name, scene, extra, interval in CASES:
            out = os.path.join(work, name)
            fly(binary, scene, extra, out)
            _, series = sampled_rows(os.path.join(out, "timeseries.csv"), interval)
            events = read_csv(os.path.join(out, "events.csv"))
            ref_series = os.path.join(REFERENCE_DIR, name + ".timeseries.csv")
            ref_events = os.path.join(REFERENCE_DIR, name + ".events.csv")
            if regenerate:
                if os.path.exists(ref_series):
                    for p in compare_series(name, read_csv(ref_series), series):
                        print("was: " + p)
                write_csv(ref_series, series)
                write_csv(ref_events, events)
                print(f"reference_cases: wrote {name} ({len(series) - 1} rows, {len(events) - 1} events)")
                continue
            if not os.path.exists(ref_series) or not os.path.exists(ref_events):
                problems.append(f"{name}: no reference in tests/reference (run with --regenerate)")
                continue
            found = compare_series(name, read_csv(ref_series), series) + compare_events(name, read_csv(ref_events), events)
            print(f"reference_cases: {name}: {len(series) - 1} rows x {len(series[0]) - 2} columns, "
                  f"{len(events) - 1} events: " + ("ok" if not found else f"{len(found)} problems"))
            problems += found
    for p in problems:
        print("FAIL " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
