"""What tells the teeth, tongue and cavity pixels a decoder keeps from the
lips, per pixel (the Preprocessing issue's cues for the mouth):

- the decoder's fringe residual (`FringeResidual`, the second harmonic over
  the fringe: the surface changing under the pixel between the images);
- the decoder's modulation, over the region's median (`Modulation`);
- the depth's change at the pixel since the previous frame (teeth do not
  move with the lips);
- the previous frame's opening (its mouth cavity's undecoded pixels, which
  a tracked frame regrows from the lips).

On the sequence ArticulatePreprocessingBenchmark decodes (WORK/preprocessing-
sequence, made by `ArticulatePreprocessingBenchmark WORK`), every frame
decoded by vtkPhaseShiftReader and run through vtkMouthCavityFilter with the
decoder's cues off: of the garbage pixels it leaves in its region and of the
skin and lip pixels there, the cues' quartiles and, per rule, the share of
that garbage and the number of skin and lip pixels the rule alone would take
(pixel by pixel: in the filter a removed pixel is also an edge, which takes
more).

Usage: /usr/bin/python3 mouth_evidence.py BUILD WORK"""
import os
import sys

import numpy

build, work = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(build, "lib", "python3", "dist-packages"))
import articulate  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from decoded_sequence import CAVITY, TEETH, TONGUE, frames  # noqa: E402

mouth = articulate.vtkMouthCavityFilter()
mouth.SetMinimumRelativeModulation(0.0)
mouth.SetMaximumFringeResidual(0.0)

rows = []  # per kept pixel of the region: garbage, residual, relative modulation, depth change, previous opening
previous = None
for frame, truth in frames(work, first=1):  # frame 0 is Gray-coded, not tracked
    mouth.SetInputData(frame)
    mouth.Update()
    data, out = frame.GetPointData(), mouth.GetOutput().GetPointData()
    width, height = frame.GetDimensions()[:2]
    valid = vtk_to_numpy(data.GetArray("Valid")).astype(bool)
    z = vtk_to_numpy(data.GetArray("Coordinates"))[:, 2]
    modulation = vtk_to_numpy(data.GetArray("Modulation"))
    residual = vtk_to_numpy(data.GetArray("FringeResidual"))
    removed = vtk_to_numpy(out.GetArray("Removed")).astype(bool)
    cavity = vtk_to_numpy(out.GetArray("MouthCavity")).astype(bool)
    region = vtk_to_numpy(truth.GetPointData().GetArray("TrueRegion"))
    i0, i1, j0, j1 = mouth.GetUsedRegionOfInterest()
    inside = numpy.zeros((height, width), bool)
    inside[j0:j1 + 1, i0:i1 + 1] = True
    inside = inside.ravel()
    kept = valid & ~removed & inside
    median = numpy.median(modulation[valid & inside])
    garbage = numpy.isin(region, [TEETH, TONGUE, CAVITY])
    if previous is None:
        change = numpy.full(kept.sum(), -1.0)
        opening = numpy.zeros(kept.sum(), bool)
    else:
        z0, valid0, opening0 = previous
        change = numpy.where(valid0[kept], numpy.abs(z - z0)[kept], -1.0)
        opening = opening0[kept]
    rows.append(numpy.stack([garbage[kept], residual[kept], modulation[kept] / median, change, opening], 1))
    previous = (z.copy(), valid & ~removed, cavity & ~removed)
table = numpy.concatenate(rows)
garbage = table[:, 0] > 0
residual, modulation, change, opening = table[:, 1], table[:, 2], table[:, 3], table[:, 4] > 0
lips = ~garbage
print("Mouth cues over %d tracked frames: %d garbage pixels the depth edges leave in the region, %d skin and lip "
      "pixels there" % (len(rows), garbage.sum(), lips.sum()))


def quartiles(values):
    return " / ".join("%.3f" % q for q in numpy.percentile(values, [25, 50, 75])) if len(values) else "-"


for name, values, known in (("fringe residual", residual, None), ("relative modulation", modulation, None),
                            ("depth change since the previous frame, mm", change, change >= 0)):
    use = numpy.ones(len(values), bool) if known is None else known
    print("  %s: garbage %s, skin and lips %s" % (name, quartiles(values[garbage & use]),
                                                   quartiles(values[lips & use])))
rules = [
    ("fringe residual > 0.2", residual > 0.2),
    ("fringe residual > 0.15", residual > 0.15),
    ("relative modulation < 0.2", modulation < 0.2),
    ("depth change > 2 mm", change > 2),
    ("depth change > 3 mm", change > 3),
    ("in the previous frame's opening", opening),
    ("residual > 0.2 or modulation < 0.2", (residual > 0.2) | (modulation < 0.2)),
    ("residual > 0.2 or modulation < 0.2 or opening", (residual > 0.2) | (modulation < 0.2) | opening),
    ("residual > 0.2 or modulation < 0.2 or depth change > 3 mm", (residual > 0.2) | (modulation < 0.2) | (change > 3)),
]
for name, rule in rules:
    print("  %-58s %5.1f %% of the garbage, %7d skin and lip pixels" % (name, 100.0 * rule[garbage].mean(),
                                                                      rule[lips].sum()))
