"""The Analysis filters from Python, connected by ports, on inputs whose
answer is known: the delimited tables round trip exactly and read a file as
numpy writes it, bad files are refused naming the line; the homogeneous
subsampler keeps and relabels as the rule says; LLE with rows placed out of
sample unrolls a curve; the star analysis codes a synthetic star; the
substitution graph obeys the inclusion rule in its JSON and .dot files; the
Table 12.1 comparison groups the literature's consonants."""
import json
import math
import os
import sys

import articulate
import vtkmodules.vtkCommonCore as cc
import vtkmodules.vtkCommonDataModel as dm

work = os.path.join(os.environ.get("ARTICULATE_TEST_OUTPUT_DIR", "."), "analysis-python")
os.makedirs(work, exist_ok=True)
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAILED:", what)


def table_of(columns):
    """A vtkTable from (name, kind, values) triples."""
    table = dm.vtkTable()
    for name, kind, values in columns:
        array = {"text": cc.vtkStringArray, "int": cc.vtkIntArray, "real": cc.vtkDoubleArray}[kind]()
        array.SetName(name)
        for v in values:
            array.InsertNextValue(v)
        table.AddColumn(array)
    return table


def read(path, text_columns=(), numeric_only=False):
    reader = articulate.vtkDelimitedTableReader()
    reader.SetFileName(path)
    for c in text_columns:
        reader.AddTextColumn(c)
    reader.SetNumericOnly(numeric_only)
    reader.Update()
    return reader


def column(table, name):
    array = table.GetColumnByName(name)
    return [table.GetValueByName(r, name).ToString() if isinstance(array, cc.vtkStringArray)
            else table.GetValueByName(r, name).ToDouble() for r in range(table.GetNumberOfRows())]


# --- delimited tables: exact round trip, and a file numpy wrote
reals = [0.1, 1.0 / 3.0, 1e-300, -2.5e10, math.pi]
source = table_of([("Phoneme", "text", ["P", "B", "M", "ZH", "SIL"]), ("Code", "text", ["2113", "2113", "2123", "0002", "2223"]),
                   ("Samples", "int", [3, 4, 5, 1, 9]), ("Spread1", "real", reals)])
for extension in ("tsv", "csv"):
    path = os.path.join(work, "round." + extension)
    writer = articulate.vtkDelimitedTableWriter()
    writer.SetInputData(source)
    writer.SetFileName(path)
    check(writer.Write(), "write %s: %s" % (extension, writer.GetErrorMessage()))
    back = read(path, text_columns=["Code"]).GetOutput()
    check(column(back, "Spread1") == reals, "reals back exactly from .%s: %r" % (extension, column(back, "Spread1")))
    check(column(back, "Code") == ["2113", "2113", "2123", "0002", "2223"], "codes stay text in .%s" % extension)
    check(column(back, "Samples") == [3, 4, 5, 1, 9] and column(back, "Phoneme")[3] == "ZH", "integers and text")
    check(("," if extension == "csv" else "\t") in open(path).readline(), "the delimiter of .%s" % extension)
numpy_file = os.path.join(work, "numpy.csv")  # numpy.savetxt(f, x, delimiter=","): no header, %.18e
with open(numpy_file, "w") as f:
    f.write("1.000000000000000000e+00,2.500000000000000000e-01\n-3.333333333333333148e-01,4.000000000000000000e+02\n")
points = read(numpy_file, numeric_only=True).GetOutput()
check(points.GetNumberOfColumns() == 2 and points.GetColumnName(0) == "x1"
      and column(points, "x1") == [1.0, float("-3.333333333333333148e-01")] and column(points, "x2") == [0.25, 400.0],
      "numpy's CSV without a header: %r" % [column(points, "x1"), column(points, "x2")])
for name, text, expected in (("ragged", "a,b,c\n1,2,3\n4,5\n", ":3: 2 cells, the header has 3"),
                             ("word", "a,b\n1,2\n3,x\n", ":3: b 'x' is not a finite number"),
                             ("nan", "a,b\n1,nan\n", ":2: b 'nan' is not a finite number")):
    path = os.path.join(work, name + ".csv")
    with open(path, "w") as f:
        f.write(text)
    reader = read(path, numeric_only=True)
    check(expected in reader.GetErrorMessage(), "%s: %r" % (name, reader.GetErrorMessage()))

# --- homogeneous subsampling: two close pairs and a lone sample at k = 0.5
rows = table_of([("Lip1", "real", [0.0, 0.1, 5.0, 5.05, 10.0]), ("Lip2", "real", [0.0] * 5),
                 ("Phoneme", "text", ["A", "B", "C", "D", "E"])])
subsampler = articulate.vtkHomogeneousSubsampler()
subsampler.SetInputData(rows)
subsampler.SetThreshold(0.5)
subsampler.Update()
out = subsampler.GetOutput(0)
check(column(out, "Retained") == [1, 0, 1, 0, 1] and column(out, "Representative") == [0, 0, 2, 2, 4],
      "kept and representatives: %r %r" % (column(out, "Retained"), column(out, "Representative")))
