"""`articulate heads`, `identity-model`, `identity` and `complete` (thesis
chapter 9): simulated people in correspondence, their identity model, a
viseme model of the built-in actor (made here from the module classes: the
PCA of its articulated heads) moved onto one of them - its neutral face
against that person's true head, the coefficient path against the mesh path
- and completed; bad input gets one-line errors and leaves nothing behind."""
import json
import math
import os
import sys

import articulate
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from articulate_cli_test import CommandLineTest

test = CommandLineTest(sys.argv[1], sys.argv[2])
work, run, check = test.work, test.run, test.check
path = lambda *p: os.path.join(work, *p)


def read(file):
    r = vtkXMLPolyDataReader()
    r.SetFileName(file)
    r.Update()
    return r.GetOutput()


def points(mesh):
    return [mesh.GetPoint(i) for i in range(mesh.GetNumberOfPoints())]


def centred_distance(a, b):
    """Mean distance between two point lists after matching their centroids."""
    n = len(a)
    ca = [sum(p[k] for p in a) / n for k in range(3)]
    cb = [sum(p[k] for p in b) / n for k in range(3)]
    return sum(math.dist([p[k] - ca[k] for k in range(3)], [q[k] - cb[k] for k in range(3)]) for p, q in zip(a, b)) / n


rc, out, err = run("heads", "-o", "heads", "--count", "16", "--seed", "500")
names = sorted(f for f in os.listdir(path("heads")) if f.endswith(".vtp")) if rc == 0 else []
check(rc == 0 and len(names) == 16 and os.path.exists(path("heads", "landmarks.json")), "heads: %r %r" % (out, err))
shapes = [json.load(open(path("heads", n.replace(".vtp", ".face-shape.json")))) for n in names]
check(len({s["jaw_length"] for s in shapes}) == 16, "the people differ: %r" % [s["jaw_length"] for s in shapes])
os.makedirs(path("mine"))
open(path("mine", "notes.txt"), "w").write("mine")
rc, out, err = run("heads", "-o", "mine", "--count", "2")
check(rc == 1 and open(path("mine", "notes.txt")).read() == "mine", "heads over a user's folder: %r" % err)

faces = [path("heads", n) for n in names]

# A session of one of them: the simulator records the person of a seed, the
# same person `heads` draws from it.
rc, out, err = run("simulate", "-o", "session", "--count", "1", "--size", "64x48", "--identity", "500")
recorded = json.load(open(path("session", "truth", "face-shape.json"))) if rc == 0 else {}
check(rc == 0 and recorded == shapes[0], "simulate --identity 500: %r against %r (%r)" % (recorded, shapes[0], err))
rc, out, err = run("simulate", "-o", "session2", "--count", "1", "--size", "64x48", "--identity", "nobody.json")
check(rc == 1 and "nobody.json: cannot open the face shape" in err and not os.path.exists(path("session2")),
      "simulate --identity nobody.json: %r" % err)
rc, out, err = run("identity-model", *faces, "-o", "im.vtp")
check(rc == 0 and "15 components of 16 heads" in out and os.path.exists(path("im.json")), "identity-model: %r %r" % (out, err))

# The viseme model: the built-in actor's articulated heads (with their landmark map).
pca = articulate.vtkIdentityModel()
for a in [(0.8, 0.5, 0, 0, 0, 0, 0, 0), (0, 0, 1, 0, 0, 0, 0, 0), (0, 0.3, 0, 1, 0, 0, 0, 0), (0, 0, 0, 0, 1, 0, 0, 0.5),
          (0.3, 0, 0, 0, 0, 1, 0, 0), (0, 0, 0, 0, 0, 0, 1, 0), (0.5, 0.8, 0.2, 0, 0, 0, 0, 1),
          articulate.vtkParametricHeadSource().GetArticulation()]:
    head = articulate.vtkParametricHeadSource()
    head.SetArticulation(a)
    head.Update()
    pca.AddInputData(head.GetOutput())
