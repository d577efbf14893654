#!/usr/bin/env bash
# Remakes the founding paper's Figures 4 and 5 with skyleaf into docs/figures/ (PNG maps
# of the lights, E_k / Ω_k per face) and docs/paper_figures.md. Relative mode, the
# paper's clear sky, as in the paper.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
skyleaf="${SKYLEAF:-$root/build/bin/skyleaf}"
out="$root/docs/figures"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"

panel() {  # name, then skyleaf sky flags
  local name="$1"; shift
  "$skyleaf" sky -q --relative --model paper-clear --map-size 400 -o "$tmp/$name" "$@"
  cp "$tmp/$name/sky_lights.png" "$out/$name.png"
  python3 - "$tmp/$name/sky.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print(f"{j['p']} lights, horizontal irradiance {j['lights_horizontal_irradiance']:.5f} vs exact {j['exact_horizontal_irradiance']:.5f} Lz")
PY
}

# Figure 4: 16, 64, 256 and 65536 lights; the sun 75° above the horizon at 14:00 local
# solar time (azimuth about 215° at that height).
for p in 16 64 256 65536; do
  echo -n "fig4 p=$p: "; panel "fig4_p$p" --sun-zenith 15 --sun-azimuth 215 -p "$p"
done

# Figure 5: 256 lights at Prague (50.08° N, 14.42° E) on 2026-06-21, local summer time
# (UTC+2): 9, 10 and 12 o'clock, and the averages 9–10, 10–15 and 8–18 (100 steps each,
# as in the paper).
place=(--lat 50.08 --lon 14.42 -p 256)
echo -n "fig5a 09:00: "; panel fig5a_0900 "${place[@]}" --at 2026-06-21T09:00+02:00
echo -n "fig5b 10:00: "; panel fig5b_1000 "${place[@]}" --at 2026-06-21T10:00+02:00
echo -n "fig5c 12:00: "; panel fig5c_1200 "${place[@]}" --at 2026-06-21T12:00+02:00
echo -n "fig5d 09-10: "; panel fig5d_0900_1000 "${place[@]}" --from 2026-06-21T09:00+02:00 --to 2026-06-21T10:00+02:00
echo -n "fig5e 10-15: "; panel fig5e_1000_1500 "${place[@]}" --from 2026-06-21T10:00+02:00 --to 2026-06-21T15:00+02:00
echo -n "fig5f 08-18: "; panel fig5f_0800_1800 "${place[@]}" --from 2026-06-21T08:00+02:00 --to 2026-06-21T18:00+02:00
