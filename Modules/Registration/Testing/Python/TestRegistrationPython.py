"""The Registration filters from Python, as the README shows them: a
simulated sentence's markers tracked, each frame aligned to the first and
mapped around its axis, the multistage flow streamed frame by frame, and
each frame resampled on the reference grid. Every registered frame has the
reference's vertices, and its texture on them is closer to the reference's
than the frame's own map is (the registration undoes the motion). Then
`articulate flow`'s chain: two PNG images on disk (vtkMapImageReader), the
flow between them (their scalars by default), written as a Middlebury .flo
(the shift at the centre) and as a .vti (the field back exactly); a missing
and a truncated image refused by name."""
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

# Two images on disk, B the texture of A moved 3 pixels right.
import math  # noqa: E402
import struct  # noqa: E402
import vtkmodules.vtkCommonCore as cc  # noqa: E402
import vtkmodules.vtkIOImage as ioimage  # noqa: E402
import vtkmodules.vtkIOXML as ioxml  # noqa: E402


def png(name, dx, w=120, h=90):
    image = dm.vtkImageData()
    image.SetDimensions(w, h, 1)
    grey = cc.vtkUnsignedCharArray()
    grey.SetName("grey")
    for y in range(h):
        for x in range(w):
            X = x - dx
            grey.InsertNextValue(max(0, min(255, int(round(128 + 60 * math.sin(X / 4.1 + 0.8 * math.sin(y / 6.0)) * math.cos(y / 5.3)
                                                            + 30 * math.sin((X + 2 * y) / 9.0))))))
    image.GetPointData().SetScalars(grey)
    writer = ioimage.vtkPNGWriter()
    writer.SetInputData(image)
    writer.SetFileName(os.path.join(out, name))
    writer.Write()
    return os.path.join(out, name)


a_file, b_file = png("a.png", 0), png("b.png", 3)
readers = []
for name in (a_file, b_file):
    r = articulate.vtkMapImageReader()
    r.SetFileName(name)
    readers.append(r)
image_flow = articulate.vtkOpticalFlow()
image_flow.SetInputConnection(0, readers[0].GetOutputPort())
image_flow.SetInputConnection(1, readers[1].GetOutputPort())
flo = articulate.vtkFlowFieldWriter()
flo.SetInputConnection(image_flow.GetOutputPort())
flo.SetFileName(os.path.join(out, "ab.flo"))
if not flo.Write():
    failures.append("the .flo: %s %s" % (flo.GetErrorMessage(), image_flow.GetErrorMessage()))
else:
    data = open(flo.GetFileName(), "rb").read()
    tag, fw, fh = struct.unpack("<fii", data[:12])
    u, v = struct.unpack("<2f", data[12 + 8 * (45 * 120 + 60):12 + 8 * (45 * 120 + 61)])
    if tag != 202021.25 or (fw, fh) != (120, 90) or abs(u - 3) > 0.05 or abs(v) > 0.05:
        failures.append("the .flo: %r %dx%d, the centre moves (%.3f, %.3f), not (3, 0)" % (tag, fw, fh, u, v))
    if not (2.5 < image_flow.GetMeanDisplacement() < 3.5 and image_flow.GetReliableFraction() > 0.1):
        failures.append("flow statistics: mean %.2f, %.0f %% reliable" % (image_flow.GetMeanDisplacement(),
                                                                         100 * image_flow.GetReliableFraction()))
vti = articulate.vtkFlowFieldWriter()
vti.SetInputConnection(image_flow.GetOutputPort())
vti.SetFileName(os.path.join(out, "ab.vti"))
back = ioxml.vtkXMLImageDataReader()
back.SetFileName(vti.GetFileName())
if vti.Write():
    back.Update()
    ours, theirs = image_flow.GetOutput().GetPointData().GetArray("Flow"), back.GetOutput().GetPointData().GetArray("Flow")
    if theirs is None or any(ours.GetTuple2(k) != theirs.GetTuple2(k) for k in range(0, ours.GetNumberOfTuples(), 97)):
        failures.append("the .vti does not give the flow back")
else:
    failures.append("the .vti: %s" % vti.GetErrorMessage())
bad_name = articulate.vtkFlowFieldWriter()
bad_name.SetInputConnection(image_flow.GetOutputPort())
bad_name.SetFileName(os.path.join(out, "ab.txt"))
if bad_name.Write() or ".flo" not in bad_name.GetErrorMessage():
    failures.append("a .txt flow file: %r" % bad_name.GetErrorMessage())
missing = articulate.vtkMapImageReader()
missing.SetFileName(os.path.join(out, "nowhere.png"))
missing.Update()
if "nowhere.png: no such file" not in missing.GetErrorMessage():
    failures.append("a missing image: %r" % missing.GetErrorMessage())
with open(b_file, "rb") as f:
    whole = f.read()
with open(os.path.join(out, "cut.png"), "wb") as f:
    f.write(whole[:len(whole) // 2])
cut = articulate.vtkMapImageReader()
cut.SetFileName(os.path.join(out, "cut.png"))
cut.Update()
if "cut.png" not in cut.GetErrorMessage() or "truncated" not in cut.GetErrorMessage():
    failures.append("a truncated PNG: %r" % cut.GetErrorMessage())

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("registration from Python: ok")
