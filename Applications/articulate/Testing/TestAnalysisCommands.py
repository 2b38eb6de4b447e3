"""`articulate analyze`, `articulate synthesize` and `articulate export` on a
simulated corpus and `articulate lle` on point files: the files written, checked against an
independent count from the coefficient table (samples per phoneme, frames
kept), the codes and the graph against the rules of thesis 10.2-10.3, the
same result from the classes in Python; a recorded sentence synthesized
with its own timing is the recording wherever its own triphones were
chosen; the exported .glb holds the synthesized faces (and a recorded
sequence's), passes the Khronos validator, its cues have each phoneme's
Rhubarb shape at the phoneme's time, its video has the audio's length; bad
input (one line, nothing half-written, a user's folder kept); `articulate
view` draws the window that fits each folder."""
import json
import math
import os
import subprocess
import sys

from articulate_cli_test import CommandLineTest

import articulate

test = CommandLineTest(sys.argv[1], sys.argv[2])
work, run, check = test.work, test.run, test.check


def path(*parts):
    return os.path.join(work, *parts)


def last_line(err):
    lines = err.strip().splitlines()
    return lines[-1] if lines else ""


def one_error(err, expected):
    """A single error line naming `expected` (progress lines may come before it)."""
    errors = [l for l in err.splitlines() if l.startswith("articulate: error")]
    return len(errors) == 1 and expected in errors[0]


def rows_of(file):
    lines = open(file).read().splitlines()
    header = lines[0].split("\t")
    return header, [dict(zip(header, l.split("\t"))) for l in lines[1:]]


for args in (["simulate", "-o", "c", "--count", "3", "--size", "160x120"], ["preprocess", "c"],
             ["register", "c", "--map", "64x64"], ["label", "c"], ["model", "c", "--components", "12"]):
    rc, out, err = run(*args)
    check(rc == 0, "%s: %s" % (args[0], last_line(err)))

rc, out, err = run("analyze", "c")
check(rc == 0 and "[analyze] a star of" in out and "viseme codes" in out, "analyze: %r %r" % (out, last_line(err)))
files = ("analysis.json", "embedding.tsv", "reduction.tsv", "branches.tsv", "visemes.tsv", "comparison.tsv",
         "substitution.dot", "substitution.json")
if os.environ.get("DISPLAY"):
    check(all(os.path.getsize(path("c", "analysis", f)) > 1000 for f in ("reduction.png", "embedding.png", "branches.png"))
          and "[analyze] figures:" in out, "the analysis's figures")
check(all(os.path.exists(path("c", "analysis", f)) for f in files), "files: %r" % (os.listdir(path("c", "analysis"))
                                                                                  if os.path.isdir(path("c", "analysis")) else None))
if rc == 0:
    summary = json.load(open(path("c", "analysis", "analysis.json")))
    _, coefficients = rows_of(path("c", "model", "coefficients.tsv"))
    speech = [r for r in coefficients if r["kept"] == "1"]
    header, embedding = rows_of(path("c", "analysis", "embedding.tsv"))
    check(len(embedding) == len(speech) == summary["subsampling"]["frames"],
          "one row per frame of the speech span: %d rows, %d frames" % (len(embedding), len(speech)))
    check(all("Lip%d" % i in header for i in range(1, 9)) and all("LLE%02d" % i in header for i in range(1, 7))
          and "LLE07" not in header and {"Retained", "Representative", "Labels", "Branch", "BranchPosition"} <= set(header),
          "embedding columns: %r" % header)
    retained = sum(int(r["Retained"]) for r in embedding)
    check(retained == summary["subsampling"]["retained"] and 0 < retained <= len(embedding)
          and summary["subsampling"]["threshold"] > 0, "retained %d, summary %r" % (retained, summary["subsampling"]))
    # Every label lands on a kept frame: the kept frames' labels hold them all.
    held = sorted(p for r in embedding for p in r["Labels"].split())
    check(held == sorted(r["Phoneme"] for r in embedding), "labels moved to kept frames: %d of %d" % (len(held), len(embedding)))
    # Samples per phoneme, recounted from the coefficient table.
    expected = {}
    for r in speech:
        if r["is_viseme"] == "1" and r["phoneme"]:
            expected[r["phoneme"]] = expected.get(r["phoneme"], 0) + 1
    _, visemes = rows_of(path("c", "analysis", "visemes.tsv"))
    got = {r["Phoneme"]: int(float(r["Samples"])) for r in visemes if r["Phoneme"] != "PIT"}
    check(got == expected, "viseme samples per phoneme: %r against %r" % (got, expected))
    branches = summary["star"]["branches"]
    codes = [r["Code"] for r in visemes]
    check(visemes[0]["Phoneme"] == "PIT" and visemes[0]["Code"] == "0" * branches
          and all(len(c) == branches and c.isdigit() for c in codes)
          and max(int(d) for c in codes for d in c) == 6, "codes of %d digits up to Q = 6: %r" % (branches, codes))
    check(all(r["Phoneme"] in out for r in visemes), "the printed table names every phoneme")
    graph = json.load(open(path("c", "analysis", "substitution.json")))
    nodes = [n["code"] for n in graph["nodes"]]
    included = lambda a, b: a != b and all(x >= y for x, y in zip(a, b))
    check(sorted(nodes) == sorted(set(codes)) and all(included(nodes[e["from"]], nodes[e["to"]]) for e in graph["edges"])
          and len(graph["edges"]) == sum(1 for a in nodes for b in nodes if included(a, b)),
          "the graph holds every substitution of the inclusion rule and no other")
    # The tips found, given back, give the same codes.
    _, branch_rows = rows_of(path("c", "analysis", "branches.tsv"))
    tips = ",".join(str(int(float(r["TipRow"]))) for r in branch_rows)
    rc, out, err = run("analyze", "c", "-o", "given", "--tips", tips)
    check(rc == 0 and [r["Code"] for r in rows_of(path("given", "visemes.tsv"))[1]] == codes,
          "--tips %s: %s" % (tips, last_line(err)))

    # One code path: the classes from Python write the same tables.
    analysis = articulate.vtkCorpusAnalysis()
    analysis.SetCorpus(path("c"))
    analysis.SetOutputDirectory(path("python"))
    check(analysis.Run(), "Python: %s" % analysis.GetErrorMessage())
    for f in ("visemes.tsv", "embedding.tsv", "branches.tsv", "reduction.tsv"):
        check(open(path("python", f)).read() == open(path("c", "analysis", f)).read(), "Python's %s is the command's" % f)