writer = articulate.vtkMorphableModelWriter()
writer.SetInputConnection(pca.GetOutputPort())
os.makedirs(path("model"))
writer.SetFileName(path("model", "model.vtp"))
check(writer.Write(), "the viseme model: %s" % writer.GetErrorMessage())
# Its coefficient table: one silent frame, the actor at rest (Eq. 8.14 with
# orthonormal components), which says where the neutral face is.
model_mesh = read(path("model", "model.vtp"))
actor = articulate.vtkParametricHeadSource()
actor.Update()
rest, mean = points(actor.GetOutput()), points(model_mesh)
components = []
k = 1
while model_mesh.GetPointData().GetArray("PC%02d" % k) is not None:
    u = model_mesh.GetPointData().GetArray("PC%02d" % k)
    components.append(sum(u.GetComponent(i, c) * (rest[i][c] - mean[i][c]) for i in range(len(rest)) for c in range(3)))
    k += 1
with open(path("model", "coefficients.tsv"), "w") as f:
    f.write("sequence\tframe\ttime\tphoneme\tis_viseme\tkept\tresidual_mm\t" +
            "\t".join("a%d" % (j + 1) for j in range(len(components))) + "\n")
    f.write("rest\t0\t0\tSIL\t0\t1\t0\t" + "\t".join("%.17g" % c for c in components) + "\n")

person = names[2]
actor_error = 0.0  # set below
rc, out, err = run("identity", "model", "--face", path("heads", person), "--in-correspondence",
                   "--identity-model", "im.vtp", "-o", "moved")
check(rc == 0 and "local-frames transfer" in out and "coefficients.tsv" in out, "identity: %r %r" % (out, err))
if rc == 0:
    neutral = points(read(path("moved", "neutral.vtp")))
    truth = points(read(path("heads", person)))
    # V_novel (Eq. 9.6) against the person's true head: the actor is 2.5 mm
    # from this person over the face, V_novel 0.28 (the actor's own face, its
    # detail above all, is not one the 16 heads' model can make exactly).
    moved_error = centred_distance(neutral, truth)
    actor_error = centred_distance(rest, truth)
    check(moved_error < 0.15 * actor_error, "neutral face %.3f mm from the person, the actor %.2f" % (moved_error, actor_error))
    for f in ("model.vtp", "model.json", "identity-coefficients.txt", "coefficients.tsv"):
        check(os.path.exists(path("moved", f)), "moved/%s missing" % f)
    # The same person as coefficients: the same face.
    rc, out, err = run("identity", "model", "--coefficients", path("moved", "identity-coefficients.txt"),
                       "--identity-model", "im.vtp", "-o", "moved2")
    check(rc == 0, "identity --coefficients: %r" % err)
    if rc == 0:
        again = points(read(path("moved2", "neutral.vtp")))
        check(max(math.dist(p, q) for p, q in zip(again, neutral)) < 0.01, "the coefficient path differs from the mesh path")

# The person as a user brings one: another mesh of the same person (a coarser
# grid: other vertices) with its own landmark map, fitted into the identity model.
coarse_person = articulate.vtkParametricHeadSource()
coarse_person.SetFaceShape("502")
coarse_person.SetPhiStep(4.0)
coarse_person.SetHeightStep(4.0)
coarse_person.Update()
wp = __import__("vtkmodules.vtkIOXML", fromlist=["vtkXMLPolyDataWriter"]).vtkXMLPolyDataWriter()
wp.SetInputData(coarse_person.GetOutput())
wp.SetFileName(path("person-coarse.vtp"))
wp.Write()
rc, out, err = run("identity", "model", "--face", "person-coarse.vtp", "--identity-model", "im.vtp", "-o", "fitted")
check(rc == 0 and "its face fitted to" in out, "identity --face (fitted): %r %r" % (out, err))
if rc == 0:
    fitted_error = centred_distance(points(read(path("fitted", "neutral.vtp"))), points(read(path("heads", names[2]))))
    # Measured 0.34 mm: the actor's fit (0.28) and the coarse mesh's.
    check(fitted_error < 0.2 * actor_error, "the fitted person's neutral face %.3f mm off (the actor %.2f)" % (fitted_error, actor_error))

# A real face (MediaPipe's canonical face mesh, in cm, where shared/ is):
# fitted into the simulated people's model, it lies far outside them.
source = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
mediapipe = os.path.join(source, "..", "shared", "data", "faces", "mediapipe-canonical", "canonical_face_model.obj")
if os.path.exists(mediapipe):
    rc, out, err = run("identity", "model", "--face", mediapipe, "--landmarks",
                       os.path.join(source, "Data", "landmarks", "mediapipe-canonical.json"), "--identity-model", "im.vtp",
                       "-o", "mediapipe")
    m = __import__("re").search(r"Mahalanobis distance ([0-9.]+) \(its face fitted to ([0-9.]+) mm RMS\)", out)
    check(rc == 0 and m and "far outside the identity model" in out and 6.0 < float(m.group(1)) and float(m.group(2)) < 5.0,
          "identity --face MediaPipe: %r %r" % (out, err))
