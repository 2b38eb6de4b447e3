"""vtkPhonemeSegmentReader from Python on a real TextGrid, checked against an
independent parse of the file's text (a regular expression), then written
back to TSV and read again."""
import os
import re
import sys

import articulate

data = os.environ.get("ARTICULATE_SHARED_DATA_DIR", "")
path = os.path.join(data, "speech", "praatio", "bobby_phones.TextGrid")
if not os.path.exists(path):
    print("Skipping: the shared real recordings are not at", data)
    sys.exit(125)

with open(path, encoding="utf-8") as f:
    expected = [(float(a), float(b), t) for a, b, t in re.findall(
        r'xmin = (\S+)\s*\n\s*xmax = (\S+)\s*\n\s*text = "(.*)"', f.read())]

reader = articulate.vtkPhonemeSegmentReader()
reader.SetFileName(path)
reader.MapPhonemesOff()
reader.Update()
table = reader.GetOutput()
got = [(table.GetValueByName(r, "Start").ToDouble(), table.GetValueByName(r, "End").ToDouble(),
        table.GetValueByName(r, "Phoneme").ToString()) for r in range(table.GetNumberOfRows())]
if got != expected:
    print("read:", got, "\nexpected:", expected)
    sys.exit(1)

out = os.path.join(os.environ.get("ARTICULATE_TEST_OUTPUT_DIR", "."), "bobby-python.tsv")
writer = articulate.vtkPhonemeSegmentWriter()
writer.SetInputData(table)
writer.SetFileName(out)
writer.Write()
if writer.GetErrorMessage():
    print(writer.GetErrorMessage())
    sys.exit(1)
again = articulate.vtkPhonemeSegmentReader()
again.SetFileName(out)
again.MapPhonemesOff()
again.Update()
if again.GetOutput().GetNumberOfRows() != len(expected):
    print("TSV round trip:", again.GetErrorMessage())
    sys.exit(1)
print("read", len(got), "intervals exactly")
