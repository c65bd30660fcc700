#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (and LeakSanitizer):
# configures and builds build-asan/ with -DDKGRASP_SANITIZE=ON, then runs ctest with options
# that turn any report into a failing test. Usage: scripts/sanitize.sh [BUILD_DIR] [CTEST_ARGS...]
# Without CTEST_ARGS it runs CI's sanitizer suite: every test but those labelled `slow`
# (tests/test_properties.cmake), two at a time. `scripts/sanitize.sh build-asan -j2` runs all.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=${1:-build-asan}
shift || true
ctest_args=("$@")
if [ ${#ctest_args[@]} -eq 0 ]; then ctest_args=(-LE slow -j"$(nproc)"); fi
start=$SECONDS
bash scripts/setup.sh
source scripts/ninja_tree.sh
ninja_tree "$build"
# -O1 -g without NDEBUG: readable stacks, and assert() and Eigen's index checks stay on.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -g" \
  -DDKGRASP_SANITIZE=ON -DDKGRASP_BUILD_BENCHMARKS=OFF > "$build/build.log" 2>&1 ||
  { cat "$build/build.log"; exit 1; }

# Every report is fatal and fails its test: a binary run by a test exits 1 (ASan, UBSan) or 23
# (a leak) instead of its documented code, and its report lands in the test's stderr capture.
# The suppression file holds system-library noise only (Mesa, LLVM), each entry explained.
supp=$root/scripts/sanitizers
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=0:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1:detect_invalid_pointer_pairs=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:report_error_type=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export OMP_WAIT_POLICY=passive
# (gtest_discover_tests runs each test binary at build time, so the options apply there too.)
cmake --build "$build" -j"$(nproc)" >> "$build/build.log" 2>&1 || { tail -50 "$build/build.log"; exit 1; }
echo "sanitize.sh: set-up, configure and build $((SECONDS - start)) s" >&2
start=$SECONDS
status=0
ctest --test-dir "$build" --output-on-failure "${ctest_args[@]}" || status=$?
echo "sanitize.sh: suite $((SECONDS - start)) s" >&2
exit "$status"