else:
    print("skipped the MediaPipe face: %s is absent" % mediapipe)

rc, out, err = run("complete", "model", "--identity-model", "im.vtp", "-o", "complete")
check(rc == 0 and "the whole-head model in complete" in out, "complete: %r %r" % (out, err))
if rc == 0:
    completed = read(path("complete", "model.vtp"))
    check(completed.GetPointData().GetArray("FaceShare") is not None and completed.GetNumberOfPoints() == len(points(read(faces[0]))),
          "the completed head")

# Both models play an animation of the viseme model and export like any other.
os.makedirs(path("anim"))
with open(path("anim", "trajectory.tsv"), "w") as f:
    f.write("Time\ta1\ta2\n0\t0\t0\n0.04\t10\t5\n0.08\t20\t-5\n")
for folder in ("moved", "complete"):
    rc, out, err = run("export", "anim", "--model", folder, "--glb", folder + ".glb")
    check(rc == 0 and "glTF 2.0, 7 morph targets" in out and os.path.getsize(path(folder + ".glb")) > 100000,
          "export --model %s: %r %r" % (folder, out, err))

# Bad input: one line, exit 1, nothing left.
open(path("bad-coefficients.txt"), "w").write("1.0\nlots\n")
# Landmarks that all name one vertex: no orientation to place a face by.
landmarks = json.load(open(path("heads", "landmarks.json")))
for key in ("mouth_corners", "eye_left", "eye_right"):
    landmarks[key] = [0] * len(landmarks[key])
for key in ("upper_lip_center", "lower_lip_center", "nose_tip", "chin"):
    landmarks[key] = 0
json.dump(landmarks, open(path("one-point.json"), "w"))
other = articulate.vtkParametricHeadSource()
other.SetPhiStep(5.0)
other.Update()
wrong = path("coarse.vtp")
w = __import__("vtkmodules.vtkIOXML", fromlist=["vtkXMLPolyDataWriter"]).vtkXMLPolyDataWriter()
w.SetInputData(other.GetOutput())
w.SetFileName(wrong)
w.Write()
for args, expected, leftover in [
        (["identity", "model", "--identity-model", "im.vtp", "-o", "x1"], "give the novel person as --face MESH or as --coefficients", "x1"),
        (["identity", "model", "--face", faces[0], "--coefficients", "c", "--identity-model", "im.vtp", "-o", "x2"], "one of them", "x2"),
        (["identity", "model", "--face", faces[0], "--method", "magic", "--identity-model", "im.vtp", "-o", "x3"], "--method 'magic'", "x3"),
        (["identity", "model", "--face", wrong, "--in-correspondence", "--identity-model", "im.vtp", "-o", "x4"],
         "it is not in correspondence", "x4"),
        (["identity", "model", "--coefficients", "bad-coefficients.txt", "--identity-model", "im.vtp", "-o", "x5"],
         "bad-coefficients.txt: line 2: 'lots' is not a number", "x5"),
        (["identity", "model", "--face", faces[0], "--identity-model", "im.vtp", "-o", "model"], "is the input", None),
        (["identity", "model", "--face", faces[0], "--identity-model", faces[0], "-o", "x6"], "the identity model", "x6"),
        (["identity-model", faces[0], faces[1], wrong, "-o", "im2.vtp"], "not in correspondence", "im2.vtp"),
        (["identity-model", faces[0], faces[1], "-o", "im3.vtp"], "at least 3 heads", "im3.vtp"),
        (["identity-model", faces[0], faces[1], faces[2], "-o", faces[0]], "is the input", None),
        (["complete", "model", "--identity-model", "im.vtp", "--model-landmarks", "none.json", "-o", "x7"],
         "none.json: cannot open the landmark map", "x7"),
        (["identity", "model", "--face", faces[0], "--landmarks", "one-point.json", "--identity-model", "im.vtp", "-o", "x8"],
         "landmarks lie on a line", "x8"),
        (["identity", "model", "--face", faces[0], "--identity-model", "im.vtp", "--model-landmarks", "heads/landmarks.json",
          "--method", "naive", "-o", "x9", "--coefficients", "c"], "one of them", "x9"),
        (["identity", "model", "--face", faces[0], "--mapping", "magic", "--identity-model", "im.vtp", "-o", "x10"], "--mapping 'magic'", "x10")]:
    rc, out, err = run(*args)
    lines = err.strip().splitlines()
    check(rc == 1 and len(lines) == 1 and expected in err, "%s: %r %r" % (" ".join(args[:2]), rc, err))
    check(leftover is None or not os.path.exists(path(leftover)), "%s left %s behind" % (args[0], leftover))
