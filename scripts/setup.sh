#!/usr/bin/env bash
# Installs what tmtechs needs on Debian or Ubuntu, and only what is missing:
# - the build: a C and C++ compiler and linker (build-essential: FLIP's C++ and the link), git, and
#   glslc, the GLSL compiler build.rs runs
# - Vulkan: the loader, Mesa's lavapipe (a CPU Vulkan device) and the Khronos validation layer
# - the viewer's tests: xvfb and the X libraries winit loads at run time
# Elsewhere, install the same things by hand and a Rust toolchain (1.95 or newer, from rustup.rs).
set -euo pipefail

packages=(build-essential git pkg-config glslc
          libvulkan1 mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
          xvfb libxcursor1 libxi6 libxkbcommon-x11-0)

if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
    echo "setup: not a Debian/Ubuntu system; install by hand: ${packages[*]} (or your distribution's names for them)" >&2
    exit 1
fi

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done

if [ ${#missing[@]} -gt 0 ]; then
    sudo=""
    if [ "$(id -u)" -ne 0 ]; then
        sudo="sudo"
    fi
    echo "setup: installing ${missing[*]}"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
fi

if ! command -v cargo >/dev/null 2>&1; then
    echo "setup: no Rust toolchain; install one from https://rustup.rs (then open a new shell)" >&2
    exit 1
fi