# articulate synthesize: a recorded sentence with its own timing (40 Hz, no
# low-pass) is the recording between two central visemes whose triphones are
# the sentence's own.
if rc == 0:
    first = speech[0]["sequence"] if speech else ""
    own = [r for r in coefficients if r["sequence"] == first]
    spans = [(float(r["time"]), r["phoneme"], int(r["frame"])) for r in own if r["is_viseme"] == "1"]
    with open(path("own.tsv"), "w") as f:
        f.write("start\tend\tphoneme\n")
        for i, (t, p, _) in enumerate(spans):
            f.write("%r\t%r\t%s\n" % (t, spans[i + 1][0] if i + 1 < len(spans) else float(own[-1]["time"]), p))
    rc, out, err = run("synthesize", "c", "--phonemes", "own.tsv", "-o", "own", "--fps", "40", "--cutoff", "0", "--no-meshes")
    check(rc == 0 and "[synthesize]" in out, "synthesize own: %s" % last_line(err))
    if rc == 0:
        _, chosen = rows_of(path("own", "triphones.tsv"))
        _, trajectory = rows_of(path("own", "trajectory.tsv"))
        recorded = {round(float(r["time"]) * 40): r for r in own}
        mine = [r["Sequence"] == first and int(float(r["CentralFrame"])) == spans[i][2] for i, r in enumerate(chosen)]
        compared, worst = 0, 0.0
        for i in range(len(spans) - 1):
            if not (mine[i] and mine[i + 1]):
                continue
            for r in trajectory:
                t = float(r["Time"])
                if spans[i][0] - 1e-9 <= t < spans[i + 1][0] - 1e-9 and round(t * 40) in recorded:
                    rec = recorded[round(t * 40)]
                    worst = max(worst, max(abs(float(r["a%d" % k]) - float(rec["a%d" % k])) for k in range(1, 13)))
                    compared += 1
        check(compared > 10 and worst < 1e-6, "resynthesis: %d samples between own triphones, worst %g" % (compared, worst))
        # One code path: vtkUtteranceSynthesis from Python writes the same trajectory.
        synthesis = articulate.vtkUtteranceSynthesis()
        synthesis.SetCorpus(path("c"))
        synthesis.SetPhonemeFile(path("own.tsv"))
        synthesis.SetOutputDirectory(path("own-python"))
        synthesis.SetFramesPerSecond(40)
        synthesis.SetCutOff(0)
        synthesis.MeshesOff()
        check(synthesis.Run() and open(path("own-python", "trajectory.tsv")).read() == open(path("own", "trajectory.tsv")).read(),
              "Python's synthesis is the command's: %s" % synthesis.GetErrorMessage())
        report = json.load(open(path("own", "report.json")))
        check(report["triphones"] == len(spans) == len(chosen)
              and report["substituted"] == sum(1 for r in chosen if float(r["SubstitutionCost"]) > 0)
              and report["neutral"] == sum(1 for r in chosen if r["Central"] == "PIT"), "the report: %r" % report)
        # Appendix 16.3's costs reach the synthesizer: the report names each,
        # and its mean cost is the mean of the table's costs (theta + phi).
        for cost in ("continuity", "signed-continuity"):
            rc, out, err = run("synthesize", "c", "--phonemes", "own.tsv", "-o", "own-" + cost, "--fps", "40",
                               "--no-meshes", "--concatenation", cost)
            if rc == 0:
                report = json.load(open(path("own-" + cost, "report.json")))
                _, costs = rows_of(path("own-" + cost, "triphones.tsv"))
                phis = [float(r["ConcatenationCost"]) for r in costs[1:]]
                total = sum(float(r["SubstitutionCost"]) for r in costs) + sum(phis)
            check(rc == 0 and report["concatenation"] == cost and all(0.0 <= p <= 1.0 for p in phis)
                  and abs(report["mean_cost"] - total / len(costs)) < 1e-9,
                  "--concatenation %s: %s" % (cost, last_line(err)))
    # The triphone database stored beside the model: what the synthesizer
    # builds itself, indexed by the viseme codes; the synthesis with it is the
    # synthesis without it; one from another model is refused.
    rc, out, err = run("triphones", "c")
    database = path("c", "model", "triphone-database.tsv")
    check(rc == 0 and "[triphones]" in out and os.path.exists(database), "triphones: %s" % last_line(err))
    if rc == 0:
        _, stored = rows_of(database)
        codes = {r["Phoneme"]: r["Code"] for r in rows_of(path("c", "analysis", "visemes.tsv"))[1]}
        labels = {(r["sequence"], r["frame"]): r for r in coefficients}
        check(len(stored) == report["database_triphones"]
              and all(codes.get(r["Central"]) == r["CentralCode"] for r in stored)
              and all(labels[(r["Sequence"], r["CentralFrame"])]["phoneme"] == r["Central"]
                      and labels[(r["Sequence"], r["CentralFrame"])]["is_viseme"] == "1" for r in stored),
              "the database: %d triphones (the synthesizer's %d), central visemes labelled and coded"
              % (len(stored), report["database_triphones"]))
        # One code path: vtkCorpusTriphones from Python writes the command's file.
        triphones = articulate.vtkCorpusTriphones()
        triphones.SetCorpus(path("c"))
        triphones.SetOutputFileName(path("python-database.tsv"))
        check(triphones.Run() and open(path("python-database.tsv")).read() == open(database).read()
              and triphones.GetNumberOfTriphones() == len(stored),
              "Python's triphone database is the command's: %s" % triphones.GetErrorMessage())
        rc, out, err = run("synthesize", "c", "--phonemes", "own.tsv", "-o", "own-stored", "--fps", "40", "--cutoff", "0",
                           "--no-meshes")
        check(rc == 0 and "triphone-database.tsv" in out and json.load(open(path("own-stored", "report.json")))["stored_database"]
              and open(path("own-stored", "trajectory.tsv")).read() == open(path("own", "trajectory.tsv")).read(),
              "the stored database gives the same synthesis: %s" % last_line(err))
        lines = open(database).read().splitlines()
        header = lines[0].split("\t")
        moved = lines[1].split("\t")
        moved[header.index("CentralTime")] = str(float(moved[header.index("CentralTime")]) + 0.5)
        with open(path("other-database.tsv"), "w") as f:
            f.write("\n".join([lines[0], "\t".join(moved)] + lines[2:]) + "\n")
        os.replace(path("other-database.tsv"), database)
        rc, out, err = run("synthesize", "c", "--phonemes", "own.tsv", "-o", "x", "--no-meshes")
        check(rc != 0 and one_error(err, "does not belong to this model"), "a database of another model: %r" % err)
        rc, out, err = run("triphones", "c")
        check(rc == 0, "triphones again: %s" % last_line(err))
    rc, out, err = run("synthesize", "c", "--text", "No time for coffee breaks.", "-o", "coffee")
    frames = [l for l in open(path("coffee", "frames.pvd")).read().splitlines() if "<DataSet" in l] if rc == 0 else []
    samples = len(open(path("coffee", "trajectory.tsv")).read().splitlines()) - 1 if rc == 0 else 0
    check(rc == 0 and os.path.getsize(path("coffee", "audio.wav")) > 10000 and len(frames) == samples > 50
          and os.path.exists(path("coffee", "frames", "frame_00000.vtp")), "synthesize a text: %s" % last_line(err))
    # A new recording (here espeak-ng's of the same text) animated through
    # its alignment: the transcript's pronunciation, timed over the recording,
    # which is the output's audio; without the transcript its phones recognized.
    import wave
    rc, out, err = run("synthesize", "c", "--audio", "coffee/audio.wav", "--text", "No time for coffee breaks.", "-o",
                       "heard", "--no-meshes")
    if rc == 0:
        _, aligned = rows_of(path("heard", "phonemes.tsv"))
        spoken = [r["phoneme"] for r in aligned if r["phoneme"] != "SIL"]
        frames = [wave.open(path(d, "audio.wav")).getnframes() for d in ("coffee", "heard")]
        heard = len(open(path("heard", "trajectory.tsv")).read().splitlines())
    check(rc == 0 and "the recording (aligned to its transcript)" in out
          and spoken == "N OW T AY M F AO R K AA F IY B R EY K S".split() and frames[0] == frames[1]
          and heard == samples + 1 and abs(float(aligned[-1]["end"]) - frames[0] / 22050.0) < 0.02,
          "synthesize --audio --text: %s" % last_line(err))
    rc, out, err = run("synthesize", "c", "--audio", "coffee/audio.wav", "-o", "heard-phones", "--no-meshes")
    check(rc == 0 and "its recognized phones" in out and len(rows_of(path("heard-phones", "phonemes.tsv"))[1]) > 5,
          "synthesize --audio without a transcript: %s" % last_line(err))
    # The leave-one-sentence-out evaluation from Python: every sentence held
    # out, every frame of theirs compared; LVE (the largest lip error of a
    # frame) is at least the mean lip error.
    evaluation = articulate.vtkSynthesisEvaluation()
    evaluation.SetCorpus(path("c"))
    sentences = len({r["sequence"] for r in coefficients if r["phoneme"] not in ("", "SIL")})
    ok = evaluation.Run()
    check(ok and evaluation.GetNumberOfHeldOut() == sentences and evaluation.GetNumberOfFrames() > 50
          and all(evaluation.GetLVE(m) >= evaluation.GetMeanVertexError(m) > 0 for m in range(3)),
          "leave-one-out: %s, %d held out, %d frames, LVE %r" % (evaluation.GetErrorMessage(), evaluation.GetNumberOfHeldOut(),
                                                               evaluation.GetNumberOfFrames(),
                                                               [evaluation.GetLVE(m) for m in range(3)]))
    # Against the registered recordings: the same frames (the model projects
    # only the unflagged ones), the registered lips instead of their
    # projection, which differ by the model's reconstruction error.
    registered = articulate.vtkSynthesisEvaluation()
    registered.SetCorpus(path("c"))
    registered.SetReference(articulate.vtkSynthesisEvaluation.REGISTERED)
    ok = registered.Run()
    check(ok and registered.GetNumberOfFrames() == evaluation.GetNumberOfFrames()
          and all(registered.GetLVE(m) != evaluation.GetLVE(m) and registered.GetLVE(m) >= registered.GetMeanVertexError(m) > 0
                  for m in range(3)),
          "leave-one-out against the registered recordings: %s, %d frames, LVE %r against %r"
          % (registered.GetErrorMessage(), registered.GetNumberOfFrames(), [registered.GetLVE(m) for m in range(3)],
             [evaluation.GetLVE(m) for m in range(3)]))
    # Against the simulator's truth (vtkRegistrationAccuracy.SetTruthReference,
    # what the demo prints): the truth sees the lips in frames of the
    # registered recordings and puts them elsewhere than they are registered.
    truth = articulate.vtkSynthesisEvaluation()
    truth.SetCorpus(path("c"))
    articulate.vtkRegistrationAccuracy.SetTruthReference(truth, path("c"))
    ok = truth.Run()
    check(ok and 0 < truth.GetNumberOfFrames() <= registered.GetNumberOfFrames()
          and all(truth.GetLVE(m) != registered.GetLVE(m) and truth.GetLVE(m) >= truth.GetMeanVertexError(m) > 0 for m in range(3)),
          "leave-one-out against the truth: %s, %d frames, LVE %r" % (truth.GetErrorMessage(), truth.GetNumberOfFrames(),
                                                                     [truth.GetLVE(m) for m in range(3)]))
    # articulate speak --model: the short form of synthesize --text, the same trajectory.
    rc, out, err = run("speak", "No time for coffee breaks.", "--model", "c/model", "-o", "spoken")
    check(rc == 0 and open(path("spoken", "trajectory.tsv")).read() == open(path("coffee", "trajectory.tsv")).read()
          and os.path.getsize(path("spoken", "audio.wav")) > 10000, "speak --model: %s" % last_line(err))
    with open(path("overlap.tsv"), "w") as f:
        f.write("start\tend\tphoneme\n0\t0.2\tAA\n0.1\t0.3\tB\n")
    for args, expected in ((["synthesize", "c", "-o", "x"], "--phonemes FILE"),
                           (["synthesize", "c", "--text", "a", "--phonemes", "own.tsv", "-o", "x"], "one of them"),
                           (["synthesize", "empty", "--text", "a", "-o", "x"], "articulate model"),
                           (["synthesize", "c", "--phonemes", "overlap.tsv", "-o", "x"], "overlap.tsv:3: segment starting at 0.1 overlaps"),
                           (["synthesize", "c", "--text", "a", "-o", "c/analysis"], "c/analysis"),
                           (["synthesize", "c", "--text", "a", "-o", "x", "--concatenation", "angle"], "signed-continuity"),
                           (["synthesize", "c", "--audio", "coffee/audio.wav", "--phonemes", "own.tsv", "-o", "x"],
                            "brings its own timing")):
        rc, out, err = run(*args)
        check(rc != 0 and one_error(err, expected), "%r: %r" % (args, err))
    check(not os.path.exists(path("x")), "nothing half-written")

