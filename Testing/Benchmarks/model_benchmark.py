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
points, codes = cc.vtkPoints(), []
coords = scan.GetOutput().GetPointData().GetArray("TrueCoordinates")
regions = scan.GetOutput().GetPointData().GetArray("TrueRegion")
for k in range(coords.GetNumberOfTuples()):
    if regions.GetTuple1(k) != 255:
        points.InsertNextPoint(coords.GetTuple3(k))
        codes.append(int(regions.GetTuple1(k)))
cloud = dm.vtkPolyData()
cloud.SetPoints(points)
locator = dm.vtkStaticPointLocator()
locator.SetDataSet(cloud)
locator.BuildLocator()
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
    results[region] = dict(frames=frames, eye_share=eye_share(m), held_out_rms=projection.GetMeanResidual(),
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
          "%.2f %%, held-out reconstruction RMS over the region %.3f mm (50 components), cumulative variance %s"
          % (region, r["region_vertices"], r["eye_vertices_in_region"], r["frames"], 100 * r["eye_share"],
             r["held_out_rms"], r["cumulative"]))
