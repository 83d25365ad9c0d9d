#!/usr/bin/env bash
# Sets up, builds and runs the main job: every scenario under scenarios/paper/, the report under
# out/paper/, and its tables printed.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
./build/apps/omni3d run scenarios/paper --out out/paper --print
# Every report of the main job in headless Chromium (console errors, missing or empty figures).
/usr/bin/python3 tests/reports/check_reports_in_browser.py out/paper --screenshots out/paper/screenshots
