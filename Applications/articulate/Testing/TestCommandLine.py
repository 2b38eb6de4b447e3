"""The `articulate` command as a user meets it: exit codes, one-line errors
with file and line, no half-written outputs, progress lines in a log, and
stages that read what the one before wrote."""
import json
import os
import sys

from articulate_cli_test import CommandLineTest

test = CommandLineTest(sys.argv[1], sys.argv[2])
work, run, check = test.work, test.run, test.check


def leftovers():
    return sorted(f for f in os.listdir(work) if ".part-" in f)


rc, out, err = run("--version")
check(rc == 0 and out.strip().startswith("articulate "), "--version: %r" % out)

rc, out, err = run("bogus")
check(rc == 2 and err.count("\n") == 1 and "unknown command 'bogus'" in err, "unknown command: %r" % err)

rc, out, err = run("segments")
check(rc == 2 and err.count("\n") == 1 and err.startswith("articulate: error:"), "missing input: %r" % err)

# A file with an overlap on line 3: one error line naming file and line, exit 1,
# and the output is not created (nor any temporary file).
with open(os.path.join(work, "bad.tsv"), "w") as f:
    f.write("start\tend\tphoneme\n0\t0.1\tM\n0.05\t0.2\tAA\n")
rc, out, err = run("segments", "bad.tsv", "-o", "out.TextGrid")
check(rc == 1, "bad input exit status %d" % rc)
check(err == "articulate: error: bad.tsv:3: segment starting at 0.05 overlaps the one before it (ends at 0.1)\n",
      "bad input message %r" % err)
check(not os.path.exists(os.path.join(work, "out.TextGrid")) and not leftovers(), "half-written output")

# An output that cannot be written: error, nothing left behind.
with open(os.path.join(work, "good.tsv"), "w") as f:
    f.write("0\t0.1\tm\n0.1\t0.25\tAA1\n0.25\t0.4\tɚ\n")
rc, out, err = run("segments", "good.tsv", "-o", "missing-folder/out.TextGrid")
check(rc == 1 and "missing-folder/out.TextGrid: cannot write" in err and err.count("\n") == 1,
      "unwritable output: %r" % err)

# Convert TSV -> TextGrid (UTF-16, short form) -> TSV: the same segments, mapped.
rc, out, err = run("segments", "good.tsv", "-o", "good.TextGrid", "--utf16", "--short")
check(rc == 0 and os.path.exists(os.path.join(work, "good.TextGrid")), "convert: %r" % err)
with open(os.path.join(work, "good.TextGrid"), "rb") as f:
    check(f.read(2) == b"\xfe\xff", "UTF-16 byte order mark")
rc, out, err = run("segments", "good.TextGrid")
check(rc == 0 and out == "start\tend\tphoneme\n0\t0.1\tM\n0.1\t0.25\tAA\n0.25\t0.4\tER\n",
      "round trip through TextGrid: %r %r" % (out, err))

# Progress in a log (not a terminal): plain lines ending at 100 %.
rc, out, err = run("segments", "good.tsv", "-v")
lines = [l for l in err.splitlines() if l.startswith("reading good.tsv:")]
check(rc == 0 and lines and lines[-1].startswith("reading good.tsv: 100%"), "progress lines: %r" % err)

# An unknown command is an error, --help after it or not.
for args in (["nosuch"], ["nosuch", "--help"]):
    rc, out, err = run(*args)
    check(rc == 2 and "unknown command 'nosuch'" in err and not out, "%r: %r %r" % (args, rc, err))

