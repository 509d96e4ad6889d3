#!/usr/bin/env bash
# Builds mrt-render and mrt-replay and prints issue 11's robustness table
# (tools/robustness/robustness_table.py; options pass through, see --help),
# also written to build/robustness-table.md and build/robustness-table.json.
# The README's table came from: bash scripts/robustness-table.sh --frames 16
set -euo pipefail
cd "$(dirname "$0")/.."
[ -d build ] || meson setup build
ninja -C build -j"$(nproc)" tools/mrt-render tools/replay/mrt-replay >&2
export POCL_CACHE_DIR="${POCL_CACHE_DIR:-$PWD/build/pocl-cache}"
export MRT_PROGRAM_CACHE="${MRT_PROGRAM_CACHE:-$PWD/build/program-cache}"
exec python3 tools/robustness/robustness_table.py \
  --markdown build/robustness-table.md --json build/robustness-table.json "$@"
