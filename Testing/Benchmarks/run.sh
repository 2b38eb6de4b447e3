#!/usr/bin/env bash
# Runs every benchmark of the toolkit and its peers in one go, and prints a
# table of times and ratios (peer time / our time). Usage:
#   Testing/Benchmarks/run.sh            (builds first with Utilities/setup.sh build)
# The peers are installed with pip into a venv made from Debian's python3
# (with its system site packages), in the build folder.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${ARTICULATE_BUILD_DIR:-$root/build}"
"$root/Utilities/setup.sh" build >/dev/null

work="$build/benchmarks"
mkdir -p "$work"
venv="$build/benchmark-venv"
if [ ! -x "$venv/bin/python" ]; then
  /usr/bin/python3 -m venv --system-site-packages "$venv"
fi
"$venv/bin/python" -m pip install -q praatio==6.2.2 scikit-learn==1.9.1 scikit-image==0.26.0 opencv-python-headless==4.10.0.84

export ARTICULATE_BENCHMARK_DIR="$work"
"$build/bin/ArticulateBenchmarks" --benchmark_format=json --benchmark_out="$work/articulate.json" \
  --benchmark_out_format=json >/dev/null
"$venv/bin/python" "$root/Testing/Benchmarks/peer_praatio.py" \
  1000="$work/articulate-bench-1000.TextGrid" 100000="$work/articulate-bench-100000.TextGrid" \
  >"$work/peers.jsonl"

/usr/bin/python3 - "$work/articulate.json" "$work/peers.jsonl" <<'PY'
import json, sys
ours = {b["name"]: b["real_time"] / 1e3 for b in json.load(open(sys.argv[1]))["benchmarks"]}  # ms -> s
peers = {p["name"]: p["seconds"] for p in map(json.loads, open(sys.argv[2]))}
print("%-34s %12s %-28s %12s %8s" % ("benchmark", "ours (ms)", "peer", "peer (ms)", "ratio"))
for name, seconds in sorted(ours.items()):
    kind, size = name.split("/")[0], name.split("/")[1]
    peer = "praatio/openTextgrid/" + size if kind == "BM_ReadTextGrid" else None
    if peer in peers:
        print("%-34s %12.3f %-28s %12.3f %7.1fx" % (name, seconds * 1e3, peer, peers[peer] * 1e3,
                                                   peers[peer] / seconds))
    else:
        print("%-34s %12.3f %-28s %12s %8s" % (name, seconds * 1e3, "-", "-", "-"))
PY

echo
echo "Speech: forced alignment (ours vs. pocketsphinx at its own 100 frames/s) and beeps, one core"
taskset -c 0 "$build/bin/ArticulateSpeechBenchmark" "$root/../shared/data"
echo "Speech: the boundaries by kind, and the refinement's variants"
taskset -c 0 "$build/bin/ArticulateSpeechBenchmark" kinds "$root/../shared/data"
echo "Speech: duration priors for collapsed phones (off by default) at several weights"
taskset -c 0 "$build/bin/ArticulateSpeechBenchmark" durations "$root/../shared/data"
echo "Speech: pause boundaries placed by the voice (off by default)"
taskset -c 0 "$build/bin/ArticulateSpeechBenchmark" voicing "$root/../shared/data"
echo "Speech: the confidence's calibration (right against wrong transcripts)"
taskset -c 0 "$build/bin/ArticulateSpeechBenchmark" match "$root/../shared/data"
echo "Speech: speaker adaptation on emur-ae and one espeak-ng voice (MLLR + MAP, MAP only, MLLR only)"
for kind in both map mllr; do
  taskset -c 0 "$build/bin/ArticulateSpeechBenchmark" adapt "$root/../shared/data" 2 "$kind"
done
echo "Speech: speaker adaptation on the thesis corpus read by one voice (116 sentences), against the simulator's truth"
"$root/Testing/Benchmarks/adaptation_benchmark.sh" "$build" "$work" 3

