#!/usr/bin/env bash
# Installs the Debian packages sotp needs, only those that are missing.
set -euo pipefail
pkgs=(
  build-essential cmake pkg-config
  libeigen3-dev libceres-dev coinor-libipopt-dev libnlopt-dev libnlopt-cxx-dev
  libsuitesparse-dev libcolpack-dev liborocos-kdl-dev liburdfdom-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-matplotlib python3-numpy
  pybind11-dev python3-dev python3-pytest
)
# `--dev`: also the tools of `make format`, `make format-check` and `make lint`.
if [ "${1:-}" = "--dev" ]; then
  pkgs+=(clang-format-14 clang-tidy-14)
fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "Installing missing Debian packages: ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
