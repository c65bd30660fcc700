#!/usr/bin/env bash
# Sets up the machine (scripts/setup.sh), then configures and builds dkgrasp in build/.
# Idempotent: a second run only rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
bash scripts/setup.sh
echo "build.sh: set-up $((SECONDS - start)) s" >&2
start=$SECONDS
source scripts/ninja_tree.sh
ninja_tree build
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > build/build.log 2>&1 ||
  { cat build/build.log; exit 1; }
cmake --build build -j"$(nproc)" >> build/build.log 2>&1 || { tail -50 build/build.log; exit 1; }
echo "build.sh: configure and build $((SECONDS - start)) s (log: build/build.log)" >&2
