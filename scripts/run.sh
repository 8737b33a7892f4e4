#!/usr/bin/env bash
# Installs what is missing, builds, and runs one scenario.
# Usage: scripts/run.sh [SCENARIO.rehab] [more rehabsim run options]
# With no scenario, runs the built-in default (0.2 Hz, no load, BSMC, 3 cycles)
# and prints the per-joint metrics table.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install_deps.sh"
"$root/scripts/build.sh" "$root/build"
exec "$root/build/app/rehabsim" run "$@"
