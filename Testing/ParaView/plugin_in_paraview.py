"""Run by pvbatch (ParaView 5.11 as Debian ships it) with Articulate's plugin:
the plugin loads; its readers and filters exist with the classes' own
defaults (each property's XML default is what the class's getter returns);
and the pipeline of plugin_pipeline.py, built from ParaView's proxies, gives
what the toolkit's own build gave (plugin_reference.py): the same hole-filled
frame, cylindrical map, flow and reconstructed face.
  pvbatch plugin_in_paraview.py PLUGIN DEMO REFERENCE_DIR"""
import json
import math
import os
import sys

from paraview import simple
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLPolyDataReader

import plugin_pipeline as settings

plugin, demo, reference = sys.argv[1], sys.argv[2], sys.argv[3]
failures = []


def check(condition, what):
    print(("ok: " if condition else "FAILED: ") + what)
    if not condition:
        failures.append(what)


simple.LoadPlugin(plugin, remote=False, ns=globals())
for name in ("ArticulateScanSequenceReader", "ArticulateMorphableModelReader", "ArticulateCoefficientTableReader",
             "ArticulateHoleFilling", "ArticulateCylindricalProjection", "ArticulateOpticalFlow",
             "ArticulateModelReconstruction"):
    check(name in globals(), "the plugin provides %s" % name)
if failures:
    sys.exit("\n".join(failures))


class_defaults = json.load(open(os.path.join(reference, "defaults.json")))


def defaults_match(proxy, vtk_class):
    """The proxy's untouched property values against the class's getters (in
    the toolkit's build: the classes are not wrapped for ParaView's Python)."""
    for name in settings.DEFAULTS[vtk_class]:
        element = proxy.SMProxy.GetProperty(name)
        value = [element.GetElement(i) for i in range(element.GetNumberOfElements())]
        got = class_defaults[vtk_class][name]
        same = len(value) == len(got) and all(abs(float(a) - float(b)) <= 1e-12 * max(1.0, abs(float(b)))
                                              for a, b in zip(value, got))
        check(same, "%s: the default %s = %s is the class's %s" % (proxy.GetXMLLabel(), name, value, got))


def read(name):
    reader = vtkXMLPolyDataReader() if name.endswith(".vtp") else vtkXMLImageDataReader()
    reader.SetFileName(os.path.join(reference, name))
    reader.Update()
    return reader.GetOutput()


def output_at(proxy, time):
    simple.UpdatePipeline(time=time, proxy=proxy)
    return proxy.GetClientSideObject().GetOutputDataObject(0)


def same_data(got, expected, what):
    """Same size, and every array of the reference (and the points) within
    1e-9 of its range."""
    worst = 0.0
    if got is None or got.GetNumberOfPoints() != expected.GetNumberOfPoints():
        check(False, "%s: %s points, expected %d" % (what, got and got.GetNumberOfPoints(), expected.GetNumberOfPoints()))
        return
    arrays = [(expected.GetPointData().GetArray(i).GetName(), expected.GetPointData().GetArray(i))
              for i in range(expected.GetPointData().GetNumberOfArrays())]
    missing = [name for name, _ in arrays if got.GetPointData().GetArray(name) is None]
    if missing:
        check(False, "%s: arrays %s missing" % (what, missing))
        return
    for name, array in arrays:
        other = got.GetPointData().GetArray(name)
        span = max(1e-12, max(abs(v) for c in range(array.GetNumberOfComponents()) for v in array.GetRange(c)))
        for t in range(array.GetNumberOfTuples()):
            for a, b in zip(array.GetTuple(t), other.GetTuple(t)):
                if not (math.isnan(a) and math.isnan(b)):
                    worst = max(worst, abs(a - b) / span)
    if expected.IsA("vtkPointSet"):
        for p in range(expected.GetNumberOfPoints()):
            a, b = expected.GetPoint(p), got.GetPoint(p)
            worst = max(worst, max(abs(x - y) for x, y in zip(a, b)) / 1000.0)
    check(worst <= 1e-9, "%s: %d points, %d arrays as the toolkit's build gives them (worst relative difference %.2g)"
          % (what, expected.GetNumberOfPoints(), len(arrays), worst))


