#!/usr/bin/env bash
# Configures and builds rehabsim into a build folder (default build/).
# Usage: scripts/build.sh [BUILD_DIR] [extra cmake -D options...]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build_dir="${1:-$root/build}"
shift || true
jobs="${REHABSIM_JOBS:-$(nproc)}"
# ccache, when installed, makes rebuilds of unchanged sources (a second
# build folder, a fresh clone) nearly free; it is optional.
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@" >/dev/null
else
  cmake "$build_dir" "$@" >/dev/null
fi
cmake --build "$build_dir" -j "$jobs" -- --no-print-directory >"$build_dir/build.log" 2>&1 || {
  grep -E "error|Error" -A3 "$build_dir/build.log" | head -60
  echo "build failed: full log in $build_dir/build.log" >&2
  exit 1
}
