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
  libgpiod-dev gpiod libasound2-dev v4l-utils   # hardware backends (GPIO, ALSA) and their tools
  espeak-ng    # spoken cue words (optional at run time: without it words are short melodies)
  libcamera-dev libcamera-ipa   # CSI cameras (libcamera backend; the IPA modules serve vimc in tests/hil)
  # Emulated-hardware suite (tests/hil): a VM, its initramfs, and what builds the extra kernel
  # modules (the kernel, its headers and source are unpacked from Debian packages into a cache)
  qemu-system-x86 busybox-static kmod cpio xz-utils bc flex bison libelf-dev
  libsystemd-shared   # udevadm (unpacked from the udev package into the cache) runs on it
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
