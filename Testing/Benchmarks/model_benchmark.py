"""The Model benchmark's corpus part: a simulated session registered and
labelled by the command line, then from Python (the classes `articulate
model` runs) the weighted PCA over the mouth and plain PCA over the face,
trained on all sequences but the last two:
 - blink robustness: the share of the first 10 components' energy in the
   eye region (the simulator's truth: each vertex of the reference frame
   takes the true face region of the nearest pixel of the reference scan);
 - accuracy: the reconstruction RMS over the mouth region of the held-out
   sequences' registered frames, with 50 components; the variance curve.
Usage: model_benchmark.py ARTICULATE WORK [SENTENCES] [SIZE] [MAP]"""
import os
import subprocess
import sys

import articulate
import vtkmodules.vtkCommonCore as cc
import vtkmodules.vtkCommonDataModel as dm
import vtkmodules.vtkIOXML as ioxml

exe, work = sys.argv[1], sys.argv[2]
count = sys.argv[3] if len(sys.argv) > 3 else "8"
size = sys.argv[4] if len(sys.argv) > 4 else "320x240"
map_size = sys.argv[5] if len(sys.argv) > 5 else "96x96"
corpus = os.path.join(work, "model-corpus")
if not os.path.exists(os.path.join(corpus, "model-ready")):
    subprocess.run(["rm", "-rf", corpus], check=True)
    for args in (["simulate", "-o", corpus, "--sentences", "all", "--count", count, "--size", size],
                 ["preprocess", corpus], ["register", corpus, "--map", map_size], ["label", corpus]):
        subprocess.run([exe, *args], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    open(os.path.join(corpus, "model-ready"), "w").close()

import json
registration = json.load(open(os.path.join(corpus, "registered", "registration.json")))
reference = registration["reference"]["sequence"]
# Sequences whose every frame the registration flagged (closed eyes) hold nothing to learn.
usable = [s["id"] for s in registration["sequences"] if len(s["flagged"]) < s["frames"]]
left_out = [s["id"] for s in registration["sequences"] if s["id"] not in usable]
ids = [reference] + [i for i in usable if i != reference]
train, held = ids[:-2], ids[-2:]


# Python must hold the readers: a connection to a reader it has dropped dangles.
kept = []


def reader(i):
    r = articulate.vtkRegisteredMeshReader()
    r.SetFileName(os.path.join(corpus, "registered", i, "frames.pvd"))
    kept.append(r)
    return r


def labels(i):
    r = articulate.vtkFrameLabelsReader()
    r.SetFileName(os.path.join(corpus, "sequences", i, "labels.tsv"))
    kept.append(r)
    return r


def model(region, components):
    pca = articulate.vtkWeightedPCA()
    for i in train:
        pca.AddInputConnection(reader(i).GetOutputPort())
        pca.AddLabelsConnection(labels(i).GetOutputPort())
    pca.SetNumberOfComponents(components)
    if region == "face":
        pca.SetRegionToFace()
    pca.Update()
    if pca.GetErrorMessage():
        sys.exit(pca.GetErrorMessage())
    out = dm.vtkPolyData()
    out.DeepCopy(pca.GetOutput())
    return out, pca.GetNumberOfTrainingFrames()


# The truth of each vertex's face region.
frame0 = ioxml.vtkXMLPolyDataReader()
frame0.SetFileName(os.path.join(corpus, "registered", reference, "frames", "frame_00000.vtp"))
frame0.Update()
scan = ioxml.vtkXMLImageDataReader()
scan.SetFileName(os.path.join(corpus, "sequences", reference, "scans", "frame_00000.vti"))
scan.Update()
def point_locator(positions):
    """A locator over points (x, y, z) and the points it finds them in."""
    points = cc.vtkPoints()
    for p in positions:
        points.InsertNextPoint(p)
    cloud = dm.vtkPolyData()
    cloud.SetPoints(points)
    locator = dm.vtkStaticPointLocator()
    locator.SetDataSet(cloud)
    locator.BuildLocator()
    return locator, points, cloud


coords = scan.GetOutput().GetPointData().GetArray("TrueCoordinates")
regions = scan.GetOutput().GetPointData().GetArray("TrueRegion")
seen = [k for k in range(coords.GetNumberOfTuples()) if regions.GetTuple1(k) != 255]
codes = [int(regions.GetTuple1(k)) for k in seen]
locator, _, _cloud = point_locator(coords.GetTuple3(k) for k in seen)
vertex_code = [codes[locator.FindClosestPoint(frame0.GetOutput().GetPoint(v))]
               for v in range(frame0.GetOutput().GetNumberOfPoints())]
eyes = [v for v, c in enumerate(vertex_code) if c == 4]


def eye_share(m, first=10):
    share = 0.0
    for k in range(first):
        a = m.GetPointData().GetArray("PC%02d" % (k + 1))
        total = inside = 0.0
        for v in range(a.GetNumberOfTuples()):
            e = sum(x * x for x in a.GetTuple3(v))
            total += e
            inside += e if vertex_code[v] == 4 else 0.0
        share += inside / total
    return share / first


# The truth of the held-out frames (scan-level corpora keep it in every scan
# frame): each reference vertex's rest position (TrueCorrespondence of the
# nearest reference pixel), found again in frame f (the pixel of nearest rest
# position, within 1.5 mm), its camera position there (TrueCoordinates) moved
# into the reference frame's pose (truth/<id>/pose.tsv: head to camera).
def pose_table(i):
    rows = [l.split("\t") for l in open(os.path.join(corpus, "truth", i, "pose.tsv")).read().splitlines()[1:]]
    return [[float(x) for x in r[2:]] for r in rows]


def apply(p, x):
    return [p[4 * r] * x[0] + p[4 * r + 1] * x[1] + p[4 * r + 2] * x[2] + p[4 * r + 3] for r in range(3)]


def unapply(p, x):
    d = [x[r] - p[4 * r + 3] for r in range(3)]
    return [p[c] * d[0] + p[4 + c] * d[1] + p[8 + c] * d[2] for c in range(3)]


rest_of_pixel = scan.GetOutput().GetPointData().GetArray("TrueCorrespondence")
valid_ref = scan.GetOutput().GetPointData().GetArray("Valid")
coords_ref = scan.GetOutput().GetPointData().GetArray("Coordinates")
ref_pixels = [k for k in range(coords_ref.GetNumberOfTuples()) if valid_ref.GetTuple1(k) and regions.GetTuple1(k) != 255]
ref_rest = [rest_of_pixel.GetTuple3(k) for k in ref_pixels]
ref_locator, _, _ref_cloud = point_locator(coords_ref.GetTuple3(k) for k in ref_pixels)
vertex_rest = [ref_rest[ref_locator.FindClosestPoint(frame0.GetOutput().GetPoint(v))]
               for v in range(frame0.GetOutput().GetNumberOfPoints())]
reference_pose = pose_table(reference)[registration["reference"]["frame"]]


def truth_errors(meshes, vertices):
    """RMS (mm) over the given vertices between each (sequence, frame, mesh)
    and the truth, and the share of vertex-frames the truth saw."""
    squares, count, missed = 0.0, 0, 0
    for i, f, mesh in meshes:
        truth_scan = ioxml.vtkXMLImageDataReader()
        truth_scan.SetFileName(os.path.join(corpus, "sequences", i, "scans", "frame_%05d.vti" % f))
        truth_scan.Update()
        data = truth_scan.GetOutput().GetPointData()
        rest, where, seen = data.GetArray("TrueCorrespondence"), data.GetArray("TrueCoordinates"), data.GetArray("TrueRegion")
        pixels = [k for k in range(rest.GetNumberOfTuples()) if seen.GetTuple1(k) != 255]
        positions = [where.GetTuple3(k) for k in pixels]
        locator, points, cloud = point_locator(rest.GetTuple3(k) for k in pixels)
        pose = pose_table(i)[f]
        for v in vertices:
            k = locator.FindClosestPoint(vertex_rest[v])
            r = points.GetPoint(k)
            if sum((a - b) ** 2 for a, b in zip(r, vertex_rest[v])) > 1.5 ** 2:
                missed += 1
                continue
            true_position = apply(reference_pose, unapply(pose, positions[k]))
            squares += sum((a - b) ** 2 for a, b in zip(mesh.GetPoint(v), true_position))
            count += 1
    return (squares / max(1, count)) ** 0.5, count / max(1, count + missed)


results = {}
for region in ("mouth", "face"):
    m, frames = model(region, 50)
    projection = articulate.vtkModelProjection()
    projection.SetInputData(0, m)
    for i in held:
        projection.AddSequenceConnection(reader(i).GetOutputPort())
    projection.Update()
    weights = m.GetPointData().GetArray("Region")
    region_vertices = sum(1 for v in range(weights.GetNumberOfTuples()) if weights.GetTuple1(v) > 0)
    cumulative = json.loads("[]")
    var = m.GetFieldData().GetArray("Variances")
    total = m.GetFieldData().GetArray("TotalVariance").GetValue(0)
    run = 0.0
    for k in range(var.GetNumberOfTuples()):
        run += var.GetValue(k)
        cumulative.append(run / total)
    # Held-out frames reconstructed (Eq. 8.15) and against the truth, every
    # 4th frame; the registered frames themselves against the truth too.
    mouth_vertices = [v for v in range(weights.GetNumberOfTuples()) if weights.GetTuple1(v) > 0] if region == "mouth" \
        else results["mouth"]["vertices_list"]
    table = projection.GetOutput()
    reconstructed, registered = [], []
    for i in held:
        faces = articulate.vtkModelReconstruction()
        faces.SetInputData(0, m)
        faces.SetInputData(1, table)
        faces.SetSequenceId(i)
        r = reader(i)
        r.UpdateInformation()
        for t in range(0, r.GetNumberOfFrames(), 4):
            faces.UpdateTimeStep(r.GetFrameTime(t))
            face = dm.vtkPolyData()
            face.DeepCopy(faces.GetOutput())
            reconstructed.append((i, r.GetFrameIndex(t), face))
            r.UpdateTimeStep(r.GetFrameTime(t))
            mesh = dm.vtkPolyData()
            mesh.DeepCopy(r.GetOutput())
            registered.append((i, r.GetFrameIndex(t), mesh))
    truth_rms, truth_seen = truth_errors(reconstructed, mouth_vertices)
    registered_rms, _ = truth_errors(registered, mouth_vertices)
    results[region] = dict(frames=frames, eye_share=eye_share(m), held_out_rms=projection.GetMeanResidual(),
                           truth_rms=truth_rms, truth_seen=truth_seen, registered_truth_rms=registered_rms,
                           vertices_list=mouth_vertices,
                           region_vertices=region_vertices, vertices=weights.GetNumberOfTuples(),
                           eye_vertices_in_region=sum(1 for v in eyes if weights.GetTuple1(v) > 0),
                           cumulative={k: round(cumulative[k - 1], 4) for k in (1, 5, 10, 20, 50)})
flagged = sum(len(s["flagged"]) for s in registration["sequences"])
frames_all = sum(s["frames"] for s in registration["sequences"])
print("corpus: %d sequences (%s, maps %s; %d of %d frames flagged by the registration, %s left out as wholly flagged), "
      "trained on %d, held out %s; %d vertices, %d of them eyes by the truth"
      % (len(registration["sequences"]), size, map_size, flagged, frames_all, ", ".join(left_out) or "none", len(train),
         ", ".join(held), len(vertex_code), len(eyes)))
for region, r in results.items():
    print("%-5s region %4d vertices (%d eye vertices in it), %d training frames: eye share of the first 10 components "
          "%.2f %%, held-out reconstruction RMS over the region %.3f mm against the registered frames, %.3f mm against the "
          "true meshes over the mouth region (the registered frames themselves: %.3f mm; %.0f %% of vertex-frames seen by "
          "the truth), 50 components, cumulative variance %s"
          % (region, r["region_vertices"], r["eye_vertices_in_region"], r["frames"], 100 * r["eye_share"],
             r["held_out_rms"], r["truth_rms"], r["registered_truth_rms"], 100 * r["truth_seen"], r["cumulative"]))
