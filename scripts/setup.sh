#!/usr/bin/env bash
# Installs every Debian package bodynav needs to build, test and simulate (Debian 12).
# Idempotent: packages already present are left alone; `apt-get update` runs at most once.
set -euo pipefail

packages=(
  build-essential cmake pkg-config ccache clang-format
  libopencv-dev libyaml-cpp-dev libeigen3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  opencv-doc   # real photographs used as textures by the simulated worlds
  libsystemd-dev systemd   # sd_notify for the service; systemd-analyze checks the unit
  crossbuild-essential-arm64 crossbuild-essential-armhf qemu-user-static mmdebstrap   # ARM targets
  file dpkg-dev python3   # package checks (file, dpkg-shlibdeps); python3 for the socket tests
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
