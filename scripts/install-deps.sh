#!/usr/bin/env bash
# Installs, from Debian bookworm's packages, whatever airground needs that is missing.
# Run as root. Does nothing (and needs no network) when everything is already there.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libvisp-dev visp-images-data
  libopencv-dev libopencv-contrib-dev
  libeigen3-dev libcli11-dev libyaml-cpp-dev nlohmann-json3-dev libpugixml-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  cyclonedds-dev cyclonedds-tools   # the mission's processes over DDS (mission/distributed; idlc)
  libstb-dev libtiff-dev libjpeg-dev libpng-dev   # image headers read before decoding
  opencv-doc                 # real test photos (tests/perception/real_photos_test.cpp)
  python3                    # tests/probe/bad_input_probe.py (standard library only)
  pybind11-dev python3-dev python3-numpy   # the Python module (python/), for /usr/bin/python3
  dpkg-dev file              # the Debian package: cpack -G DEB runs dpkg-shlibdeps (tests/install)
  clang libclang-rt-14-dev   # the libFuzzer targets (scripts/fuzz.sh)
  chromium-headless-shell    # the mission report as a browser draws it (tests/mission/report_browser_test.cpp)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}" >&2
  if [[ $(id -u) -ne 0 ]]; then
    echo "install-deps: must run as root to install packages (try: sudo $0)" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
