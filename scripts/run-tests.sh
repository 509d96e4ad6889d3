#!/usr/bin/env bash
# Builds mrt and runs the whole test suite on PoCL (the README's test command).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -d build ] || meson setup build
ninja -C build -j"$(nproc)"
export POCL_CACHE_DIR="$PWD/build/pocl-cache"
meson test -C build --print-errorlogs --num-processes 1 "$@"
