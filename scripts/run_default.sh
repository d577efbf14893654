#!/usr/bin/env bash
# The main job on bundled defaults: installs what is missing, builds, and writes the
# default sky (a clear summer solstice at Wageningen, 256 lights) and its maps to out/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SKYLEAF_BUILD_DIR:-$root/build}"
out="${1:-$root/out}"
bash "$root/scripts/build.sh"
"$build/bin/skyleaf" sky -o "$out/sky"
echo "skyleaf: the default sky is in $out/sky (lights.csv, sky.json, sky_radiance.exr/.png, sky_lights.exr/.png)"