check(column(out, "Labels") == ["A B", "", "C D", "", "E"], "labels moved to the kept samples: %r" % column(out, "Labels"))
curve = subsampler.GetOutput(1)
check(curve.GetNumberOfRows() == 40 and column(curve, "Remaining")[0] == 5, "the reduction curve: %d rows" % curve.GetNumberOfRows())

# --- LLE of a curve in 10-D, every third row placed out of sample
m = 300
curve_rows = []
for i in range(m):
    t = 4.0 * (i + 0.5) / m
    curve_rows.append([math.cos(0.7 * j * t) / j for j in range(1, 6)] + [math.sin(0.7 * j * t) / j for j in range(1, 6)])
columns = [("Lip%d" % (c + 1), "real", [r[c] for r in curve_rows]) for c in range(10)]
columns.append(("Retained", "int", [0 if i % 3 == 1 else 1 for i in range(m)]))
lle = articulate.vtkLLEEmbedding()
lle.SetInputData(table_of(columns))
lle.SetInputColumnPrefix("Lip")
lle.SetEmbeddedColumn("Retained")
lle.SetNumberOfNeighbors(6)
lle.SetNumberOfDimensions(1)
lle.Update()
y = column(lle.GetOutput(), "LLE01")
increasing = sum(1 for a, b in zip(y, y[1:]) if b > a)
check(lle.GetNumberOfEmbeddedRows() == 200 and max(increasing, m - 1 - increasing) == m - 1,
      "every row, embedded or placed, follows the curve: %d of %d steps one way" % (max(increasing, m - 1 - increasing), m - 1))
check(lle.GetOutput().GetColumnByName("Lip1") is not None, "the input's columns are kept")

# --- LLE of a vtkPolyData's points: a helix-like curve in 3-D, the same type out.
# (The curve's 3-D points with k = 2 < 3: the neighbours cannot reconstruct a
# point exactly.)
curve_points = cc.vtkPoints()
for i in range(200):
    t = 3.0 * (i + 0.5) / 200
    curve_points.InsertNextPoint(math.cos(t), math.sin(t), 0.5 * t * t)
poly = dm.vtkPolyData()
poly.SetPoints(curve_points)
lle_points = articulate.vtkLLEEmbedding()
lle_points.SetInputData(poly)
lle_points.SetNumberOfNeighbors(2)
lle_points.SetNumberOfDimensions(1)
lle_points.Update()
out_points = lle_points.GetOutput()
check(isinstance(out_points, dm.vtkPolyData) and out_points.GetNumberOfPoints() == 200
      and out_points.GetPointData().GetArray("LLE01") is not None, "a vtkPolyData in, a vtkPolyData out: %s" % lle_points.GetErrorMessage())
if out_points.GetPointData().GetArray("LLE01") is not None:
    yp = [out_points.GetPointData().GetArray("LLE01").GetValue(i) for i in range(200)]
    up = sum(1 for a, b in zip(yp, yp[1:]) if b > a)
    check(max(up, 199 - up) == 199, "the points' embedding follows the curve: %d of 199 steps" % max(up, 199 - up))

# --- the star: three arms along the axes of a 3-D embedding
star_rows, phonemes, visemes = [], [], []
lengths = (1.0, 0.8, 0.6)
for arm in range(3):
    for i in range(60):
        p = [0.0, 0.0, 0.0]
        p[arm] = lengths[arm] * (i + 1) / 60.0
        star_rows.append(p)
        phonemes.append("SIL")
        visemes.append(0)
for arm, name, position in ((0, "W", 0.95), (0, "W", 0.9), (1, "IY", 0.5), (2, "AA", 0.7), (1, "K", 0.05)):
    p = [0.0, 0.0, 0.0]
    p[arm] = lengths[arm] * position
    star_rows.append(p)
    phonemes.append(name)
    visemes.append(1)
star_table = table_of([("LLE%02d" % (c + 1), "real", [r[c] for r in star_rows]) for c in range(3)]
                      + [("Phoneme", "text", phonemes), ("IsViseme", "int", visemes)])
star = articulate.vtkVisemeStarAnalysis()
star.SetInputData(star_table)
star.Update()
check(star.GetNumberOfBranches() == 3, "three branches: %s" % star.GetErrorMessage())
branches = star.GetOutput(1)
tips = [int(branches.GetValueByName(b, "TipRow").ToInt()) for b in range(branches.GetNumberOfRows())]
check(tips == [59, 119, 179], "the arms' ends are the tips, farthest first: %r" % tips)
codes = dict(zip(column(star.GetOutput(0), "Phoneme"), column(star.GetOutput(0), "Code")))
# W: q = (0.95^2 + 0.9^2) / 2 = 0.856 -> Q; IY 0.25 / 0.856 * 6 = 1.75 -> 2; AA 0.49 -> 3.4 -> 3; K 0.0025 -> 0.
check(codes == {"PIT": "000", "W": "600", "IY": "020", "AA": "003", "K": "000"}, "the codes: %r" % codes)
check(column(star.GetOutput(0), "Phoneme")[0] == "PIT", "PIT comes first")
projection = star.GetOutput(2)
check(column(projection, "Branch")[30] == 1 and abs(column(projection, "BranchPosition")[29] - 0.5) < 1e-12,
      "every row's branch and position")

