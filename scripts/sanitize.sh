#!/usr/bin/env bash
# The sanitizer group of CI: the whole suite (long tests and the Xvfb GUI suite included) built
# with AddressSanitizer and UndefinedBehaviorSanitizer (-DANCF_SANITIZE=ON, RelWithDebInfo) in
# build-asan/, run by CTest. Any finding fails the run: UBSan does not recover, ASan aborts.
# Leak checking is off (Mesa's llvmpipe and Open MPI keep allocations to exit by design).
# About 20-25 minutes on two cores. Usage: scripts/sanitize.sh [ctest arguments...]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DANCF_SANITIZE=ON > build-asan.log
cmake --build build-asan -j"$(nproc)" >> build-asan.log 2>&1 || { tail -50 build-asan.log; exit 1; }
cd build-asan
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest -j"$(nproc)" --output-on-failure --timeout 1800 "$@"
