#!/usr/bin/env bash
# Builds the whole toolkit with AddressSanitizer and UndefinedBehaviorSanitizer
# (gcc, RelWithDebInfo) in build-sanitize/ and runs the whole test suite in it:
#   Utilities/sanitize.sh [CTEST-ARGUMENTS...]
# A test fails on the first memory error, leak (C++ tests) or undefined
# behaviour. The Python tests run through a wrapper that preloads the
# sanitizer runtimes (CMakeLists.txt, ARTICULATE_TEST_PYTHON). Left out: the
# packaging tests (Install-*, which build and install a normal toolkit) and
# ParaView's (its own interpreter). Environment:
#   ARTICULATE_SANITIZE_BUILD_DIR  build folder (default: build-sanitize)
#   ARTICULATE_JOBS                parallel jobs (default: number of cores)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ARTICULATE_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
jobs="${ARTICULATE_JOBS:-$(nproc)}"
say() { printf '[sanitize] %s\n' "$*"; }

ARTICULATE_BUILD_DIR="$build" "$root/Utilities/setup.sh" packages
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
mkdir -p "$build"
say "configuring in $build (ASan + UBSan)"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DARTICULATE_SANITIZE=ON \
  -DARTICULATE_BUILD_BENCHMARKS=OFF -DPython3_EXECUTABLE=/usr/bin/python3 "${launcher[@]}" >"$build/configure.log" 2>&1 \
  || { cat "$build/configure.log" >&2; exit 1; }
say "building with $jobs jobs"
cmake --build "$build" -j "$jobs"

say "running the test suite under the sanitizers"
cd "$build"
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:check_initialization_order=1:abort_on_error=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Reports with function names and lines (llvm-symbolizer comes with clang).
for symbolizer in llvm-symbolizer /usr/lib/llvm-*/bin/llvm-symbolizer; do
  if command -v "$symbolizer" >/dev/null; then
    export ASAN_SYMBOLIZER_PATH="$(command -v "$symbolizer")"
    break
  fi
done
# Leaks inside the system's libraries (fontconfig, Mesa, OpenMPI) are not ours.
export LSAN_OPTIONS="suppressions=$root/Utilities/sanitize-leaks.supp:print_suppressions=0"
xvfb-run -a -s "-noreset -screen 0 1280x1024x24" ctest --output-on-failure -j "$jobs" -E '^(Install-|ParaView-)' "$@"
