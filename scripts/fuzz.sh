#!/usr/bin/env bash
# Fuzzes load -> analyze (fuzz/load_analyze_fuzzer.cpp) with libFuzzer, ASan and UBSan for a
# bounded time. Usage: scripts/fuzz.sh [SECONDS] [BUILD_DIR] [LIBFUZZER_ARGS...]
# (default 600 s in build-fuzz/). The corpus grows in BUILD_DIR/corpus and is kept between
# runs; it starts from tests/data, tests/data/bad and fuzz/seeds. A crash, leak, hang (30 s) or
# memory blow-up (4 GB) stops the run with a non-zero exit and leaves the input in
# BUILD_DIR/artifacts/; replay it with `BUILD_DIR/fuzz/load_analyze_fuzzer FILE`.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
build=${2:-build-fuzz}
shift 2 || shift $# || true
bash scripts/setup.sh fuzz
mkdir -p "$build"
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Sanitize \
  -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -g" -DDKGRASP_SANITIZE=ON -DDKGRASP_BUILD_FUZZERS=ON \
  -DDKGRASP_BUILD_TESTS=OFF -DDKGRASP_BUILD_BENCHMARKS=OFF > "$build/build.log" 2>&1 ||
  { cat "$build/build.log"; exit 1; }
cmake --build "$build" -j"$(nproc)" --target load_analyze_fuzzer >> "$build/build.log" 2>&1 ||
  { tail -50 "$build/build.log"; exit 1; }

# Seeds: each file behind the byte that makes the fuzzer save it under its own extension
# (0 .obj, 1 .stl, 2 .off, 3 .ply, 4 .bin: see kExtensions); files over 64 KB are left out
# and libFuzzer cuts the others to 16 KB (-max_len), which makes truncated variants too.
seeds=$build/seeds
rm -rf "$seeds"
mkdir -p "$seeds" "$build/corpus" "$build/artifacts"
for f in tests/data/* tests/data/bad/* fuzz/seeds/*; do
  case "$f" in *.md | *.py) continue ;; esac
  [ -f "$f" ] && [ "$(stat -c %s "$f")" -le 65536 ] || continue
  case "${f##*.}" in
    obj) selector='\000' ;; stl) selector='\001' ;; off) selector='\002' ;;
    ply) selector='\003' ;; *) selector='\004' ;;
  esac
  name=$(basename "$f" | LC_ALL=C tr -c 'A-Za-z0-9._-' _)
  { printf "$selector"; cat "$f"; } > "$seeds/$name"
done

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:report_error_type=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitizers/lsan.supp:print_suppressions=0"
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
"$build/fuzz/load_analyze_fuzzer" "$build/corpus" "$seeds" -max_total_time="$seconds" \
  -timeout=30 -rss_limit_mb=4096 -max_len=16384 -print_final_stats=1 \
  -artifact_prefix="$build/artifacts/" "$@"
