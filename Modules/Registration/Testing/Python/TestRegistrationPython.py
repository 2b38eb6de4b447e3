"""The Registration filters from Python, as the README shows them: a
simulated sentence's markers tracked, each frame aligned to the first and
mapped around its axis, the multistage flow streamed frame by frame, and
each frame resampled on the reference grid. Every registered frame has the
reference's vertices, and its texture on them is closer to the reference's
than the frame's own map is (the registration undoes the motion)."""
import os
import sys

import articulate
import vtkmodules.vtkCommonDataModel as dm

out = os.path.join(os.environ.get("ARTICULATE_TEST_OUTPUT_DIR", "."), "python-registration")
failures = []

simulator = articulate.vtkSessionSimulator()
simulator.SetOutputDirectory(out)
simulator.SetImageSize(320, 240)
simulator.AddSentence("s1", "Bob bit the apple.")
if not simulator.Write():
    failures.append(simulator.GetErrorMessage())

scans = articulate.vtkScanSequenceReader()
scans.SetFileName(os.path.join(out, "sequences", "s1", "scans.pvd"))
tracker = articulate.vtkMarkerTracker()
tracker.SetInputConnection(scans.GetOutputPort())
tracker.Update()
markers = os.path.join(out, "markers.tsv")
if tracker.GetErrorMessage() or not tracker.WriteMarkers(markers):
    failures.append("tracker: " + tracker.GetErrorMessage())

align = articulate.vtkRigidHeadAlignment()
align.SetInputConnection(scans.GetOutputPort())
align.SetMarkersFileName(markers)
align.SetReferenceMarkersFileName(markers)
project = articulate.vtkCylindricalProjection()
project.SetInputConnection(align.GetOutputPort())
project.SetMapSize(96, 96)
project.UpdateTimeStep(scans.GetFrameTime(0))
reference = dm.vtkImageData()
reference.DeepCopy(project.GetOutput())
origin = [reference.GetFieldData().GetArray("AxisOrigin").GetValue(c) for c in range(3)]
heights = [reference.GetFieldData().GetArray("HeightRange").GetValue(c) for c in range(2)]
project.AutomaticAxisOff()
project.SetAxisOrigin(origin)
project.SetHeightRange(heights)

flow = articulate.vtkMultistageFlow()
flow.SetInputConnection(project.GetOutputPort())
flow.SetLocalReferenceFrame(0)
resample = articulate.vtkCorrespondenceResampler()
resample.SetInputConnection(project.GetOutputPort())
resample.SetFlowConnection(flow.GetOutputPort())
resample.SetInputData(2, reference)

ref_texture = reference.GetPointData().GetArray("Texture")
counts = set()
registered_diff = raw_diff = 0.0
frames = list(range(0, scans.GetNumberOfFrames(), 6))
for f in frames:
    resample.UpdateTimeStep(scans.GetFrameTime(f))
    mesh = resample.GetOutput()
    if resample.GetErrorMessage() or flow.GetErrorMessage():
        failures.append("frame %d: %s %s" % (f, resample.GetErrorMessage(), flow.GetErrorMessage()))
        break
    counts.add(mesh.GetNumberOfPoints())
    # The reference's texture on its own vertices, in vertex order.
    cells = mesh.GetPointData().GetArray("ReferenceCell")
    texture, valid = mesh.GetPointData().GetArray("Texture"), mesh.GetPointData().GetArray("Valid")
    own = project.GetOutput().GetPointData()
    s_reg = s_raw = n = 0
    for v in range(mesh.GetNumberOfPoints()):
        c = cells.GetValue(v)
        if valid.GetValue(v) and own.GetArray("Valid").GetValue(c):
            s_reg += abs(texture.GetValue(v) - ref_texture.GetValue(c))
            s_raw += abs(own.GetArray("Texture").GetValue(c) - ref_texture.GetValue(c))
            n += 1
    registered_diff += s_reg / max(n, 1) / len(frames)
    raw_diff += s_raw / max(n, 1) / len(frames)

print("%d frames registered, %s vertices each; texture against the reference: %.2f grey levels registered, %.2f as mapped"
      % (len(frames), sorted(counts), registered_diff, raw_diff))
if len(counts) != 1 or min(counts) < 1000:
    failures.append("registered frames have %r vertices" % sorted(counts))
if not registered_diff < 0.8 * raw_diff:
    failures.append("registration does not bring the texture closer: %.2f against %.2f" % (registered_diff, raw_diff))

# vtkOpticalFlow and vtkFlowWarp on two maps, with the channels named.
project.UpdateTimeStep(scans.GetFrameTime(frames[-1]))
last = dm.vtkImageData()
last.DeepCopy(project.GetOutput())
single = articulate.vtkOpticalFlow()
single.SetInputData(0, reference)
single.SetInputData(1, last)
single.AddChannel("Texture", 1.0)
single.SetPyramidTypeToLaplacian()
warp = articulate.vtkFlowWarp()
warp.SetInputData(last)
warp.SetFlowConnection(single.GetOutputPort())
warp.Update()
if single.GetErrorMessage() or warp.GetErrorMessage() or warp.GetOutput().GetPointData().GetArray("Texture") is None:
    failures.append("flow and warp: %s %s" % (single.GetErrorMessage(), warp.GetErrorMessage()))

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("registration from Python: ok")
