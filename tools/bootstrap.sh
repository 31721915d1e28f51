#!/usr/bin/env bash
# One-command set-up for a fresh Debian 12 machine (run as root, or with sudo available):
#   bash tools/bootstrap.sh run    install packages, build Release, fly scenes/drogue_failure.xml
#   bash tools/bootstrap.sh test   install packages, run the whole test suite twice: in the Release
#                                  build and in the ASan+UBSan build (build-san)
# Packages are installed only when one is missing, so a second call costs only the build.
set -euo pipefail
cd "$(dirname "$0")/.."

mode="${1:-}"
case "$mode" in
  run|test) ;;
  *) echo "usage: bash tools/bootstrap.sh run|test" >&2; exit 2 ;;
esac

packages=(build-essential cmake pkg-config libbullet-dev libbullet-extras-dev libeigen3-dev
          libtinyxml2-dev libassimp-dev doctest-dev libpng-dev libosmesa6-dev ffmpeg python3
          librandom123-dev python3-matplotlib python3-scipy python3-numpy libfreetype-dev fonts-dejavu-core
          nlohmann-json3-dev
          pybind11-dev python3-dev python3-pytest python3-pandas
          slurm-wlm munge parallel)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "bootstrap: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
fi

jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$jobs"

if [ "$mode" = run ]; then
  ./build/chutesim run scenes/drogue_failure.xml --out out/drogue_failure --force  # the demo folder is the tool's own
else
  ctest --test-dir build --output-on-failure -j "$jobs"
  # The same suite with AddressSanitizer and UndefinedBehaviorSanitizer; any report aborts the test.
  # -O1: the usual level for sanitizers, and it compiles in half the time of -O3. stress_plots is
  # left out there: it runs only the Python plot script, with no instrumented code.
  cmake -S . -B build-san -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O1 -DCHUTESIM_SANITIZE=address,undefined
  cmake --build build-san -j "$jobs"
  LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer/lsan.supp" ctest --test-dir build-san --output-on-failure -j "$jobs" -E stress_plots
fi
