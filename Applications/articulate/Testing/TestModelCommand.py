"""`articulate model` on a simulated corpus: the model files and the
coefficient table it writes, the mouth region against the simulator's truth
(the lips in, the eyes out), the same model and coefficients from the
classes in Python (one code path), and bad input (one line, no half-written
model, an older model kept)."""
import json
import math
import os
import shutil
import subprocess
import sys

from articulate_cli_test import CommandLineTest

import articulate
import vtkmodules.vtkCommonCore as cc
import vtkmodules.vtkCommonDataModel as dm
import vtkmodules.vtkIOXML as xml_reader_module
import vtkmodules.vtkIOXML as ioxml

test = CommandLineTest(sys.argv[1], sys.argv[2])
work, run, check = test.work, test.run, test.check


def path(*parts):
    return os.path.join(work, *parts)


def last_line(err):
    lines = err.strip().splitlines()
    return lines[-1] if lines else ""


def largest_gap(a, b, step=1):
    """The largest coordinate difference of two meshes' vertices (every step-th), 1e9 for an empty one."""
    if not a.GetNumberOfPoints() or not b.GetNumberOfPoints():
        return 1e9
    return max(max(abs(p - q) for p, q in zip(a.GetPoint(v), b.GetPoint(v))) for v in range(0, b.GetNumberOfPoints(), step))


def frame_of(folder, frame):
    """Frame `frame` of a mesh series (synthesize's, export's) in FOLDER/frames."""
    r = ioxml.vtkXMLPolyDataReader()
    r.SetFileName(path(folder, "frames", "frame_%05d.vtp" % frame))
    r.Update()
    return r.GetOutput()


for args in (["simulate", "-o", "c", "--count", "2", "--size", "160x120"], ["preprocess", "c"],
             ["register", "c", "--map", "64x64"], ["label", "c"]):
    rc, out, err = run(*args)
    check(rc == 0, "%s: %s" % (args[0], last_line(err)))

rc, out, err = run("model", "c", "--components", "12")
check(rc == 0 and "[model] 12 components from" in out and "with their labels" in out, "model: %r %r" % (out, last_line(err)))
side = json.load(open(path("c", "model", "model.json"))) if rc == 0 else {}
if os.environ.get("DISPLAY"):
    check(all(os.path.getsize(path("c", "model", f)) > 1000 for f in ("components.png", "variance.png"))
          and "[model] figures:" in out, "the model's figures: %r" % os.listdir(path("c", "model")))
check(side.get("format") == "articulate-model" and side.get("components") == 12 and side.get("region") == "mouth"
      and len(side.get("variances_mm2", [])) == 12 and side["provenance"]["command_line"] == "articulate model c",
      "model.json: %r" % {k: side.get(k) for k in ("format", "components", "region")})
cumulative = side.get("cumulative_variance", [0])
check(all(b >= a for a, b in zip(cumulative, cumulative[1:])) and 0.5 < cumulative[-1] <= 1.0,
      "cumulative variance %r" % cumulative)
registration = json.load(open(path("c", "registered", "registration.json")))
expected_rows = sum(s["frames"] - len(s["flagged"]) for s in registration["sequences"])
rows = open(path("c", "model", "coefficients.tsv")).read().splitlines() if rc == 0 else []
header = rows[0].split("\t") if rows else []
check(header[:7] == ["sequence", "frame", "time", "phoneme", "is_viseme", "kept", "residual_mm"]
      and header[7:] == ["a%d" % k for k in range(1, 13)] and len(rows) - 1 == expected_rows,
      "coefficients.tsv: %d rows for %d unflagged frames, header %r" % (len(rows) - 1, expected_rows, header[:8]))
# The phonemes are those of labels.tsv, frame by frame.
labels = {}
for s in registration["sequences"]:
    for line in open(path("c", "sequences", s["id"], "labels.tsv")).read().splitlines()[1:]:
        f = line.split("\t")
        labels[(s["id"], int(f[0]))] = (f[2], f[3], f[4])
mismatched = [r for r in rows[1:] if labels.get((r.split("\t")[0], int(r.split("\t")[1]))) != tuple(r.split("\t")[3:6])]
check(rows and not mismatched, "%d rows whose label is not labels.tsv's: %r" % (len(mismatched), mismatched[:2]))

# The mouth region against the truth: each vertex of the reference frame takes
# the true face region of the nearest pixel of the reference scan.
reference = registration["reference"]["sequence"]
mesh_reader = ioxml.vtkXMLPolyDataReader()
mesh_reader.SetFileName(path("c", "model", "model.vtp"))
mesh_reader.Update()
model = mesh_reader.GetOutput()
frame0 = ioxml.vtkXMLPolyDataReader()
frame0.SetFileName(path("c", "registered", reference, "frames", "frame_00000.vtp"))
frame0.Update()
scan = ioxml.vtkXMLImageDataReader()
scan.SetFileName(path("c", "sequences", reference, "scans", "frame_00000.vti"))
scan.Update()
true_points = dm.vtkPolyData()
true_xyz = cc.vtkPoints()
true_region = []
coords = scan.GetOutput().GetPointData().GetArray("TrueCoordinates")
regions = scan.GetOutput().GetPointData().GetArray("TrueRegion")
for k in range(coords.GetNumberOfTuples()):
    if regions.GetTuple1(k) != 255:
        true_xyz.InsertNextPoint(coords.GetTuple3(k))
        true_region.append(int(regions.GetTuple1(k)))
