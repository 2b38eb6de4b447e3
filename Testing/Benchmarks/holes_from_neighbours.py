"""The hole filling against the same pixels seen in the neighbouring frames
(the Preprocessing issue's "the same region seen in the neighbouring frames"):
on the sequence ArticulatePreprocessingBenchmark decodes (WORK/preprocessing-
sequence), every frame through vtkMouthCavityFilter and vtkHoleFillFilter
with their defaults; of the filled pixels on the face (not teeth, tongue or
cavity), those decoded in a frame at most K frames away, and there the depth
error against the truth of our filling and of the nearest such frame's
decoded depth as it is (no motion compensated).

Usage: /usr/bin/python3 holes_from_neighbours.py BUILD WORK [K]"""
import os
import sys

import numpy

build, work = sys.argv[1], sys.argv[2]
reach = int(sys.argv[3]) if len(sys.argv) > 3 else 3
sys.path.insert(0, os.path.join(build, "lib", "python3", "dist-packages"))
import articulate  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from decoded_sequence import CAVITY, TEETH, TONGUE, frames as decoded_frames  # noqa: E402

mouth = articulate.vtkMouthCavityFilter()
holes = articulate.vtkHoleFillFilter()
holes.SetInputConnection(mouth.GetOutputPort())
frames = []
for frame, truth in decoded_frames(work):
    mouth.SetInputData(frame)
    holes.Update()
    cleaned, filled_out = mouth.GetOutput().GetPointData(), holes.GetOutput().GetPointData()
    truths = truth.GetPointData()
    decoded = vtk_to_numpy(cleaned.GetArray("Valid")).astype(bool) & \
        ~vtk_to_numpy(cleaned.GetArray("MouthCavity")).astype(bool)
    true_z = vtk_to_numpy(truths.GetArray("TrueCoordinates"))[:, 2].copy()
    face = ~numpy.isin(vtk_to_numpy(truths.GetArray("TrueRegion")), [TEETH, TONGUE, CAVITY]) & (true_z > 0)
    frames.append((decoded, vtk_to_numpy(cleaned.GetArray("Coordinates"))[:, 2].copy(),
                   vtk_to_numpy(filled_out.GetArray("Filled")).astype(bool) & face,
                   vtk_to_numpy(filled_out.GetArray("Coordinates"))[:, 2].copy(), true_z))
ours, neighbours, elsewhere = [], [], []
filled_total = 0
count = len(frames)
for f, (_, _, filled, ours_z, true_z) in enumerate(frames):
    filled_total += filled.sum()
    seen = numpy.full(ours_z.shape, numpy.nan)
    for step in range(1, reach + 1):
        for g in (f - step, f + step):
            if 0 <= g < count:
                decoded, z = frames[g][0], frames[g][1]
                take = filled & decoded & numpy.isnan(seen)
                seen[take] = z[take]
    found = filled & ~numpy.isnan(seen)
    ours.append(ours_z[found] - true_z[found])
    neighbours.append(seen[found] - true_z[found])
    elsewhere.append(ours_z[filled & ~found] - true_z[filled & ~found])
ours, neighbours, elsewhere = (numpy.concatenate(e) for e in (ours, neighbours, elsewhere))


def rms(e):
    return numpy.sqrt(numpy.mean(e ** 2)) if len(e) else float("nan")


print("Holes against the neighbouring frames (%d frames, K = %d): %d of %d filled face pixels (%.1f %%) decoded within "
      "K frames; there our filling %.3f mm RMS, the nearest frame's depth %.3f mm; our filling elsewhere %.3f mm"
      % (count, reach, len(ours), filled_total, 100.0 * len(ours) / max(1, filled_total), rms(ours), rms(neighbours),
         rms(elsewhere)))
