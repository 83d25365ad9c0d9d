#!/usr/bin/env bash
# Sets up, builds and runs the main job: every scenario under scenarios/paper/ with its checks,
# the report under out/paper/ (index.html first: every table with the paper's figure beside ours
# and each check), and its tables printed. Only the main job's packages (scripts/setup.sh main)
# and the omni3d command line (scripts/build.sh main) are installed and built; scripts/test.sh
# adds the rest to the same build/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh main
./scripts/build.sh main
status=0
./build/apps/omni3d run scenarios/paper --out out/paper --check --print || status=$?
echo "reproduce: the report is out/paper/index.html (omni3d run exited with $status)"
# With the test packages (scripts/setup.sh all): every report in headless Chromium (console
# errors, missing or empty figures), as the tests check theirs.
if [ -x /usr/bin/chromium ] && [ -f out/paper/index.html ]; then
  /usr/bin/python3 tests/reports/check_reports_in_browser.py out/paper \
    --screenshots out/paper/screenshots
fi
exit "$status"
