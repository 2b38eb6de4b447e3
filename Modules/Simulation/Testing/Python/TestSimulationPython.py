"""The Simulation classes from Python: the corpus sentences, coarticulation
on a segment table, the head, a scan frame, a tiny session on disk, and its
scans against its truth (vtkScanAccuracy: within the scanner's noise, the
whole corpus pooled, a strict gross-error bound counting more, a missing
file refused by name); the session labelled and its labels against the
truth (vtkLabelingAccuracy: the beeps and boundaries found, then the
phonemes shifted by 60 ms found wrong)."""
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
    # The scans against the simulator's truth (the scan level keeps both in each frame).
    scans = os.path.join(out, "sequences", "hello", "scans.pvd")
    accuracy = articulate.vtkScanAccuracy()
    accuracy.SetScanFileName(scans)
    accuracy.SetTruthFileName(scans)
    if not (accuracy.Run() and accuracy.GetRMS() < 1.5 and accuracy.GetGrossShare() < 0.05 and accuracy.GetCoverage() > 0.5
            and accuracy.GetNumberOfFrames() == corpus["sequences"][0]["frames"]):
        failures.append("the scans against their truth: %.3f mm, %.2f %% gross, %.0f %% covered, %d frames %s" % (
            accuracy.GetRMS(), 100 * accuracy.GetGrossShare(), 100 * accuracy.GetCoverage(), accuracy.GetNumberOfFrames(),
            accuracy.GetErrorMessage()))
    pooled = articulate.vtkScanAccuracy()
    pooled.SetCorpus(out)
    if not (pooled.Run() and pooled.GetNumberOfFrames() == accuracy.GetNumberOfFrames()
            and abs(pooled.GetRMS() - accuracy.GetRMS()) < 1e-9):
        failures.append("the corpus of one sequence pooled: %.3f against %.3f mm" % (pooled.GetRMS(), accuracy.GetRMS()))
    strict = articulate.vtkScanAccuracy()
    strict.SetScanFileName(scans)
    strict.SetTruthFileName(scans)
    strict.SetGrossError(0.01)  # below the noise: nearly every pixel is gross
    if not (strict.Run() and strict.GetGrossShare() > 10 * max(accuracy.GetGrossShare(), 0.01)):
        failures.append("a 0.01 mm bound: %.2f %% gross" % (100 * strict.GetGrossShare()))
    missing = articulate.vtkScanAccuracy()
    missing.SetScanFileName(os.path.join(out, "nowhere.pvd"))
    missing.SetTruthFileName(scans)
    if missing.Run() or "nowhere.pvd" not in missing.GetErrorMessage():
        failures.append("a missing scan file: %r" % missing.GetErrorMessage())

    labeling = articulate.vtkCorpusLabeling()
    labeling.SetCorpus(out)
    labels = articulate.vtkLabelingAccuracy()
    labels.SetCorpus(out)
    if not labeling.Run():
        failures.append("labelling: %s" % labeling.GetErrorMessage())
    elif not (labels.Run() and labels.GetNumberOfBoundaries() >= 5 and labels.GetWithin20ms() > 0.7
              and labels.GetWorstBeepError() < 0.002):
        failures.append("the labels against the truth: %d boundaries, %.0f %% within 20 ms, beeps %.4f s %s" % (
            labels.GetNumberOfBoundaries(), 100 * labels.GetWithin20ms(), labels.GetWorstBeepError(),
            labels.GetErrorMessage()))
    else:
        found = labels.GetWithin20ms()
        phonemes = os.path.join(out, "sequences", "hello", "phonemes.tsv")
        rows = open(phonemes).read().splitlines()
        shifted = [rows[0]] + ["\t".join([str(float(c[0]) + 0.06), str(float(c[1]) + 0.06)] + c[2:])
                               for c in (r.split("\t") for r in rows[1:])]
        open(phonemes, "w").write("\n".join(shifted) + "\n")
        if not (labels.Run() and labels.GetWithin20ms() < 0.5 * found and labels.GetMeanBoundaryError() > 0.05):
            failures.append("phonemes 60 ms late: %.0f %% within 20 ms, mean error %.3f s" % (
                100 * labels.GetWithin20ms(), labels.GetMeanBoundaryError()))

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("simulation from Python: %d coarticulation rows" % table.GetNumberOfRows())
