#!/usr/bin/env bash
# A speed guard that does not drift with the machine's load (issue 16): the
# instructions callgrind counts for one pass of the host decode over
# arena64, against the budget in tests/budgets/decode-instructions.txt.
# Fails when the count is more than 15 % over it (or a budget is missing for
# this CPU's level); prints the ratio either way. Needs build/ (run-tests.sh)
# and valgrind.
#   scripts/check-instruction-budget.sh
set -euo pipefail
cd "$(dirname "$0")/.."
budget_file=tests/budgets/decode-instructions.txt
command -v valgrind >/dev/null || { echo "check-instruction-budget: valgrind is missing (scripts/install-deps.sh installs it)" >&2; exit 1; }
ninja -C build tests/decode/bench_decode >/dev/null
# The clone the loader picks (simd_loops.hpp) sets how many instructions a
# loop takes.
level=default
if grep -qw avx2 /proc/cpuinfo && grep -qw fma /proc/cpuinfo && grep -qw bmi2 /proc/cpuinfo; then level=x86-64-v3; fi
budget=$(awk -v l="$level" '$1 == l {print $2}' "$budget_file")
[ -n "$budget" ] || { echo "check-instruction-budget: no budget for CPU level $level in $budget_file" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
MRT_BENCH_OFFSET=0.05 MRT_TESTDATA="$(cd .. && pwd)/shared/testdata" \
  valgrind --tool=callgrind --callgrind-out-file="$work/callgrind.out" \
  build/tests/decode/bench_decode 1 arena64 > "$work/log" 2>&1 || { cat "$work/log" >&2; exit 1; }
count=$(awk '$1 == "totals:" {print $2}' "$work/callgrind.out")
python3 - "$count" "$budget" "$level" <<'PY'
import sys
count, budget, level = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
ratio = count / budget
print(f"host decode, arena64: {count:,} instructions, {ratio:.3f} x the {level} budget of {budget:,}")
if ratio > 1.15:
    print("check-instruction-budget: more than 15 % over the budget (tests/budgets/decode-instructions.txt)", file=sys.stderr)
    sys.exit(1)
PY
