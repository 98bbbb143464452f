#!/usr/bin/env bash
# Installs every build, test and plot dependency of odyn from Debian 12 packages (clang and
# its runtime for the libFuzzer targets, libomp because SUNDIALS' CMake package asks for OpenMP).
# Chromium renders the glTF animations and report pages in the visual tests (tests/visual).
# Idempotent: when everything is present it only checks and returns.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libsundials-dev libsuitesparse-dev liburdfdom-dev libyaml-cpp-dev
  libgtest-dev libbenchmark-dev nlohmann-json3-dev libhdf5-dev libcli11-dev python3-h5py chromium python3-matplotlib python3-scipy python3-jsonschema python3-venv python3-dev pybind11-dev
  clang libclang-rt-14-dev libomp-14-dev
)
# The visual checks (tests/visual) run Node.js with npm: Debian's when the machine has none
# (a machine with another Node.js, which bundles npm, keeps its own).
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then packages+=(nodejs npm); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
