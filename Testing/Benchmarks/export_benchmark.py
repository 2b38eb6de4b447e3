"""Export: each output of `articulate export` timed on the demo's synthesis and
on a registered sequence; the .glb against VTK's own glTF exporter (size and
time, the model's mean face alone, as both can write it); the blendshape
curves against the simulator's articulation (the true head, and the
registered sequences of the demo corpus). Usage:
  export_benchmark.py BUILD WORK     (under xvfb-run: the video and VTK's exporter render)"""
import csv
import math
import os
import subprocess
import sys
import time

build, work = sys.argv[1], sys.argv[2]
articulate_bin = os.path.join(build, "bin", "articulate")
sys.path.insert(0, os.path.join(build, "lib", "python3", "dist-packages"))
import articulate  # noqa: E402
from vtkmodules.vtkIOExport import vtkGLTFExporter  # noqa: E402
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderWindow, vtkRenderer  # noqa: E402
import vtkmodules.vtkRenderingOpenGL2  # noqa: E402,F401

corpus = os.path.join(work, "export-demo")
if not os.path.exists(os.path.join(corpus, "synthesis", "trajectory.tsv")):
    subprocess.run([articulate_bin, "demo", "--out", corpus], check=True, capture_output=True)


def timed(*args, repeat=3):
    best = 1e300
    for _ in range(repeat):
        start = time.perf_counter()
        subprocess.run([articulate_bin, *args], check=True, capture_output=True)
        best = min(best, time.perf_counter() - start)
    return best


synthesis = os.path.join(corpus, "synthesis")
out = os.path.join(work, "export-out")
os.makedirs(out, exist_ok=True)
frames = sum(1 for _ in open(os.path.join(synthesis, "trajectory.tsv"))) - 1
print("%-44s %10s %12s" % ("articulate export (best of 3, 2 cores)", "seconds", "size"))
for option, name in (("--glb", "a.glb"), ("--cues", "a.json"), ("--curves", "a.csv"), ("--html", "a.html"), ("--video", "a.mp4")):
    seconds = timed("export", synthesis, option, os.path.join(out, name))
    print("%-44s %10.3f %10.1f kB" % ("synthesis (%d samples, 1.54 s) %s" % (frames, option), seconds,
                                       os.path.getsize(os.path.join(out, name)) / 1024))

# The mean face alone: ours (morph targets included) against VTK's vtkGLTFExporter (the static mesh).
model = articulate.vtkMorphableModelReader()
model.SetFileName(os.path.join(corpus, "model", "model.vtp"))
model.Update()
ours = os.path.join(out, "model-ours.glb")
start = time.perf_counter()
writer = articulate.vtkGLTFAnimationWriter()
writer.SetModelConnection(model.GetOutputPort())
writer.SetFileName(ours)
writer.Write()
ours_seconds = time.perf_counter() - start
mapper = vtkPolyDataMapper()
mapper.SetInputConnection(model.GetOutputPort())
actor = vtkActor()
actor.SetMapper(mapper)
renderer = vtkRenderer()
renderer.AddActor(actor)
window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.AddRenderer(renderer)
peer = os.path.join(out, "model-vtk.gltf")
start = time.perf_counter()
exporter = vtkGLTFExporter()
exporter.SetRenderWindow(window)
exporter.SetFileName(peer)
exporter.InlineDataOn()
exporter.Write()
peer_seconds = time.perf_counter() - start
print()
print("the model's mean face as glTF (%d vertices, %d components)" % (model.GetOutput().GetNumberOfPoints(),
                                                                     writer.GetNumberOfTargets()))
print("  ours, vtkGLTFAnimationWriter (.glb, with the %d morph targets): %.1f ms, %.1f kB" % (
    writer.GetNumberOfTargets(), 1e3 * ours_seconds, os.path.getsize(ours) / 1024))
print("  VTK's vtkGLTFExporter (.gltf, base64 inline, the static mesh only): %.1f ms, %.1f kB" % (
    1e3 * peer_seconds, os.path.getsize(peer) / 1024))


def correlation(a, b):
    n = len(a)
    ma, mb = sum(a) / n, sum(b) / n
    sab = sum((x - ma) * (y - mb) for x, y in zip(a, b))
    saa = sum((x - ma) ** 2 for x in a)
    sbb = sum((y - mb) ** 2 for y in b)
    return sab / math.sqrt(saa * sbb) if saa > 0 and sbb > 0 else float("nan")


print()
print("blendshape curves against the simulator's articulation (correlation over a sentence; goal >= 0.9)")
head = subprocess.run([os.path.join(build, "bin", "ArticulateExportCxxTests"), "TestBlendshapeCurves"],
                      capture_output=True, text=True).stdout.strip()
print("  the true head (no scanner, no registration):", head.replace("correlation over the sentence: ", ""))
coefficients = [l.split("\t") for l in open(os.path.join(corpus, "model", "coefficients.tsv")).read().splitlines()[1:]]
for sequence in sorted({r[0] for r in coefficients}):
    curves_file = os.path.join(out, sequence + ".csv")
    subprocess.run([articulate_bin, "export", os.path.join(corpus, "registered", sequence), "--curves", curves_file],
                   check=True, capture_output=True)
    t0 = min(float(r[2]) for r in coefficients if r[0] == sequence)
    truth = [l.split("\t") for l in open(os.path.join(corpus, "truth", sequence, "articulation.tsv")).read().splitlines()]
    columns, truth = truth[0], truth[1:]
    rows = list(csv.reader(open(curves_file)))
    header, rows = rows[0], rows[1:]
    pairs = {"JawOpen/jaw_open": ([], []), "MouthPucker+MouthFunnel/lip_round": ([], []),
             "MouthStretch/lip_spread": ([], [])}
    for i, r in enumerate(rows):
        frame = round((i / 25 + t0) * 40)
        if frame >= len(truth):
            continue
        value = lambda name: float(r[header.index(name)])
        param = lambda name: float(truth[frame][columns.index(name)])
        pairs["JawOpen/jaw_open"][0].append(value("JawOpen"))
        pairs["JawOpen/jaw_open"][1].append(param("jaw_open"))
        pairs["MouthPucker+MouthFunnel/lip_round"][0].append(value("MouthPucker") + value("MouthFunnel"))
        pairs["MouthPucker+MouthFunnel/lip_round"][1].append(param("lip_round"))
        pairs["MouthStretch/lip_spread"][0].append(0.5 * (value("MouthStretchLeft") + value("MouthStretchRight")))
        pairs["MouthStretch/lip_spread"][1].append(param("lip_spread"))
    print("  registered %s (demo corpus, 64x64 maps of 160x120 scans): %s" % (
        sequence, ", ".join("%s %.3f" % (k, correlation(*v)) for k, v in pairs.items())))
