#!/usr/bin/env bash
# Configures and builds uavmarl (Release, -O3 -march=native) into ./build.
# Extra arguments go to CMake, e.g. scripts/build.sh -DUAVMARL_NATIVE=OFF.
set -euo pipefail
cd "$(dirname "$0")/.."
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# A configure that stopped half-way leaves build/CMakeCache.txt but no build system; the
# cache alone is no finished configuration, so configure again instead of letting the
# build tool fail on a missing build.ninja.
configured=false
[ -f build/build.ninja ] || [ -f build/Makefile ] && configured=true
if [ "$configured" = false ]; then
  if [ -f build/CMakeCache.txt ]; then
    echo "build.sh: build/ holds no finished configuration (no build.ninja or Makefile); configuring again" >&2
    # The generator of the failed configure is kept in the cache; a new one would clash.
    generator=()
  fi
  cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@" >/dev/null
elif [ $# -gt 0 ]; then
  cmake -S . -B build "$@" >/dev/null
fi
cmake --build build -j "$(nproc)"
