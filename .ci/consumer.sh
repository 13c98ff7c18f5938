#!/usr/bin/env bash
# The installed package, as another project sees it: install the host-release
# build into a temporary prefix, then configure, build and run
# examples/consumer/ against that prefix only (it fails if the package lacks
# its targets or the determinism flags, or if the example does not servo).
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install build/host-release --prefix "$prefix" > /dev/null
cmake -S examples/consumer -B "$prefix/consumer-build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF > /dev/null
cmake --build "$prefix/consumer-build"
grep -q -- "-ffp-contract=off" "$prefix/consumer-build/build.ninja"
"$prefix/consumer-build/ibvs_free_camera"