echo
echo "Simulation: the virtual scanner at 640x480 (goals on 2 cores: 40 scan frames/s at --level scans, 10 3D frames/s at --level patterns)"
"$build/bin/ArticulateSimulationBenchmark" 40

echo
echo "Acquisition: decoding against the simulator's truth at 640x480, the OpenCV peer, speed on one core"
taskset -c 0 "$build/bin/ArticulateAcquisitionBenchmark" "$work"

echo
echo "Preprocessing: teeth/tongue removal, hole filling (peer: OpenCV inpaint), stripes, against the truth at 640x480, one core"
taskset -c 0 "$build/bin/ArticulatePreprocessingBenchmark" "$work"
echo "Preprocessing: what tells the mouth's garbage from the lips, pixel by pixel (the same decoded sequence)"
/usr/bin/python3 "$root/Testing/Benchmarks/mouth_evidence.py" "$build" "$work"
echo "Preprocessing: the hole filling against the same pixels in the neighbouring frames"
/usr/bin/python3 "$root/Testing/Benchmarks/holes_from_neighbours.py" "$build" "$work" 3
echo "Preprocessing: the same on a held-out actor, seed and sentence"
mkdir -p "$work/held-out"
ARTICULATE_SIM_FACE=5 ARTICULATE_SIM_SEED=9 ARTICULATE_SIM_SENTENCE="Every morning the old man walks his dog along the river." \
  taskset -c 0 "$build/bin/ArticulatePreprocessingBenchmark" "$work/held-out"

if [ -x "$build/bin/ArticulateCameraBenchmark" ]; then
  echo
  echo "Camera: the background writer and Aravis's fake camera at 640x480 (goal: >= 250 frames/s to disk, none dropped)"
  "$build/bin/ArticulateCameraBenchmark" "$work" 2000
fi

echo
echo "Registration: optical flow on cylindrical maps against the simulator's true flow (peers: OpenCV DIS MEDIUM, Farneback), one core"
VTK_SMP_MAX_THREADS=1 taskset -c 0 "$build/bin/ArticulateRegistrationBenchmark" 5
echo "Registration: the same pairs, the thesis's local flow against the default combined local-global flow"
VTK_SMP_MAX_THREADS=1 taskset -c 0 "$build/bin/ArticulateRegistrationBenchmark" 1 settings thesis "s=0.3"
echo "Registration: optical flow on a real photograph pair, Middlebury's Motorcycle (scikit-image's copy; peers: DIS MEDIUM, Farneback), one core"
VTK_SMP_MAX_THREADS=1 PYTHONPATH="$build/lib/python3/dist-packages" taskset -c 0 "$venv/bin/python" \
  "$root/Testing/Benchmarks/real_flow_benchmark.py" 3
echo "Registration: the multistage flow over 1000 frames against the truth, with the absolute-only and relative-only baselines"
"$build/bin/ArticulateRegistrationBenchmark" multistage 1000 "$work/registered-strip.png" 6 10 20 10:3
echo "Registration: closed-eye flags against the simulator's eyelids at three sizes (goal: precision and recall >= 0.9 at each)"
"$root/Testing/Benchmarks/eye_flags_benchmark.sh" "$build" "$work" 8
echo "Registration: the same on other sentences (seed 21 / 28; the eye flow tolerance was chosen on these and the above)"
"$root/Testing/Benchmarks/eye_flags_benchmark.sh" "$build" "$work/held-out" 8 21
echo "Registration: the same on sentences no setting was chosen on (seed 35 / 42)"
"$root/Testing/Benchmarks/eye_flags_benchmark.sh" "$build" "$work/held-out-2" 8 35
echo "Registration: the same on a fourth set of sentences (seed 49 / 56)"
"$root/Testing/Benchmarks/eye_flags_benchmark.sh" "$build" "$work/held-out-3" 8 49
echo "Registration: the same on a fifth set (seed 63 / 70)"
"$root/Testing/Benchmarks/eye_flags_benchmark.sh" "$build" "$work/held-out-4" 8 63
echo "Registration: the same on a sixth set (seed 77 / 84)"
"$root/Testing/Benchmarks/eye_flags_benchmark.sh" "$build" "$work/held-out-5" 8 77
echo "Registration: the closed-eye measure against the lids alone (the head still; no flow, and the flow found), at the three sizes"
for size in "640 480 256 256" "320 240 96 96" "160 120 64 64"; do
  "$build/bin/ArticulateRegistrationBenchmark" eyes $size
