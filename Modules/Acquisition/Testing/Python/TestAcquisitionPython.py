"""The Acquisition classes from Python: the pattern source's time steps, a
simulated pattern-level session decoded by vtkPhaseShiftReader and streamed
through vtkScanSequenceWriter, read back by vtkScanSequenceReader, one frame
exported with vtkScanPointCloudWriter; depth against the simulator's truth;
vtkCorpusCheck finds the decoded corpus whole, then names a missing frame
file and a sequence of the manifest without a folder."""
import json
import math
import os
import sys

import articulate

out = os.path.join(os.environ.get("ARTICULATE_TEST_OUTPUT_DIR", "."), "python-acquisition")
failures = []

source = articulate.vtkStructuredLightPatternSource()
source.SetNumberOfCycles(3)
source.UpdateInformation()
if source.GetNumberOfPatterns() != 7 + 5 * 3:
    failures.append("patterns: %d" % source.GetNumberOfPatterns())
source.UpdateTimeStep(8 / 200.0)
if source.GetOutput().GetFieldData().GetAbstractArray("PatternKind").GetValue(0) != "sinusoid":
    failures.append("pattern 8 is not a sinusoid")

simulator = articulate.vtkSessionSimulator()
simulator.SetOutputDirectory(out)
simulator.SetImageSize(96, 72)
simulator.SetLevelToPatterns()
simulator.AddSentence("s1", "Pop up.")
if not simulator.Write():
    failures.append(simulator.GetErrorMessage())

decoder = articulate.vtkPhaseShiftReader()
decoder.SetDescriptionFileName(os.path.join(out, "sequences", "s1", "patterns", "patterns.json"))
decoder.SetCalibrationFileName(os.path.join(out, "calibration.json"))
writer = articulate.vtkScanSequenceWriter()
writer.SetInputConnection(decoder.GetOutputPort())
writer.SetFileName(os.path.join(out, "sequences", "s1", "scans.pvd"))
if not writer.Write():
    failures.append(writer.GetErrorMessage())

scans = articulate.vtkScanSequenceReader()
scans.SetFileName(writer.GetFileName())
truth = articulate.vtkScanSequenceReader()
truth.SetFileName(os.path.join(out, "truth", "s1", "scans.pvd"))
scans.UpdateInformation()
truth.UpdateInformation()
if scans.GetNumberOfFrames() != decoder.GetNumberOfFrames() or scans.GetNumberOfFrames() < 40:
    failures.append("frames: %d of %d" % (scans.GetNumberOfFrames(), decoder.GetNumberOfFrames()))
frame = scans.GetNumberOfFrames() // 2
scans.UpdateTimeStep(scans.GetFrameTime(frame))
truth.UpdateTimeStep(truth.GetFrameTime(frame))
points, valid = scans.GetOutput().GetPointData().GetArray("Coordinates"), scans.GetOutput().GetPointData().GetArray("Valid")
true_points = truth.GetOutput().GetPointData().GetArray("TrueCoordinates")
regions = truth.GetOutput().GetPointData().GetArray("TrueRegion")
errors = []
for k in range(points.GetNumberOfTuples()):
    if valid.GetValue(k) and regions.GetValue(k) in (0, 1, 2, 3, 4):  # the face: skin, lips, rigid parts, eyes
        errors.append(math.dist(points.GetTuple3(k), true_points.GetTuple3(k)))
errors.sort()
median = errors[len(errors) // 2] if errors else 1e9
if len(errors) < 500 or median > 1.0:
    failures.append("frame %d: %d skin pixels, median depth error %.3f mm" % (frame, len(errors), median))

pcd = articulate.vtkScanPointCloudWriter()
pcd.SetInputData(scans.GetOutput())
pcd.SetFileName(os.path.join(out, "frame.pcd"))
pcd.Write()
with open(os.path.join(out, "frame.pcd"), "rb") as f:
    header = f.read(400).split(b"DATA binary\n")[0].decode()
if "WIDTH 96" not in header or "HEIGHT 72" not in header or "POINTS 6912" not in header:
    failures.append("pcd header: %r" % header)

check = articulate.vtkCorpusCheck()
check.SetCorpus(out)
if not check.Run() or check.GetNumberOfProblems() != 0:
    failures.append("the decoded corpus: %r" % [check.GetProblem(i) for i in range(check.GetNumberOfProblems())])
os.remove(os.path.join(out, "sequences", "s1", "scans", "frame_00002.vti"))
manifest_file = os.path.join(out, "corpus.json")
manifest = json.load(open(manifest_file))
manifest["sequences"].append({"id": "ghost", "frames": 10, "kind": "sentence", "text": "Nobody here."})
json.dump(manifest, open(manifest_file, "w"))
check = articulate.vtkCorpusCheck()
check.SetCorpus(out)
problems = [check.GetProblem(i) for i in range(check.GetNumberOfProblems())] if not check.Run() else []
if len(problems) != 2 or not any("frame_00002.vti" in p for p in problems) or not any("ghost" in p and "no folder" in p for p in problems):
    failures.append("the damaged corpus: %r" % problems)

print("frame %d: %d skin pixels, median depth error %.3f mm" % (frame, len(errors), median))
if failures:
    print("\n".join(failures))
    sys.exit(1)