true_points.SetPoints(true_xyz)
locator = dm.vtkStaticPointLocator()
locator.SetDataSet(true_points)
locator.BuildLocator()
weights = model.GetPointData().GetArray("Region")
counts = {"lips": 0, "lips_in": 0, "eyes_in": 0, "rigid_in": 0, "mobile": 0, "in": 0}
for v in range(frame0.GetOutput().GetNumberOfPoints()):
    code = true_region[locator.FindClosestPoint(frame0.GetOutput().GetPoint(v))]
    inside = weights.GetTuple1(v) > 0
    counts["lips"] += code in (1, 2)
    counts["lips_in"] += code in (1, 2) and inside
    counts["eyes_in"] += code == 4 and inside
    counts["rigid_in"] += code == 3 and inside
    counts["mobile"] += code in (0, 1, 2)
    counts["in"] += inside
# The lips in, the eyes and the rigid parts (forehead, nose bridge, temples)
# out, and no more than half of the skin that can move: the region is the
# lips with the cheeks and chin that move with them, not the face.
check(counts["lips"] > 20 and counts["lips_in"] >= 0.9 * counts["lips"] and counts["eyes_in"] == 0
      and counts["rigid_in"] == 0 and counts["in"] < 0.5 * counts["mobile"], "mouth region against the truth: %r" % counts)

# The eyelid motion (thesis 12.2): learned from the blinks the registration
# flagged, its opening on the actor's eyes (the true region of the nearest
# pixel of the reference scan, as above); a face of the model with the lid
# shut is the open face plus the learned displacement and texture change.
true_blinks = 0
for s in registration["sequences"]:
    closure = [float(l.split("\t")[2]) for l in open(path("c", "truth", s["id"], "eyelids.tsv")).read().splitlines()[1:]]
    true_blinks += sum(1 for a, b in zip([0.0] + closure, closure) if b >= 0.5 > a)
learned = [l for l in out.splitlines() if l.startswith("[model] eyelid motion from ")]
blinks = int(learned[0].split()[4]) if learned else 0
order = model.GetPointData().GetArray("EyelidOrder")
opening = [v for v in range(model.GetNumberOfPoints()) if order and order.GetTuple1(v) >= 0]
on_eyes = sum(1 for v in opening if true_region[locator.FindClosestPoint(frame0.GetOutput().GetPoint(v))] == 4)
eye_share = sum(1 for code in true_region if code == 4) / len(true_region)
print("eyelid motion: %d of %d true blinks, %d of its %d opening vertices on the actor's eyes (%.1f %% of the face is eyes)"
      % (blinks, true_blinks, on_eyes, len(opening), 100 * eye_share))
check(true_blinks > 0 and 1 <= blinks <= true_blinks and len(opening) >= 10 and on_eyes >= 0.6 * len(opening),
      "eyelid motion: %d of %d true blinks, %d of its %d opening vertices on the actor's eyes (%.1f %% of the face is eyes)"
      % (blinks, true_blinks, on_eyes, len(opening), 100 * eye_share))
open_model = articulate.vtkMorphableModelReader()
open_model.SetFileName(path("c", "model", "model.vtp"))
table_reader = articulate.vtkCoefficientTableReader()
table_reader.SetFileName(path("c", "model", "coefficients.tsv"))
open_face, shut_face = articulate.vtkModelReconstruction(), articulate.vtkModelReconstruction()
for face in (open_face, shut_face):
    face.SetModelConnection(open_model.GetOutputPort())
    face.SetCoefficientsConnection(table_reader.GetOutputPort())
    face.SetSequenceId(reference)
shut_face.AddBlink(0.2)
shut_face.AddGazeKeyframe(0.0, 0.0, 0.0)
open_face.UpdateTimeStep(0.3)
shut_face.UpdateTimeStep(0.3)  # 100 ms into the blink: shut
lid = open_model.GetOutput().GetPointData().GetArray("EyelidDisplacement")
change = open_model.GetOutput().GetPointData().GetArray("EyelidTextureChange")
worst = 0.0 if shut_face.GetOutput().GetNumberOfPoints() == model.GetNumberOfPoints() else 1e9
for v in range(model.GetNumberOfPoints() if worst == 0.0 else 0):
    p, q, d = open_face.GetOutput().GetPoint(v), shut_face.GetOutput().GetPoint(v), lid.GetTuple3(v)
    t = (open_face.GetOutput().GetPointData().GetArray("Texture").GetTuple1(v),
         shut_face.GetOutput().GetPointData().GetArray("Texture").GetTuple1(v))
    worst = max([worst, abs(t[1] - t[0] - change.GetTuple1(v))] + [abs(q[c] - p[c] - d[c]) for c in range(3)])
check(worst < 1e-9 and shut_face.GetErrorMessage() == "", "the shut lid on a face of the model: largest difference %g %s"
      % (worst, shut_face.GetErrorMessage()))

# The same chain from Python: the same coefficients, to the last digit written.
readers = []
for s in [reference] + [s["id"] for s in registration["sequences"] if s["id"] != reference]:
    r = articulate.vtkRegisteredMeshReader()
    r.SetFileName(path("c", "registered", s, "frames.pvd"))
    readers.append(r)
pca = articulate.vtkWeightedPCA()
for r in readers:
    pca.AddInputConnection(r.GetOutputPort())
    labels_reader = articulate.vtkFrameLabelsReader()
    labels_reader.SetFileName(path("c", "sequences", r.GetFileName().split("/")[-2], "labels.tsv"))
    pca.AddLabelsConnection(labels_reader.GetOutputPort())
pca.SetNumberOfComponents(12)
projection = articulate.vtkModelProjection()
projection.SetModelConnection(pca.GetOutputPort())
for r in readers:
    projection.AddSequenceConnection(r.GetOutputPort())
