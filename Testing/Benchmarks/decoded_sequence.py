"""The preprocessing benchmark's decoded sequence for the Python benchmarks:
ArticulatePreprocessingBenchmark WORK simulates it (WORK/preprocessing-
sequence: the camera images of one sentence and the truth). `frames` yields,
for each frame, the frame decoded by vtkPhaseShiftReader (a vtkImageData that
the caller's filters take with SetInputData; the same object every time) and
the simulator's truth of it."""
import os

import articulate

# The simulator's TrueRegion values of the mouth's inside (ParametricHead.h).
TEETH, TONGUE, CAVITY = 5, 6, 7
FRAME_RATE = 40.0


def frames(work, first=0):
    from vtkmodules.vtkCommonDataModel import vtkImageData
    corpus = os.path.join(work, "preprocessing-sequence")
    decoder = articulate.vtkPhaseShiftReader()
    decoder.SetDescriptionFileName(os.path.join(corpus, "sequences", "s1", "patterns", "patterns.json"))
    decoder.SetCalibrationFileName(os.path.join(corpus, "calibration.json"))
    decoder.UpdateInformation()
    truth = articulate.vtkScanSequenceReader()
    truth.SetFileName(os.path.join(corpus, "truth", "s1", "scans.pvd"))
    truth.UpdateInformation()
    frame = vtkImageData()
    for f in range(first, decoder.GetNumberOfFrames()):
        decoder.UpdateTimeStep(f / FRAME_RATE)
        truth.UpdateTimeStep(truth.GetFrameTime(f))
        frame.DeepCopy(decoder.GetOutput())
        yield frame, truth.GetOutput()