# articulate export: the synthesis and a recorded sequence.
SHAPES = {}
for shape, phonemes in (("A", "P B M"), ("B", "K G NG S Z T D N TH DH SH ZH CH JH HH Y IY IH"), ("C", "EH AE AH EY AY"),
                        ("D", "AA AW"), ("E", "AO ER R OY UH"), ("F", "UW OW W"), ("G", "F V"), ("H", "L")):
    SHAPES.update({p: shape for p in phonemes.split()})


def max_distance(a, b):
    return max(max(abs(p - q) for p, q in zip(a.GetPoint(i), b.GetPoint(i))) for i in range(a.GetNumberOfPoints()))


def validator_report(glb):
    modules = os.environ.get("ARTICULATE_NODE_MODULES", "")
    if not os.path.isdir(os.path.join(modules, "gltf-validator")):
        return None
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "Utilities", "gltf", "validate.js")
    done = subprocess.run(["node", script, modules, glb], capture_output=True, text=True)
    return done.returncode, done.stdout


if os.path.exists(path("coffee", "trajectory.tsv")):
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline
    video = ["--video", "coffee.mp4"] if os.environ.get("DISPLAY") else []
    rc, out, err = run("export", "coffee", "--model", "c/model", "--glb", "out/coffee.glb", "--cues", "out/coffee.json",
                       "--meshes", "out/meshes", "--curves", "out/coffee.csv", *video)
    check(rc == 0 and "[export] animation coffee" in out and "[export] out/coffee.glb: glTF 2.0, 12 morph targets" in out,
          "export the synthesis: %r %s" % (out, last_line(err)))

    # vtkAnimationSource, what export and view start from: an animation
    # folder is its trajectory's rows with its audio at 0; a corpus's
    # sequence is its rows of coefficients.tsv, its audio placed by sync.json
    # and its phonemes shifted by as much.
    source = articulate.vtkAnimationSource()
    source.SetSource(path("coffee"))
    source.SetModelDirectory(path("c", "model"))
    rows = len(open(path("coffee", "trajectory.tsv")).read().splitlines()) - 1
    resolved = source.Resolve()
    steps = source.GetFaces().GetOutputInformation(0).Get(vtkStreamingDemandDrivenPipeline.TIME_STEPS()) if resolved else []
    check(resolved and source.GetSourceKind() == "animation" and len(steps) == rows and source.GetAudioOffset() == 0
          and source.GetAudioFile().endswith("audio.wav") and source.GetDuration() >= rows * source.GetSamplePeriod() - 1e-9,
          "the animation resolved: %s %d of %d frames %s" % (source.GetSourceKind(), len(steps), rows, source.GetErrorMessage()))
    recording = articulate.vtkAnimationSource()
    recording.SetSource(path("c"))
    recording.SetSequence("short-02")
    resolved = recording.Resolve()
    own = [l.split("\t") for l in open(path("c", "model", "coefficients.tsv")).read().splitlines()[1:] if l.startswith("short-02\t")]
    steps = recording.GetFaces().GetOutputInformation(0).Get(vtkStreamingDemandDrivenPipeline.TIME_STEPS()) if resolved else []
    sync = json.load(open(path("c", "sequences", "short-02", "sync.json")))
    first_phoneme = float(open(path("c", "sequences", "short-02", "phonemes.tsv")).read().splitlines()[1].split("\t")[0])
    segments = recording.GetSegments() if resolved else None
    check(resolved and recording.GetSourceKind() == "recording" and recording.GetPlayedFolder().endswith("registered/short-02")
          and len(steps) == len(own) and abs(recording.GetFirstTime() - float(own[0][2])) < 1e-9
          and sync["start_beep"] <= recording.GetAudioOffset() <= sync["end_beep"] and segments is not None
          and abs(segments.GetValue(0, 0).ToDouble() - (first_phoneme - recording.GetAudioOffset())) < 1e-9,
          "the recording resolved: %d faces for %d rows, audio at %.3f s %s" % (
              len(steps), len(own), recording.GetAudioOffset(), recording.GetErrorMessage()))
    nowhere = articulate.vtkAnimationSource()
    nowhere.SetSource(path("nowhere"))
    check(not nowhere.Resolve() and "nowhere" in nowhere.GetErrorMessage(), "a missing source: %r" % nowhere.GetErrorMessage())
    if rc == 0:
        reader = articulate.vtkGLTFAnimationReader()
        reader.SetFileName(path("out", "coffee.glb"))
        reader.UpdateInformation()
        worst = 0.0
        for frame in (0, 17, 60):
            mesh = vtkXMLPolyDataReader()
            mesh.SetFileName(path("coffee", "frames", "frame_%05d.vtp" % frame))
            mesh.Update()
            reader.UpdateTimeStep(frame / 100.0)
            worst = max(worst, max_distance(reader.GetOutput(), mesh.GetOutput()))
        check(worst < 1e-3, "the .glb's faces are the synthesized faces: %g mm" % worst)
        report = validator_report(path("out", "coffee.glb"))
        check(report is None or (report[0] == 0 and "0 errors, 0 warnings" in report[1]), "the validator: %r" % (report,))
        cues = json.load(open(path("out", "coffee.json")))["mouthCues"]
        phonemes = [l.split("\t") for l in open(path("coffee", "phonemes.tsv")).read().splitlines()[1:]]
        wrong = []
        for start, end, phoneme in ((float(p[0]), float(p[1]), p[2]) for p in phonemes):
            if end - start >= 0.08:
                middle = 0.5 * (start + end)
                cue = [c for c in cues if c["start"] <= middle < c["end"]]
                if not cue or cue[0]["value"] != SHAPES.get(phoneme, "X"):
                    wrong.append((phoneme, cue))
        check(not wrong and cues[0]["start"] == 0, "each phoneme's Rhubarb shape at its time: %r" % wrong)
        exporter = articulate.vtkAnimationExport()
        exporter.SetSource(path("coffee"))
        exporter.SetModelDirectory(path("c", "model"))
        exporter.SetGLBFile(path("python.glb"))
        check(exporter.Run() and open(path("python.glb"), "rb").read() == open(path("out", "coffee.glb"), "rb").read(),
              "Python's export is the command's: %s" % exporter.GetErrorMessage())
        curves = articulate.vtkBlendshapeCurveReader()
        curves.SetFileName(path("out", "coffee.csv"))
        curves.Update()
        table = curves.GetOutput()
        jaw = [table.GetValueByName(r, "jawOpen").ToDouble() for r in range(table.GetNumberOfRows())]
        weights = [table.GetValue(r, c).ToDouble() for r in range(table.GetNumberOfRows()) for c in range(1, 62)]
        check(table.GetNumberOfColumns() == 62 and table.GetNumberOfRows() == int((samples - 1) / 4) + 1
              and min(weights) >= 0 and max(weights) <= 1 and max(jaw) > 0.5 and jaw[0] == 0,
              "the blendshape curves: %d rows of %d columns" % (table.GetNumberOfRows(), table.GetNumberOfColumns()))
        pvd = open(path("out", "meshes", "frames.pvd")).read()
        check(pvd.count("<DataSet") == samples, "one mesh per sample: %d" % pvd.count("<DataSet"))
        if video:
            probe = subprocess.run(["ffprobe", "-v", "error", "-show_entries", "stream=codec_name,duration", "-of", "csv=p=0",
                                    path("coffee.mp4")], capture_output=True, text=True).stdout.split()
            codecs = dict(line.split(",") for line in probe)
            check(set(codecs) == {"h264", "aac"} and abs(float(codecs["aac"]) - float(codecs["h264"])) < 0.05,
                  "the video's streams: %r" % probe)
    # Subdivided, as PLY files: each the synthesized face refined (subdivision is linear).
    rc, out, err = run("export", "coffee", "--model", "c/model", "--subdivide", "1", "--meshes", "plys",
                       "--mesh-format", "ply", "--glb", "out/smooth.glb")
    report = validator_report(path("out", "smooth.glb")) if rc == 0 else None
    check(report is None or (report[0] == 0 and "0 errors, 0 warnings" in report[1]), "the validator, subdivided: %r" % (report,))
    listed = open(path("plys", "frames.tsv")).read().splitlines()[1:] if rc == 0 else []
    check(rc == 0 and len(listed) == samples and listed[17].split("\t") == ["0.17", "frames/frame_00017.ply"],
          "export --subdivide 1 --mesh-format ply: %s" % last_line(err))
    if rc == 0:
        from vtkmodules.vtkIOPLY import vtkPLYReader
        ply = vtkPLYReader()
        ply.SetFileName(path("plys", "frames", "frame_00017.ply"))
        ply.Update()
        face = vtkXMLPolyDataReader()
        face.SetFileName(path("coffee", "frames", "frame_00017.vtp"))
        smooth = articulate.vtkSubdivisionSurfaceFilter()
        smooth.SetInputConnection(face.GetOutputPort())
        smooth.Update()
        check(ply.GetOutput().GetNumberOfPoints() == smooth.GetOutput().GetNumberOfPoints() > face.GetOutput().GetNumberOfPoints()
              and max_distance(ply.GetOutput(), smooth.GetOutput()) < 1e-3
              and ply.GetOutput().GetPointData().GetArray("RGB") is not None,
              "the PLY frame is the synthesized face refined, with its colours")
    # A recorded sequence through the model: the first face is the first row's.
    sequence = speech[0]["sequence"] if speech else ""
    rc, out, err = run("export", path("c", "registered", sequence), "--glb", "rec.glb", "--cues", "rec.tsv")
    check(rc == 0 and "[export] recording" in out, "export a recorded sequence: %s" % last_line(err))
    if rc == 0:
        rows = [r for r in coefficients if r["sequence"] == sequence]
        reader = articulate.vtkGLTFAnimationReader()
        reader.SetFileName(path("rec.glb"))
        reader.UpdateInformation()
        # One per row, and the last face held for one frame period.
        check(reader.GetNumberOfKeyframes() == len(rows) + 1, "one keyframe per row: %d, %d" % (reader.GetNumberOfKeyframes(), len(rows)))
        model = articulate.vtkMorphableModelReader()
        model.SetFileName(path("c", "model", "model.vtp"))
        table = articulate.vtkCoefficientTableReader()
        table.SetFileName(path("c", "model", "coefficients.tsv"))
        faces = articulate.vtkModelReconstruction()
        faces.SetModelConnection(model.GetOutputPort())
        faces.SetCoefficientsConnection(table.GetOutputPort())
        faces.SetSequenceId(sequence)
        faces.UpdateTimeStep(float(rows[5]["time"]))
        reader.UpdateTimeStep(float(rows[5]["time"]) - float(rows[0]["time"]))
        check(max_distance(reader.GetOutput(), faces.GetOutput()) < 1e-3, "the recorded face at its time")
        sync = json.load(open(path("c", "sequences", sequence, "sync.json")))
        offset = sync["start_beep"] + 0.5 / sync["frame_rate"] + float(rows[0]["time"])
        spoken = [l.split("\t") for l in open(path("c", "sequences", sequence, "phonemes.tsv")).read().splitlines()[1:]]
        onset = min(float(p[0]) for p in spoken if p[2] != "SIL") - offset
        lines = [l.split("\t") for l in open(path("rec.tsv")).read().splitlines()]
        first_open = [float(l[0]) for l in lines if l[1] != "X"][0]
        check(abs(first_open - onset) <= 0.041, "cues in the frames' time: first at %.3f, speech at %.3f" % (first_open, onset))
    open(path("keep.tsv"), "w").write("mine")
    for args, expected in ((["export", "coffee", "--model", "c/model"], "nothing to export"),
                           (["export", "c/analysis", "--glb", "x.glb"], "neither an animation folder"),
                           (["export", "coffee", "--glb", "x.glb"], "--model"),
                           (["export", "coffee", "--model", "c/model", "--glb", "x.gltf"], "ends in .glb"),
                           (["export", "coffee", "--model", "c/model", "--cues", "coffee/phonemes.tsv"], "coffee/phonemes.tsv"),
                           (["export", "coffee", "--model", "c/model", "--size", "wide", "--glb", "x.glb"], "--size"),
                           (["export", "coffee", "--model", "c/model", "--mesh-format", "stl", "--meshes", "x"], "--mesh-format")):
        rc, out, err = run(*args)
        check(rc != 0 and one_error(err, expected), "%r: %r" % (args, err))
    check(not os.path.exists(path("x.glb")) and not os.path.exists(path("x.gltf"))
          and open(path("coffee", "phonemes.tsv")).read().startswith("start"), "nothing written, inputs kept")

