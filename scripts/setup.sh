#!/usr/bin/env bash
# Installs omni3d's dependencies from Debian 12's archive: `setup.sh main` what the main job
# (scripts/reproduce.sh) builds and runs with, `setup.sh all` (the default) also what the tests,
# benchmarks, style checks, checking build and POV-Ray comparison need (scripts/test.sh, .ci/run).
# Idempotent and non-interactive; run as root (or through sudo).
set -euo pipefail
set_name=${1:-all}
main=(
  build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev libopencv-dev libopencv-contrib-dev libceres-dev libembree-dev
  libopenimageio-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libopengv-dev zlib1g-dev
  libdeflate-dev
  python3 python3-matplotlib
  # python3-fonttools (matplotlib's) needs python3-scipy or python3-munkres: with munkres, apt
  # leaves out scipy, pythran and Boost's headers (11 packages, 25 MB, 19,000 files fewer).
  python3-munkres
)
rest=(
  openimageio-tools povray
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-format clang-tidy
  clang-14 libfuzzer-14-dev libclang-rt-14-dev
  chromium
  slurm-wlm munge
)
case "$set_name" in
  main) packages=("${main[@]}") ;;
  all) packages=("${main[@]}" "${rest[@]}") ;;
  *)
    echo "usage: setup.sh [main|all]" >&2
    exit 2
    ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages of '$set_name' already installed"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
