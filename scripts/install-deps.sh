#!/usr/bin/env bash
# Installs the Debian 12 packages mrt builds and tests with (.ci/debian-packages.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends $(cat .ci/debian-packages.txt)