done
echo "Registration: articulate register on two simulated 640x480 sentences (goal: >= 5 frames/s on 2 cores)"
rm -rf "$work/register-corpus"
"$build/bin/articulate" simulate -o "$work/register-corpus" --sentences short --count 2 --size 640x480 >/dev/null
for jobs in 1 2; do
  start=$(date +%s.%N)
  "$build/bin/articulate" register "$work/register-corpus" --jobs "$jobs" >/dev/null 2>&1
  end=$(date +%s.%N)
  frames=$(grep -o '"frames": [0-9]*' "$work/register-corpus/registered/registration.json" | awk '{s += $2} END {print s}')
  /usr/bin/python3 -c "import sys; f, t = int(sys.argv[1]), float(sys.argv[3]) - float(sys.argv[2]); print('register --jobs %s: %d frames in %.1f s, %.1f frames/s' % (sys.argv[4], f, t, f / t))" "$frames" "$start" "$end" "$jobs"
done

echo
echo "Model: the weighted PCA at the thesis's corpus size (17,142 synthetic frames of 30,000 vertices), 2 cores (goals: <= 120 s, <= 8 GB, subspace cosine >= 0.999, >= 1000 projections/s)"
"$build/bin/ArticulateModelBenchmark" 17142 30000 2000
"$build/bin/ArticulateModelBenchmark" 17142 30000 2000 streamed   # the same corpus streamed: memory without the matrix
echo "Model: the peer, scikit-learn's randomized PCA of the region's matrix (17,142 x 30,000), same machine"
"$venv/bin/python" "$root/Testing/Benchmarks/peer_sklearn_pca.py" 17142 30000
echo "Model: blink robustness and held-out accuracy on a simulated corpus (8 sentences, 320x240, 96x96 maps; goals: eye share <= 2 %, held-out RMS <= 0.2 mm)"
PYTHONPATH="$build/lib/python3/dist-packages" /usr/bin/python3 "$root/Testing/Benchmarks/model_benchmark.py" \
  "$build/bin/articulate" "$work" 8 320x240 96x96

echo
echo "Identity: the actor's articulation on 8 other people and its head completed, against the simulator's truth"
echo "  (goals: LVE <= 0.5 x the naive transfer's; completion RMS <= 2 mm, no seam jump over 10 degrees); 40 heads in the identity model, four actors"
for actor in 2000 2002 2001 3; do "$build/bin/ArticulateIdentityBenchmark" 8 40 12 "$actor"; done

echo
echo "Analysis: LLE against scikit-learn 1.9.1 (method standard, the same points, k = 6, d = 5, reg 1e-3), one core"
echo "  (goals: Procrustes disparity <= 1e-3 at 2,000; <= 2 s and >= 50x arpack at 17,142; <= 30 s and <= 2 GB at 100,000)"
"$root/Testing/Benchmarks/analysis_benchmark.sh" "$build" "$work" "$venv"

echo
echo "Export: each output of articulate export on the demo's synthesis, the .glb against VTK's vtkGLTFExporter, the blendshape curves against the simulator's articulation"
PYTHONPATH="$build/lib/python3/dist-packages" /usr/bin/python3 "$root/Testing/Benchmarks/export_benchmark.py" "$build" "$work"