# The demo writes a corpus that the next command reads.
rc, out, err = run("demo", "--out", "demo")
check(rc == 0 and os.path.exists(os.path.join(work, "demo", "corpus.json")), "demo: %r" % err)
check("Stages run: Core, Simulation (simulate), Acquisition (decode), Preprocessing (preprocess), Registration (register), "
      "Speech (label), Model (model), Analysis (analyze), Synthesis (synthesize), Export (export)." in out
      and "[synthesize] 18 triphones" in out and "[export] demo/export/animation.glb: glTF 2.0, 20 morph targets" in out
      and os.path.getsize(os.path.join(work, "demo", "export", "cues.json")) > 100
      and os.path.getsize(os.path.join(work, "demo", "export", "animation.html")) > 1000000
      and (os.path.getsize(os.path.join(work, "demo", "export", "animation.mp4")) > 10000 if os.environ.get("DISPLAY")
           else "[export] no X display" in out) and os.path.exists(os.path.join(work, "demo", "synthesis", "frames.pvd"))
      and "decoded 107 of 107 frames" in out and "[analyze] a star of" in out and "viseme codes" in out
      and os.path.exists(os.path.join(work, "demo", "analysis", "visemes.tsv"))
      and "[model] 20 components from" in out and "reconstruction RMS over the region" in out
      and os.path.exists(os.path.join(work, "demo", "model", "coefficients.tsv"))
      and "[preprocess] 2 sequences" in out and "[register] 2 sequences" in out
      and "[decode] against the truth:" in out and "[register] against the truth:" in out
      and "[model] the registration over the model's mouth region is" in out and "[demo] all stages:" in out
      and all("[synthesize] leave-one-sentence-out against %s (2 sentences" % reference in out for reference in
              ("the recordings projected into the model", "the registered recordings", "the simulator's truth"))
      and "[model] eyelid motion from 2 recorded blinks" in out and "[synthesize] the eyes (thesis 12.2)" in out
      and os.path.exists(os.path.join(work, "demo", "registered", "short-02", "frames.pvd")),
      "demo says what it ran: %r" % out)
# The three references of the demo's leave-one-out: the truth (Simulation's
# RegisteredVertexTruth, through TruthLipReference) sees the lips in the same
# frames as the registered recordings, and puts them elsewhere.
import re
lve = {m.group(1): (int(m.group(2)), float(m.group(3))) for m in
       re.finditer(r"leave-one-sentence-out against (.+?) \(2 sentences, (\d+) frames.*?LVE triphone ([0-9.]+) mm", out)}
check(len(lve) == 3 and len({v[0] for v in lve.values()}) == 1 and list(lve.values())[0][0] > 100
      and lve.get("the simulator's truth", (0, 0))[1] != lve.get("the registered recordings", (0, 0))[1]
      and all(0 < v[1] < 100 for v in lve.values()), "the demo's three references: %r" % lve)
rc, out, err = run("info", "demo")
check(rc == 0 and "corpus 'simulated' (simulated): 2 sequences" in out and "calibrated" in out and not err,
      "info: %r %r" % (out, err))
# info checks the folder against its manifest: a sequence without a folder,
# a frame count that differs, a missing frame, another image size.
import shutil
shutil.copytree(os.path.join(work, "demo", "sequences"), os.path.join(work, "broken", "sequences"))
shutil.copy(os.path.join(work, "demo", "calibration.json"), os.path.join(work, "broken"))
manifest = json.load(open(os.path.join(work, "demo", "corpus.json")))
manifest["sequences"][0]["frames"] += 5
manifest["sequences"].append({"id": "ghost", "frames": 10, "kind": "sentence", "text": "Nobody here."})
json.dump(manifest, open(os.path.join(work, "broken", "corpus.json"), "w"))
os.remove(os.path.join(work, "broken", "sequences", "short-02", "scans", "frame_00003.vti"))
rc, out, err = run("info", "broken")
problems = [l for l in err.splitlines() if l.startswith("articulate: problem:")]
check(rc == 1 and len(problems) == 3 and "ghost of corpus.json has no folder" in err and "112 frames" not in err
      and "107 frames where corpus.json says 112" in err and "1 frame file missing (scans/frame_00003.vti)" in err
      and "articulate: error: broken: 3 problems (above)" in err, "info on a broken corpus: %r" % err)
manifest = json.load(open(os.path.join(work, "demo", "corpus.json")))
manifest["image_size"] = [320, 240]
json.dump(manifest, open(os.path.join(work, "broken", "corpus.json"), "w"))
shutil.copy(os.path.join(work, "demo", "sequences", "short-02", "scans", "frame_00004.vti"),
            os.path.join(work, "broken", "sequences", "short-02", "scans", "frame_00003.vti"))
