#!/usr/bin/env bash
# Fuzzes the toolkit's parsers (Testing/Fuzzing) with libFuzzer:
#   Utilities/fuzz.sh [RUNS] [TARGET...]
# builds the targets with clang, coverage, ASan and UBSan in build-fuzz/ (apt
# installs clang and its runtimes when missing), then runs each target until
# it has made RUNS executions (default 10000000) or found a problem. Each
# target starts from its committed seeds (Testing/Fuzzing/Corpus/<name>) and
# keeps what it learns in build-fuzz/corpus/<name>; a crashing input is
# saved under build-fuzz/crashes/<name>/ (copy it into the committed corpus
# once fixed: it then replays as a regression test in every build).
# TARGET: SegmentFiles, CorpusFiles, ... (default: all). Environment:
#   ARTICULATE_FUZZ_BUILD_DIR  build folder (default: build-fuzz)
#   ARTICULATE_JOBS            parallel build jobs and fuzzers (default: cores)
#   ARTICULATE_FUZZ_SECONDS    stop each target after this long (default: none)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ARTICULATE_FUZZ_BUILD_DIR:-$root/build-fuzz}"
jobs="${ARTICULATE_JOBS:-$(nproc)}"
runs="${1:-10000000}"
shift || true
say() { printf '[fuzz] %s\n' "$*"; }

fuzzer_runtime="$(clang++ -print-file-name=libclang_rt.fuzzer-x86_64.a 2>/dev/null || true)"
if [ ! -f "$fuzzer_runtime" ]; then
  say "installing clang and libFuzzer (Debian's clang, libclang-rt-14-dev)"
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends clang libclang-rt-14-dev >/dev/null
fi
# The toolkit's own packages (VTK, ...) come from the normal set-up.
"$root/Utilities/setup.sh" packages

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
mkdir -p "$build"
say "configuring in $build (clang, libFuzzer, ASan, UBSan)"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DARTICULATE_FUZZING=ON \
  -DARTICULATE_WRAP_PYTHON=OFF -DARTICULATE_BUILD_BENCHMARKS=OFF "${launcher[@]}" >"$build/configure.log" 2>&1 \
  || { cat "$build/configure.log" >&2; exit 1; }
say "building the fuzz targets with $jobs jobs"
cmake --build "$build" -j "$jobs" --target fuzzers

targets=("$@")
if ((${#targets[@]} == 0)); then
  mapfile -t targets < <(cd "$root/Testing/Fuzzing" && ls Fuzz*.cxx | sed -e 's/^Fuzz//' -e 's/\.cxx$//' | grep -v '^Replay$')
fi
seconds=()
[ -n "${ARTICULATE_FUZZ_SECONDS:-}" ] && seconds=(-max_total_time="$ARTICULATE_FUZZ_SECONDS")

# One target: its output in build-fuzz/logs/<name>.log, a summary line on stdout.
fuzz_one() {
  local name="$1" log="$build/logs/$1.log"
  mkdir -p "$build/corpus/$name" "$build/crashes/$name" "$build/logs"
  local start=$SECONDS status=0
  # Input files go to a folder of their own (ArticulateFuzzing.h), in memory where there is one.
  TMPDIR="$( [ -d /dev/shm ] && echo /dev/shm || echo /tmp )" \
  ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1" UBSAN_OPTIONS="print_stacktrace=1" \
    "$build/bin/ArticulateFuzz$name" -runs="$runs" "${seconds[@]}" -rss_limit_mb=2048 -timeout=10 \
      -max_len=8192 -print_final_stats=1 -artifact_prefix="$build/crashes/$name/" \
      "$build/corpus/$name" "$root/Testing/Fuzzing/Corpus/$name" >"$log" 2>&1 || status=$?
  local executed rate
  executed="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')"
  rate="$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')"
  if [ "$status" -eq 0 ]; then
    printf '%-16s %12s executions  %7s/s  %5ss  no crash, leak or hang\n' "$name" "$executed" "$rate" "$((SECONDS - start))"
  else
    printf '%-16s FAILED after %ss: %s (input in %s)\n' "$name" "$((SECONDS - start))" \
      "$(grep -m1 -E 'ERROR: |articulate fuzzing:|runtime error' "$log" || echo "exit $status")" "$build/crashes/$name/"
    return 1
  fi
}

say "fuzzing ${targets[*]} ($runs executions each, $jobs at a time)"
failed=0
running=0
for name in "${targets[@]}"; do
  fuzz_one "$name" &
  running=$((running + 1))
  if ((running >= jobs)); then
    wait -n || failed=1
    running=$((running - 1))
  fi
done
while ((running > 0)); do
  wait -n || failed=1
  running=$((running - 1))
done
exit "$failed"
