#!/usr/bin/env bash
# The single list of Debian packages pioneer-mesh needs, installed with apt-get.
# Idempotent and quick: when everything is present it only checks and returns.
#
#   deploy/install-deps.sh            install what is missing
#   deploy/install-deps.sh --check    only say what is missing (exit 1 if anything is)
set -euo pipefail

PACKAGES=(
  # toolchain
  cmake g++ pkg-config ninja-build git
  # the code's format is checked by a test (.clang-format at the root)
  clang-format
  # DDS: Cyclone's C API, idlc, ddsperf
  cyclonedds-dev cyclonedds-tools
  # vision, maths, physics, terminal UI, fuzzy logic
  libopencv-dev libeigen3-dev libode-dev libncurses-dev libfuzzylite-dev
  # opencv-doc ships OpenCV's sample images (stereo chessboards, Middlebury Aloe) the tests use
  opencv-doc
  # command line, logging, config files, JSON for pmesh-topic
  libcli11-dev libspdlog-dev libyaml-cpp-dev nlohmann-json3-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev tmux valgrind
  # the launcher (ss finds busy ports; ip makes the two-host test's network namespaces) and the
  # shell linter its test runs (systemd-analyze, for the units' test, comes with systemd where
  # there is one; the test skips without it)
  iproute2 shellcheck
  # the QoS-loss experiment runner (deploy/experiments: Python 3, standard library only) and its
  # plots (gnuplot without X, PNG output)
  python3 gnuplot-nox
  # the ARCOS parser's libFuzzer targets
  clang libclang-rt-14-dev
)

missing=()
for pkg in "${PACKAGES[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$pkg" 2>/dev/null || true)
  [[ "$status" == "installed" ]] || missing+=("$pkg")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi
if [[ "${1:-}" == "--check" ]]; then
  echo "install-deps: missing: ${missing[*]}"
  exit 1
fi

SUDO=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: not root and no sudo; install as root: ${missing[*]}" >&2; exit 1; }
  SUDO=(sudo)
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update -q
"${SUDO[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install-deps: done"
