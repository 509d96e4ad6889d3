#!/usr/bin/env bash
# The README's first command: install, build, then track the sample frames
# of ../shared/testdata/small16 on PoCL, score them against their ground
# truth and draw the poses into build/demo-overlay/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
[ -d build ] || meson setup build
ninja -C build -j"$(nproc)"
export POCL_CACHE_DIR="$PWD/build/pocl-cache"
data=../shared/testdata/small16
build/tools/replay/mrt-replay --device pocl --truth "$data" --overlay build/demo-overlay \
  --output build/demo-poses.jsonl "$data"
echo "poses: build/demo-poses.jsonl   pictures: build/demo-overlay/"
