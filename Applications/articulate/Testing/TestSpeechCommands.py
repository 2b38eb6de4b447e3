"""`articulate demo`, `label`, `speak` and `align` end to end: the labels of a
recorded session checked against its truth (beep times, espeak-ng timing),
recomputed here independently of the C++ code; bad sessions fail clearly and
leave no label files."""
import json
import os
import shutil
import sys
import wave

from articulate_cli_test import CommandLineTest

test = CommandLineTest(sys.argv[1], sys.argv[2])
work, run, check = test.work, test.run, test.check


def table(path):
    with open(path) as f:
        rows = [line.rstrip("\n").split("\t") for line in f if line.strip() and not line.startswith("#")]
    return rows[0], rows[1:]


rc, out, err = run("demo", "--out", "demo")
check(rc == 0, "demo failed: %s" % err)
corpus = json.load(open(os.path.join(work, "demo", "corpus.json")))
check(len(corpus["sequences"]) == 2, "demo sequences")
for seq in corpus["sequences"]:
    folder = os.path.join(work, "demo", "sequences", seq["id"])
    truth = os.path.join(work, "demo", "truth", seq["id"])
    sync = json.load(open(os.path.join(folder, "sync.json")))
    beeps = json.load(open(os.path.join(truth, "session.json")))
    check(abs(sync["start_beep"] - beeps["start_beep"]) <= 0.001, "start beep %s" % sync)
    check(abs(sync["end_beep"] - beeps["end_beep"]) <= 0.001, "end beep %s" % sync)
    check(abs(sync["mismatch_frames"]) < 0.1, "mismatch %s" % sync["mismatch_frames"])
    # Frame i stands for start_beep + (i + 0.5) / 40; its phoneme is the
    # aligned segment holding that time.
    _, segments = table(os.path.join(folder, "phonemes.tsv"))
    segments = [(float(a), float(b), p) for a, b, p in (s[:3] for s in segments)]
    header, labels = table(os.path.join(folder, "labels.tsv"))
    check(header == ["frame", "time", "phoneme", "is_viseme", "kept"], "labels header %s" % header)
    check(len(labels) == seq["frames"], "%d label rows for %d frames" % (len(labels), seq["frames"]))
    previous = None
    for frame, time, phoneme, is_viseme, kept in labels:
        t = sync["start_beep"] + (int(frame) + 0.5) / 40.0
        check(abs(float(time) - t) < 1e-9, "frame %s time" % frame)
        holding = [(n, p) for n, (a, b, p) in enumerate(segments) if a <= t < b]
        check(holding and holding[0][1] == phoneme, "frame %s: %s, segments say %s" % (frame, phoneme, holding))
        # A new span (a viseme) where the segment changes.
        check((is_viseme == "1") == (previous is None or holding != previous), "frame %s viseme flag" % frame)
        previous = holding
    # The kept frames hold all of the true speech.
    _, true_segments = table(os.path.join(truth, "phonemes.tsv"))
    spoken = [(float(a), float(b)) for a, b, p in (s[:3] for s in true_segments) if p != "SIL"]
    first_kept = min(int(l[0]) for l in labels if l[4] == "1")
    last_kept = max(int(l[0]) for l in labels if l[4] == "1")
    check(sync["start_beep"] + first_kept / 40.0 <= spoken[0][0], "speech starts before the kept frames")
    check(sync["start_beep"] + (last_kept + 1) / 40.0 >= spoken[-1][1], "speech ends after the kept frames")
    # Triphones: one per span of labels, contexts from the neighbours.
    _, triphones = table(os.path.join(folder, "triphones.tsv"))
    spans = [l[2] for l in labels if l[3] == "1"]
    check([t[1] for t in triphones] == spans, "triphone phonemes")
    check(all(t[0] == (spans[i - 1] if i else "SIL") and t[2] == (spans[i + 1] if i + 1 < len(spans) else "SIL")
              for i, t in enumerate(triphones)), "triphone contexts")
check("[label] against the truth: beeps within" in out, "demo reports the speech figures: %r" % out)

# A recording that stopped before its end beep: that sequence fails with one
# clear line and gets no label files.
shutil.copytree(os.path.join(work, "demo"), os.path.join(work, "cut"))
seq = os.path.join(work, "cut", "sequences", "short-02")
for name in ("labels.tsv", "triphones.tsv", "sync.json", "phonemes.tsv"):
    os.remove(os.path.join(seq, name))
