"""The Simulation classes from Python: the corpus sentences, coarticulation
on a segment table, the head, a scan frame, and a tiny session on disk."""
import json
import os
import shutil
import sys

import articulate

out = os.path.join(os.environ.get("ARTICULATE_TEST_OUTPUT_DIR", "."), "python-session")
failures = []

if articulate.vtkCorpusSentences.GetNumberOfSentences("all") != 116:
    failures.append("corpus size")

# Coarticulation of a reader's table: P closes the lips.
segments = os.path.join(os.path.dirname(out), "python-segments.tsv")
with open(segments, "w") as f:
    f.write("0\t0.2\tSIL\n0.2\t0.29\tAA\n0.29\t0.35\tP\n0.35\t0.44\tAA\n0.44\t0.64\tSIL\n")
reader = articulate.vtkPhonemeSegmentReader()
reader.SetFileName(segments)
filt = articulate.vtkCoarticulationFilter()
filt.SetInputConnection(reader.GetOutputPort())
filt.Update()
table = filt.GetOutput()
row = int(round(0.32 * 200))  # the middle of P at 200 Hz
if not table.GetValueByName(row, "lip_open").ToDouble() < 0.05:
    failures.append("P lip_open %f" % table.GetValueByName(row, "lip_open").ToDouble())

head = articulate.vtkParametricHeadSource()
scanner = articulate.vtkVirtualScanFrameSource()
scanner.SetInputConnection(head.GetOutputPort())
scanner.SetImageSize(64, 48)
scanner.Update()
if scanner.GetOutput().GetPointData().GetArray("TrueCoordinates") is None:
    failures.append("no truth in the scan frame")

shutil.rmtree(out, ignore_errors=True)
session = articulate.vtkSessionSimulator()
session.SetOutputDirectory(out)
session.SetImageSize(64, 48)
session.AddSentence("hello", "Hello there.")
if not session.Write():
    failures.append(session.GetErrorMessage())
else:
    corpus = json.load(open(os.path.join(out, "corpus.json")))
    if corpus["sequences"][0]["id"] != "hello" or not os.path.exists(os.path.join(out, "sequences", "hello", "scans.pvd")):
        failures.append("session layout")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("simulation from Python: %d coarticulation rows" % table.GetNumberOfRows())
