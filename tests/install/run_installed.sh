#!/usr/bin/env bash
# An installed omni3d runs scenarios and draws their figures from its install prefix alone
# (issue 28): BUILD is installed into a fresh prefix; the binary holds neither the source nor the
# build folder's path; the prefix's own copy of a scenario runs from an unrelated folder, its
# scenes and designs resolved in <prefix>/share/omni3d, with its checks and its figures.
#   run_installed.sh BUILD SOURCE
set -euo pipefail
build=$(cd "$1" && pwd) source=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
for dir in "$source" "$build"; do
  if strings "$prefix/bin/omni3d" | grep -qF "$dir"; then
    echo "run_installed: $prefix/bin/omni3d holds the path $dir:" >&2
    strings "$prefix/bin/omni3d" | grep -F "$dir" >&2
    exit 1
  fi
done
mkdir "$work/elsewhere"
cd "$work/elsewhere"
"$prefix/bin/omni3d" run "$prefix/share/omni3d/scenarios/paper/slam_facade_small.yaml" \
  --out runs --check
out=runs/slam_facade_small
test -s "$out/metrics.json"
grep -q '"file": "scenarios/paper/slam_facade_small.yaml"' "$out/metrics.json"
grep -q '"scene": "scenes/building_front.yaml"' "$out/metrics.json"
pngs=$(find "$out" -name '*.png' -path '*/slam/*' | wc -l)
if [ "$pngs" -lt 1 ]; then
  echo "run_installed: no figure drawn in $out/slam" >&2
  exit 1
fi
echo "run_installed: $prefix/bin/omni3d ran slam_facade_small from its prefix ($pngs figures)"
