#!/usr/bin/env bash
# Sets up and builds undex as run.sh does, runs the whole test suite (unit, verification, MPI on
# 2 ranks, driver and scenario tests, the options fuzz and the kill-and-restart soak), then the
# unit tests again in an AddressSanitizer + UndefinedBehaviorSanitizer build, then a short run of
# each input-file fuzzer (libFuzzer, clang; docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")"
source scripts/common.sh
undex_install_packages
mkdir -p build build-sanitize
undex_build build -DCMAKE_BUILD_TYPE=Release
echo "== test suite (Release) =="
(cd build && ctest --output-on-failure -j "$(nproc)" --timeout 900)

echo "== unit tests under AddressSanitizer + UndefinedBehaviorSanitizer =="
undex_build build-sanitize -DCMAKE_BUILD_TYPE=Debug -DUNDEX_SANITIZE=ON -DUNDEX_BUILD_BENCH=OFF
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
(cd build-sanitize && ctest --output-on-failure -L unit -j "$(nproc)" --timeout 900)

echo "== input-file fuzz (libFuzzer: Gmsh reader, options files, checkpoint reader) =="
undex_build build-fuzz -DUNDEX_FUZZ=ON -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++
tests/fuzz/run_fuzz.sh build-fuzz 10 build/undex
