"""`import articulate` with Debian's python3 and its VTK: the wrapped Core classes work."""
import sys

import articulate

failures = []
for name in ("vtkPhonemeInventory", "vtkPhonemeSegmentReader", "vtkPhonemeSegmentWriter",
             "vtkForcedAligner", "vtkFrameLabeler", "vtkBeepSynchronizer", "vtkSpeechSynthesizer",
             "vtkCorpusSentences", "vtkCoarticulationFilter", "vtkParametricHeadSource",
             "vtkVirtualScanFrameSource", "vtkSessionSimulator", "vtkPhaseShiftReader",
             "vtkCorpusManifest", "vtkScannerCalibration"):
    if not hasattr(articulate, name):
        failures.append("articulate has no " + name)

inventory = articulate.vtkPhonemeInventory
if inventory.GetNumberOfPhonemes() != 40:
    failures.append("inventory size %d" % inventory.GetNumberOfPhonemes())
if inventory.Normalize("AXR") != "ER" or inventory.Normalize("\u0283") != "SH":
    failures.append("Normalize")
table = inventory.NewVisemeGroupingTable()
if table.GetNumberOfRows() != 23:
    failures.append("groupings %d rows" % table.GetNumberOfRows())

manifest = articulate.vtkCorpusManifest()
manifest.AddSequence("s001", 10, 0.0)
if manifest.GetSequenceDirectory(0) != "sequences/s001":
    failures.append("manifest")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("articulate", articulate.__version__, "imported from", articulate.__file__)
