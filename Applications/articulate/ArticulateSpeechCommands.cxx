#include "ArticulateSpeechCommands.h"
#include "ArticulateSynthesisCommands.h"

#include "ArticulateProgress.h"

#include "AlignmentEvaluation.h"
#include "ArticulateAtomicFile.h"
#include "PhonemeSegmentFormats.h"
#include "PhonemeSegmentTable.h"
#include "vtkForcedAligner.h"
#include "vtkNew.h"
#include "vtkPhonemeSegmentWriter.h"
#include "vtkSpeechSynthesizer.h"
#include "vtkTable.h"


#include <CLI/CLI.hpp>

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
  std::string Model;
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
  aligner->SetAcousticModel(o.Model.c_str());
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

} // namespace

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
  a->add_option("--model", align->Model,
    "Acoustic model folder (default: Debian's en-us; e.g. one written by `articulate adapt`)");
  a->add_option("--passes", align->Passes, "Averaged passes with shifted padding")->capture_default_str()->check(CLI::Range(1, 16));
  a->add_option("--frame-rate", align->FrameRate, "Recognizer frames per second")->capture_default_str()->check(CLI::Range(50, 400));
  a->add_flag("--no-confidence", align->NoConfidence, "Leave out the confidences (match and per phone)");
  commands.push_back({ a, [align, text] {
    AlignOptions options = *align;
    options.TextGiven = text->count() > 0;
    RunAlign(options);
  } });

  AddLabelCommand(app, commands);
}
} // namespace cli
} // namespace articulate