# articulate view: the window that fits, to a PNG; bad input refused.
if os.path.exists(path("coffee", "trajectory.tsv")) and os.environ.get("DISPLAY"):
    from vtkmodules.vtkIOImage import vtkPNGReader

    def png_size(file):
        reader = vtkPNGReader()
        reader.SetFileName(file)
        reader.Update()
        return reader.GetOutput().GetDimensions()[:2]

    sequence = speech[0]["sequence"] if speech else ""
    for args, expected in ((["view", "c", "--screenshot", "v-corpus.png", "--time", "1"], "[view] recording"),
                           (["view", "c/model", "--screenshot", "v-model.png", "--size", "640x400"], "[view] recording"),
                           (["view", "coffee", "--model", "c/model", "--compare", "c/registered/" + sequence,
                             "--screenshot", "v-compare.png"], "[view] animation"),
                           (["view", "c/analysis", "--screenshot", "v-manifold.png", "--highlight", "AA", "--dims", "1,3,2"],
                            "[view] the manifold"),
                           (["view", "c/analysis", "--graph", "--screenshot", "v-graph.png"], "[view] the substitution graph"),
                           (["view", "coffee", "--model", "c/model", "--compare", "c/registered/" + sequence, "--chart",
                             "--component", "2", "--screenshot", "v-chart.png", "--size", "640x400"], "[view] a2 of coffee")):
        rc, out, err = run(*args)
        shot = path(args[args.index("--screenshot") + 1])
        size = (640, 400) if "--size" in args else (960, 640)
        check(rc == 0 and expected in out and os.path.exists(shot) and png_size(shot) == size,
              "%r: %r %s" % (args, out, last_line(err)))
    for args, expected in ((["view", "nothing", "--screenshot", "x.png"], "nothing"),
                           (["view", "c/analysis", "--screenshot", "x.png", "--dims", "1,2"], "--dims"),
                           (["view", "c/analysis", "--screenshot", "x.png", "--dims", "1,2,99"], "dimension 99"),
                           (["view", "c", "--graph", "--screenshot", "x.png"], "visemes.tsv"),
                           (["view", "coffee", "--model", "c/model", "--chart", "--component", "99", "--screenshot", "x.png"], "a99")):
        rc, out, err = run(*args)
        check(rc != 0 and one_error(err, expected), "%r: %r" % (args, err))
    check(not os.path.exists(path("x.png")), "no screenshot of a refused view")
    done = subprocess.run([sys.argv[1], "view", "c"], capture_output=True, text=True, cwd=work,
                          env={k: v for k, v in os.environ.items() if k != "DISPLAY"})
    check(done.returncode != 0 and "no X display" in done.stderr, "no display, no window: %r" % done.stderr)

