"""`articulate register` on a small simulated corpus: every sequence becomes
registered meshes on the reference grid (the same vertices in every frame of
every sequence), a summary names the reference and the flagged frames (the
eyes closed: against the simulator's eyelids), the
MPI run on 2 ranks writes the same files as the single process, and bad
options get one-line errors."""
import filecmp
import json
import os
import re
import shutil
import subprocess
import sys

from articulate_cli_test import CommandLineTest

test = CommandLineTest(sys.argv[1], sys.argv[2])
work, run, check = test.work, test.run, test.check

rc, out, err = run("simulate", "-o", "corpus", "--sentences", "short", "--count", "2", "--size", "320x240")
check(rc == 0, "simulate: %r" % err)
shutil.copytree(os.path.join(work, "corpus"), os.path.join(work, "corpus-mpi"))

rc, out, err = run("register", "corpus", "--map", "96x96")
check(rc == 0 and "2 sequences to registered/<id>/frames.pvd" in out, "register: %r %r" % (out, err))
summary = json.load(open(os.path.join(work, "corpus", "registered", "registration.json"))) if rc == 0 else {}
sequences = summary.get("sequences", [])
check(summary.get("reference") == {"sequence": "short-01", "frame": 0} and [s["id"] for s in sequences] == ["short-01", "short-02"],
      "registration.json: %r" % summary)
vertices = set()
for s in sequences:
    folder = os.path.join(work, "corpus", "registered", s["id"])
    scans = open(os.path.join(work, "corpus", "sequences", s["id"], "scans.pvd")).read().count("<DataSet")
    pvd = open(os.path.join(folder, "frames.pvd")).read()
    check(s["frames"] == scans == pvd.count("<DataSet"), "%s: %d frames registered of %d" % (s["id"], s["frames"], scans))
    check(os.path.exists(os.path.join(folder, "markers.tsv")), "%s: no markers.tsv" % s["id"])
    for name in sorted(f for f in os.listdir(os.path.join(folder, "frames")) if f.endswith(".vtp"))[::20]:
        head = open(os.path.join(folder, "frames", name), "rb").read(2000).decode("latin-1")
        m = re.search(r'NumberOfPoints="(\d+)"', head)
        vertices.add(int(m.group(1)) if m else -1)
    check(s["mean_valid_fraction"] > 0.8, "%s: %r" % (s["id"], s))
check(len(vertices) == 1 and min(vertices) > 1000, "every registered frame has the same vertices: %r" % vertices)
common = summary.get("common_mask_vertices", -1)
check(os.path.exists(os.path.join(work, "corpus", "registered", "common_mask.vti")) and 0.5 * min(vertices) < common <= min(vertices),
      "the common mask: %r of %r vertices" % (common, vertices))