with wave.open(os.path.join(seq, "audio.wav")) as w:
    params, frames = w.getparams(), w.readframes(w.getnframes())
beeps = json.load(open(os.path.join(work, "cut", "truth", "short-02", "session.json")))
keep = int((beeps["end_beep"] - 0.05) * params.framerate) * params.sampwidth
with wave.open(os.path.join(seq, "audio.wav"), "wb") as w:
    w.setparams(params)
    w.writeframes(frames[:keep])
rc, out, err = run("label", "cut")
check(rc == 1 and err.strip().splitlines()[-1].startswith("articulate: error: sequence short-02: only one 2000 Hz beep"),
      "cut recording: %r" % err)
check(not any(os.path.exists(os.path.join(seq, n)) for n in ("labels.tsv", "triphones.tsv", "sync.json", "phonemes.tsv")),
      "label files written for a sequence that failed")
check(os.path.exists(os.path.join(work, "cut", "sequences", "short-01", "labels.tsv")), "the good sequence is labelled")

# Another aligner's segments instead of aligning (here: the truth), a manual
# crop, and motion energy that widens the automatic one.
for seq_id in ("short-01", "short-02"):
    shutil.copy(os.path.join(work, "demo", "truth", seq_id, "phonemes.tsv"),
                os.path.join(work, "demo", "sequences", seq_id, "reference.tsv"))
rc, out, err = run("label", "demo", "--segments", "reference.tsv", "--keep", "5:60")
check(rc == 0, "label --segments --keep: %r" % err)
_, labels = table(os.path.join(work, "demo", "sequences", "short-01", "labels.tsv"))
check([int(l[0]) for l in labels if l[4] == "1"] == list(range(5, 61)), "--keep 5:60")
_, truth_segments = table(os.path.join(work, "demo", "truth", "short-01", "phonemes.tsv"))
sync = json.load(open(os.path.join(work, "demo", "sequences", "short-01", "sync.json")))
for frame, time, phoneme, _, _ in labels:
    t = float(time)
    holding = [p for a, b, p in (s[:3] for s in truth_segments) if float(a) <= t < float(b)]
    check((holding[0] if holding else "SIL") == phoneme, "frame %s labelled from the given segments" % frame)
frames = corpus["sequences"][0]["frames"]
for seq_id in ("short-01", "short-02"):
    with open(os.path.join(work, "demo", "sequences", seq_id, "motion.txt"), "w") as f:
        n = [s["frames"] for s in corpus["sequences"] if s["id"] == seq_id][0]
        f.write("\n".join("1.0" for _ in range(n)) + "\n")
rc, out, err = run("label", "demo", "--motion", "motion.txt")
_, labels = table(os.path.join(work, "demo", "sequences", "short-01", "labels.tsv"))
check(rc == 0 and all(l[4] == "1" for l in labels), "motion everywhere keeps every frame: %r" % err)
# Motion energy of the scans widens the crop (the mouth moves before and after
# the sound), never narrows it.
audio_only = {}
for seq_id in ("short-01", "short-02"):
    os.remove(os.path.join(work, "demo", "sequences", seq_id, "motion.txt"))
rc, out, err = run("label", "demo")
for seq_id in ("short-01", "short-02"):
    audio_only[seq_id] = json.load(open(os.path.join(work, "demo", "sequences", seq_id, "sync.json")))["kept_frames"]
rc, out, err = run("label", "demo", "--motion-from-scans")
check(rc == 0, "label --motion-from-scans: %r" % err)
for seq_id in ("short-01", "short-02"):
    kept = json.load(open(os.path.join(work, "demo", "sequences", seq_id, "sync.json")))["kept_frames"]
    check(kept[0] <= audio_only[seq_id][0] and kept[1] >= audio_only[seq_id][1] and kept[0] >= 20,
          "%s: kept %s with motion, %s from the audio" % (seq_id, kept, audio_only[seq_id]))

rc, out, err = run("label", "demo", "--keep", "9:3")
check(rc == 1 and "--keep '9:3' is not FIRST:LAST" in err, "bad --keep: %r" % err)

# speak, then align the speech to its transcript and to the truth.
rc, out, err = run("speak", "We were away a year ago.", "-o", "spoken")
check(rc == 0 and all(os.path.exists(os.path.join(work, "spoken", f))
                      for f in ("audio.wav", "phonemes.tsv", "words.tsv", "transcript.txt")), "speak: %r" % err)