projection.Update()
table = projection.GetOutput()
command = [r.split("\t") for r in rows[1:]]
worst = 0.0
for i in range(min(table.GetNumberOfRows(), len(command))):
    for k in range(12):
        worst = max(worst, abs(table.GetValueByName(i, "a%d" % (k + 1)).ToDouble() - float(command[i][7 + k])))
check(table.GetNumberOfRows() == len(command) and worst == 0.0,
      "Python's coefficients against the command's: %d rows, largest difference %g" % (table.GetNumberOfRows(), worst))

# The same model with the sequences over 2 MPI ranks (Gram and randomized).
mpirun = shutil.which("mpirun")
if mpirun:
    def coefficients_of(folder):
        return [[float(x) for x in r.split("\t")[7:]] for r in open(path(folder, "coefficients.tsv")).read().splitlines()[1:]]
    for method in ("gram", "randomized", "streamed"):
        serial_out, mpi_out = "serial-" + method, "mpi-" + method
        rc, out, err = run("model", "c", "--components", "12", "--method", method, "-o", serial_out)
        p = subprocess.run([mpirun, "--allow-run-as-root", "--oversubscribe", "-np", "2", sys.argv[1], "model", "c",
                            "--components", "12", "--method", method, "-o", mpi_out, "--mpi"],
                           capture_output=True, text=True, cwd=work)
        check(rc == 0 and p.returncode == 0 and "on 2 ranks" in p.stdout, "mpirun model: %r %r" % (p.stdout, p.stderr[-2000:]))
        if rc == 0 and p.returncode == 0:
            a, b = coefficients_of(serial_out), coefficients_of(mpi_out)
            scale = max(abs(x) for row in a for x in row)
            worst = max(abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra, rb)) / scale
            sa, sb = json.load(open(path(serial_out, "model.json"))), json.load(open(path(mpi_out, "model.json")))
            variance = max(abs(x - y) / x for x, y in zip(sa["variances_mm2"], sb["variances_mm2"]))
            check(len(a) == len(b) and worst < 1e-6 and variance < 1e-6 and sa["training_frames"] == sb["training_frames"],
                  "MPI against one process (%s): coefficients %.2g, variances %.2g relative" % (method, worst, variance))
else:
    print("mpirun not found: the MPI run is not checked")

# Streamed (the frames read again on every pass, memory independent of the
# corpus's length) is the randomized model of the same seed; randomized
# turns into it above --memory.
for name, options in (("streamed", ["--method", "streamed"]), ("limited", ["--method", "randomized", "--memory", "0.01"]),
                      ("randomized", ["--method", "randomized"])):
    rc, out, err = run("model", "c", "--components", "12", "-o", "memory-" + name, *options)
    check(rc == 0 and ("streamed SVD" in out) == (name != "randomized"), "model %s: %r %r" % (name, out, err))
# The default memory limit is the Model issue's 8 GB budget, the same in the
# corpus stage and in the PCA it drives (written in both headers), so that
# the thesis-size model keeps its held SVD (BENCHMARKS.md, Model).
check(articulate.vtkCorpusModel().GetMemoryLimit() == articulate.vtkWeightedPCA().GetMemoryLimit() == 8192.0,
      "default memory limits: vtkCorpusModel %g MB, vtkWeightedPCA %g MB"
      % (articulate.vtkCorpusModel().GetMemoryLimit(), articulate.vtkWeightedPCA().GetMemoryLimit()))
held = [[float(x) for x in r.split("\t")[7:]] for r in open(path("memory-randomized", "coefficients.tsv")).read().splitlines()[1:]]
for name in ("streamed", "limited"):
    rows = [[float(x) for x in r.split("\t")[7:]] for r in open(path("memory-" + name, "coefficients.tsv")).read().splitlines()[1:]]
    scale = max(abs(x) for row in held for x in row)
    worst = max(abs(x - y) for ra, rb in zip(held, rows) for x, y in zip(ra, rb)) / scale
    check(len(rows) == len(held) and worst < 1e-6, "%s against held randomized: coefficients %.2g relative" % (name, worst))

# Provenance (Core's ArticulateProvenance.h): each stage's output records
# what it was made from, and a later stage refuses stale or mixed inputs.
other = [s for s in sorted(os.listdir(path("c", "sequences"))) if s != reference][0]


def edited(file, change):
    """Runs change(text) -> text on a file; returns a function that puts the original back."""
    original = open(file, "rb").read()
    with open(file, "w") as f:
        f.write(change(original.decode()))
    def restore():
        with open(file, "wb") as f:
            f.write(original)
    return restore


model_before = open(path("c", "model", "model.json")).read()
# A register run cut short: one sequence of another map size beside the old summary.
def larger_map(text):
    record = json.loads(text)
    record["settings"]["map_size"] = [128, 128]
    return json.dumps(record)


restore = edited(path("c", "registered", other, "provenance.json"), larger_map)
rc, out, err = run("model", "c", "--components", "12")
check(rc == 1 and "registered/%s: registered with a [128,128] map" % other in last_line(err) and
      "a register run was cut short" in last_line(err) and open(path("c", "model", "model.json")).read() == model_before,
      "model over a register run cut short: %r" % last_line(err))
restore()
# Scans preprocessed again after the registration: the meshes are stale.
restore = edited(path("c", "preprocessed", reference, "scans.pvd"), lambda t: t + "\n")
rc, out, err = run("model", "c", "--components", "12")
check(rc == 1 and "made by articulate register from preprocessed/%s/scans.pvd, which has changed since" % reference
      in last_line(err), "model over stale meshes: %r" % last_line(err))
