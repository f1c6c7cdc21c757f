#!/usr/bin/env bash
# Installs, from Debian 12 packages, whatever hashire needs that is missing. Idempotent: when
# everything is present it asks apt nothing and returns at once.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libembree-dev libopenimageio-dev openimageio-tools libopenexr-dev
  libglm-dev libtbb-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  libeigen3-dev libutf8proc-dev fonts-dejavu-core googletest libgtest-dev clang-14 libclang-rt-14-dev clang-format-14
  zlib1g-dev                            # CRCs of PNG chunks (renderer/image_check)
  libfreetype-dev fonts-ipafont-gothic  # the burn-in's Japanese text (OIIO's render_text cannot decode UTF-8)
  libcairo2-dev                         # report plots (PNG and SVG)
  ffmpeg                                # render --movie, and its test
  slurm-wlm munge                       # tests/slurm: a real single-node cluster
  libcpp-httplib-dev                    # hashire live: the HTTP server
  chromium python3-websocket            # tests/live: the live page in a real headless browser (DevTools protocol)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo=sudo
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
