#!/usr/bin/env bash
# Closed-eye flags of `articulate register` against the simulator's eyelids,
# at the sizes the toolkit is used at: the demo's (160x120 camera images
# decoded, 64x64 maps), 320x240 scans with 96x96 maps, 640x480 scans with the
# default 256x256 maps. A frame is closed when truth/<id>/eyelids.tsv has the
# lids at least half down. Prints precision and recall per size.
#   eye_flags_benchmark.sh BUILD WORK [SENTENCES [SEED]]
# SEED gives other corpora (the simulator's seed: SEED at 160x120, SEED + 7
# at the larger sizes) to check a setting on sentences it was not chosen on.
set -euo pipefail
build="$1" work="$2" count="${3:-8}" seed="${4:-}"
mkdir -p "$work"
small_seed=() large_seed=(--seed 7)
if [ -n "$seed" ]; then
  small_seed=(--seed "$seed")
  large_seed=(--seed "$((seed + 7))")
fi
articulate="$build/bin/articulate"
run() { "$articulate" "$@" > /dev/null 2>&1; }
score() {
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, os, sys
corpus, label = sys.argv[1], sys.argv[2]
summary = json.load(open(os.path.join(corpus, "registered", "registration.json")))
tp = fp = fn = 0
edges = 0
for s in summary["sequences"]:
    lines = open(os.path.join(corpus, "truth", s["id"], "eyelids.tsv")).read().splitlines()[1:]
    closure = {int(l.split("\t")[0]): float(l.split("\t")[2]) for l in lines}
    flagged = {f["frame"] for f in s["flagged"] if "eyes look closed" in f["reason"]}
    closed = {f for f, c in closure.items() if c >= 0.5}
    tp += len(flagged & closed)
    fp += len(flagged - closed)
    fn += len(closed - flagged)
    edges += len({f for f in flagged - closed if closure.get(f, 0) > 0})
p = tp / (tp + fp) if tp + fp else 1.0
r = tp / (tp + fn) if tp + fn else 1.0
print("| %s | %d | %d | %d (%d with the lids moving) | %d | %.3f | %.3f |" % (label, tp + fn, tp, fp, edges, fn, p, r))
PY
}
echo "| size | closed frames | flagged closed | flagged open | missed | precision | recall |"
echo "|---|---|---|---|---|---|---|"
c="$work/eyes-160"
rm -rf "$c"
run simulate -o "$c" --sentences short --count "$count" --size 160x120 --level patterns "${small_seed[@]}"
run decode "$c"
run preprocess "$c"
run register "$c" --map 64x64
score "$c" "160x120 camera images decoded, 64x64 maps"
for size in 320x240:96x96 640x480:256x256; do
  d="$work/eyes-${size%%:*}"
  rm -rf "$d"
  run simulate -o "$d" --sentences short --count "$count" --size "${size%%:*}" "${large_seed[@]}"
  run register "$d" --map "${size##*:}"
  score "$d" "${size%%:*} scans, ${size##*:} maps"
done
