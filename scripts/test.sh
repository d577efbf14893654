#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite with ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SKYLEAF_BUILD_DIR:-$root/build}"
bash "$root/scripts/build.sh" -DSKYLEAF_BUILD_TESTS=ON
ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)"
