#!/usr/bin/env bash
# Speaker adaptation on a corpus of one voice (the Speech part of run.sh):
# the virtual actor reads the thesis corpus's 116 sentences (espeak-ng, one
# voice), `articulate label` aligns them with Debian's en-us model, then with
# the model `articulate adapt` made, iteration after iteration (each adapting
# the one before), all against the simulator's truth (vtkLabelingAccuracy).
#   adaptation_benchmark.sh BUILD WORK [ITERATIONS]
set -euo pipefail
build="$1" work="$2" iterations="${3:-3}"
articulate="$build/bin/articulate"
export PYTHONPATH="$build/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}"
corpus="$work/adaptation-corpus"
rm -rf "$corpus"
"$articulate" simulate -o "$corpus" --sentences all --size 80x60 > /dev/null 2>&1
accuracy() {
  /usr/bin/python3 - "$corpus" <<'PY'
import sys
from articulate import vtkLabelingAccuracy
a = vtkLabelingAccuracy()
a.SetCorpus(sys.argv[1])
if not a.Run():
    sys.exit(a.GetErrorMessage())
print("%d boundaries, %.1f %% within 20 ms, mean error %.1f ms" % (a.GetNumberOfBoundaries(), 100 * a.GetWithin20ms(), 1000 * a.GetMeanBoundaryError()))
PY
}
start=$SECONDS # whole seconds: bc is not in the base image
"$articulate" label "$corpus" > /dev/null 2>&1
echo "| base model (Debian's en-us) | $(accuracy) | label $((SECONDS - start)) s |"
model=""
for k in $(seq 1 "$iterations"); do
  start=$SECONDS
  "$articulate" adapt "$corpus" -o "$work/adapted-$k" --force --iterations 1 ${model:+--model "$model"} 2> /dev/null | sed -n 's/^  iteration 1: /  /p' > "$work/adapt-$k.txt"
  took=$((SECONDS - start))
  model="$work/adapted-$k"
  "$articulate" label "$corpus" --model "$model" > /dev/null 2>&1
  echo "| adapted, iteration $k ($(cat "$work/adapt-$k.txt" | sed 's/^ *//')) | $(accuracy) | adapt $took s |"
done