# Closed eyes break the mapping (thesis Fig. 8.5): the frames whose lids are
# down are flagged, and few others.
for s in sequences:
    lines = open(os.path.join(work, "corpus", "truth", s["id"], "eyelids.tsv")).read().splitlines()[1:]
    closure = {int(l.split("\t")[0]): float(l.split("\t")[2]) for l in lines}
    eyes = {f["frame"] for f in s["flagged"] if "eyes look closed" in f["reason"]}
    shut = {f for f, c in closure.items() if c >= 0.95}
    closing = {f for f, c in closure.items() if c > 0.5}
    check(shut <= eyes and len(eyes) <= len(closing) + 3,
          "%s: eyes flagged %r, lids shut %r, closing %r" % (s["id"], sorted(eyes), sorted(shut), sorted(closing)))
    # The decision explained: the measured share of the irises covered, per
    # frame, against the threshold; above it exactly where flagged.
    coverage, threshold = s["eye_coverage"], s["closed_eye_threshold"]
    check(len(coverage) == s["frames"] and threshold == 0.35, "%s: eye_coverage %d for %d frames, threshold %r"
          % (s["id"], len(coverage), s["frames"], threshold))
    check(all((c is not None and c > threshold) == (f in eyes) for f, c in enumerate(coverage)),
          "%s: flags and coverage disagree" % s["id"])
    opened = sorted(c for f, c in enumerate(coverage) if c is not None and closure.get(f, 0.0) == 0.0)
    check(all(coverage[f] > opened[len(opened) // 2] + 0.2 for f in shut),
          "%s: shut frames' coverage %r, open frames' median %r" % (s["id"], [coverage[f] for f in shut], opened[len(opened) // 2]))
check(not [f for f in os.listdir(os.path.join(work, "corpus", "registered")) if f.endswith(".partial") or f.startswith(".")],
      "leftovers in registered/")

# The same chain built from the module classes in Python, connected by
# ports (no file between two filters): the reference sequence's registered
# meshes are the command's, byte for byte.
sys.path.insert(0, os.path.join(os.path.dirname(sys.argv[1]), "..", "lib", "python3", "dist-packages"))
import articulate  # noqa: E402

scans = articulate.vtkScanSequenceReader()
scans.SetFileName(os.path.join(work, "corpus", "sequences", "short-01", "scans.pvd"))
tracker = articulate.vtkMarkerTracker()
tracker.SetInputConnection(scans.GetOutputPort())
tracker.Update()
markers = tracker.GetOutput()
reference_map = articulate.vtkAlignedCylindricalMap()  # f_ref around its fitted axis
reference_map.SetInputConnection(scans.GetOutputPort())
reference_map.SetMarkersData(markers)
reference_map.SetReferenceMarkersData(markers)
reference_map.SetMapSize(96, 96)
reference_map.UpdateTimeStep(scans.GetFrameTime(0))
import vtkmodules.vtkCommonDataModel as dm  # noqa: E402
f_ref = dm.vtkImageData()
f_ref.DeepCopy(reference_map.GetOutput())
maps = articulate.vtkAlignedCylindricalMap()
maps.SetInputConnection(scans.GetOutputPort())
maps.SetMarkersData(markers)
maps.SetReferenceMarkersData(markers)
maps.SetMapSize(96, 96)
maps.AutomaticAxisOff()
maps.SetAxisOrigin([f_ref.GetFieldData().GetArray("AxisOrigin").GetValue(i) for i in range(3)])
maps.SetHeightRange([f_ref.GetFieldData().GetArray("HeightRange").GetValue(i) for i in range(2)])
flow = articulate.vtkMultistageFlow()
flow.SetInputConnection(maps.GetOutputPort())
resample = articulate.vtkCorrespondenceResampler()
resample.SetInputConnection(0, maps.GetOutputPort())
resample.SetInputConnection(1, flow.GetOutputPort())
resample.SetInputData(2, f_ref)
quality = articulate.vtkRegistrationQuality()
quality.SetInputConnection(resample.GetOutputPort())
quality.SetReferenceMapData(f_ref)
quality.SetFrameMapConnection(maps.GetOutputPort())
quality.SetFlowConnection(flow.GetOutputPort())
writer = articulate.vtkMeshSequenceWriter()
writer.SetInputConnection(quality.GetOutputPort())
writer.SetDirectory(os.path.join(work, "python-short-01"))
check(writer.Write(), "the Python chain: %s" % writer.GetErrorMessage())
ours = os.path.join(work, "python-short-01", "frames")
theirs = os.path.join(work, "corpus", "registered", "short-01", "frames")
names = sorted(f for f in os.listdir(theirs) if f.endswith(".vtp"))
match, mismatch, errors = filecmp.cmpfiles(ours, theirs, names, shallow=False)
check(len(names) > 50 and len(match) == len(names), "Python against the command: %d of %d frames identical (%r)" %
      (len(match), len(names), (mismatch + errors)[:3]))
command_flags = {f["frame"]: f["reason"] for f in sequences[0]["flagged"]} if sequences else {}
python_flags = {quality.GetFlaggedFrame(i): quality.GetFlagReason(i) for i in range(quality.GetNumberOfFlaggedFrames())}
check(python_flags == command_flags and abs(quality.GetMeanValidFraction() - sequences[0]["mean_valid_fraction"]) < 1e-9,
      "flags: Python %r, the command %r" % (sorted(python_flags), sorted(command_flags)))

# The same registration with the sequences over 2 MPI ranks.
mpirun = shutil.which("mpirun")
if mpirun:
    p = subprocess.run([mpirun, "--allow-run-as-root", "--oversubscribe", "-np", "2", sys.argv[1], "register", "corpus-mpi",
                        "--map", "96x96", "--mpi"], capture_output=True, text=True, cwd=work)
    check(p.returncode == 0 and "on 2 ranks" in p.stdout, "mpirun: %r %r" % (p.stdout, p.stderr[-2000:]))
    a, b = os.path.join(work, "corpus", "registered"), os.path.join(work, "corpus-mpi", "registered")
    files = [os.path.relpath(os.path.join(d, f), a) for d, _, fs in os.walk(a) for f in fs]
    match, mismatch, errors = filecmp.cmpfiles(a, b, files, shallow=False)
    check(len(files) > 200 and not mismatch and not errors, "MPI output differs: %r %r of %d" % (mismatch[:5], errors[:5], len(files)))
else:
    print("mpirun not found: the MPI run is not checked")

# Cropped to the corpus's common mask before the flows: the registered
# meshes have only the cells every frame covers, fewer than without.
shutil.copytree(os.path.join(work, "corpus"), os.path.join(work, "corpus-crop"), ignore=shutil.ignore_patterns("registered"))
rc, out, err = run("register", "corpus-crop", "--map", "96x96", "--crop")
head = open(os.path.join(work, "corpus-crop", "registered", "short-02", "frames", "frame_00010.vtp"), "rb").read(2000).decode("latin-1") if rc == 0 else ""
m = re.search(r'NumberOfPoints="(\d+)"', head)
cropped = int(m.group(1)) if m else -1
check(rc == 0 and 0.5 * min(vertices) < cropped < min(vertices), "--crop: %d vertices against %r" % (cropped, vertices))

# One run at a time writes into a corpus: while another holds its lock, a
# second register is refused at once and touches nothing; then it runs.
import fcntl  # noqa: E402
summary_file = os.path.join(work, "corpus", "registered", "registration.json")
before = os.stat(summary_file).st_mtime_ns
with open(os.path.join(work, "corpus", ".articulate-lock"), "a+") as held:
    fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)
    held.truncate(0)
    held.write("another articulate register (process 1, since a minute ago)\n")
    held.flush()
    rc, out, err = run("register", "corpus", "--map", "96x96")
    check(rc == 1 and "is writing into it; wait for it to end" in err and "another articulate register (process 1" in err
          and os.stat(summary_file).st_mtime_ns == before, "register beside another run: %r" % err[-300:])
    rc, out, err = run("label", "corpus")
    check(rc == 1 and "is writing into it" in err, "label beside another run: %r" % err[-300:])
    manifest_before = open(os.path.join(work, "corpus", "corpus.json")).read()
    rc, out, err = run("simulate", "-o", "corpus", "--count", "1", "--size", "160x120")
    check(rc == 1 and "is writing into it" in err and open(os.path.join(work, "corpus", "corpus.json")).read() == manifest_before,
          "simulate into a corpus another run writes: %r" % err[-300:])
    fcntl.flock(held, fcntl.LOCK_UN)

rc, out, err = run("register", "corpus", "--mode", "sideways")
check(rc == 1 and "--mode 'sideways' is not multistage, literal, absolute or relative" in err, "bad mode: %r" % err)
rc, out, err = run("register", "corpus", "--reference", "nobody:0")
check(rc == 1 and "no sequence 'nobody'" in err, "bad reference: %r" % err)
rc, out, err = run("register", "corpus", "--reference", "short-01:9999")
check(rc == 1 and "short-01 has no frame 9999" in err, "bad reference frame: %r" % err)
rc, out, err = run("register", "nowhere")
check(rc == 1 and "nowhere: not a corpus" in err, "not a corpus: %r" % err)

test.finish("register checks passed")