rc, out, err = run("info", "broken")
check(rc == 1 and "where corpus.json says images are 320x240" in err and "a camera of 160x120" in err,
      "info on another image size: %r" % err)
with open(os.path.join(work, "demo", "corpus.json"), "a") as f:
    f.write("}")
rc, out, err = run("info", "demo")
check(rc == 1 and "corpus.json:" in err and "invalid JSON" in err, "info on a bad manifest: %r" % err)

# simulate: bad arguments give one line; the same seed gives the same bytes
# from two runs; --count and --size are honoured.
for args, message in [(["--sentences", "medium"], "--sentences 'medium' is not short, long-a, long-b, all, perception or a file"),
                      (["--size", "161x120"], "--size '161x120' is not WIDTHxHEIGHT"),
                      (["--level", "raw"], "--level 'raw' is not 'scans' or 'patterns'"),
                      (["--face", "face.obj"], "--face and --landmarks go together"),
                      (["--face", "face.obj", "--landmarks", "map.json"], "face.obj: cannot open the face mesh")]:
    rc, out, err = run("simulate", "-o", "sim-bad", "--count", "1", *args)
    check(rc == 1 and err.startswith("articulate: error: ") and err.count("\n") == 1 and message in err,
          "simulate %s: %r" % (args, err))
for name in ("sim-a", "sim-b"):
    rc, out, err = run("simulate", "-o", name, "--count", "1", "--size", "64x48", "--seed", "9")
    check(rc == 0, "simulate: %r" % err)
def tree(root):
    found = {}
    for folder, _, files in os.walk(os.path.join(work, root)):
        for f in files:
            path = os.path.join(folder, f)
            found[os.path.relpath(path, os.path.join(work, root))] = open(path, "rb").read()
    return found
a, b = tree("sim-a"), tree("sim-b")
check(len(a) > 50 and a == b, "two runs with one seed differ: %s" % sorted(k for k in a if a.get(k) != b.get(k))[:5])
for name in ("simp-a", "simp-b"):
    rc, out, err = run("simulate", "-o", name, "--count", "1", "--size", "64x48", "--seed", "9", "--level", "patterns")
    check(rc == 0, "simulate --level patterns: %r" % err)
pa, pb = tree("simp-a"), tree("simp-b")
check(len(pa) > 500 and pa == pb and "sequences/short-01/patterns/image_00100.png" in pa,
      "two pattern-level runs with one seed differ: %s" % sorted(k for k in pa if pa.get(k) != pb.get(k))[:5])
check("sequences/short-01/scans.pvd" in a and "truth/short-01/phonemes.tsv" in a, "simulate layout: %s" % sorted(a)[:8])

# decode: the real capture (where shared/ is), and a bad description.
source = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
capture = os.path.join(source, "..", "shared", "data", "structured-light", "kamino410-object2")
spec = os.path.join(source, "Data", "patterns", "kamino410-object2.json")
if os.path.exists(os.path.join(capture, "pat00.png")):
    rc, out, err = run("decode", capture, "--spec", spec, "-o", "capture.vti", "--preview", "capture.png")
    check(rc == 0 and "decoded 1936x1216 pixels" in out and os.path.exists(os.path.join(work, "capture.vti"))
          and os.path.exists(os.path.join(work, "capture.png")), "decode the real capture: %r %r" % (out, err))
with open(os.path.join(work, "bad-spec.json"), "w") as f:
    f.write('{"format": "articulate-patterns", "projector_size": [64, 64], "images": [{"file": "a.png", "kind": "stripes"}]}')
rc, out, err = run("decode", ".", "--spec", "bad-spec.json", "-o", "bad.vti")
check(rc == 1 and "bad-spec.json: images[0].kind 'stripes' is not sinusoid" in err and err.count("\n") == 1
      and not os.path.exists(os.path.join(work, "bad.vti")), "decode with a bad description: %r" % err)

