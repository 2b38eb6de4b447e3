#include "ArticulateSpeechCommands.h"
#include "ArticulateSynthesisCommands.h"

#include "ArticulateProgress.h"

#include "AlignmentEvaluation.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateJSON.h"
#include "BeepSynchronization.h"
#include "EspeakSpeech.h"
#include "PhonemeSegmentFormats.h"
#include "PhonemeSegmentTable.h"
#include "PocketsphinxAligner.h"
#include "SessionSyncFile.h"
#include "vtkCorpusLabeling.h"
#include "vtkForcedAligner.h"
#include "vtkCorpusManifest.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPhonemeInventory.h"
#include "vtkPhonemeSegmentWriter.h"
#include "vtkPointData.h"
#include "vtkPronunciationDictionary.h"
#include "vtkScanSequenceReader.h"
#include "vtkSpeechSynthesizer.h"
#include "vtkTable.h"

#include <algorithm>

#include <CLI/CLI.hpp>

#include <cmath>
#include <limits>
#include <cstring>
#include <cstdio>
#include <memory>
#include <sstream>

namespace articulate
{
namespace cli
{
namespace
{
// Writes segments in the format of the file's extension (atomically).
void WriteSegments(const std::vector<PhonemeSegment>& segments, const std::string& fileName, const char* tier)
{
  vtkNew<vtkTable> table;
  SegmentsToTable(segments, table);
  vtkNew<vtkPhonemeSegmentWriter> writer;
  ObserveErrors(writer);
  writer->SetInputData(table);
  writer->SetFileName(fileName.c_str());
  writer->SetTierName(tier);
  writer->Write();
  if (!std::string(writer->GetErrorMessage()).empty())
  {
    throw CommandError(writer->GetErrorMessage());
  }
}

std::vector<PhonemeSegment> ReadSegments(const std::string& fileName)
{
  auto segments = ReadSegmentFile(fileName);
  NormalizePhonemeLabels(segments, fileName);
  return segments;
}

std::string Trimmed(std::string s)
{
  const std::size_t b = s.find_first_not_of(" \t\r\n");
  const std::size_t e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// ---------------------------------------------------------------- speak
struct SpeakOptions
{
  std::string Text;
  std::string Out;
  std::string Voice = "en-us";
  int WordsPerMinute = 175;
  std::string Model;
};

void RunSpeak(const SpeakOptions& o)
{
  if (Trimmed(o.Text).empty())
  {
    throw CommandError("nothing to say: the text is empty");
  }
  if (!o.Model.empty())
  {
    // The short form of synthesize --text: the face speaks it too.
    RunSpeakWithModel(o.Text, o.Model, o.Out, o.Voice, o.WordsPerMinute);
    return;
  }
  vtkNew<vtkSpeechSynthesizer> speech;
  ObserveErrors(speech);
  speech->SetText(o.Text.c_str());
  speech->SetVoice(o.Voice.c_str());
  speech->SetWordsPerMinute(o.WordsPerMinute);
  if (!speech->Synthesize())
  {
    throw CommandError(speech->GetErrorMessage());
  }
  MakeDirectories(o.Out);
  if (!speech->WriteAudio(o.Out + "/audio.wav"))
  {
    throw CommandError(speech->GetErrorMessage());
  }
  WriteSegments(TableToSegments(speech->GetPhonemes()), o.Out + "/phonemes.tsv", "phones");
  WriteSegments(TableToSegments(speech->GetWords()), o.Out + "/words.tsv", "words");
  WriteFileAtomically(o.Out + "/transcript.txt", o.Text + "\n");
  Say("spoke " + Fixed(speech->GetDuration(), 2) + " s (" + std::to_string(speech->GetPhonemes()->GetNumberOfRows()) +
    " phonemes, " + std::to_string(speech->GetWords()->GetNumberOfRows()) + " words) to " + o.Out +
    "/{audio.wav,phonemes.tsv,words.tsv,transcript.txt}");
}

// ---------------------------------------------------------------- align
struct AlignOptions
{
  std::string Audio;
  std::string Text;
  std::string Transcript;
  std::string Out;
  std::string Words;
  std::string Reference;
  std::string Dictionary;
  int Passes = 1;
  int FrameRate = 200;
  bool NoConfidence = false;
  bool TextGiven = false; ///< --text or --transcript was given (then it must say something)
};

void PrintAccuracy(const BoundaryAccuracy& a, const std::string& against)
{
  Say("against " + against + ": " + std::to_string(a.MatchedPhones) + "/" +
    std::to_string(a.ReferencePhones) + " phones matched, " + std::to_string(a.Boundaries) +
    " boundaries, " + Fixed(100 * a.Within20ms, 1) + " % within 20 ms, mean error " +
    Fixed(1000 * a.MeanError, 1) + " ms");
}

void RunAlign(const AlignOptions& o)
{
  // The recording, transcript and reference are never overwritten.
  const std::vector<std::string> inputs{ o.Audio, o.Transcript, o.Reference, o.Dictionary };
  CheckOutputAgainstInputs(o.Out, inputs);
  if (!o.Words.empty())
  {
    CheckOutputAgainstInputs(o.Words, inputs);
    CheckOutputAgainstInputs(o.Words, { o.Out });
  }
  // Every input is read before anything is written: a bad reference must
  // not leave an alignment behind an exit status of 1.
  std::vector<PhonemeSegment> reference;
  if (!o.Reference.empty())
  {
    reference = ReadSegments(o.Reference);
  }
  const std::string text = o.Transcript.empty() ? o.Text : ReadText(o.Transcript);
  if (Trimmed(text).empty() && (o.TextGiven || !o.Transcript.empty()))
  {
    throw CommandError((o.Transcript.empty() ? std::string("--text") : o.Transcript) +
      ": the transcript is empty (leave out --text and --transcript to recognize the phones instead)");
  }
  vtkNew<vtkForcedAligner> aligner;
  ObserveErrors(aligner);
  aligner->SetFileName(o.Audio.c_str());
  aligner->SetText(text.c_str());
  aligner->SetDictionaryFileName(o.Dictionary.c_str());
  aligner->SetPasses(o.Passes);
  aligner->SetFrameRate(o.FrameRate);
  aligner->SetMatchScoring(!o.NoConfidence);
  // No transcript: the free phone loop's phone string.
  aligner->SetRecognizePhones(Trimmed(text).empty());
  aligner->Update();
  std::istringstream warnings(aligner->GetWarnings());
  for (std::string w; std::getline(warnings, w);)
  {
    std::fprintf(stderr, "articulate: warning: %s\n", w.c_str());
  }
  if (*aligner->GetErrorMessage())
  {
    throw CommandError(aligner->GetErrorMessage());
  }
  const std::vector<PhonemeSegment> phones = TableToSegments(aligner->GetPhones());
  if (aligner->GetRecognizePhones())
  {
    Say("recognized " + std::to_string(phones.size()) + " phones (no transcript given)");
  }
  else
  {
    if (!o.Words.empty())
    {
      WriteSegments(TableToSegments(aligner->GetWords()), o.Words, "words");
    }
    Say("aligned " + std::to_string(phones.size()) + " phones, " +
      std::to_string(aligner->GetWords()->GetNumberOfRows()) + " words of " + Fixed(aligner->GetAudioDuration(), 2) +
      " s; match " + Fixed(aligner->GetMatchFactor(), 3));
  }
  WriteSegments(phones, o.Out, "phones");
  if (!o.Reference.empty())
  {
    PrintAccuracy(CompareBoundaries(reference, phones), o.Reference);
  }
}

// ---------------------------------------------------------------- label
struct LabelOptions
{
  std::string Corpus;
  double Lead = 0.15;
  double Lag = 0.15;
  std::string Segments;
  std::string Motion;
  bool MotionFromScans = false;
  std::string Keep;
  int Passes = 1;
};

void RunLabel(const LabelOptions& o)
{
  int keepFirst = -1, keepLast = -1;
  if (!o.Keep.empty() && (std::sscanf(o.Keep.c_str(), "%d:%d", &keepFirst, &keepLast) != 2 ||
                           keepFirst < 0 || keepLast < keepFirst))
  {
    throw CommandError("--keep '" + o.Keep + "' is not FIRST:LAST (frame numbers, FIRST <= LAST)");
  }
  vtkNew<vtkCorpusLabeling> labeling;
  labeling->SetCorpus(o.Corpus.c_str());
  labeling->SetLead(o.Lead);
  labeling->SetLag(o.Lag);
  labeling->SetSegmentsFile(o.Segments.c_str());
  labeling->SetMotionFile(o.Motion.c_str());
  labeling->SetMotionFromScans(o.MotionFromScans);
  labeling->SetKeepFirst(keepFirst);
  labeling->SetKeepLast(keepLast);
  labeling->SetPasses(o.Passes);
  ObserveErrors(labeling);
  ProgressReporter progress("labelling " + o.Corpus);
  progress.Observe(labeling);
  const bool ok = labeling->Run();
  progress.Finish();
  for (int w = 0; w < labeling->GetNumberOfWarnings(); ++w)
  {
    std::fprintf(stderr, "articulate: warning: %s\n", labeling->GetWarning(w).c_str());
  }
  if (!ok)
  {
    throw CommandError(labeling->GetErrorMessage());
  }
  const int labelled = labeling->GetNumberOfLabelled(), n = labeling->GetNumberOfSequences();
  Say("labelled " + std::to_string(labelled) + " sequences of " + o.Corpus +
    " (phonemes.tsv, labels.tsv, triphones.tsv, sync.json in each)" +
    (labelled < n ? "; " + std::to_string(n - labelled) + " expression sequences have nothing to label" : ""));
}
} // namespace

void RunSpeechDemo(const std::string& corpus)
{
  LabelOptions options;
  options.Corpus = corpus;
  RunLabel(options);

  // Against the simulator's truth.
  vtkNew<vtkCorpusManifest> manifest;
  if (!manifest->Read(corpus + "/corpus.json"))
  {
    throw CommandError(manifest->GetErrorMessage());
  }
  std::vector<BoundaryAccuracy> parts;
  double beepError = 0.0;
  for (int i = 0; i < manifest->GetNumberOfSequences(); ++i)
  {
    const std::string id = manifest->GetSequenceId(i);
    parts.push_back(CompareBoundaries(ReadSegments(corpus + "/truth/" + id + "/phonemes.tsv"),
      ReadSegments(corpus + "/sequences/" + id + "/phonemes.tsv")));
    const SessionSyncRecord found = ReadSessionSync(corpus + "/sequences/" + id + "/sync.json");
    const json::Value truthFile = json::ReadFile(corpus + "/truth/" + id + "/session.json");
    const json::Object truth(truthFile, corpus + "/truth/" + id + "/session.json", "");
    beepError = std::max({ beepError, std::abs(found.StartBeep - truth.Number("start_beep")),
      std::abs(found.EndBeep - truth.Number("end_beep")) });
  }
  const auto all = PoolBoundaries(parts);
  Say("[label] against the truth: beeps within " + Fixed(1000 * beepError, 3) + " ms; phone boundaries " +
    Fixed(100 * all.Within20ms, 1) + " % within 20 ms, mean error " + Fixed(1000 * all.MeanError, 1) + " ms (" +
    std::to_string(all.Boundaries) + " boundaries)");
}

void AddSpeechCommands(CLI::App& app, std::vector<Command>& commands)
{
  auto speak = std::make_shared<SpeakOptions>();
  auto* s = app.add_subcommand("speak", "Speak a text with espeak-ng: audio and its phoneme timing, no recognition needed");
  s->add_option("text", speak->Text, "What to say")->required();
  s->add_option("-o,--out", speak->Out, "Folder for audio.wav, phonemes.tsv, words.tsv, transcript.txt")->required();
  s->add_option("--voice", speak->Voice, "espeak-ng voice")->capture_default_str();
  s->add_option("--wpm", speak->WordsPerMinute, "Words per minute")->capture_default_str()->check(CLI::Range(80, 450));
  s->add_option("--model", speak->Model,
    "A model folder (CORPUS/model, with CORPUS/analysis): the face speaks it too, as articulate synthesize --text does");
  commands.push_back({ s, [speak] { RunSpeak(*speak); } });

  auto align = std::make_shared<AlignOptions>();
  auto* a = app.add_subcommand("align", "Align audio to its transcript (pocketsphinx): phone and word segments");
  a->add_option("audio", align->Audio, "Audio file (WAV, FLAC, OGG; any sample rate)")->required();
  auto* text = a->add_option("--text", align->Text, "What is said (without it: the phones heard, no transcript)");
  a->add_option("--transcript", align->Transcript, "File holding what is said")->excludes(text);
  a->add_option("-o,--out", align->Out, "Phone segments to write (.tsv, .TextGrid, .ctm, .lab, .seg)")->required();
  a->add_option("--words", align->Words, "Word segments to write");
  a->add_option("--reference", align->Reference, "Reference segments: print the boundary accuracy against them");
  a->add_option("--dictionary", align->Dictionary, "Pronunciation dictionary (default: Debian's CMU dictionary)");
  a->add_option("--passes", align->Passes, "Averaged passes with shifted padding")->capture_default_str()->check(CLI::Range(1, 16));
  a->add_option("--frame-rate", align->FrameRate, "Recognizer frames per second")->capture_default_str()->check(CLI::Range(50, 400));
  a->add_flag("--no-confidence", align->NoConfidence, "Skip the phone-loop pass that gives the confidences (twice as fast)");
  commands.push_back({ a, [align, text] {
    AlignOptions options = *align;
    options.TextGiven = text->count() > 0;
    RunAlign(options);
  } });

  auto label = std::make_shared<LabelOptions>();
  auto* l = app.add_subcommand("label", "Beeps, alignment and frame labels for every sequence of a corpus");
  l->add_option("corpus", label->Corpus, "Corpus folder")->required();
  l->add_option("--lead", label->Lead, "Seconds kept before the speech")->capture_default_str()->check(FiniteNumber(0.0));
  l->add_option("--lag", label->Lag, "Seconds kept after the speech")->capture_default_str()->check(FiniteNumber(0.0));
  l->add_option("--segments", label->Segments,
    "Use this segment file of each sequence (another aligner's TextGrid, CTM, .lab, TSV) instead of aligning");
  l->add_option("--motion", label->Motion,
    "Per-frame motion energy file of each sequence (one number per line): widens the kept frames to the movement");
  l->add_flag("--motion-from-scans", label->MotionFromScans,
    "Widen the kept frames to where the scans (scans.pvd) show the face moving");
  l->add_option("--keep", label->Keep, "Frames to keep, FIRST:LAST, instead of the automatic crop");
  l->add_option("--passes", label->Passes, "Averaged alignment passes")->capture_default_str()->check(CLI::Range(1, 16));
  commands.push_back({ l, [label] { RunLabel(*label); } });
}
} // namespace cli
} // namespace articulate
