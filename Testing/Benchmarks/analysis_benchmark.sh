#!/usr/bin/env bash
# The Analysis part of run.sh: LLE against scikit-learn on the same points
# (one core each: taskset, one BLAS and one SMP thread), then the analysis of
# the virtual actor's whole corpus with exact correspondence, then
# `articulate analyze` on the registered corpus of the Model benchmark; and
# the Synthesis leave-one-sentence-out on the actor's corpus, at its full size
# and halved three times, and the lip-reading test on five more sentences.
#   analysis_benchmark.sh BUILD WORK VENV
set -euo pipefail
build="$1" work="$2" venv="$3"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
bench="$build/bin/ArticulateAnalysisBenchmark"
peer="$root/Testing/Benchmarks/peer_sklearn_lle.py"
one=(env OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 VTK_SMP_MAX_THREADS=1 taskset -c 0)
"$bench" points 2000 "$work/lle-2000.csv"
for solver in dense shift-invert; do
  "${one[@]}" "$bench" lle "$work/lle-2000.csv" "$work/lle-2000-$solver.csv" 6 5 "$solver"
  "${one[@]}" "$venv/bin/python" "$peer" "$work/lle-2000.csv" 6 5 dense "$work/lle-2000-$solver.csv"
done
for kind in points trajectories; do
  "$bench" "$kind" 17142 "$work/lle-$kind-17142.csv"
  "${one[@]}" "$bench" lle "$work/lle-$kind-17142.csv" "$work/lle-$kind-17142-ours.csv" 6 5 auto
  "${one[@]}" "$venv/bin/python" "$peer" "$work/lle-$kind-17142.csv" 6 5 arpack "$work/lle-$kind-17142-ours.csv"
done
"$bench" trajectories 100000 "$work/lle-100000.csv"
"${one[@]}" /usr/bin/time -f "peak RSS %M kB" "$bench" lle "$work/lle-100000.csv" "$work/lle-100000-ours.csv" 6 5 auto
echo "Analysis: the virtual actor speaking the 116 sentences of the thesis corpus, exact correspondence (goal: >= 80 % of near-identical targets' codes within 1)"
"${one[@]}" "$bench" truth "$work/analysis-truth"
echo "Synthesis: leave-one-sentence-out on that corpus, the three methods, one core (goals: triphone LVE <= 0.7x average, <= pca; 10 s <= 50 ms);"
echo "the concatenation costs, the corpus halved three times (Fig 13.1's PNGs in $work/analysis-truth) and the lip-reading test"
xvfb-run -a -s "-noreset -screen 0 1280x1024x24" "${one[@]}" "$bench" synthesis "$work/analysis-truth" 10
echo "Analysis: articulate analyze on the Model benchmark's registered corpus (model with the defaults)"
"$build/bin/articulate" model "$work/model-corpus" -o "$work/model-corpus/model" --force >/dev/null 2>&1
"$build/bin/articulate" analyze "$work/model-corpus" --force 2>/dev/null
"$bench" codes "$work/model-corpus/analysis/visemes.tsv" | grep "^pairs"
echo "Synthesis on a registered corpus: the 116 sentences simulated at 160x120, decoded, preprocessed, registered (64x64),"
echo "labelled, modelled and analysed by the command line (one thread, about 13 minutes), then the leave-one-out against the"
echo "recordings projected into the model, the registered recordings and the simulator's truth"
registered="$work/synthesis-registered"
if [ ! -e "$registered/analysis/visemes.tsv" ]; then
  rm -rf "$registered"
  for stage in "simulate -o $registered --sentences all --size 160x120" "preprocess $registered" \
               "register $registered --map 64x64" "label $registered" "model $registered" "analyze $registered"; do
    # shellcheck disable=SC2086
    VTK_SMP_MAX_THREADS=1 "$build/bin/articulate" $stage >/dev/null 2>&1
  done
fi
"${one[@]}" "$bench" synthesis-registered "$registered" 10
