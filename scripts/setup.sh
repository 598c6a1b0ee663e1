#!/usr/bin/env bash
# Installs the Debian 12 packages guidefleet needs (only those missing), then configures and builds
# it into build/. Run as root, or as a user with sudo. Used by both quick-start commands;
# `--tests` adds what only the test suite needs (a headless browser).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ pkg-config ninja-build
  libeigen3-dev
  libmujoco-dev libqhull-dev libgl-dev
  libompl-dev libboost-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  cyclonedds-dev cyclonedds-tools
  libsqlite3-dev sqlite3
  libjemalloc-dev
  libssl-dev
  libspdlog-dev nlohmann-json3-dev libcli11-dev libtomlplusplus-dev
  librsvg2-dev fonts-dejavu-core
  libgtest-dev libgmock-dev
)
# The browser tests of the operator terminal: headless Chromium driven through chromedriver; the
# format and clang-tidy checks (tests/architecture/); clang and its sanitizer and libFuzzer
# runtimes for the sanitized tests and the fuzz targets (scripts/run-sanitized-tests.sh);
# iproute2, nftables, iptables and libnetfilter-queue for the fleet across network namespaces
# (scripts/netns-fleet.sh: its loss, and its delay where the kernel has no netem); eProsima
# Fast DDS for the wire-compatibility test with ROS 2's default middleware (tests/hardware/fastdds);
# libfaketime for workers whose clocks are off (tests/fleet/clock_skew_test.cc).
if [ "${1:-}" = "--tests" ]; then
  packages+=(chromium chromium-driver python3 python3-selenium clang-format clang-tidy
             clang libclang-rt-14-dev iproute2 nftables iptables libnetfilter-queue-dev
             libfastrtps-dev faketime)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "==> installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  sudo=()
  if [ "$(id -u)" -ne 0 ]; then sudo=(sudo); fi
  "${sudo[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "==> all ${#packages[@]} Debian packages present"
fi

echo "==> configuring and building into build/"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"