# The same bytes back (a new time): read as unchanged, by their hash.
restore()
rc, out, err = run("model", "c", "--components", "4", "-o", path("c", "model-4"))
check(rc == 0, "model after the scans were put back unchanged: %r" % last_line(err))
# A sequence recorded again after labelling: the labels are stale (label's
# labels.provenance.json); the same bytes back are unchanged.
audio = path("c", "sequences", other, "audio.wav")
original_audio = open(audio, "rb").read()
with open(audio, "ab") as f:
    f.write(b"\0\0")
rc, out, err = run("model", "c", "--components", "4", "-o", path("c", "model-stale"))
check(rc == 1 and "sequences/%s/labels.tsv: made by articulate label from sequences/%s/audio.wav, which has changed since"
      % (other, other) in last_line(err) and "run articulate label" in last_line(err)
      and not os.path.exists(path("c", "model-stale")), "model over stale labels: %r" % last_line(err))
with open(audio, "wb") as f:
    f.write(original_audio)
provenance = json.load(open(path("c", "sequences", other, "labels.provenance.json")))
check(provenance["stage"] == "label" and [i["file"] for i in provenance["inputs"]][0] == "sequences/%s/audio.wav" % other,
      "label's provenance: %r" % provenance["inputs"])
rc, out, err = run("model", "c", "--components", "4", "-o", path("c", "model-4"), "--force")
check(rc == 0, "model after the audio was put back unchanged: %r" % last_line(err))
# A sequence decoded again after preprocessing: register refuses the stale cleaned scans.
restore = edited(path("c", "sequences", reference, "scans.pvd"), lambda t: t + "\n")
rc, out, err = run("register", "c", "--map", "64x64")
check(rc == 1 and "preprocessed/%s: made by articulate preprocess from sequences/%s/scans.pvd, which has changed since"
      % (reference, reference) in last_line(err) and "run articulate preprocess" in last_line(err),
      "register over stale preprocessed scans: %r" % last_line(err))
restore()
# A preprocess run cut short: one sequence preprocessed, the other not.
shutil.move(path("c", "preprocessed", other), path("c", "aside"))
registration_before = open(path("c", "registered", "registration.json")).read()
rc, out, err = run("register", "c", "--map", "64x64")
check(rc == 1 and "holds sequence %s but not %s" % (reference, other) in last_line(err) and
      open(path("c", "registered", "registration.json")).read() == registration_before,
      "register over a mix of preprocessed and raw scans: %r" % last_line(err))
shutil.move(path("c", "aside"), path("c", "preprocessed", other))
# preprocess checks every sequence before it starts, and replaces preprocessed/ as a whole.
pre_before = sorted(os.listdir(path("c", "preprocessed", reference, "scans")))
shutil.move(path("c", "sequences", other, "scans.pvd"), path("c", "scans.pvd.aside"))
rc, out, err = run("preprocess", "c")
check(rc == 1 and "sequences/%s/scans.pvd: no scan sequence" % other in last_line(err) and
      sorted(os.listdir(path("c", "preprocessed", reference, "scans"))) == pre_before and
      os.path.exists(path("c", "preprocessed", other, "scans.pvd")) and
      not [f for f in os.listdir(path("c")) if f.startswith(".preprocessed")],
      "preprocess with a sequence missing: %r" % last_line(err))
shutil.move(path("c", "scans.pvd.aside"), path("c", "sequences", other, "scans.pvd"))

# Bad input: one line each; a failed run keeps the model that was there.
kept = open(path("c", "model", "model.json")).read()
for args, message in [(["model", "nowhere"], "nowhere/registered/registration.json: cannot open"),
                      (["model", "c", "--components", "5000"], "give at most"),
                      (["model", "c", "--region", "eyes"], "--region 'eyes' is not mouth, face or a .vtp"),
                      (["model", "c", "--method", "fast"], "--method 'fast' is not automatic, gram, randomized or streamed")]:
    rc, out, err = run(*args)
    check(rc == 1 and message in last_line(err) and sum(l.startswith("articulate: error") for l in err.splitlines()) == 1,
          "%s: %r" % (args, last_line(err)))
labels_file = path("c", "sequences", reference, "labels.tsv")
shutil.copy(labels_file, labels_file + ".keep")
with open(labels_file) as f:
    short = f.read().splitlines()[:11]
with open(labels_file, "w") as f:
    f.write("\n".join(short) + "\n")
rc, out, err = run("model", "c", "--components", "12")
check(rc == 1 and "the labels of sequence %s have 10 frames" % reference in last_line(err)
      and open(path("c", "model", "model.json")).read() == kept
      and not [f for f in os.listdir(path("c")) if f.startswith(".model")],
      "labels of another length: %r" % last_line(err))
shutil.move(labels_file + ".keep", labels_file)
# The model folder may not be an input: the registered meshes stay.
frames_before = sorted(os.listdir(path("c", "registered", reference, "frames")))
for target in (path("c", "registered", reference), path("c", "registered"), path("c")):
    rc, out, err = run("model", "c", "-o", target, "--force")
    check(rc == 1 and ("holding the input" in last_line(err) or "is the input" in last_line(err))
          and sorted(os.listdir(path("c", "registered", reference, "frames"))) == frames_before,
          "model -o %s: %r" % (target, last_line(err)))
os.makedirs(path("mine"))
with open(path("mine", "notes.txt"), "w") as f:
    f.write("mine\n")
rc, out, err = run("model", "c", "-o", "mine")
check(rc == 1 and "not written by articulate" in last_line(err) and os.path.exists(path("mine", "notes.txt")),
      "model into a user's folder: %r" % last_line(err))

