#!/usr/bin/env bash
# Offline parse of the OpenCL kernels with clang, no OpenCL device needed:
#  - every file of kernels/ as OpenCL C 1.2, after the prelude (as the
#    library concatenates them), and the whole program in kernel_files order;
#  - the streaming form emulated for PoCL (-DMRT_STREAM_EMULATE=1);
#  - the FPGA form (-DINTELFPGA_CL, as aoc defines it) up to the channel
#    syntax only aoc knows: stream_channels.cl is left out and a check-only
#    shim (kernels/check/fpga_channel_shim.cl) stands in for its channel
#    macros (read/write_channel_intel) and for aoc's get_compute_id. aoc's
#    own attributes (autorun, max_global_work_dim, num_compute_units) are
#    unknown to clang and only warned about.
# Usage: scripts/check-kernels.sh [CLANG] (default: $CLANG, else clang).
set -euo pipefail
cd "$(dirname "$0")/.."
clang="${1:-${CLANG:-clang}}"
command -v "$clang" > /dev/null || { echo "check-kernels: '$clang' not found (apt-get install clang)" >&2; exit 2; }

# Warnings are shown, not fatal: the check is about what aoc and drivers
# would refuse to parse.
cl=(-x cl -cl-std=CL1.2 -fsyntax-only -Wno-unknown-attributes)
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
failed=0
check() {  # description, clang arguments...
  local what="$1"; shift
  if "$clang" "${cl[@]}" "$@" 2> "$tmp/log"; then
    echo "ok    $what"
    if [ -s "$tmp/log" ]; then sed 's/^/      /' "$tmp/log"; fi
  else
    echo "FAIL  $what"; sed 's/^/      /' "$tmp/log"; failed=1
  fi
}

# kernel_files of kernels/meson.build, in order.
mapfile -t files < <(python3 - <<'PY'
import re
text = open("kernels/meson.build").read()
for call in re.findall(r"files\(([^)]*)\)", text):
    for name in re.findall(r"'([^']+\.cl)'", call):
        print("kernels/" + name)
PY
)
[ "${#files[@]}" -gt 0 ] || { echo "check-kernels: no kernel files in kernels/meson.build" >&2; exit 2; }
for f in kernels/*.cl; do
  printf '%s\n' "${files[@]}" | grep -qx "$f" || { echo "FAIL  $f is not in kernel_files"; failed=1; }
done

check "kernels/prelude.cl" kernels/prelude.cl
for f in "${files[@]}"; do
  [ "$f" = kernels/prelude.cl ] && continue
  check "$f" -include kernels/prelude.cl "$f"
done
cat "${files[@]}" > "$tmp/program.cl"
check "whole program (NDRange form)" "$tmp/program.cl"
check "whole program, streaming form emulated" -DMRT_STREAM_EMULATE=1 "$tmp/program.cl"
check "whole program, streaming form emulated, 4 streams at full resolution" \
  -DMRT_STREAM_EMULATE=1 -DMRT_STREAM_BANDS=4 -DMRT_STREAM_STEP=1 "$tmp/program.cl"

for bands in 1 2 4; do
  check "kernels/stream_pipeline.cl, FPGA form, $bands stream(s)" -DINTELFPGA_CL=202010 \
    -DMRT_STREAM_BANDS=$bands -include kernels/prelude.cl -include kernels/check/fpga_channel_shim.cl \
    kernels/stream_pipeline.cl
done

exit $failed