rc, out, err = run("align", "spoken/audio.wav", "--transcript", "spoken/transcript.txt", "-o", "spoken/aligned.TextGrid",
                   "--words", "spoken/aligned-words.tsv", "--reference", "spoken/phonemes.tsv")
check(rc == 0 and "within 20 ms" in out, "align: %r %r" % (out, err))
_, words = table(os.path.join(work, "spoken", "aligned-words.tsv"))
check([w[2] for w in words] == ["we", "were", "away", "a", "year", "ago"], "aligned words %s" % words)
rc, out, err = run("segments", "spoken/aligned.TextGrid")
check(rc == 0 and out.startswith("start\tend\tphoneme"), "aligned TextGrid reads back: %r" % err)

# adapt: the acoustic model adapted to the demo's speaker, its record, and
# label and align using it; bad requests refused in one line.
rc, out, err = run("adapt", "demo")
check(rc == 0 and "adapted the acoustic model to 2 sequences" in out, "adapt: %r %r" % (out, err))
model = os.path.join(work, "demo", "acoustic-model")
record = json.load(open(os.path.join(model, "adaptation.json")))
check(record["utterances"] == 2 and 1 <= len(record["iterations"]) <= 2, "adaptation.json %s" % record)
gain = record["iterations"][0]["log_likelihood_after"] - record["iterations"][0]["log_likelihood_before"]
check(gain > 0.5 and "iteration 1: log-likelihood per frame" in out, "likelihood gain %s: %r" % (gain, out))
check(all(os.path.exists(os.path.join(model, f)) for f in ("mdef", "means", "variances", "mixture_weights",
                                                          "transition_matrices", "feat.params", "noisedict")),
      "adapted model files: %s" % os.listdir(model))
check(not os.path.exists(os.path.join(model, "sendump")) and not os.path.exists(os.path.join(model, "work")),
      "adapted model holds a sendump or its work folder: %s" % os.listdir(model))
rc, out, err = run("label", "demo", "--model", "demo/acoustic-model")
check(rc == 0, "label --model: %r" % err)
provenance = json.load(open(os.path.join(work, "demo", "sequences", "short-01", "labels.provenance.json")))
check(provenance["settings"]["acoustic_model"] == "demo/acoustic-model", "label provenance %s" % provenance["settings"])
rc, out, err = run("label", "demo", "--adapt")
check(rc == 0 and "aligned with the acoustic model adapted to the speaker" in out, "label --adapt: %r %r" % (out, err))
rc, out, err = run("align", "spoken/audio.wav", "--transcript", "spoken/transcript.txt", "-o", "spoken/adapted.tsv",
                   "--model", "demo/acoustic-model", "--reference", "spoken/phonemes.tsv")
check(rc == 0 and "within 20 ms" in out, "align --model: %r %r" % (out, err))
rc, out, err = run("align", "spoken/audio.wav", "--transcript", "spoken/transcript.txt", "-o", "spoken/none.tsv",
                   "--model", "no-such-model")
check(rc == 1 and "no pocketsphinx acoustic model there" in err and not os.path.exists(os.path.join(work, "spoken", "none.tsv")),
      "align --model missing: %r" % err)
rc, out, err = run("adapt", "demo", "--no-mllr", "--no-map")
check(rc == 1 and "leave nothing to adapt" in err, "adapt --no-mllr --no-map: %r" % err)
os.makedirs(os.path.join(work, "mine"))
open(os.path.join(work, "mine", "notes.txt"), "w").write("a user's file")
# Never onto the corpus, a sequence's folder or the model it adapts.
for target, extra in (("demo", []), ("demo/sequences/short-01", []),
                      ("demo/acoustic-model", ["--model", "demo/acoustic-model"])):
    rc, out, err = run("adapt", "demo", "-o", target, *extra)
    check(rc == 1 and ("is the input" in err or "holding the input" in err), "adapt -o %s: %r" % (target, err))
check(os.path.exists(os.path.join(work, "demo", "corpus.json")) and
      os.path.exists(os.path.join(work, "demo", "sequences", "short-01", "audio.wav")) and
      os.path.exists(os.path.join(model, "adaptation.json")), "adapt onto an input removed it")
rc, out, err = run("adapt", "demo", "-o", "mine")
check(rc == 1 and os.path.exists(os.path.join(work, "mine", "notes.txt")), "adapt over a user's folder: %r" % err)

test.finish("speech command checks passed")
