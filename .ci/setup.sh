#!/usr/bin/env bash
# Installs the Debian 12 packages CrashSpeed needs to build, test and run:
# only those that are missing, so running it again costs nothing.
set -euo pipefail

packages=(
  git cmake ninja-build g++
  qt6-base-dev qt6-charts-dev libqt6opengl6-dev qt6-tools-dev qt6-l10n-tools
  qt6-translations-l10n libeigen3-dev
  xvfb xauth fonts-wqy-microhei fonts-arphic-uming fonts-noto-cjk poppler-utils unzip
  clang-14 libclang-rt-14-dev
  desktop-file-utils appstream dpkg-dev
  at-spi2-core python3-pyatspi dbus-daemon
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$package")
  fi
done

if ((${#missing[@]} > 0)); then
  echo "Installing: ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi
