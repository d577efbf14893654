#!/usr/bin/env bash
# Installs the Debian 12 packages skyleaf builds with, and any extra packages named as
# arguments (scripts/fuzz.sh asks for clang and libFuzzer this way). Idempotent and
# quiet when all are present; needs root (or sudo) only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libembree-dev libopenmesh-dev libglm-dev libopenexr-dev libtbb-dev
  libgtest-dev libbenchmark-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libcairo2-dev fonts-dejavu-core
  libssl-dev libhowardhinnant-date-dev tzdata libutfcpp-dev
  libnetcdf-dev netcdf-bin
  python3-dev python3-venv
  "$@"
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "skyleaf: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
