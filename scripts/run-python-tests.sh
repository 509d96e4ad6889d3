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
pip=("$venv/bin/pip" --quiet --disable-pip-version-check)
# The build requirements go into the venv itself (read from pyproject.toml)
# and the package is built without pip's throw-away build environment: its
# meson and numpy paths then stay the same from run to run, so the build
# tree kept in build/py-build rebuilds only what changed (with a new
# temporary environment each time, every command line changes and all of
# libmrt is rebuilt).
mapfile -t build_requires < <("$venv/bin/python" -c \
  'import tomllib; [print(r) for r in tomllib.load(open("pyproject.toml", "rb"))["build-system"]["requires"]]')
"${pip[@]}" install "${build_requires[@]}" pytest
"${pip[@]}" install --no-build-isolation -Cbuild-dir="$root/build/py-build" .
installed=$(date +%s)
echo "run-python-tests: venv + pip install . took $((installed - start)) s"
(cd "$root/build" && "$venv/bin/python" -m pytest -q -p no:cacheprovider "$root/tests/python")
echo "run-python-tests: pytest took $(($(date +%s) - installed)) s"