# decode CORPUS: a simulated session at the pattern level decodes into one
# scans.pvd per sequence with every frame; a missing image drops its frame
# and says so; no corpus, or a wrong output name, is one line of error.
rc, out, err = run("simulate", "-o", "pat", "--count", "1", "--size", "96x72", "--level", "patterns")
check(rc == 0 and "camera images of the patterns at 200 Hz" in out
      and os.path.exists(os.path.join(work, "pat", "sequences", "short-01", "patterns", "patterns.json"))
      and not os.path.exists(os.path.join(work, "pat", "sequences", "short-01", "scans.pvd")),
      "simulate --level patterns: %r %r" % (out, err))
frames = json.load(open(os.path.join(work, "pat", "corpus.json")))["sequences"][0]["frames"]
rc, out, err = run("decode", "pat")
pvd = open(os.path.join(work, "pat", "sequences", "short-01", "scans.pvd")).read() if rc == 0 else ""
check(rc == 0 and ("decoded %d of %d frames, triangulated" % (frames, frames)) in out and pvd.count("<DataSet") == frames,
      "decode a corpus: %r %r" % (out, err))


def valid_pixels(file):
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader
    reader = vtkXMLImageDataReader()
    reader.SetFileName(file)
    reader.Update()
    valid = reader.GetOutput().GetPointData().GetArray("Valid")
    return sum(1 for k in range(valid.GetNumberOfTuples()) if valid.GetValue(k)) if valid else -1


# The thresholds reach every sequence of a corpus too (then decoded again with the defaults).
first = os.path.join(work, "pat", "sequences", "short-01", "scans", "frame_00000.vti")
counts = [valid_pixels(first)]
rc, out, err = run("decode", "pat", "--min-modulation", "60")
counts.append(valid_pixels(first) if rc == 0 else -1)
rc, out, err = run("decode", "pat")
check(rc == 0 and counts[0] > counts[1] > 0 and valid_pixels(first) == counts[0],
      "decode CORPUS --min-modulation 60 keeps fewer pixels: %r %r" % (counts, err))
os.remove(os.path.join(work, "pat", "sequences", "short-01", "patterns", "image_00022.png"))  # frame 4
rc, out, err = run("decode", "pat")
pvd = open(os.path.join(work, "pat", "sequences", "short-01", "scans.pvd")).read() if rc == 0 else ""
check(rc == 0 and "dropped frame 4: " in out and "image_00022.png: cannot open the image" in out
      and pvd.count("<DataSet") == frames - 1 and "frame_00004.vti" not in pvd, "decode with a missing image: %r %r" % (out, err))

# decode a stack of fringes without code (the still start's four sinusoids
# alone): unwrapped spatially, relative, each pixel a whole number of periods
# from the Gray-coded decode of the same images; a known point (a pixel with
# the coded decode's column) makes its region absolute.
patterns = os.path.join(work, "pat", "sequences", "short-01", "patterns")
full = json.load(open(os.path.join(patterns, "patterns.json")))
still = [i for i in full["images"] if i.get("frame", 0) == 0]
for name, images in (("coded.json", still), ("nocode.json", [i for i in still if i["kind"] == "sinusoid"])):
    with open(os.path.join(work, name), "w") as f:
        json.dump(dict(full, images=images), f)
rc, out, err = run("decode", patterns, "--spec", "coded.json", "-o", "coded.vti")
check(rc == 0, "decode the coded still start: %r" % err)
# --auto-modulation: the threshold from the frame's modulation histogram
# (above the fixed 3 on the simulated camera's noise), so a few pixels fewer.
rc2, out2, err2 = run("decode", patterns, "--spec", "coded.json", "-o", "coded-auto.vti", "--auto-modulation")
count = lambda text: int(__import__("re").search(r"pixels, (\d+) valid", text).group(1)) if "valid" in text else -1
check(rc2 == 0 and 0.9 * count(out) < count(out2) < count(out), "decode --auto-modulation: %r against %r %r" % (out2, out, err2))
rc, out, err = run("decode", patterns, "--spec", "nocode.json", "-o", "nocode.vti")
check(rc == 0 and "unwrapped spatially: the x coordinates are relative" in out, "decode without code: %r %r" % (out, err))


