#!/usr/bin/env bash
# The main job on bundled defaults: installs what is missing, builds, writes the default
# sky (a clear summer solstice at Wageningen, 256 lights) and scores the bundled maize
# plant under it, with a false-colour picture, into out/ (or the folder given).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SKYLEAF_BUILD_DIR:-$root/build}"
out="${1:-$root/out}"
bash "$root/scripts/build.sh"
"$build/bin/skyleaf" sky -o "$out/sky"
"$build/bin/skyleaf" score "$root/data/plants/maize.obj" --sky "$out/sky" --receivers 'leaf.*' --render -o "$out"
echo "skyleaf: results in $out (maize.ply, maize.leaves.csv, maize.summary.json, maize.png; the sky in $out/sky)"