# Run again: the toolkit's own folder is replaced; a user's folder is not.
rc, out, err = run("analyze", "c")
check(rc == 0, "analyze again: %s" % last_line(err))
os.makedirs(path("mine"))
open(path("mine", "notes.txt"), "w").write("mine")
rc, out, err = run("analyze", "c", "-o", "mine")
check(rc != 0 and one_error(err, "mine") and open(path("mine", "notes.txt")).read() == "mine"
      and os.listdir(path("mine")) == ["notes.txt"], "a user's folder: %r" % err)

# Bad input: one line, no analysis folder left behind.
os.makedirs(path("empty"))
open(path("empty", "corpus.json"), "w").write("{}")
for args, expected in ((["analyze", "empty"], "articulate model"),
                       (["analyze", "c", "-o", "bad", "--neighbors", "4", "--dims", "6"], "at least as many neighbours"),
                       (["analyze", "c", "-o", "bad", "--threshold", "-1"], "--threshold"),
                       (["analyze", "c", "-o", "bad", "--threshold", "wide"], "--threshold"),
                       (["analyze", "c", "-o", "bad", "--tips", "100000"], "not a sample"),
                       (["analyze", "c", "-o", "c/model"], "c/model")):
    rc, out, err = run(*args)
    check(rc != 0 and one_error(err, expected), "%r: %r" % (args, err))
