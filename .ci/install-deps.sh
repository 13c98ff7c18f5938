#!/usr/bin/env bash
# Installs what the builds need, from Debian's packages. Idempotent.
#   bash .ci/install-deps.sh          host build (cmake, g++, Eigen, GoogleTest, Benchmark, CLI11, nlohmann-json, GNU parallel,
#                                     clang with its sanitizer, libFuzzer and OpenMP runtimes for the host-asan
#                                     preset, clang-tidy)
#   bash .ci/install-deps.sh --cross  also the Cortex-M7 and aarch64 cross compilers and QEMU
#   bash .ci/install-deps.sh --visp   also ViSP 3.5 (libvisp-dev), the oracle of tests/visp/
set -euo pipefail
packages=(cmake ninja-build g++ libeigen3-dev libgtest-dev googletest libbenchmark-dev libcli11-dev nlohmann-json3-dev parallel
          clang libclang-rt-14-dev libomp-dev clang-tidy)
for arg in "$@"; do
  case $arg in
    --cross)
      packages+=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib picolibc-arm-none-eabi
                 qemu-system-arm qemu-user crossbuild-essential-arm64) ;;
    --visp) packages+=(libvisp-dev) ;;
    *) echo "install-deps.sh: unknown option $arg" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