# Surfaces that are not (all of) a surface: a head flattened onto a line (a
# broken export) is refused by name; a fin glued to one of its edges (three
# polygons on it: non-manifold) is fitted as given, and said.
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkCommonDataModel import vtkPolyData
def write_variant(name, change):
    mesh = vtkPolyData()
    mesh.DeepCopy(read(faces[0]))
    change(mesh)
    w = vtkXMLPolyDataWriter()
    w.SetInputData(mesh)
    w.SetFileName(path(name))
    w.Write()
    return path(name)
def flatten(mesh):
    points = mesh.GetPoints()
    for i in range(points.GetNumberOfPoints()):
        x = points.GetPoint(i)
        points.SetPoint(i, x[0], 0.0, 0.0)
def add_fin(mesh):
    cell, other = vtkIdList(), vtkIdList()
    mesh.GetCellPoints(mesh.GetNumberOfCells() // 2, cell)
    mesh.GetCellPoints(mesh.GetNumberOfCells() // 3, other)
    for tip in (other.GetId(0), other.GetId(1)):  # two fins on one edge: four polygons share it
        mesh.GetPolys().InsertNextCell(3, [cell.GetId(0), cell.GetId(1), tip])
    mesh.GetCellData().Initialize()  # no cell array of the old length
flat = write_variant("flat.vtp", flatten)
rc, out, err = run("identity", "model", "--face", flat, "--landmarks", "heads/landmarks.json", "--identity-model", "im.vtp",
                   "-o", "flat-out")
check(rc == 1 and "flat.vtp: a degenerate surface (" in err and len(err.strip().splitlines()) == 1 and not os.path.exists(path("flat-out")),
      "a flattened face: %r" % err)
fin = write_variant("fin.vtp", add_fin)
rc, out, err = run("identity", "model", "--face", fin, "--landmarks", "heads/landmarks.json", "--identity-model", "im.vtp",
                   "-o", "fin-out")
check(rc == 0 and "fin.vtp: 1 edges are shared by more than two polygons (non-manifold)" in out and os.path.exists(path("fin-out", "model.vtp")),
      "a face with a fin: %r %r" % (out, err))
rc, out, err = run("identity", "model", "--face", faces[0], "--landmarks", "heads/landmarks.json", "--identity-model", "im.vtp",
                   "-o", "plain-out")
check(rc == 0 and "non-manifold" not in out and "no area" not in out, "the simulated head itself is a clean surface: %r %r" % (out, err))

# Heads without a landmark map (a PLY keeps none) and no --landmarks.
from vtkmodules.vtkIOPLY import vtkPLYWriter
plys = []
for i, face in enumerate(faces[:3]):
    pw = vtkPLYWriter()
    pw.SetInputData(read(face))
    pw.SetFileName(path("head%d.ply" % i))
    pw.Write()
    plys.append(path("head%d.ply" % i))
rc, out, err = run("identity-model", *plys, "-o", "im-ply.vtp")
check(rc == 1 and "head 1 has no landmark map" in err and len(err.strip().splitlines()) == 1 and not os.path.exists(path("im-ply.vtp")),
      "identity-model of PLY heads without landmarks: %r" % err)
rc, out, err = run("identity-model", *plys, "--landmarks", path("heads", "landmarks.json"), "-o", "im-ply.vtp")
check(rc == 0, "identity-model of PLY heads with --landmarks: %r" % err)
check(not [f for f in os.listdir(work) if f.startswith(".")], "hidden leftovers: %r" % os.listdir(work))

test.finish("identity commands: heads, identity model, transfer and completion checked")