check(not os.path.exists(path("empty", "analysis")) and not os.path.exists(path("bad")), "no half-written analysis")
check(os.path.exists(path("c", "model", "model.vtp")), "the model is kept")

# articulate lle: a curve in 10-D with a header row unrolls to its arc length.
with open(path("curve.csv"), "w") as f:
    f.write(",".join("c%d" % i for i in range(10)) + "\n")
    for i in range(300):
        t = 4.0 * (i + 0.5) / 300
        f.write(",".join("%.17g" % v for v in [math.cos(0.7 * j * t) / j for j in range(1, 6)]
                         + [math.sin(0.7 * j * t) / j for j in range(1, 6)]) + "\n")
rc, out, err = run("lle", "curve.csv", "-o", "embedding.csv", "--neighbors", "6", "--dims", "1")
lines = open(path("embedding.csv")).read().splitlines() if rc == 0 else []
y = [float(l) for l in lines[1:]]
steps = sum(1 for a, b in zip(y, y[1:]) if b > a)
check(rc == 0 and lines[0] == "LLE01" and len(y) == 300 and max(steps, 299 - steps) == 299 and "[lle] 300 points" in out,
      "lle of a curve: %r %s" % (lines[:2], last_line(err)))
# Held poses (10 groups of 7 points each other's nearest, along the curve,
# 3 passing points between them): the default makes the neighbourhoods
# symmetric, says so, and the groups come out in order; --neighborhoods
# nearest is standard LLE.
times = [g + (0.002 * j if j < 7 else 0.25 * (j - 6)) for g in range(10) for j in range(10 if g < 9 else 7)]
with open(path("held.csv"), "w") as f:
    for t in times:
        t *= 0.4
        f.write(",".join("%.17g" % v for v in [math.cos(0.7 * j * t) / j for j in range(1, 6)]
                         + [math.sin(0.7 * j * t) / j for j in range(1, 6)]) + "\n")