# Expression vectors (thesis 8.5): the expression sequences registered with
# the speech become vectors stored with the model, peaking where the truth
# holds the expression; the reconstruction adds them with a weight curve.
for args in (["simulate", "-o", "e", "--count", "1", "--size", "160x120", "--expressions"], ["preprocess", "e"],
             ["register", "e", "--map", "64x64"], ["label", "e"]):
    rc, out, err = run(*args)
    check(rc == 0, "%s with expressions: %s" % (args[0], last_line(err)))
rc, out, err = run("model", "e", "--components", "8")
check(rc == 0 and "[model] expression vectors: happiness (peak at frame" in out, "model with expressions: %r %r" % (out, last_line(err)))
side = json.load(open(path("e", "model", "model.json"))) if rc == 0 else {}
expressions = {x["name"]: x for x in side.get("expressions", [])}
check(sorted(expressions) == ["disgust", "fear", "happiness", "sadness"], "expressions in model.json: %r" % sorted(expressions))
for name, x in expressions.items():
    truth = [l.split("\t") for l in open(path("e", "truth", "expression-" + name, "expression.tsv")).read().splitlines()[1:]]
    weight = float(truth[x["peak_frame"]][2]) if x["peak_frame"] < len(truth) else 0.0
    check(weight > 0.9 and x["rms_mm"] > 0.5, "%s: peak at frame %d where the true weight is %.2f, %.2f mm RMS"
          % (name, x["peak_frame"], weight, x["rms_mm"]))
model_reader = articulate.vtkMorphableModelReader()
model_reader.SetFileName(path("e", "model", "model.vtp"))
coefficients = articulate.vtkCoefficientTableReader()
coefficients.SetFileName(path("e", "model", "coefficients.tsv"))
plain_face = articulate.vtkModelReconstruction()
plain_face.SetModelConnection(model_reader.GetOutputPort())
plain_face.SetCoefficientsConnection(coefficients.GetOutputPort())
plain_face.UpdateTimeStep(0.5)
neutral = dm.vtkPolyData()
neutral.DeepCopy(plain_face.GetOutput())
smiling = articulate.vtkModelReconstruction()
smiling.SetModelConnection(model_reader.GetOutputPort())
smiling.SetCoefficientsConnection(coefficients.GetOutputPort())
smiling.AddExpressionKeyframe("happiness", 0.0, 0.0)
smiling.AddExpressionKeyframe("happiness", 1.0, 1.0)
smiling.UpdateTimeStep(0.5)
field = model_reader.GetOutput().GetPointData().GetArray("Expression_happiness")
worst = 0.0
for v in range(0, neutral.GetNumberOfPoints(), 7):
    p, q, e = neutral.GetPoint(v), smiling.GetOutput().GetPoint(v), field.GetTuple3(v)
    worst = max(worst, max(abs(q[c] - p[c] - 0.5 * e[c]) for c in range(3)))
check(field is not None and smiling.GetOutput().GetNumberOfPoints() == neutral.GetNumberOfPoints() and worst < 1e-9,
      "half the happiness at 0.5 s: largest difference %g %s" % (worst, smiling.GetErrorMessage()))

# Expressions keyed over a synthesis (thesis 12.2): the faces are the plain
# synthesis's plus the keyed share of the expression vector, written to
# expressions.tsv and played again by export; an expression the model has
# not is refused.
common = ["synthesize", "e", "--text", "No time for coffee breaks.", "--method", "average", "--fps", "100"]
rc, out, err = run(*common, "-o", "plain")
rc2, out2, err2 = run(*common, "-o", "smile", "--expression", "happiness:0:0", "--expression", "happiness:1:1")
check(rc == 0 and rc2 == 0 and os.path.exists(path("smile", "expressions.tsv")), "synthesize --expression: %s %s"
      % (last_line(err), last_line(err2)))
if rc == 0 and rc2 == 0:
    xml = xml_reader_module.vtkXMLPolyDataReader
    face = frame_of
    worst = 0.0
    for frame, weight in ((0, 0.0), (50, 0.5), (120, 1.0)):
        p_face, q_face = face("plain", frame), face("smile", frame)
        for v in range(0, p_face.GetNumberOfPoints(), 7):
            p, q, e = p_face.GetPoint(v), q_face.GetPoint(v), field.GetTuple3(v)
            worst = max(worst, max(abs(q[c] - p[c] - weight * e[c]) for c in range(3)))
    check(worst < 1e-4, "the synthesis with happiness keyed 0 -> 1 over the first second: largest difference %g" % worst)
    rc, out, err = run("export", "smile", "--model", "e/model", "--meshes", "smile-meshes")
    played = xml()
    played.SetFileName(path("smile-meshes", "frames", "frame_00050.vtp"))
    played.Update()
    q_face = face("smile", 50)
    gap = largest_gap(played.GetOutput(), q_face, 7) if rc == 0 else 1e9
    check(gap < 1e-4, "export plays the keyed expression: %g %s" % (gap, last_line(err)))
    # The .glb carries it too: a target Expression_happiness after the
    # components, its weight keyed; the file's face at a frame is the
    # synthesis's (32-bit floats).
    rc, out, err = run("export", "smile", "--model", "e/model", "--glb", "smile.glb")
    glb = articulate.vtkGLTFAnimationReader()
    glb.SetFileName(path("smile.glb"))
    glb.UpdateInformation()
    import vtkmodules.vtkCommonExecutionModel as em
    steps = glb.GetOutputInformation(0).Get(em.vtkStreamingDemandDrivenPipeline.TIME_STEPS()) if rc == 0 else None
    worst, weights = 1e9, []
    if steps:
        worst = 0.0
        for frame in (0, 50, 120):
            glb.UpdateTimeStep(steps[frame])
            q_face = face("smile", frame)
            mesh = glb.GetOutput()
            worst = max([worst] + [max(abs(a - b) for a, b in zip(mesh.GetPoint(v), q_face.GetPoint(v)))
                                   for v in range(0, q_face.GetNumberOfPoints(), 7)])
            column = glb.GetOutputDataObject(1).GetColumnByName("Expression_happiness")
            weights.append(column.GetValue(frame) if column else None)
    check(rc == 0 and worst < 1e-3 and weights == [0.0, 0.5, 1.0] and glb.GetNumberOfTargets() > 1,
          "the .glb plays the keyed expression: %g mm, weights %r, %r" % (worst, weights, last_line(err)))
