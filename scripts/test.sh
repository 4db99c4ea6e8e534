#!/usr/bin/env bash
# Sets up, builds and runs the test suite for a preset (default: host).
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-host}"
./scripts/setup.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
# The emulated-hardware suite (label hil, a VM; its first run downloads Debian's kernel packages)
# runs on its own: ctest --preset host -L hil
ctest --preset "$preset" -LE hil
