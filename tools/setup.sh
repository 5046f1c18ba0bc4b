#!/usr/bin/env bash
# Installs exactly the Debian packages this project needs that are missing, then returns.
# Idempotent: a second run installs nothing. Exits non-zero with a clear message when
# apt cannot install (no root, no network to the Debian mirror, unknown package).
set -euo pipefail

PACKAGES=(
  cmake g++ make ninja-build pkg-config git
  libbox2d-dev          # Box2D 2.4.1: the world
  libeigen3-dev         # Eigen 3.4: BG channel arrays
  libosmesa6-dev        # offscreen OpenGL
  libegl-dev libgles-dev libgl-dev  # EGL surfaceless path, GL headers
  libimgui-dev          # Dear ImGui 1.86 (+ backend sources)
  libstb-dev            # stb_image_write
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libcli11-dev
  libavformat-dev libavcodec-dev libswscale-dev libavutil-dev
  libglfw3-dev xvfb xauth
  libcairo2-dev         # Cairo: the report's figures (PNG, SVG)
  fonts-dejavu-core     # overlay and figure font
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

echo "setup: installing ${#missing[@]} missing packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "setup: error: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; fi
fi
export DEBIAN_FRONTEND=noninteractive
if ! $SUDO apt-get update -qq; then
  echo "setup: error: 'apt-get update' failed; cannot reach the Debian mirror to install: ${missing[*]}" >&2
  exit 1
fi
if ! $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/tmp/animat-setup-apt.log 2>&1; then
  echo "setup: error: apt-get install failed for: ${missing[*]} (log: /tmp/animat-setup-apt.log)" >&2
  tail -n 5 /tmp/animat-setup-apt.log >&2
  exit 1
fi
echo "setup: done"
