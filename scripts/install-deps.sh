#!/usr/bin/env bash
# Installs the Debian packages glissade needs, only those that are missing.
# Run as root on Debian 12 (the Makefile calls it before every build).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev   # the core component
  libpng-dev                                          # its heightfield images
  libmujoco-dev libqhull-dev                          # the mujoco component
  libcli11-dev                                        # the glissade command
  libgtest-dev libgmock-dev libbenchmark-dev          # tests and benchmarks
  clang-14 libclang-rt-14-dev                         # the sanitizer tree and the fuzzers (libFuzzer, ASan, UBSan)
  python3-dev pybind11-dev python3-numpy              # the Python module
  python3-venv python3-setuptools python3-wheel python3-pytest python3-matplotlib  # its install, tests, examples
  python3-distributed python3-zarr python3-xarray python3-pandas python3-tqdm python3-yaml  # glissade.batch
  chromium
  qemu-user                                           # the start-up CPU check, run on an emulated older CPU
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# Node.js and npm build the report page; any install that provides the commands will do.
if ! command -v npm >/dev/null 2>&1; then
  missing+=(nodejs npm)
fi

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}" >&2
  echo "install-deps: run as root (or install them) and try again" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
