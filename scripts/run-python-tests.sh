#!/usr/bin/env bash
# The Python package's tests (issue 14): `pip install .` into a venv
# (build/py-venv; meson-python builds libmrt's parts and the extension only,
# see pyproject.toml), then pytest on tests/python from outside the source
# tree, so the installed module is what is tested. Run by run-tests.sh
# after the meson tests; prints how long the install and the tests took.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
venv="$root/build/py-venv"
export POCL_CACHE_DIR="${POCL_CACHE_DIR:-$root/build/pocl-cache}"
export MRT_PROGRAM_CACHE="${MRT_PROGRAM_CACHE:-$root/build/program-cache}"

start=$(date +%s)
python3 -m venv "$venv"
# build/py-build keeps the package's build tree, so a second run rebuilds
# only what changed.
"$venv/bin/pip" install --quiet --disable-pip-version-check -Cbuild-dir="$root/build/py-build" . pytest
installed=$(date +%s)
echo "run-python-tests: venv + pip install . took $((installed - start)) s"
(cd "$root/build" && "$venv/bin/python" -m pytest -q -p no:cacheprovider "$root/tests/python")
echo "run-python-tests: pytest took $(($(date +%s) - installed)) s"