for args, message in (([ "--expression", "anger:0:1"], "the model has no expression 'anger' (it has "),
                      (["--expression", "happiness:zero:1"], "--expression 'happiness:zero:1' is not NAME:TIME:WEIGHT")):
    rc, out, err = run(*common, "-o", "bad-expression", *args)
    check(rc != 0 and message in last_line(err) and not os.path.exists(path("bad-expression")), "%r: %r" % (args, err))

# The eyes over a synthesis (thesis 12.2): blinks and gaze as asked, written
# to eyes.tsv and played again by export; the faces with the lid shut are the
# still-eyed synthesis's plus the lid; a schedule of their own by default;
# bad keyframes and a model without eyelid motion refused in one line.
eyes_common = ["synthesize", "c", "--text", "No time for coffee breaks.", "--method", "average"]
rc, out, err = run(*eyes_common, "-o", "still-eyes", "--still-eyes")
rc2, out2, err2 = run(*eyes_common, "-o", "blinking", "--blink", "0.2", "--gaze", "0:0:0", "--gaze", "1:10:-5")
rc3, out3, err3 = run(*eyes_common, "-o", "own-eyes")
check(rc == 0 and rc2 == 0 and rc3 == 0 and not os.path.exists(path("still-eyes", "eyes.tsv"))
      and "1 blinks and 2 gaze keyframes to blinking/eyes.tsv" in out2 and "of their own schedule" in out3,
      "synthesize with eyes: %r %r %r" % (last_line(err), out2.splitlines()[-1:], out3.splitlines()[-1:]))
if rc == 0 and rc2 == 0:
    rows = [l.split("\t") for l in open(path("blinking", "eyes.tsv")).read().splitlines()]
    check(rows[0] == ["Kind", "Time", "X", "Y"] and [r[0] for r in rows[1:]] == ["blink", "gaze", "gaze"]
          and [float(x) for x in rows[3][1:]] == [1.0, 10.0, -5.0], "eyes.tsv: %r" % rows)
    face_of = frame_of
    still, shut = face_of("still-eyes", 30), face_of("blinking", 30)  # 0.3 s: 100 ms into the blink, the gaze still ahead
    worst = 0.0
    for v in range(still.GetNumberOfPoints()):
        worst = max([worst] + [abs(shut.GetPoint(v)[c] - still.GetPoint(v)[c] - lid.GetTuple3(v)[c]) for c in range(3)])
    moved = sum(1 for v in opening if abs(face_of("blinking", 100).GetPointData().GetArray("Texture").GetTuple1(v)
                                          - face_of("still-eyes", 100).GetPointData().GetArray("Texture").GetTuple1(v)) > 1)
    check(worst < 1e-4 and moved > 0, "the shut lid over the synthesis: largest difference %g; gaze (10, -5) at 1 s "
          "changes the texture of %d of the opening's %d vertices" % (worst, moved, len(opening)))
    rc, out, err = run("export", "blinking", "--model", "c/model", "--meshes", "blinking-meshes")
    played = face_of("blinking-meshes", 30) if rc == 0 else dm.vtkPolyData()
    gap = largest_gap(played, shut)
    check(gap < 1e-4, "export plays the blink: %g %s" % (gap, last_line(err)))
    # The .glb carries the blink: at 0.3 s (shut, an in-between's closure)
    # its face is the synthesis's, its colours changed over the opening only.
    rc, out, err = run("export", "blinking", "--model", "c/model", "--glb", "blinking.glb")
    glb = articulate.vtkGLTFAnimationReader()
    glb.SetFileName(path("blinking.glb"))
    glb.UpdateInformation()
    import vtkmodules.vtkCommonExecutionModel as em
    steps = glb.GetOutputInformation(0).Get(em.vtkStreamingDemandDrivenPipeline.TIME_STEPS()) if rc == 0 else None
    worst, changed, elsewhere = 1e9, 0, 0
    if steps:
        glb.UpdateTimeStep(steps[0])
        open_colors = [glb.GetOutput().GetPointData().GetArray("COLOR_0").GetTuple3(v)[0] for v in range(shut.GetNumberOfPoints())]
        glb.UpdateTimeStep(steps[30])
        mesh = glb.GetOutput()
        worst = largest_gap(mesh, shut)
        colors = mesh.GetPointData().GetArray("COLOR_0")
        inside = set(opening)
        for v in range(shut.GetNumberOfPoints()):
            moved = abs(colors.GetTuple3(v)[0] - open_colors[v]) > 1e-3
            changed += moved and v in inside
            elsewhere += moved and v not in inside
    check(rc == 0 and worst < 1e-3 and changed > 0.5 * len(opening) and elsewhere == 0
          and glb.GetOutputDataObject(1).GetColumnByName("Eyelid_4") is not None,
          "the .glb's blink: %g mm from the synthesis at 0.3 s, colours changed at %d of the opening's %d vertices and %d "
          "others; %s" % (worst, changed, len(opening), elsewhere, last_line(err)))
    # Its COLOR_0 morph targets are valid glTF 2.0 (the Khronos validator, where setup.sh installed it).
    modules = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[1]))), "npm", "node_modules")
    validator = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "Utilities", "gltf", "validate.js")
    if shutil.which("node") and os.path.isdir(os.path.join(modules, "gltf-validator")) and os.path.exists(validator):
        p = subprocess.run(["node", validator, modules, path("blinking.glb")], capture_output=True, text=True)
        check(p.returncode == 0 and "0 errors, 0 warnings" in p.stdout, "the blinking .glb against the glTF validator: %r %r"
              % (p.stdout[-300:], p.stderr[-300:]))
    else:
        print("the glTF validator is not installed: the blinking .glb is not validated")
