#!/usr/bin/env bash
# Builds everything with gcc's AddressSanitizer + UndefinedBehaviorSanitizer (HDS_SANITIZE=ON)
# into build-asan/ and runs the whole ctest suite there: any heap or stack error, leak or
# undefined behaviour fails its test. ctest itself sets ASAN_OPTIONS / UBSAN_OPTIONS /
# LSAN_OPTIONS for every test (tests/sanitizer/sanitizer_env.cmake.in), so a later
# `ctest --test-dir build-asan` behaves the same; tests/sanitizer/lsan.supp silences the leaks
# inside Mesa's llvmpipe / LLVM only.
# Usage: tools/sanitize.sh [extra ctest arguments, e.g. -L delegate]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/install-deps.sh"
cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHDS_SANITIZE=ON >/dev/null
cmake --build "$root/build-asan" -j"$(nproc)"
ctest --test-dir "$root/build-asan" -j2 --output-on-failure "$@"
