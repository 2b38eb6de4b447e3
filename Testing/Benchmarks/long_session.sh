#!/usr/bin/env bash
# The long run of the Reliability issue: a simulated session as long as the
# thesis's second corpus (all 116 sentences of Appendix 16.1, about 17,000
# frames at 40 Hz) at reduced resolution, through every stage, with each
# stage's wall time and peak memory (GNU time's maximum resident set size).
# The same pipeline on a quarter of the sentences shows whether the memory
# grows with the number of frames. Usage:
#   Testing/Benchmarks/long_session.sh [BUILD] [SIZE] [MAP]
# (defaults: build, 160x120 camera images, 64x64 maps as the demo; at 64x48 the
# markers are too small to find). Work in BUILD/long-session.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
size="${2:-160x120}"
map="${3:-64x64}"
exe="$build/bin/articulate"
work="$build/long-session"
mkdir -p "$work"

# One stage: its time and peak RSS into the table, its output into a log.
stage() {
  local corpus="$1" name="$2"
  shift 2
  local log="$work/$(basename "$corpus")-$name.log"
  /usr/bin/time -f "%e %M" -o "$work/time.txt" "$exe" "$@" >"$log" 2>&1 \
    || { echo "$name failed on $(basename "$corpus"): $(tail -1 "$log")" >&2; exit 1; }
  read -r seconds kilobytes <"$work/time.txt"
  printf '%-10s %-12s %10s %9.1f %10.0f\n' "$(basename "$corpus")" "$name" "$frames" "$seconds" "$((kilobytes / 1024))"
}

printf '%-10s %-12s %10s %9s %10s\n' corpus stage frames "time (s)" "peak MB"
for count in 29 0; do
  corpus="$work/sentences-$([ "$count" = 0 ] && echo all || echo "$count")"
  rm -rf "$corpus"
  frames="-"
  counted=()
  [ "$count" != 0 ] && counted=(--count "$count")
  stage "$corpus" simulate simulate -o "$corpus" --sentences all "${counted[@]}" --size "$size"
  frames="$(/usr/bin/python3 -c "import json,sys; print(sum(s['frames'] for s in json.load(open(sys.argv[1]))['sequences']))" "$corpus/corpus.json")"
  stage "$corpus" preprocess preprocess "$corpus"
  stage "$corpus" register register "$corpus" --map "$map" --jobs 2
  stage "$corpus" label label "$corpus"
  stage "$corpus" model model "$corpus" --components 20 --jobs 2
  # The same model with the training frames streamed (read again on every
  # pass, never held): the memory that does not grow with the frames.
  stage "$corpus" model-stream model "$corpus" --components 20 --jobs 2 --method streamed -o "$corpus/model-streamed"
  stage "$corpus" analyze analyze "$corpus"
done