rc, out, err = run("lle", "held.csv", "-o", "held-embedding.csv", "--dims", "1")
y = [float(l) for l in open(path("held-embedding.csv")).read().splitlines()[1:]] if rc == 0 else []
means = [sum(v for v, t in zip(y, times) if int(t) == g and t - g < 0.1) / 7 for g in range(10)] if y else []
ordered = means and (means == sorted(means) or means == sorted(means, reverse=True))
check(rc == 0 and ordered and "10 closed classes" in out and "made symmetric" in out,
      "lle of held poses: groups %r, %r %s" % (means, out, last_line(err)))
rc, out, err = run("lle", "held.csv", "-o", "held-nearest.csv", "--dims", "1", "--neighborhoods", "nearest")
check(rc == 0 and "made symmetric" not in out, "--neighborhoods nearest: %r %s" % (out, last_line(err)))
with open(path("ragged.csv"), "w") as f:
    f.write("a,b\n1,2\n3\n")
with open(path("few.csv"), "w") as f:
    f.write("1,2\n3,4\n5,6\n")
for args, expected in ((["lle", "ragged.csv", "-o", "r.csv"], "ragged.csv:3: 1 cells"),
                       (["lle", "few.csv", "-o", "f.csv"], "at least 7 points"),
                       (["lle", "curve.csv", "-o", "d.csv", "--neighbors", "3", "--dims", "4"], "at least as many neighbours"),
                       (["lle", "curve.csv", "-o", "curve.csv"], "curve.csv"),
                       (["lle", "curve.csv", "-o", "s.csv", "--solver", "magic"], "--solver"),
                       (["lle", "curve.csv", "-o", "s.csv", "--neighborhoods", "all"], "--neighborhoods")):
    rc, out, err = run(*args)
    check(rc != 0 and one_error(err, expected), "%r: %r" % (args, err))
check(not any(os.path.exists(path(f)) for f in ("r.csv", "f.csv", "d.csv", "s.csv"))
      and open(path("curve.csv")).readline().startswith("c0,"), "nothing written on bad input; the input kept")

test.finish("analyze and lle: files, codes, graph, Python, bad input")
