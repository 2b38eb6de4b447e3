#!/usr/bin/env bash
# Every kind of file the toolkit writes, opened and rendered by ParaView 5.11
# as Debian ships it (pvbatch, with python3-paraview unpacked privately beside
# our python3-vtk9: FACTS.md). Skips (125) where ParaView is not installed.
#   run.sh ARTICULATE PARAVIEW_PYTHON WORK
set -euo pipefail
articulate="$1"
pvpython="$2"
work="$3"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if ! command -v pvbatch >/dev/null || [ ! -d "$pvpython/paraview" ]; then
  echo "ParaView (pvbatch and python3-paraview unpacked in $pvpython) is not installed: not tested"
  exit 125
fi
rm -rf "$work"
mkdir -p "$work"
cd "$work"
"$articulate" demo --out demo >demo.log 2>&1 || { tail -5 demo.log >&2; exit 1; }
"$articulate" flow demo/sequences/short-01/scans/frame_00000.vti demo/sequences/short-01/scans/frame_00001.vti \
  -o flow.vti --channels Texture >flow.log 2>&1 || { cat flow.log >&2; exit 1; }
"$articulate" export demo/synthesis --meshes ply --mesh-format ply >/dev/null 2>&1
frames() { grep -c "<DataSet" "$1"; }
PYTHONPATH="$pvpython" pvbatch "$here/open_in_paraview.py" "$work" \
  "demo/sequences/short-01/scans.pvd=$(frames demo/sequences/short-01/scans.pvd)" \
  "demo/preprocessed/short-01/scans.pvd=$(frames demo/preprocessed/short-01/scans.pvd)" \
  "demo/registered/short-01/frames.pvd=$(frames demo/registered/short-01/frames.pvd)" \
  "demo/registered/common_mask.vti=0" \
  "flow.vti=0" \
  "demo/model/model.vtp=0" \
  "demo/synthesis/frames.pvd=$(frames demo/synthesis/frames.pvd)" \
  "ply/frames/frame_00010.ply=0" \
  "demo/export/animation.glb=0"
