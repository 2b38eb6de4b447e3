"""The Acquisition classes from Python: the pattern source's time steps, a
simulated pattern-level session decoded by vtkPhaseShiftReader and streamed
through vtkScanSequenceWriter, read back by vtkScanSequenceReader, one frame
exported with vtkScanPointCloudWriter, the sequence with its WriteSequence;
depth against the simulator's truth; vtkProjectorCoordinatePreview's colours
against the decoded coordinates; vtkCorpusDecoding (what `articulate decode
CORPUS` runs) gives the same frames as the chain built here;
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

# The tracking's temporal blend, from Python: the same sequence decoded with
# the reader's default (0.5) and with each frame alone (0), every frame in
# order, against the truth over the face; the blend averages the still face's
# cycles (measured at 96x72: 0.82 against 0.89 mm RMS; 0.442 against 0.575 on
# the 640x480 benchmark).
def tracked_rms(blend):
    reader = articulate.vtkPhaseShiftReader()
    reader.SetDescriptionFileName(decoder.GetDescriptionFileName())
    reader.SetCalibrationFileName(decoder.GetCalibrationFileName())
    if blend is not None:
        reader.SetTemporalBlend(blend)
    reader.UpdateInformation()
    squares, count = 0.0, 0
    for f in range(reader.GetNumberOfFrames()):
        reader.UpdateTimeStep(truth.GetFrameTime(f))
        truth.UpdateTimeStep(truth.GetFrameTime(f))
        got = reader.GetOutput().GetPointData()
        want = truth.GetOutput().GetPointData()
        p, v = got.GetArray("Coordinates"), got.GetArray("Valid")
        t, r = want.GetArray("TrueCoordinates"), want.GetArray("TrueRegion")
        for k in range(0, p.GetNumberOfTuples(), 2):
            if v.GetValue(k) and r.GetValue(k) in (0, 1, 2, 3, 4):
                e = math.dist(p.GetTuple3(k), t.GetTuple3(k))
                if e < 5.0:  # gross points (depth jumps) are the same either way
                    squares += e * e
                    count += 1
    return math.sqrt(squares / max(count, 1)), count


blended, alone = tracked_rms(None), tracked_rms(0.0)
print("tracking with the temporal blend: %.3f mm RMS (%d points), each frame alone %.3f mm (%d)" % (blended + alone))
if articulate.vtkPhaseShiftReader().GetTemporalBlend() != 0.5 or not blended[0] < 0.95 * alone[0]:
    failures.append("temporal blend: %.3f mm against %.3f alone" % (blended[0], alone[0]))
truth.UpdateTimeStep(truth.GetFrameTime(frame))

pcd = articulate.vtkScanPointCloudWriter()
pcd.SetInputData(scans.GetOutput())
pcd.SetFileName(os.path.join(out, "frame.pcd"))
pcd.Write()
with open(os.path.join(out, "frame.pcd"), "rb") as f:
    header = f.read(400).split(b"DATA binary\n")[0].decode()
if "WIDTH 96" not in header or "HEIGHT 72" not in header or "POINTS 6912" not in header:
    failures.append("pcd header: %r" % header)

# The preview: red and green the projector coordinates mod 256, blue 128 where decoded.
decoder.UpdateTimeStep(scans.GetFrameTime(frame))
preview = articulate.vtkProjectorCoordinatePreview()
preview.SetInputData(decoder.GetOutput())
preview.Update()
rgb = preview.GetOutput().GetPointData().GetScalars()
px, py = decoder.GetOutput().GetPointData().GetArray("ProjectorX"), decoder.GetOutput().GetPointData().GetArray("ProjectorY")
dvalid = decoder.GetOutput().GetPointData().GetArray("Valid")
wrong, decoded_pixels = 0, 0
for k in range(0, rgb.GetNumberOfTuples(), 7):
    if dvalid.GetValue(k):
        decoded_pixels += 1
        # A pattern of one direction decodes one coordinate; the other's colour stays 0.
        expected = (math.floor(px.GetValue(k)) % 256 if px else 0, math.floor(py.GetValue(k)) % 256 if py else 0, 128)
    else:
        expected = (0, 0, 0)
    wrong += tuple(int(v) for v in rgb.GetTuple3(k)) != expected
if rgb.GetNumberOfComponents() != 3 or wrong or decoded_pixels < 100 or not (px or py):
    failures.append("preview: %d of the sampled pixels wrong, %d decoded" % (wrong, decoded_pixels))
empty = articulate.vtkProjectorCoordinatePreview()
empty.SetInputData(truth.GetOutput())
empty.AddObserver("ErrorEvent", lambda *args: None)
empty.GetExecutive().AddObserver("ErrorEvent", lambda *args: None)
empty.Update()
if "no ProjectorX" not in empty.GetErrorMessage():
    failures.append("preview of a frame without projector coordinates: %r" % empty.GetErrorMessage())

# The sequence as point clouds: one file a time step; a user's folder is refused and left alone.
pcd.SetInputConnection(scans.GetOutputPort())
if not pcd.WriteSequence(os.path.join(out, "clouds")) or pcd.GetNumberOfWrittenFrames() != scans.GetNumberOfFrames():
    failures.append("pcd sequence: %r, %d frames" % (pcd.GetErrorMessage(), pcd.GetNumberOfWrittenFrames()))
clouds = sorted(f for f in os.listdir(os.path.join(out, "clouds")) if not f.startswith(".")) if os.path.isdir(os.path.join(out, "clouds")) else []
if len(clouds) != scans.GetNumberOfFrames() or clouds[0] != "frame_00000.pcd":
    failures.append("pcd sequence files: %r" % clouds[:3])
user = os.path.join(out, "user-folder")
os.makedirs(user, exist_ok=True)
open(os.path.join(user, "notes.txt"), "w").write("mine")
pcd.AddObserver("ErrorEvent", lambda *args: None)
if pcd.WriteSequence(user) or not os.path.exists(os.path.join(user, "notes.txt")) or len(os.listdir(user)) != 1:
    failures.append("pcd into a user's folder: %r %r" % (pcd.GetErrorMessage(), os.listdir(user)))

# Never into the sequence it reads: its frame folder (the toolkit's own, so
# Force would not stop it) is refused, and its frames stay.
frames_folder = os.path.join(out, "sequences", "s1", "scans")
before_frames = sorted(os.listdir(frames_folder))
pcd.SetForce(True)
if pcd.WriteSequence(frames_folder) or "scans" not in pcd.GetErrorMessage() or sorted(os.listdir(frames_folder)) != before_frames:
    failures.append("pcd into its own input's frames: %r" % pcd.GetErrorMessage())
pcd.SetForce(False)

# The corpus decoded by the class the command runs: the same frames as above.
scans.UpdateTimeStep(scans.GetFrameTime(frame))
before = scans.GetOutput().GetPointData().GetArray("Coordinates")
before = [before.GetTuple3(k) for k in range(0, before.GetNumberOfTuples(), 5)]
decoding = articulate.vtkCorpusDecoding()
decoding.SetCorpus(out)
if not decoding.Run() or decoding.GetNumberOfSequences() != 1 or decoding.GetSequence(0) != "s1" \
        or decoding.GetNumberOfWrittenFrames(0) != decoder.GetNumberOfFrames() or not decoding.GetTriangulated():
    failures.append("vtkCorpusDecoding: %r" % decoding.GetErrorMessage())
again = articulate.vtkScanSequenceReader()
again.SetFileName(os.path.join(out, "sequences", "s1", "scans.pvd"))
again.UpdateInformation()
again.UpdateTimeStep(again.GetFrameTime(frame))
after = again.GetOutput().GetPointData().GetArray("Coordinates")
after = [after.GetTuple3(k) for k in range(0, after.GetNumberOfTuples(), 5)]
if again.GetNumberOfFrames() != scans.GetNumberOfFrames() or str(after) != str(before):
    failures.append("vtkCorpusDecoding's frame %d differs from the chain's" % frame)
missing = articulate.vtkCorpusDecoding()
missing.SetCorpus(os.path.join(out, "nowhere"))
missing.AddObserver("ErrorEvent", lambda *args: None)
if missing.Run() or "not a corpus" not in missing.GetErrorMessage():
    failures.append("vtkCorpusDecoding of a missing corpus: %r" % missing.GetErrorMessage())
# Every corpus stage is a vtkCorpusStage: its messages read through the base.
if not isinstance(missing, articulate.vtkCorpusStage) or not issubclass(articulate.vtkCorpusCheck, articulate.vtkCorpusStage) \
        or not articulate.vtkCorpusStage.GetErrorMessage(missing).startswith(os.path.join(out, "nowhere")):
    failures.append("vtkCorpusDecoding as a vtkCorpusStage: %r" % missing.GetErrorMessage())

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

# Colour and alpha: frame 0's images as grey + alpha (a random alpha) decode
# as the grey ones; as RGB with the pattern in green only (noise in red and
# blue), the GREEN channel decodes as the grey ones; luminance mixes the noise
# in (here 9 % of the pixels came out otherwise).
import random
patterns = json.load(open(os.path.join(out, "sequences", "s1", "patterns", "patterns.json")))
still = dict(patterns, images=[image for image in patterns["images"] if image.get("frame", 0) == 0])
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
# The names of the channels (`decode --channel`), from the reader.
channels = [articulate.vtkPhaseShiftReader.GetChannelFromName(n) for n in ("luminance", "red", "green", "blue", "alpha")]
if channels != [articulate.vtkPhaseShiftReader.LUMINANCE, articulate.vtkPhaseShiftReader.RED,
                articulate.vtkPhaseShiftReader.GREEN, articulate.vtkPhaseShiftReader.BLUE, -1]:
    failures.append("channel names: %r" % channels)
def decode_variant(name, make, channel):
    folder = os.path.join(out, "variant-" + name)
    os.makedirs(folder, exist_ok=True)
    json.dump(still, open(os.path.join(folder, "patterns.json"), "w"))
    for image in still["images"]:
        reader = vtkPNGReader()
        reader.SetFileName(os.path.join(out, "sequences", "s1", "patterns", image["file"]))
        reader.Update()
        writer = vtkPNGWriter()
        writer.SetInputData(make(reader.GetOutput()))
        writer.SetFileName(os.path.join(folder, image["file"]))
        writer.Write()
    variant = articulate.vtkPhaseShiftReader()
    variant.SetDescriptionFileName(os.path.join(folder, "patterns.json"))
    variant.SetChannel(channel)
    variant.UpdateTimeStep(0.0)
    return variant.GetOutput().GetPointData().GetArray("ProjectorX"), variant.GetOutput().GetPointData().GetArray("Valid")
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
def with_components(grey, pick):
    image = vtkImageData()
    image.SetDimensions(grey.GetDimensions())
    values = vtkUnsignedCharArray()
    scalars = grey.GetPointData().GetScalars()
    parts = pick(0)
    values.SetNumberOfComponents(len(parts))
    values.SetNumberOfTuples(scalars.GetNumberOfTuples())
    rng = random.Random(7)
    for k in range(scalars.GetNumberOfTuples()):
        g = int(scalars.GetComponent(k, 0))
        values.SetTuple(k, [g if p == "g" else rng.randrange(256) for p in pick(k)])
    image.GetPointData().SetScalars(values)
    return image
grey_x, grey_valid = decode_variant("grey", lambda g: g, articulate.vtkPhaseShiftReader.LUMINANCE)
alpha_x, alpha_valid = decode_variant("alpha", lambda g: with_components(g, lambda k: ("g", "a")), articulate.vtkPhaseShiftReader.LUMINANCE)
green_x, green_valid = decode_variant("green", lambda g: with_components(g, lambda k: ("n", "g", "n")), articulate.vtkPhaseShiftReader.GREEN)
luma_x, luma_valid = decode_variant("luma", lambda g: with_components(g, lambda k: ("n", "g", "n")), articulate.vtkPhaseShiftReader.LUMINANCE)
def differing(x, valid):
    return sum(1 for k in range(grey_x.GetNumberOfTuples())
               if valid.GetValue(k) != grey_valid.GetValue(k) or (valid.GetValue(k) and x.GetValue(k) != grey_x.GetValue(k)))
decoded_grey = sum(grey_valid.GetValue(k) for k in range(grey_valid.GetNumberOfTuples()))
if decoded_grey < 500 or differing(alpha_x, alpha_valid) or differing(green_x, green_valid) \
        or differing(luma_x, luma_valid) < decoded_grey // 100:  # the noise must matter, or GREEN proves nothing
    failures.append("colour and alpha: %d decoded; %d differ with alpha, %d in green, %d by luminance" % (
        decoded_grey, differing(alpha_x, alpha_valid), differing(green_x, green_valid), differing(luma_x, luma_valid)))

# A description may carry its scanner's thresholds (8-bit grey levels): the
# reader uses them unless it is given its own, and says which it used.
described = dict(still, thresholds={"min_modulation": 40.0})
json.dump(described, open(os.path.join(out, "variant-grey", "described.json"), "w"))
def valid_count(threshold=None):
    r = articulate.vtkPhaseShiftReader()
    r.SetDescriptionFileName(os.path.join(out, "variant-grey", "described.json"))
    if threshold is not None:
        r.SetMinimumModulation(threshold)
    r.UpdateTimeStep(0.0)
    v = r.GetOutput().GetPointData().GetArray("Valid")
    return sum(v.GetValue(k) for k in range(v.GetNumberOfTuples())), r.GetUsedMinimumModulation()
(described_count, described_used), (own_count, own_used) = valid_count(), valid_count(3.0)
if not (described_used == 40.0 and own_used == 3.0 and own_count == decoded_grey and described_count < 0.9 * own_count):
    failures.append("the description's thresholds: %d valid at its %g, %d at the reader's %g (the plain stack: %d)" % (
        described_count, described_used, own_count, own_used, decoded_grey))
# The automatic threshold (the noise of the unlit pixels) is the floor or above.
automatic = articulate.vtkPhaseShiftReader()
automatic.SetDescriptionFileName(os.path.join(out, "variant-grey", "patterns.json"))
automatic.SetAutomaticModulation(True)
automatic.UpdateTimeStep(0.0)
automatic_valid = automatic.GetOutput().GetPointData().GetArray("Valid")
automatic_count = sum(automatic_valid.GetValue(k) for k in range(automatic_valid.GetNumberOfTuples()))
# (4.6 grey levels when this was written: the simulated camera's noise; the
# fixed 3 would mean the option did not reach the decoder.)
if not (automatic.GetUsedMinimumModulation() > 3.5 and 0.9 * decoded_grey <= automatic_count < decoded_grey):
    failures.append("the automatic modulation threshold: %g, %d valid against %d" % (
        automatic.GetUsedMinimumModulation(), automatic_count, decoded_grey))
if articulate.vtkPhaseShiftReader().GetMinimumModulation() != -1 or articulate.vtkPhaseShiftReader.GetDefaultMinimumModulation() != 3:
    failures.append("the reader's default: the description's threshold, else 3")

# Other scanners' files: the same still stack as BMP and TIFF (8 bits) decodes
# exactly as the PNGs; as 16-bit TIFF (the grey values times 257) the same
# pixels decode (the thresholds are scaled to the depth; a 16-bit stack used
# to keep its background valid) and land within 1 projector pixel; JPEG
# (quality 95) is lossy: 89 % within 1 px
# when this was written, and a flipped or misread image would give a few %.
# A text file named like an image is refused by name.
from vtkmodules.vtkIOImage import vtkBMPWriter, vtkJPEGWriter, vtkTIFFWriter
from vtkmodules.vtkImagingCore import vtkImageShiftScale
def decode_format(extension, make_writer, scale=1.0):
    folder = os.path.join(out, "format-" + extension + ("-16" if scale != 1.0 else ""))
    os.makedirs(folder, exist_ok=True)
    renamed = dict(still, images=[dict(image, file=image["file"].replace(".png", "." + extension)) for image in still["images"]])
    json.dump(renamed, open(os.path.join(folder, "patterns.json"), "w"))
    for image, named in zip(still["images"], renamed["images"]):
        reader = vtkPNGReader()
        reader.SetFileName(os.path.join(out, "sequences", "s1", "patterns", image["file"]))
        last = reader
        if scale != 1.0:
            last = vtkImageShiftScale()
            last.SetInputConnection(reader.GetOutputPort())
            last.SetScale(scale)
            last.SetOutputScalarTypeToUnsignedShort()
        writer = make_writer()
        writer.SetInputConnection(last.GetOutputPort())
        writer.SetFileName(os.path.join(folder, named["file"]))
        writer.Write()
    decoded = articulate.vtkPhaseShiftReader()
    decoded.SetDescriptionFileName(os.path.join(folder, "patterns.json"))
    decoded.AddObserver("ErrorEvent", lambda *args: None)
    decoded.GetExecutive().AddObserver("ErrorEvent", lambda *args: None)
    decoded.UpdateTimeStep(0.0)
    x, valid = decoded.GetOutput().GetPointData().GetArray("ProjectorX"), decoded.GetOutput().GetPointData().GetArray("Valid")
    if x is None:
        return None, decoded.GetErrorMessage()
    near = sum(1 for k in range(grey_x.GetNumberOfTuples())
               if grey_valid.GetValue(k) and valid.GetValue(k) and abs(x.GetValue(k) - grey_x.GetValue(k)) <= 1.0)
    return (differing(x, valid), near), decoded.GetErrorMessage()
def jpeg_writer():
    writer = vtkJPEGWriter()
    writer.SetQuality(95)
    return writer
results = {"bmp": decode_format("bmp", vtkBMPWriter), "tif": decode_format("tif", vtkTIFFWriter),
           "tif16": decode_format("tif", vtkTIFFWriter, 257.0), "jpg": decode_format("jpg", jpeg_writer)}
if results["bmp"][0] is None or results["bmp"][0][0] or results["tif"][0] is None or results["tif"][0][0] \
        or results["tif16"][0] is None or results["tif16"][0][1] < 0.99 * decoded_grey \
        or results["tif16"][0][0] > decoded_grey // 200 \
        or results["jpg"][0] is None or results["jpg"][0][1] < 0.75 * decoded_grey:
    failures.append("other image formats (differing pixels, within 1 px of %d): %r" % (decoded_grey, results))
# vtkMapImageReader (what `articulate flow` reads) takes the same reader: a
# TIFF gives the PNG's pixels, row for row.
maps = []
for name in (os.path.join(out, "sequences", "s1", "patterns", still["images"][3]["file"]),
             os.path.join(out, "format-tif", still["images"][3]["file"].replace(".png", ".tif"))):
    m = articulate.vtkMapImageReader()
    m.SetFileName(name)
    m.Update()
    scalars = m.GetOutput().GetPointData().GetScalars()
    maps.append([scalars.GetTuple1(k) for k in range(scalars.GetNumberOfTuples())] if scalars else [])
if not maps[0] or maps[0] != maps[1]:
    failures.append("vtkMapImageReader: a TIFF differs from its PNG in %d of %d pixels" % (
        sum(a != b for a, b in zip(*maps)), len(maps[0])))
bogus = os.path.join(out, "format-bogus")
os.makedirs(bogus, exist_ok=True)
json.dump(dict(still, images=[dict(image, file=image["file"].replace(".png", ".tif")) for image in still["images"]]),
          open(os.path.join(bogus, "patterns.json"), "w"))
for image in still["images"]:
    open(os.path.join(bogus, image["file"].replace(".png", ".tif")), "w").write("not an image\n")
refused = articulate.vtkPhaseShiftReader()
refused.SetDescriptionFileName(os.path.join(bogus, "patterns.json"))
refused.AddObserver("ErrorEvent", lambda *args: None)
refused.GetExecutive().AddObserver("ErrorEvent", lambda *args: None)
refused.UpdateInformation()
if "image_00000.tif: not an image VTK can read" not in refused.GetErrorMessage():
    failures.append("text files named .tif: %r" % refused.GetErrorMessage())
print("other formats (pixels differing from the PNGs' decode, within 1 px): %r" % results)

# A camera image missing: its frame is dropped, and Python reads which and why.
patterns = json.load(open(os.path.join(out, "sequences", "s1", "patterns", "patterns.json")))
lost = [image for image in patterns["images"] if image.get("frame") == 5]
if lost:
    os.remove(os.path.join(out, "sequences", "s1", "patterns", lost[0]["file"]))
dropper = articulate.vtkPhaseShiftReader()
dropper.SetDescriptionFileName(os.path.join(out, "sequences", "s1", "patterns", "patterns.json"))
dropped = articulate.vtkScanSequenceWriter()
dropped.SetInputConnection(dropper.GetOutputPort())
dropped.SetFileName(os.path.join(out, "dropped.pvd"))
dropper.AddObserver("ErrorEvent", lambda *args: None)
dropper.AddObserver("WarningEvent", lambda *args: None)
dropper.GetExecutive().AddObserver("ErrorEvent", lambda *args: None)
if not dropped.Write() or dropped.GetNumberOfDroppedFrames() != 1 or dropped.GetDroppedFrameIndex(0) != 5 \
        or not lost or lost[0]["file"] not in dropped.GetDroppedFrameReason(0):
    failures.append("a missing image: %r, %d dropped %s" % (dropped.GetErrorMessage(), dropped.GetNumberOfDroppedFrames(),
                    [dropped.GetDroppedFrameReason(i) for i in range(dropped.GetNumberOfDroppedFrames())]))

print("frame %d: %d skin pixels, median depth error %.3f mm" % (frame, len(errors), median))
if failures:
    print("\n".join(failures))
    sys.exit(1)
