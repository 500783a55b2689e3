#!/usr/bin/env bash
# Installs every system dependency of MotionPyramid from Debian packages.
# Idempotent: does nothing when all packages are present. Run as root (or with sudo).
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build git pkg-config
  libeigen3-dev libccd-dev libfcl-dev libtinyxml2-dev libmujoco-dev
  libbenchmark-dev libgtest-dev libgmock-dev
  libpng-dev zlib1g-dev libzip-dev
  nlohmann-json3-dev libtomlplusplus-dev libcli11-dev
  libopenblas-dev
  python3-torch python3-matplotlib libblis-dev libdnnl-dev
  python3-dev python3-pybind11 python3-pytest python3-numpy python3-onnx
  libopenmpi-dev openmpi-bin
  chromium
)

# The web viewer's bundle and browser test need node and npm; use Debian's when none is installed.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  PACKAGES+=(nodejs npm)
fi

missing=()
for package in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "setup: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