# A model whose corpus recorded no blink: the arrays taken away.
os.makedirs(path("no-blink"), exist_ok=True)
for f in os.listdir(path("c", "model")):
    if os.path.isfile(path("c", "model", f)):
        shutil.copy(path("c", "model", f), path("no-blink", f))
stripped = ioxml.vtkXMLPolyDataReader()
stripped.SetFileName(path("c", "model", "model.vtp"))
stripped.Update()
for name in ("EyelidDisplacement", "EyelidTextureChange", "EyelidOrder"):
    stripped.GetOutput().GetPointData().RemoveArray(name)
stripped_writer = ioxml.vtkXMLPolyDataWriter()
stripped_writer.SetInputData(stripped.GetOutput())
stripped_writer.SetFileName(path("no-blink", "model.vtp"))
stripped_writer.Write()
rc, out, err = run(*eyes_common, "--model", "no-blink", "-o", "no-blink-still")
check(rc == 0 and "the model has no recorded blink: the eyes stay still" in out
      and not os.path.exists(path("no-blink-still", "eyes.tsv")), "no eyelid motion, no eyes asked: %r %r" % (out, last_line(err)))
for args, message in ((["--model", "no-blink", "--blink", "0.5"], "the model has no eyelid motion to blink or move the eyes with"),
                      (["--gaze", "1:ten:2"], "--gaze '1:ten:2' is not TIME:X:Y"),
                      (["--gaze", "1:2"], "--gaze '1:2' is not TIME:X:Y")):
    rc, out, err = run(*eyes_common, "-o", "bad-eyes", *args)
    check(rc != 0 and message in last_line(err) and not os.path.exists(path("bad-eyes")), "%r: %r" % (args, err[-300:]))

# The scans against the simulator's truth (vtkScanAccuracy): a corpus
# simulated as scans keeps both in each frame; its scans are within the
# scanner's noise (few gross errors); the same scans moved 10 mm away are
# all gross errors, with nothing left to average.
first_id = sorted(os.listdir(path("c", "sequences")))[0]
scans = path("c", "sequences", first_id, "scans.pvd")
accuracy = articulate.vtkScanAccuracy()
accuracy.SetScanFileName(scans)
accuracy.SetTruthFileName(scans)
check(accuracy.Run() and accuracy.GetRMS() < 1.5 and accuracy.GetGrossShare() < 0.05 and accuracy.GetCoverage() > 0.5
      and accuracy.GetNumberOfFrames() > 10,
      "the scans against their truth: %.3f mm, %.2f %% gross, %.0f %% covered %s" % (
          accuracy.GetRMS(), 100 * accuracy.GetGrossShare(), 100 * accuracy.GetCoverage(), accuracy.GetErrorMessage()))
# The corpus as a whole counts every sequence's frames.
pooled = articulate.vtkScanAccuracy()
pooled.SetCorpus(path("c"))
check(pooled.Run() and pooled.GetNumberOfFrames() > accuracy.GetNumberOfFrames() and pooled.GetRMS() < 1.5,
      "the corpus's scans: %d frames, %.3f mm %s" % (pooled.GetNumberOfFrames(), pooled.GetRMS(), pooled.GetErrorMessage()))
os.makedirs(path("moved-scans", "scans"), exist_ok=True)
lines = open(scans).read().splitlines()
kept, taken = [], 0
for line in lines:
    if "<DataSet" in line:
        if taken == 5:
            continue
        name = line.split('file="')[1].split('"')[0]
        frame = ioxml.vtkXMLImageDataReader()
        frame.SetFileName(os.path.join(os.path.dirname(scans), name))
        frame.Update()
        image = frame.GetOutput()
        coordinates = image.GetPointData().GetArray("Coordinates")
        for k in range(coordinates.GetNumberOfTuples()):
            coordinates.SetComponent(k, 2, coordinates.GetComponent(k, 2) + 10.0)
        writer = ioxml.vtkXMLImageDataWriter()
        writer.SetInputData(image)
        writer.SetFileName(path("moved-scans", name))
        writer.Write()
        taken += 1
    kept.append(line)
open(path("moved-scans", "scans.pvd"), "w").write("\n".join(kept) + "\n")
moved = articulate.vtkScanAccuracy()
moved.SetScanFileName(path("moved-scans", "scans.pvd"))
moved.SetTruthFileName(scans)
check(moved.Run() and moved.GetNumberOfFrames() == 5 and moved.GetGrossShare() > 0.99 and moved.GetRMSAll() > 9.0,
      "the scans moved 10 mm: %.2f %% gross, all %.2f mm %s" % (100 * moved.GetGrossShare(), moved.GetRMSAll(),
                                                               moved.GetErrorMessage()))

