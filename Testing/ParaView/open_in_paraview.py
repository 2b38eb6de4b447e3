"""Run by pvbatch (ParaView 5.11 as Debian ships it): every file given opens,
has points, has the time steps expected (FILE=STEPS; 0 for a single
dataset), and renders: its screenshot is not just the background.
  pvbatch open_in_paraview.py OUT_DIR FILE=STEPS ..."""
import os
import sys

from paraview.simple import GetActiveViewOrCreate, OpenDataFile, ResetCamera, SaveScreenshot, Show
from paraview.vtk.vtkIOImage import vtkPNGReader

out = sys.argv[1]
failures = []
for i, argument in enumerate(sys.argv[2:]):
    name, steps = argument.rsplit("=", 1)
    reader = OpenDataFile(name)
    if reader is None:
        failures.append("%s: ParaView has no reader for it" % name)
        continue
    reader.UpdatePipeline()
    points = reader.GetDataInformation().GetNumberOfPoints()
    times = len(reader.TimestepValues) if getattr(reader, "TimestepValues", None) else 0
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [320, 240]
    view.Background = [0, 0, 0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    display = Show(reader, view)
    ResetCamera(view)
    shot = os.path.join(out, "paraview-%02d.png" % i)
    SaveScreenshot(shot, view, ImageResolution=[320, 240])
    png = vtkPNGReader()
    png.SetFileName(shot)
    png.Update()
    scalars = png.GetOutput().GetPointData().GetScalars()
    lit = sum(1 for k in range(scalars.GetNumberOfTuples()) if max(scalars.GetTuple(k)[:3]) > 30)
    from paraview.simple import Delete, Hide
    Hide(reader, view)
    print("%s: %d points, %d time steps, %d lit pixels" % (name, points, times, lit))
    if points == 0 or times != int(steps) or lit < 200:
        failures.append("%s: %d points, %d time steps (expected %s), %d lit pixels" % (name, points, times, steps, lit))
    Delete(reader)
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("ParaView opened and rendered %d files" % (len(sys.argv) - 2))
