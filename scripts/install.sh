#!/usr/bin/env bash
# Installs mechgen into PREFIX: set up, build what is installed (mechgen, mechsim, the runtime
# library; Release, in build/), `cmake --install build --prefix PREFIX`.
#   ./scripts/install.sh ~/opt/mechgen
set -euo pipefail
if [ $# -ne 1 ]; then
  echo "usage: $0 PREFIX" >&2
  exit 1
fi
prefix=$(realpath -m "$1")  # before the cd: relative to the caller
cd "$(dirname "$0")/.."
./scripts/bootstrap.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target mechgen mechsim mechgen_runtime
cmake --install build --prefix "$prefix"