# --- the substitution graph and its files
graph = articulate.vtkSubstitutionGraph()
graph.SetInputConnection(star.GetOutputPort(0))
graph.Update()
g = graph.GetOutput()
check(g.GetNumberOfVertices() == 4, "one vertex per distinct code (K shares PIT's): %d" % g.GetNumberOfVertices())
for extension in ("json", "dot"):
    writer = articulate.vtkSubstitutionGraphWriter()
    writer.SetInputConnection(graph.GetOutputPort())
    writer.SetFileName(os.path.join(work, "graph." + extension))
    check(writer.Write(), "graph .%s: %s" % (extension, writer.GetErrorMessage()))
document = json.load(open(os.path.join(work, "graph.json")))
nodes = [n["code"] for n in document["nodes"]]
ok = all(all(int(a) >= int(b) for a, b in zip(nodes[e["from"]], nodes[e["to"]]))
         and e["cost"] == sum(int(a) - int(b) for a, b in zip(nodes[e["from"]], nodes[e["to"]])) for e in document["edges"])
expected_edges = sum(1 for a in nodes for b in nodes if a != b and all(int(x) >= int(y) for x, y in zip(a, b)))
check(ok and len(document["edges"]) == expected_edges == 3, "edges obey the inclusion rule: %r" % document["edges"])
check(any(n["phonemes"] == "PIT K" for n in document["nodes"]), "phonemes of a code together: %r" % document["nodes"])
check(open(os.path.join(work, "graph.dot")).read().startswith("digraph"), "GraphViz file")

# --- Table 12.1 beside the recovered codes
literature = table_of([("Phoneme", "text", ["P", "B", "M", "F", "V"]), ("Code", "text", ["2113", "2113", "2123", "1111", "3112"])])
comparison = articulate.vtkVisemeGroupingComparison()
comparison.SetInputData(literature)
comparison.Update()
c = comparison.GetOutput()
found = {(c.GetValueByName(r, "Scheme").ToString(), c.GetValueByName(r, "Phonemes").ToString()):
         (c.GetValueByName(r, "Codes").ToString(), c.GetValueByName(r, "LargestDistance").ToInt(), c.GetValueByName(r, "Matches").ToInt())
         for r in range(c.GetNumberOfRows())}
check(found.get(("mpeg4-binnie", "P B M")) == ("2113 2113 2123", 1, 1), "P B M: %r" % (found.get(("mpeg4-binnie", "P B M")),))
check(found.get(("walden", "F V")) == ("1111 3112", 3, 0), "F V (the thesis's own codes: 3 apart): %r" % (found.get(("walden", "F V")),))
check(found.get(("walden", "CH JH SH ZH")) == ("- - - -", -1, 0), "a group without samples")

# One run at a time writes into a corpus: while another process holds its
# lock (Core's CorpusLock), vtkCorpusAnalysis is refused at once and writes nothing.
import fcntl  # noqa: E402
locked = os.path.join(work, "locked-corpus")
os.makedirs(locked, exist_ok=True)
with open(os.path.join(locked, "corpus.json"), "w") as f:
    f.write('{ "format": "articulate-corpus", "version": 1, "name": "session", "units": "mm",\n  "simulated": false, "scan_frame_rate": 40, "camera_frame_rate": 200,\n  "image_size": [640, 480], "reference": { "sequence": "s001", "frame": 0 },\n  "sequences": [ { "id": "s001", "frames": 412, "frame_rate": 40, "kind": "sentence",\n                   "text": "Bobby ripped the ledger." } ] }')
os.makedirs(os.path.join(locked, "model"), exist_ok=True)
for name in ("model.vtp", "coefficients.tsv"):
    open(os.path.join(locked, "model", name), "w").close()
with open(os.path.join(locked, ".articulate-lock"), "a+") as held:
    fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)
    held.truncate(0)
    held.write("another articulate analyze (process 1, since a minute ago)\n")
    held.flush()
    stage = articulate.vtkCorpusAnalysis()
    stage.SetCorpus(locked)
    stage.GlobalWarningDisplayOff()
    ran = stage.Run()
    fcntl.flock(held, fcntl.LOCK_UN)
message = stage.GetErrorMessage()
if ran or "is writing into it" not in message or "another articulate analyze (process 1" not in message:
    failures.append("vtkCorpusAnalysis beside a held lock: %r" % message)
if os.path.exists(os.path.join(locked, "analysis")):
    failures.append("vtkCorpusAnalysis wrote beside a held lock")

sys.exit(1 if failures else 0)
