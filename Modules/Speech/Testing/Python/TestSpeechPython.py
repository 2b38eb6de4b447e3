"""The Speech classes from Python: speak, align, label frames, synchronize."""
import os
import sys

import articulate

out = os.environ.get("ARTICULATE_TEST_OUTPUT_DIR", ".")
failures = []

synth = articulate.vtkSpeechSynthesizer()
synth.SetText("Peter Piper picked a peck of pickled peppers.")
if not synth.Synthesize():
    sys.exit(synth.GetErrorMessage())
wav = os.path.join(out, "peter.wav")
if not synth.WriteAudio(wav):
    sys.exit(synth.GetErrorMessage())
truth = synth.GetPhonemes()

aligner = articulate.vtkForcedAligner()
aligner.SetFileName(wav)
aligner.SetText(synth.GetText())
aligner.Update()
phones, words = aligner.GetPhones(), aligner.GetWords()
if aligner.GetErrorMessage():
    sys.exit(aligner.GetErrorMessage())
said = [words.GetValueByName(r, "Phoneme").ToString() for r in range(words.GetNumberOfRows())]
if said != ["peter", "piper", "picked", "a", "peck", "of", "pickled", "peppers"]:
    failures.append("words %s" % said)
if not aligner.GetMatchFactor() > 0.5:
    failures.append("match %f" % aligner.GetMatchFactor())
# Every word's start within 40 ms of espeak-ng's timing for it.
espeak_words = synth.GetWords()
for r in range(min(words.GetNumberOfRows(), espeak_words.GetNumberOfRows())):
    got = words.GetValueByName(r, "Start").ToDouble()
    want = espeak_words.GetValueByName(r, "Start").ToDouble()
    if abs(got - want) > 0.04:
        failures.append("word %d starts at %.3f, espeak-ng says %.3f" % (r, got, want))

# The audio's duration; at 100 recognizer frames/s no phone is shorter than
# its 3 HMM states (30 ms), at the default 200 some consonants are; without a
# transcript the free phone loop recognizes phones and no words.
if abs(aligner.GetAudioDuration() - synth.GetDuration()) > 0.01:
    failures.append("audio duration %.3f, espeak-ng made %.3f" % (aligner.GetAudioDuration(), synth.GetDuration()))
def shortest(table):
    spoken = [r for r in range(table.GetNumberOfRows()) if table.GetValueByName(r, "Phoneme").ToString() != "SIL"]
    return min(table.GetValueByName(r, "End").ToDouble() - table.GetValueByName(r, "Start").ToDouble() for r in spoken)
at200 = shortest(phones)
aligner.SetFrameRate(100)
aligner.SetMatchScoring(False)
aligner.Update()
at100 = shortest(aligner.GetPhones())
if not (at100 >= 0.0299 and at200 < 0.0299):
    failures.append("shortest phone %.3f s at 100 frames/s, %.3f s at 200" % (at100, at200))
aligner.SetFrameRate(200)
aligner.SetRecognizePhones(True)
aligner.Update()
recognized = aligner.GetPhones()
if aligner.GetErrorMessage() or recognized.GetNumberOfRows() < 10 or aligner.GetWords().GetNumberOfRows() != 0:
    failures.append("recognition: %r, %d phones, %d words" % (aligner.GetErrorMessage(), recognized.GetNumberOfRows(),
                                                            aligner.GetWords().GetNumberOfRows()))
aligner.SetRecognizePhones(False)
aligner.SetMatchScoring(True)
aligner.Update()
phones, words = aligner.GetPhones(), aligner.GetWords()

labeler = articulate.vtkFrameLabeler()
labeler.SetInputConnection(aligner.GetOutputPort(0))
labeler.Update()
frames = labeler.GetFrames()
expected = int(-(-phones.GetValueByName(phones.GetNumberOfRows() - 1, "End").ToDouble() * 40 // 1))
if frames.GetNumberOfRows() != expected:
    failures.append("%d frames, expected %d" % (frames.GetNumberOfRows(), expected))
visemes = sum(frames.GetValueByName(r, "IsViseme").ToInt() for r in range(frames.GetNumberOfRows()))
if visemes != labeler.GetTriphones().GetNumberOfRows():
    failures.append("%d visemes but %d triphones" % (visemes, labeler.GetTriphones().GetNumberOfRows()))

sync = articulate.vtkBeepSynchronizer()
sync.SetFileName(wav)
sync.SetNumberOfFrames(100)
if sync.Update() or "no 2000 Hz beep" not in sync.GetErrorMessage():
    failures.append("beeps in plain speech: %s" % sync.GetErrorMessage())

dictionary = articulate.vtkPronunciationDictionary()
dictionary.Load("")
if dictionary.Pronounce("ledger") != "L EH JH ER" or dictionary.GetNumberOfWords() < 100000:
    failures.append("dictionary: %s" % dictionary.Pronounce("ledger"))

# One run at a time writes into a corpus: while another process holds its
# lock (Core's CorpusLock), vtkCorpusLabeling is refused at once and writes nothing.
import fcntl  # noqa: E402
locked = os.path.join(out, "locked-corpus")
os.makedirs(locked, exist_ok=True)
with open(os.path.join(locked, "corpus.json"), "w") as f:
    f.write('{ "format": "articulate-corpus", "version": 1, "name": "session", "units": "mm",\n  "simulated": false, "scan_frame_rate": 40, "camera_frame_rate": 200,\n  "image_size": [640, 480], "reference": { "sequence": "s001", "frame": 0 },\n  "sequences": [ { "id": "s001", "frames": 412, "frame_rate": 40, "kind": "sentence",\n                   "text": "Bobby ripped the ledger." } ] }')
with open(os.path.join(locked, ".articulate-lock"), "a+") as held:
    fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)
    held.truncate(0)
    held.write("another articulate label (process 1, since a minute ago)\n")
    held.flush()
    stage = articulate.vtkCorpusLabeling()
    stage.SetCorpus(locked)
    stage.GlobalWarningDisplayOff()
    ran = stage.Run()
    fcntl.flock(held, fcntl.LOCK_UN)
message = stage.GetErrorMessage()
if ran or "is writing into it" not in message or "another articulate label (process 1" not in message:
    failures.append("vtkCorpusLabeling beside a held lock: %r" % message)
if os.path.exists(os.path.join(locked, "sequences")):
    failures.append("vtkCorpusLabeling wrote beside a held lock")

# Speaker adaptation from Python: the same class as `articulate adapt`; a
# folder that is not a corpus is refused in one line, nothing written.
adaptation = articulate.vtkSpeakerAdaptation()
adaptation.SetCorpus(os.path.join(out, "no-such-corpus"))
adaptation.SetMaximumIterations(1)
adaptation.GlobalWarningDisplayOff()
if adaptation.Run() or "corpus.json" not in adaptation.GetErrorMessage() or adaptation.GetNumberOfIterations() != 0:
    failures.append("vtkSpeakerAdaptation of no corpus: %r" % adaptation.GetErrorMessage())
if os.path.exists(os.path.join(out, "no-such-corpus")):
    failures.append("vtkSpeakerAdaptation wrote into a folder that is no corpus")
aligner.SetAcousticModel("/no/such/model")
aligner.Update()
if "no pocketsphinx acoustic model there" not in aligner.GetErrorMessage():
    failures.append("vtkForcedAligner with a missing acoustic model: %r" % aligner.GetErrorMessage())
aligner.SetAcousticModel("")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("speech from Python: %d phones, %d frames" % (phones.GetNumberOfRows(), frames.GetNumberOfRows()))