def columns(file):
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader
    reader = vtkXMLImageDataReader()
    reader.SetFileName(os.path.join(work, file))
    reader.Update()
    data = reader.GetOutput().GetPointData()
    x, valid, region = data.GetArray("ProjectorX"), data.GetArray("ValidX"), data.GetArray("RegionX")
    return [(x.GetValue(k), valid.GetValue(k), region.GetValue(k) if region else 0) for k in range(x.GetNumberOfTuples())]


if rc == 0:
    coded, relative = columns("coded.vti"), columns("nocode.vti")
    both = [(c[0], r[0]) for c, r in zip(coded, relative) if c[1] and r[1] and r[2] == 1]
    offsets = {}
    for c, r in both:
        offsets[round((r - c) / 128.0)] = offsets.get(round((r - c) / 128.0), 0) + 1
    mode = max(offsets.values()) if offsets else 0
    check(len(both) > 1000 and mode >= 0.99 * len(both),
          "the relative decode is the coded one a whole number of periods off: %d of %d at one offset" % (mode, len(both)))
    known = max(range(len(coded)), key=lambda k: coded[k][1] and relative[k][1] and relative[k][2] == 1)
    rc, out, err = run("decode", patterns, "--spec", "nocode.json", "-o", "known.vti", "--known-point",
                       "%d,%d,%r" % (known % 96, 71 - known // 96, coded[known][0]))
    absolute = columns("known.vti") if rc == 0 else []
    agree = [abs(a[0] - c[0]) < 1.0 for a, c in zip(absolute, coded) if a[1] and c[1]]
    check(rc == 0 and "relative" not in out and len(agree) > 1000 and sum(agree) >= 0.99 * len(agree),
          "decode with a known point: %d of %d pixels the coded column; %r" % (sum(agree), len(agree), err))
# A stack where nothing decodes (black images) to a .pvd names the cause.
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
os.makedirs(os.path.join(work, "dark"), exist_ok=True)
black = vtkImageData()
black.SetDimensions(96, 72, 1)
black.AllocateScalars(3, 1)  # VTK_UNSIGNED_CHAR
black.GetPointData().GetScalars().Fill(0)
for image in still:
    writer = vtkPNGWriter()
    writer.SetInputData(black)
    writer.SetFileName(os.path.join(work, "dark", image["file"]))
    writer.Write()
rc, out, err = run("decode", "dark", "--spec", "coded.json", "-o", "black.pvd")
check(rc == 1 and err.count("\n") == 1 and "black.pvd: " in err and "no pixel of the stack decodes" in err
      and not os.path.exists(os.path.join(work, "black.pvd")), "a black stack to a .pvd: %r" % err)

# calibrate (vtkScannerCalibrator; its simulated boards are TestScannerCalibration's):
# bad input is one line, and nothing is written.
for args, message in [([patterns, "--spec", "coded.json", "-o", "calib.json"],
                       "the board was found in 0 of 1 captures; calibration needs 3 or more"),
                      ([patterns, "--spec", "coded.json", "-o", "calib.json", "--board", "9"], "--board"),
                      ([patterns, "--spec", "coded.json", "-o", "calib.json", "--coded-axis", "z"], "--coded-axis 'z'"),
                      ([patterns, "--spec", "coded.json", "-o", "coded.json"], "coded.json"),
                      ([patterns, "--spec", "coded.json", "-o", "calib.json", "--board-type", "round"], "--board-type 'round'"),
                      ([patterns, "--spec", "coded.json", "-o", "calib.json", "--board-type", "charuco", "--dictionary", "3X3_10"],
                       "ArUco dictionary '3X3_10' is not 4X4_50 ... 7X7_1000 or ARUCO_ORIGINAL"),
                      ([patterns, "--spec", "coded.json", "-o", "calib.json", "--board-type", "charuco", "--board", "20x20",
                        "--dictionary", "4X4_50"], "ArUco dictionary 4X4_50 has 50 markers; a board of 20 x 20 inner corners needs 220"),
                      (["--spec", "coded.json"], "calibrate needs captures, --spec and -o")]:
    rc, out, err = run("calibrate", *args)
    errors = [line for line in err.splitlines() if line.startswith("articulate: error: ")]  # (progress lines besides)
    check(rc == 1 and len(errors) == 1 and message in errors[0] and not os.path.exists(os.path.join(work, "calib.json")),
          "calibrate %s: %r" % (args, err))

# The board to print: a ChArUco board's PNG at the asked resolution, its
# squares one more than the inner corners each way (10 x 7 of 20 mm at 100
# dpi: 787 x 551 pixels), black and white only.
rc, out, err = run("calibrate", "--board-type", "charuco", "--draw-board", "board.png", "--dpi", "100")
board = vtkPNGReader()
board.SetFileName(os.path.join(work, "board.png"))
board.Update()
size = board.GetOutput().GetDimensions()
values = set(board.GetOutput().GetPointData().GetScalars().GetTuple1(k) for k in range(0, size[0] * size[1], 7))
check(rc == 0 and size[:2] == (787, 551) and values == {0.0, 255.0} and "board.png at 100 dpi" in out,
      "calibrate --draw-board: %r %r %r %r" % (size, sorted(values)[:4], out, err))

# The thresholds from the command line, in 8-bit grey levels.
import re
counts = []
for extra in ([], ["--min-modulation", "60"]):
    rc, out, err = run("decode", patterns, "--spec", "coded.json", "-o", "thresholds.vti", *extra)
    found = re.search(r"(\d+) valid", out)
    counts.append(int(found.group(1)) if rc == 0 and found else -1)
check(counts[0] > counts[1] > 0, "--min-modulation 60 keeps fewer pixels than the default 3: %r" % counts)
for args, message in [(["pat", "--known-point", "1,2,3"], "--known-point is for one stack without code"),

                      ([patterns, "--spec", "nocode.json", "-o", "k.vti", "--known-point", "-1,2,3"], "COLUMN,ROW,X[,Y]"),
                      ([patterns, "--spec", "nocode.json", "-o", "k.vti", "--known-point", "0,0,3"],
                       "the known point's pixel has no decoded x coordinate (pixel 0, 0 of frame 0)")]:
    rc, out, err = run("decode", *args)
    check(rc == 1 and err.count("\n") == 1 and message in err, "decode %s: %r" % (args, err))
    check(not os.path.exists(os.path.join(work, "k.vti")), "nothing written for %s" % args)
for args, message in [(["sim-bad-none"], "neither a corpus (no corpus.json) nor given with --spec"),
                      (["pat/sequences/short-01/patterns", "--spec", "pat/sequences/short-01/patterns/patterns.json",
                        "-o", "x.txt"], "--out 'x.txt' must end in .vti (one frame) or .pvd (a sequence)")]:
    rc, out, err = run("decode", *args)
    check(rc == 1 and err.count("\n") == 1 and message in err, "decode %s: %r" % (args, err))

# preprocess: every decoded sequence to preprocessed/<id>/scans.pvd, frame
# for frame; bad options and a corpus not decoded yet are one line of error.
rc, out, err = run("preprocess", "pat")
pre = os.path.join(work, "pat", "preprocessed", "short-01", "scans.pvd")
check(rc == 0 and "[preprocess] 1 sequences" in out and os.path.exists(pre)
      and open(pre).read().count("<DataSet") == frames - 1, "preprocess: %r %r" % (out, err))


def removed_pixels(folder):
    """The Removed pixels of every frame of a preprocessed sequence."""
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader
    total = 0
    for name in sorted(n for n in os.listdir(folder) if n.endswith(".vti")):
        reader = vtkXMLImageDataReader()
        reader.SetFileName(os.path.join(folder, name))
        reader.Update()
        removed = reader.GetOutput().GetPointData().GetArray("Removed")
        total += sum(1 for k in range(removed.GetNumberOfTuples()) if removed.GetValue(k)) if removed else -10**9
    return total


# The decoder's reliability in the mouth (on by default in decoded frames:
# the decoder writes FringeResidual) reaches the filter, and the settings the
# provenance: with both tests off fewer pixels are removed, with the
# residual's alone more than with none.
pre_frames = os.path.join(work, "pat", "preprocessed", "short-01", "scans")
provenance = json.load(open(os.path.join(work, "pat", "preprocessed", "short-01", "provenance.json")))
removed = [removed_pixels(pre_frames)]
rc, out, err = run("preprocess", "pat", "--max-fringe-residual", "0", "--min-relative-modulation", "0")
off = json.load(open(os.path.join(work, "pat", "preprocessed", "short-01", "provenance.json")))
removed.append(removed_pixels(pre_frames) if rc == 0 else -1)
# The fringe residual alone: the decoder's FringeResidual reaches the filter by its name.
rc3, out, err3 = run("preprocess", "pat", "--min-relative-modulation", "0")
removed.append(removed_pixels(pre_frames) if rc3 == 0 else -1)
rc2, out, err2 = run("preprocess", "pat")
check(rc == 0 and rc2 == 0 and rc3 == 0 and b"FringeResidual" in open(first, "rb").read()
      and removed[0] > removed[1] >= 0 and removed[2] > removed[1]
      and provenance["settings"]["max_fringe_residual"] == 0.2
      and provenance["settings"]["min_relative_modulation"] == 0.2
      and off["settings"]["max_fringe_residual"] == 0 and off["settings"]["min_relative_modulation"] == 0,
      "preprocess --max-fringe-residual 0 --min-relative-modulation 0 removes fewer pixels (default, both off, "
      "the residual alone): %r %r %r %r" % (removed, err, err3, err2))
for args, message in [(["pat", "--roi", "5,2,1,9"], "--roi '5,2,1,9' is not I0,I1,J0,J1"),
                      (["pat", "--edges", "colour"], "--edges 'colour' is not depth or texture"),
                      (["simp-a"], "scans.pvd: no scan sequence (decode the camera images first")]:
    rc, out, err = run("preprocess", *args)
    check(rc == 1 and err.count("\n") == 1 and message in err, "preprocess %s: %r" % (args, err))

# import-raw: frames in the thesis scanner's five arrays, written here by
# Python's struct (planar: texture, mask, X, Y, Z; row 0 on top); pcd: the
# imported sequence as PCL point clouds.
import struct
w, h = 6, 4
for f in range(3):
    texture = bytes(10 * f + k for k in range(w * h))
    mask = bytes(1 if k % 5 == 0 else 0 for k in range(w * h))
    xyz = b"".join(struct.pack("<%df" % (w * h), *[c * 100.0 + f + k * 0.5 for k in range(w * h)]) for c in range(3))
    with open(os.path.join(work, "raw_%02d.bin" % f), "wb") as out_file:
        out_file.write(texture + mask + xyz)
rc, out, err = run("import-raw", "raw_%02d.bin", "--size", "6x4", "-o", "raw.pvd")
check(rc == 0 and "imported 3 raw frames (6x4)" in out and open(os.path.join(work, "raw.pvd")).read().count("<DataSet") == 3,
      "import-raw: %r %r" % (out, err))
rc, out, err = run("pcd", "raw.pvd", "-o", "raw-pcd", "--ascii")
lines = open(os.path.join(work, "raw-pcd", "frame_00002.pcd")).read().splitlines() if rc == 0 else []
data = lines[lines.index("DATA ascii") + 1:] if "DATA ascii" in lines else []
# Point (u, v) = (1, 0) is pixel 1 of row 0: valid; pixel 0 is masked.
check(rc == 0 and len(data) == w * h and data[0].startswith("nan") and
      [float(x) for x in data[1].split()] == [2.5, 102.5, 202.5, 21.0], "pcd of the import: %r %r" % (data[:2], err))
rc, out, err = run("import-raw", "raw_%02d.bin", "--size", "6x5", "-o", "raw-bad.pvd")
check(rc == 1 and "bytes, a 6x5 frame of 5 arrays" in err and not os.path.exists(os.path.join(work, "raw-bad.pvd")),
      "import-raw with a wrong size: %r" % err)

rc, out, err = run("phonemes", "tʃ", "AXR")
check(rc == 0 and out.splitlines()[0].split("\t")[1] == "CH" and out.splitlines()[1].split("\t")[1] == "ER",
      "phonemes: %r" % out)
rc, out, err = run("phonemes", "xyz")
check(rc == 1 and "unknown phoneme 'xyz'" in err, "unknown phoneme: %r" % err)

# flow: two PGM images, the second the first moved by 3 px right and 2 up;
# the Middlebury file (rows from the top, v downwards) says so at the centre.
import math


def pgm(name, dx, dy, w=120, h=90):
    rows = []
    for y in range(h):  # from the top
        for x in range(w):
            X, Y = x - dx, y - dy
            v = 128 + 60 * math.sin(X / 4.1 + 0.8 * math.sin(Y / 6.0)) * math.cos(Y / 5.3) + 30 * math.sin((X + 2 * Y) / 9.0)
            rows.append(max(0, min(255, int(round(v)))))
    with open(os.path.join(work, name), "wb") as out_file:
        out_file.write(b"P5\n%d %d\n255\n" % (w, h) + bytes(rows))


pgm("flow-a.pgm", 0, 0)
pgm("flow-b.pgm", 3, -2)
pgm("flow-small.pgm", 0, 0, 60, 45)
rc, out, err = run("flow", "flow-a.pgm", "flow-b.pgm", "-o", "ab.flo")
flo = open(os.path.join(work, "ab.flo"), "rb").read() if rc == 0 else b""
tag, fw, fh = struct.unpack("<fii", flo[:12]) if len(flo) >= 12 else (0, 0, 0)
centre = struct.unpack("<2f", flo[12 + 8 * (45 * 120 + 60):12 + 8 * (45 * 120 + 61)]) if fw == 120 else (0, 0)
check(rc == 0 and tag == 202021.25 and (fw, fh) == (120, 90) and abs(centre[0] - 3) < 0.05 and abs(centre[1] + 2) < 0.05,
      "flow: %r %r %r" % (centre, out, err))
# The maps' form, the thesis's and the photographs' (vtkOpticalFlow's
# presets) find the same shift by other means; for an image the automatic
# default is the photographs' form: the same file, the others other files.
default_flo = open(os.path.join(work, "ab.flo"), "rb").read() if os.path.exists(os.path.join(work, "ab.flo")) else b""
for form in ("map", "thesis", "photograph"):
    rc, out, err = run("flow", "flow-a.pgm", "flow-b.pgm", "--form", form, "-o", "ab-%s.flo" % form)
    flo = open(os.path.join(work, "ab-%s.flo" % form), "rb").read() if rc == 0 else b""
    centre = struct.unpack("<2f", flo[12 + 8 * (45 * 120 + 60):12 + 8 * (45 * 120 + 61)]) if len(flo) > 12 else (0, 0)
    check(rc == 0 and (flo == default_flo) == (form == "photograph") and abs(centre[0] - 3) < 0.1 and abs(centre[1] + 2) < 0.1,
          "flow --form %s: %r %r" % (form, centre, err))
rc, out, err = run("flow", "flow-a.pgm", "flow-b.pgm", "--form", "lucas", "-o", "bad.flo")
check(rc != 0 and "--form" in err and not os.path.exists(os.path.join(work, "bad.flo")), "flow --form lucas: %r" % err)
rc, out, err = run("flow", "flow-a.pgm", "flow-small.pgm", "-o", "bad.flo")
check(rc == 1 and "must be the same size" in err and not os.path.exists(os.path.join(work, "bad.flo")),
      "flow of mismatched images: %r" % err)
rc, out, err = run("flow", "flow-a.pgm", "missing.pgm", "-o", "bad.flo")
check(rc == 1 and "missing.pgm: no such file" in err, "flow of a missing image: %r" % err)

test.finish("command line checks passed")