# One code path: vtkCorpusLabeling from Python labels the corpus as `articulate label` did.
written = {i: open(path("c", "sequences", i, "labels.tsv")).read() for i in os.listdir(path("c", "sequences"))}
# Every corpus-level stage shares vtkCorpusStage's corpus folder and messages.
stages = ("vtkCorpusDecoding", "vtkCorpusCheck", "vtkCorpusPreprocessing", "vtkCorpusRegistration", "vtkCorpusLabeling",
          "vtkCorpusModel", "vtkCorpusAnalysis", "vtkCorpusTriphones")
check(all(issubclass(getattr(articulate, name), articulate.vtkCorpusStage) for name in stages),
      "the corpus stages as vtkCorpusStage: %r" % [n for n in stages if not issubclass(getattr(articulate, n), articulate.vtkCorpusStage)])
labeling = articulate.vtkCorpusLabeling()
labeling.SetCorpus(path("c"))
check(labeling.Run() and labeling.GetNumberOfLabelled() == len(written)
      and all(open(path("c", "sequences", i, "labels.tsv")).read() == text for i, text in written.items()),
      "Python's labeling is the command's: %s" % labeling.GetErrorMessage())

# One code path: vtkCorpusPreprocessing from Python cleans a copy of the
# recordings frame for frame as `articulate preprocess` did (same bytes).
copy = path("c-python")
shutil.rmtree(copy, ignore_errors=True)
os.makedirs(copy)
for name in ("corpus.json", "calibration.json", "sequences"):
    (shutil.copytree if os.path.isdir(path("c", name)) else shutil.copy)(path("c", name), os.path.join(copy, name))
preprocessing = articulate.vtkCorpusPreprocessing()
preprocessing.SetCorpus(copy)
ran = preprocessing.Run()
frames = sorted(os.listdir(path("c", "preprocessed", reference, "scans")))
same = ran and all(open(path("c", "preprocessed", i, "scans", f), "rb").read() ==
                   open(os.path.join(copy, "preprocessed", i, "scans", f), "rb").read()
                   for i in os.listdir(path("c", "sequences")) for f in sorted(os.listdir(path("c", "preprocessed", i, "scans"))))
check(same and preprocessing.GetNumberOfSequences() == len(os.listdir(path("c", "sequences"))) and len(frames) > 50
      and json.load(open(os.path.join(copy, "preprocessed", reference, "provenance.json")))["stage"] == "preprocess",
      "Python's preprocessing is the command's: %s" % preprocessing.GetErrorMessage())
nowhere = articulate.vtkCorpusPreprocessing()
nowhere.SetCorpus(path("no-corpus"))
check(not nowhere.Run() and "not a corpus (no corpus.json)" in nowhere.GetErrorMessage(), "preprocessing nowhere: %r"
      % nowhere.GetErrorMessage())

# The registration against the simulator's truth (vtkRegistrationAccuracy):
# the reference frame lies within the scanner's noise of it; another
# sequence's first frame moved 10 mm one way and the other is off by
# exactly that (RMS+^2 + RMS-^2 = 2 RMS^2 + 200 mm^2: the cross terms
# cancel); the whole corpus is measured.
summary = json.load(open(path("c", "registered", "registration.json")))
reference = summary["reference"]["sequence"]
other = [s["id"] for s in summary["sequences"] if s["id"] != reference][0]
accuracy = articulate.vtkRegistrationAccuracy()
accuracy.SetCorpus(path("c"))
accuracy.SetSequenceId(reference)
accuracy.SetFrameStep(100000)  # the first frame alone
check(accuracy.Run() and accuracy.GetRMS() < 2.5 and accuracy.GetSeen() > 0.8 and accuracy.GetNumberOfFrames() == 1,
      "the reference frame against the truth: %.2f mm, %.0f %% seen %s" % (accuracy.GetRMS(), 100 * accuracy.GetSeen(),
                                                                          accuracy.GetErrorMessage()))
accuracy.SetSequenceId(other)
accuracy.Run()
own = accuracy.GetRMS()
frame0 = path("c", "registered", other, "frames", "frame_00000.vtp")
kept = open(frame0, "rb").read()
shifted = []
for shift in (10.0, -10.0):
    mesh = ioxml.vtkXMLPolyDataReader()
    mesh.SetFileName(frame0)
    mesh.Update()
    moved = dm.vtkPolyData()
    moved.DeepCopy(mesh.GetOutput())
    points = moved.GetPoints()
    for v in range(points.GetNumberOfPoints()):
        x, y, z = points.GetPoint(v)
        points.SetPoint(v, x + shift, y, z)
    writer = ioxml.vtkXMLPolyDataWriter()
    writer.SetInputData(moved)
    writer.SetFileName(frame0)
    writer.Write()
    accuracy.Run()
    shifted.append(accuracy.GetRMS())
    open(frame0, "wb").write(kept)
check(abs(shifted[0] ** 2 + shifted[1] ** 2 - 2 * own ** 2 - 200.0) < 1.0,
      "moved +-10 mm: %.2f and %.2f mm (own %.2f)" % (shifted[0], shifted[1], own))
accuracy.SetSequenceId("")
accuracy.SetFrameStep(4)
check(accuracy.Run() and accuracy.GetNumberOfFrames() > 20 and accuracy.GetRMS() > 0,
      "every 4th frame of the corpus: %.2f mm over %d frames" % (accuracy.GetRMS(), accuracy.GetNumberOfFrames()))

test.finish("model command checks passed")
