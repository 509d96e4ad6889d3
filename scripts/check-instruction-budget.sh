#!/usr/bin/env bash
# A speed guard that does not drift with the machine's load (issue 16): the
# instructions callgrind counts for one pass of the host decode over
# arena64, against the budget in tests/budgets/decode-instructions.txt, and
# each kernel's for one arena64 frame on PoCL (counted only inside PoCL's
# kernel functions, so PoCL's compiler, runtime and thread count are not in
# it), against tests/budgets/kernel-instructions.txt.
# Fails when a count is more than 15 % over its budget (or a budget is
# missing for this CPU's level); prints the ratios either way. Needs build/
# (run-tests.sh; its PoCL cache keeps PoCL's kernel builds out of the run)
# and valgrind.
#   scripts/check-instruction-budget.sh
set -euo pipefail
cd "$(dirname "$0")/.."
budget_file=tests/budgets/decode-instructions.txt
command -v valgrind >/dev/null || { echo "check-instruction-budget: valgrind is missing (scripts/install-deps.sh installs it)" >&2; exit 1; }
ninja -C build tests/decode/bench_decode tests/kernels/bench_kernels >/dev/null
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

# The kernels: one arena64 frame through the C API on PoCL, callgrind
# collecting only inside the kernels' work-group functions.
kernel_budget_file=tests/budgets/kernel-instructions.txt
export POCL_CACHE_DIR="${POCL_CACHE_DIR:-$PWD/build/pocl-cache}"
export MRT_PROGRAM_CACHE="${MRT_PROGRAM_CACHE:-$PWD/build/program-cache}"
MRT_DEVICE=pocl valgrind --tool=callgrind --callgrind-out-file="$work/kernels.out" --collect-atstart=no \
  '--toggle-collect=_pocl_kernel_*' \
  build/tests/kernels/bench_kernels "$(cd .. && pwd)/shared/testdata/arena64/000000.pgm" > "$work/kernels.log" 2>&1 ||
  { cat "$work/kernels.log" >&2; exit 1; }
callgrind_annotate "$work/kernels.out" > "$work/kernels.txt"
python3 - "$work/kernels.txt" "$kernel_budget_file" "$level" <<'PY'
import re, sys
annotated, budget_file, level = sys.argv[1], sys.argv[2], sys.argv[3]
counts = {}
for line in open(annotated):
    m = re.match(r"\s*([\d,]+) .*_pocl_kernel_(\w+?)_workgroup", line)
    if m:
        counts[m.group(2)] = counts.get(m.group(2), 0) + int(m.group(1).replace(",", ""))
budgets = {}
for line in open(budget_file):
    f = line.split("#")[0].split()
    if len(f) == 3 and f[0] == level:
        budgets[f[1]] = int(f[2])
if not counts:
    sys.exit("check-instruction-budget: callgrind counted no kernel (is PoCL the device?)")
failed = False
for kernel in sorted(set(counts) | set(budgets)):
    count, budget = counts.get(kernel, 0), budgets.get(kernel)
    if budget is None:
        print(f"check-instruction-budget: kernel {kernel} ran ({count:,} instructions) but has no {level} budget in {budget_file}", file=sys.stderr)
        failed = True
        continue
    ratio = count / budget
    print(f"kernel {kernel}, arena64 frame: {count:,} instructions, {ratio:.3f} x the {level} budget of {budget:,}")
    if ratio > 1.15:
        print(f"check-instruction-budget: kernel {kernel} more than 15 % over its budget ({budget_file})", file=sys.stderr)
        failed = True
sys.exit(1 if failed else 0)
PY
