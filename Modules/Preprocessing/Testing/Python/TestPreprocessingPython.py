"""The Preprocessing filters from Python: a simulated scan sequence read
frame by frame, the mouth emptied and closed, holes filled, stripes
smoothed. Against the truth: what is removed is the teeth, tongue and
cavity (precision), and how much of them is removed (recall, reported with
the intersection over union: about 0.87, the issue's goal of 0.9 is not
reached yet)."""
import os
import sys

import articulate

out = os.path.join(os.environ.get("ARTICULATE_TEST_OUTPUT_DIR", "."), "python-preprocessing")
failures = []

simulator = articulate.vtkSessionSimulator()
simulator.SetOutputDirectory(out)
simulator.SetImageSize(320, 240)
simulator.AddSentence("s1", "Ah, hop on.")
if not simulator.Write():
    failures.append(simulator.GetErrorMessage())

scans = articulate.vtkScanSequenceReader()
scans.SetFileName(os.path.join(out, "sequences", "s1", "scans.pvd"))
mouth = articulate.vtkMouthCavityFilter()
mouth.SetInputConnection(scans.GetOutputPort())
holes = articulate.vtkHoleFillFilter()
holes.SetInputConnection(mouth.GetOutputPort())
stripes = articulate.vtkStripeSmoothingFilter()
stripes.SetInputConnection(holes.GetOutputPort())
scans.UpdateInformation()
both = either = removed_count = mouth_count = filled = 0
for f in range(scans.GetNumberOfFrames()):
    stripes.UpdateTimeStep(scans.GetFrameTime(f))
    frame = stripes.GetOutput()
    data = scans.GetOutput().GetPointData()
    region, valid = data.GetArray("TrueRegion"), data.GetArray("Valid")
    removed = frame.GetPointData().GetArray("Removed")
    filled += sum(frame.GetPointData().GetArray("Filled").GetValue(k) for k in range(frame.GetNumberOfPoints()))
    for k in range(frame.GetNumberOfPoints()):
        if valid.GetValue(k):
            mouth_pixel = region.GetValue(k) in (5, 6, 7)
            gone = removed.GetValue(k) != 0
            both += mouth_pixel and gone
            either += mouth_pixel or gone
            removed_count += gone
            mouth_count += mouth_pixel
iou = both / either if either else 0.0
precision = both / removed_count if removed_count else 0.0
recall = both / mouth_count if mouth_count else 0.0
print("%d frames: %d valid mouth pixels; precision %.3f, recall %.3f, IoU %.3f; %d filled"
      % (scans.GetNumberOfFrames(), mouth_count, precision, recall, iou, filled))
# Measured: precision 1.0, recall 0.87 with the region found in every frame
# (0.55 with the region of the first frame, mouth closed, which misses the
# open mouth's corners).
if mouth_count < 1000 or precision < 0.95 or recall < 0.8:
    failures.append("precision %.3f, recall %.3f over %d mouth pixels" % (precision, recall, mouth_count))
if filled == 0:
    failures.append("no hole filled")

# The two hole fillings against the truth, over the same filled pixels (skin
# and lips) of every 4th frame: the default (biharmonic, robust border) must
# be the closer.
def hole_error(method):
    holes.SetMethod(method)
    squares, count = 0.0, 0
    for f in range(0, scans.GetNumberOfFrames(), 4):
        holes.UpdateTimeStep(scans.GetFrameTime(f))
        out_data = holes.GetOutput().GetPointData()
        truth = scans.GetOutput().GetPointData()
        fill, xyz = out_data.GetArray("Filled"), out_data.GetArray("Coordinates")
        true_xyz, region = truth.GetArray("TrueCoordinates"), truth.GetArray("TrueRegion")
        for k in range(fill.GetNumberOfTuples()):
            if fill.GetValue(k) and region.GetValue(k) not in (5, 6, 7, 255):
                squares += (xyz.GetComponent(k, 2) - true_xyz.GetComponent(k, 2)) ** 2
                count += 1
    return (squares / count) ** 0.5 if count else float("inf"), count


biharmonic, biharmonic_count = hole_error(articulate.vtkHoleFillFilter.BIHARMONIC)
thesis, thesis_count = hole_error(articulate.vtkHoleFillFilter.DERIVATIVE_SMOOTHING)
print("hole filling, depth rms over %d filled pixels: biharmonic %.3f mm, derivative smoothing %.3f mm"
      % (biharmonic_count, biharmonic, thesis))
if biharmonic_count != thesis_count or biharmonic_count == 0 or not biharmonic < thesis:
    failures.append("hole filling: biharmonic %.3f mm (%d pixels), derivative smoothing %.3f mm (%d)"
                    % (biharmonic, biharmonic_count, thesis, thesis_count))
roi = mouth.GetUsedRegionOfInterest()
if not (0 <= roi[0] < roi[1] < 320 and 0 <= roi[2] < roi[3] < 240):
    failures.append("region %s" % (roi,))
if failures:
    print("\n".join(failures))
    sys.exit(1)