# The scan sequence: every frame a time step.
scans = ArticulateScanSequenceReader(FileName=os.path.join(demo, settings.SCANS))
steps = list(scans.TimestepValues)
frames = open(os.path.join(demo, settings.SCANS)).read().count("<DataSet")
check(len(steps) == frames, "the scan reader has %d time steps for the %d frames" % (len(steps), frames))

fill = ArticulateHoleFilling(Input=scans)
defaults_match(fill, "vtkHoleFillFilter")
fill.MaximumHoleSize = settings.MAXIMUM_HOLE_SIZE
filled = output_at(fill, steps[settings.FRAME])
same_data(filled, read("hole-fill.vti"), "hole filling of frame %d" % settings.FRAME)
valid = lambda image: sum(1 for i in range(image.GetNumberOfPoints()) if image.GetPointData().GetArray("Valid").GetTuple1(i))
before = valid(output_at(scans, steps[settings.FRAME]))
after = valid(output_at(fill, steps[settings.FRAME]))
check(after > before, "hole filling made %d of the frame's invalid pixels valid" % (after - before))

aligned = ArticulateScanSequenceReader(FileName=os.path.join(demo, settings.ALIGNED))
projection = ArticulateCylindricalProjection(Input=aligned)
defaults_match(projection, "vtkCylindricalProjection")
projection.MapSize = list(settings.MAP_SIZE)
same_data(output_at(projection, steps[settings.FRAME]), read("map.vti"), "the cylindrical map of frame %d" % settings.FRAME)

# Two frames of one sequence in one pipeline: a reader and a projection for
# each, their times fixed by ParaView's Force Time (one projection under two
# Force Times would be asked for two times in one update).
ends = []
for frame in (settings.FRAME, settings.FRAME + 1):
    frame_projection = ArticulateCylindricalProjection(
        Input=ArticulateScanSequenceReader(FileName=os.path.join(demo, settings.ALIGNED)), MapSize=list(settings.MAP_SIZE))
    ends.append(simple.ForceTime(Input=frame_projection, IgnorePipelineTime=1, ForcedTime=steps[frame]))
flow = ArticulateOpticalFlow(Source=ends[0], Target=ends[1])
defaults_match(flow, "vtkOpticalFlow")
flow.PyramidLevels = settings.PYRAMID_LEVELS
same_data(output_at(flow, 0.0), read("flow.vti"), "the optical flow between frames %d and %d" % (settings.FRAME, settings.FRAME + 1))

model = ArticulateMorphableModelReader(FileName=os.path.join(demo, settings.MODEL))
table = ArticulateCoefficientTableReader(FileName=os.path.join(demo, settings.COEFFICIENTS))
faces = ArticulateModelReconstruction(Model=model, Coefficients=table, SequenceId=settings.SEQUENCE)
faces.UpdatePipelineInformation()
rows = sum(1 for line in open(os.path.join(demo, settings.COEFFICIENTS)) if line.startswith(settings.SEQUENCE + "\t"))
check(len(faces.TimestepValues) == rows, "the reconstruction has %d time steps for the sequence's %d rows"
      % (len(faces.TimestepValues), rows))
same_data(output_at(faces, settings.FACE_TIME), read("face.vtp"), "the face at %.2f s" % settings.FACE_TIME)

# And it renders.
view = simple.GetActiveViewOrCreate("RenderView")
view.ViewSize = [320, 240]
simple.Show(faces, view)
simple.ResetCamera(view)
simple.SaveScreenshot(os.path.join(reference, "plugin-face.png"), view, ImageResolution=[320, 240])
check(os.path.getsize(os.path.join(reference, "plugin-face.png")) > 1000, "the reconstructed face renders")

if failures:
    print("%d failed:\n%s" % (len(failures), "\n".join(failures)))
    sys.exit(1)
print("the plugin's readers and filters in ParaView give the toolkit's results")
