#!/usr/bin/env bash
# Installs the Debian 12 packages mdock needs, only when one is missing.
# Called by every Makefile target, so a fresh machine needs nothing else.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libopencv-dev libeigen3-dev libyaml-cpp-dev libyaml-dev libcli11-dev libfmt-dev libspdlog-dev
  libboost-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libapriltag-dev
  python3-matplotlib python3-numpy
  # Real photographs for the real-world accuracy corpus (data/real_world/backgrounds.csv,
  # mdock accuracy --real-world): scikit-image's sample photos (CC0 / public domain) and the
  # Ubuntu Touch 16.04 wallpapers (CC-BY / CC-BY-SA / CC0), used where they are installed.
  python3-skimage lomiri-wallpapers-16.04
  cyclonedds-dev cyclonedds-tools
  libfastrtps-dev fastddsgen nftables iproute2
  clang-format clang-tidy clang libclang-rt-14-dev
  g++-aarch64-linux-gnu qemu-user googletest
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm
  # The aarch64 build's yaml-cpp (mdock::config under qemu-aarch64): the arm64 runtime only,
  # with the host's headers (the same 0.7.0); libyaml-cpp-dev:arm64 conflicts with the host's.
  libyaml-cpp0.7:arm64
  # libyaml parses the configuration (host and arm64: the runtime, with the host's yaml.h).
  libyaml-0-2:arm64
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
# arm64 packages come from Debian's arm64 archive (multiarch); the update below reads it.
dpkg --print-foreign-architectures | grep -qx arm64 || "${sudo_cmd[@]}" dpkg --add-architecture arm64
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
