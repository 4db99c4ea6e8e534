#!/usr/bin/env bash
# make-sysroot.sh ARCH: builds the Debian bookworm sysroot for cross-building bodynav for ARCH
# (arm64 or armhf) and prints its path. Cached: a finished sysroot is reused as it is.
#
# The sysroot is a folder of unpacked Debian packages (mmdebstrap --variant=extract: no maintainer
# scripts run, the host's package database is untouched). Installing arm64 OpenCV through dpkg
# multiarch instead would remove the native OpenCV (its dependency chain conflicts with amd64).
# Apt sources are the host's own (its bookworm entries), so no mirror name is written here.
#
# Cache folder: $BODYNAV_CACHE/sysroot-ARCH, default .cache/sysroot-ARCH in the source tree.
set -euo pipefail

arch="${1:-}"
case "$arch" in
  arm64) triplet=aarch64-linux-gnu ;;
  armhf) triplet=arm-linux-gnueabihf ;;
  *) echo "usage: $0 arm64|armhf" >&2; exit 2 ;;
esac

root="$(cd "$(dirname "$0")/.." && pwd)"
cache="${BODYNAV_CACHE:-$root/.cache}"
sysroot="$cache/sysroot-$arch"
# The -dev packages the build needs; bump the stamp's content when this list changes.
packages=(
  libc6-dev libstdc++-12-dev
  libopencv-dev          # the full one: only it ships OpenCVConfig.cmake
  libyaml-cpp-dev libeigen3-dev libgtest-dev libgmock-dev
  libsystemd-dev libgpiod-dev libasound2-dev libcamera-dev
)
want="bookworm ${packages[*]}"
stamp="$sysroot/.bodynav-sysroot"

if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then
  echo "$sysroot"
  exit 0
fi

command -v mmdebstrap >/dev/null || { echo "$0: mmdebstrap is missing (run scripts/setup.sh)" >&2; exit 1; }

# The host's bookworm apt sources (one-line .list entries and deb822 .sources stanzas).
sources=()
for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources; do
  [ -f "$f" ] && grep -Eq '^[^#]*bookworm' "$f" && sources+=("$f")
done
if [ ${#sources[@]} -eq 0 ]; then
  echo "$0: no bookworm entry in the host's apt sources (/etc/apt/sources.list*)" >&2
  exit 1
fi

rm -rf "$sysroot" "$sysroot.tmp"
mkdir -p "$cache"
t0=$SECONDS
mmdebstrap --quiet --variant=extract --mode=root --arch="$arch" \
  --include="$(IFS=,; echo "${packages[*]}")" \
  bookworm "$sysroot.tmp" "${sources[@]}" >&2

# Extract mode runs no maintainer scripts, so the BLAS/LAPACK alternatives (which OpenCV's
# libraries link against) are missing: make the links update-alternatives would have made.
lib="$sysroot.tmp/usr/lib/$triplet"
for l in blas/libblas.so.3 lapack/liblapack.so.3; do
  [ -e "$lib/$l" ] || { echo "$0: $lib/$l missing from the sysroot" >&2; exit 1; }
  ln -sf "$l" "$lib/$(basename "$l")"
done
# Nothing in the sysroot runs as a system: drop what only an installed system needs.
rm -rf "$sysroot.tmp/usr/share/doc" "$sysroot.tmp/usr/share/man" "$sysroot.tmp/usr/share/locale" \
  "$sysroot.tmp/var/cache/apt/archives"/*.deb
echo "$want" >"$sysroot.tmp/.bodynav-sysroot"
mv "$sysroot.tmp" "$sysroot"
echo "$0: sysroot for $arch in $((SECONDS - t0)) s: $(du -sh "$sysroot" | cut -f1)" >&2
echo "$sysroot"
