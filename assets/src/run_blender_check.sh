#!/usr/bin/env bash
# Runs a Blender Python check headless; exits 77 (ctest SKIP) only when blender is absent.
#   run_blender_check.sh SCRIPT.py FILE
set -euo pipefail
if ! command -v blender >/dev/null 2>&1; then
  echo "blender not installed: skipped (scripts/setup installs it)"
  exit 77
fi
exec blender -b --factory-startup --python-exit-code 1 --python "$1" -- "$2"
