#!/usr/bin/env bash
# Runs a libFuzzer target of tests/fuzz with ASan and UBSan (clang-14, libclang-rt-14-dev).
#   bash tools/fuzz.sh scene_reader --runs 1000000      a given number of inputs
#   bash tools/fuzz.sh aero_table --seconds 60          for a given time (what CI does)
# The corpus persists in build-fuzz/corpus/TARGET (seeded from scenes/ and assets/aero/); findings
# go to build-fuzz/findings/TARGET/ and make the script exit non-zero (slow units go to
# build-fuzz/slow/TARGET/ and do not). Each finding, once fixed,
# becomes a regression case (tests/scene/bad/ for scenes, tests/aero/grid_table_test.cpp for tables).
set -euo pipefail
cd "$(dirname "$0")/.."

target="${1:-}"
shift || true
case "$target" in
  scene_reader|aero_table) ;;
  *) echo "usage: bash tools/fuzz.sh scene_reader|aero_table [--runs N] [--seconds S]" >&2; exit 2 ;;
esac
runs=-1
seconds=0
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --seconds) seconds="$2"; shift 2 ;;
    *) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
  esac
done

# clang-14 and its sanitizer runtimes (libFuzzer) from Debian, installed when missing.
for p in clang-14 libclang-rt-14-dev; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    sudo_cmd=()
    [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
    "${sudo_cmd[@]}" apt-get update
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends clang-14 libclang-rt-14-dev
    break
  fi
done

if [ ! -x build-fuzz/fuzz_$target ] || [ -n "$(find src tests/fuzz -newer build-fuzz/fuzz_$target -name '*.cpp' -o -newer build-fuzz/fuzz_$target -name '*.h' | head -1)" ]; then
  CXX=clang++-14 cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g" -DCHUTESIM_FUZZ=ON -DBUILD_TESTING=OFF >/dev/null
  cmake --build build-fuzz -j "$(nproc)" --target fuzz_$target >/dev/null
fi

corpus="build-fuzz/corpus/$target"
findings="build-fuzz/findings/$target"
mkdir -p "$corpus" "$findings"
if [ -z "$(ls -A "$corpus")" ]; then
  if [ "$target" = scene_reader ]; then
    for f in scenes/*.xml scenes/base/*.xml tests/scene/bad/*.xml tests/scene/data/*.xml; do
      cp "$f" "$corpus/seed_$(echo "$f" | tr '/' '_')"
    done
  else
    # The first byte picks the layout: 0 static_alpha, 1 static_beta, 2 damping.
    i=0
    for f in assets/aero/static_alpha.csv assets/aero/static_beta.csv assets/aero/damping.csv; do
      { printf "\\x0$i"; cat "$f"; } > "$corpus/seed_$(basename "$f")"
      i=$((i + 1))
    done
  fi
fi

# A hang is a finding; a slow unit is not, by itself: its time depends on what else the machine runs
# (CI once recorded an 18 s unit on a busy machine). So the timeout is long enough that only a hang
# reaches it, and slow units (over 5 s) are kept and listed in build-fuzz/slow/TARGET/ for a look,
# without failing the script.
args=(-artifact_prefix="$findings/" -print_final_stats=1 -timeout=120 -report_slow_units=5 -rss_limit_mb=2048)
[ "$runs" != -1 ] && args+=(-runs="$runs")
[ "$seconds" != 0 ] && args+=(-max_total_time="$seconds")
[ "$target" = scene_reader ] && args+=(-dict=tests/fuzz/scene.dict -max_len=16384)
[ "$target" = aero_table ] && args+=(-max_len=65536)
"./build-fuzz/fuzz_$target" "${args[@]}" "$corpus"
slow="build-fuzz/slow/$target"
for f in "$findings"/slow-unit-*; do
  [ -e "$f" ] || continue
  mkdir -p "$slow"
  mv "$f" "$slow/"
  echo "fuzz.sh: slow unit kept in $slow/$(basename "$f") (not a failure; time it alone to see if it is slow)" >&2
done
if [ -n "$(ls -A "$findings")" ]; then
  echo "fuzz.sh: findings in $findings" >&2
  exit 1
fi
