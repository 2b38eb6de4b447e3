#include "ArticulateSpeechCommands.h"
#include "ArticulateSynthesisCommands.h"

#include "ArticulateProgress.h"

#include "vtkAlignmentEvaluation.h"
#include "vtkArticulateAtomicFile.h"
#include "vtkArticulateArrayNames.h"
#include "vtkBeepSynchronization.h"
#include "vtkCorpusManifest.h"
#include "vtkEspeakSpeech.h"
#include "vtkNew.h"
#include "vtkPhonemeInventory.h"
#include "vtkPhonemeSegmentFormats.h"
#include "vtkPhonemeSegmentTable.h"
#include "vtkPhonemeSegmentWriter.h"
#include "vtkPocketsphinxAligner.h"
#include "vtkPronunciationDictionary.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkTable.h"
#include "vtkScanSequenceReader.h"
#include "vtkSessionSyncFile.h"
#include "vtkArticulateJSON.h"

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

vtkPronunciationDictionary* LoadDictionary(vtkPronunciationDictionary* dictionary, const std::string& file)
{
  if (!dictionary->Load(file))
  {
    throw CommandError(dictionary->GetErrorMessage());
  }
  return dictionary;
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
  SpeechVoice voice;
  voice.Name = o.Voice;
  voice.WordsPerMinute = o.WordsPerMinute;
  SpokenText spoken;
  try
  {
    spoken = SpeakText(o.Text, voice);
  }
  catch (const std::exception& e)
  {
    throw CommandError(e.what());
  }
  MakeDirectories(o.Out);
  WriteAudio(o.Out + "/audio.wav", spoken.Audio);
  WriteSegments(spoken.Phonemes, o.Out + "/phonemes.tsv", "phones");
  WriteSegments(spoken.Words, o.Out + "/words.tsv", "words");
  WriteFileAtomically(o.Out + "/transcript.txt", o.Text + "\n");
  Say("spoke " + Fixed(spoken.Audio.GetDuration(), 2) + " s (" + std::to_string(spoken.Phonemes.size()) +
    " phonemes, " + std::to_string(spoken.Words.size()) + " words) to " + o.Out +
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
  const AudioSignal audio = ReadAudio(o.Audio);
  std::string text = o.Text;
  if (!o.Transcript.empty())
  {
    text = ReadText(o.Transcript);
  }
  AlignmentOptions options;
  options.Passes = o.Passes;
  options.FrameRate = o.FrameRate;
  options.ScoreMatch = !o.NoConfidence;
  PhoneAligner aligner(options);
  std::vector<PhonemeSegment> phones;
  if (Trimmed(text).empty() && (o.TextGiven || !o.Transcript.empty()))
  {
    throw CommandError((o.Transcript.empty() ? std::string("--text") : o.Transcript) +
      ": the transcript is empty (leave out --text and --transcript to recognize the phones instead)");
  }
  if (Trimmed(text).empty())
  {
    // No transcript: the free phone loop's phone string.
    phones = aligner.Recognize(audio);
    Say("recognized " + std::to_string(phones.size()) + " phones (no transcript given)");
  }
  else
  {
    vtkNew<vtkPronunciationDictionary> dictionary;
    const auto words = Transcribe(text, LoadDictionary(dictionary, o.Dictionary));
    const auto alignment = aligner.Align(audio, words);
    phones = alignment.Phones;
    for (const auto& w : alignment.Warnings)
    {
      std::fprintf(stderr, "articulate: warning: %s\n", w.c_str());
    }
    if (!o.Words.empty())
    {
      WriteSegments(alignment.Words, o.Words, "words");
    }
    Say("aligned " + std::to_string(alignment.Phones.size()) + " phones, " +
      std::to_string(alignment.Words.size()) + " words of " + Fixed(audio.GetDuration(), 2) +
      " s; match " + Fixed(alignment.MatchFactor, 3));
  }
  WriteSegments(phones, o.Out, "phones");
  if (!o.Reference.empty())
  {
    PrintAccuracy(CompareBoundaries(ReadSegments(o.Reference), phones), o.Reference);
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

// Motion energy of a sequence's scans (thesis 8.4.2: frames are kept where
// the face moves): for each frame, the share of 4 x 4 pixel blocks valid in it
// and in the frame before whose mean depth changed by more than 1 mm. Blocks,
// not pixels: a decoded scan's depth noise (about 0.7 mm per pixel at
// 160 x 120) falls by 4 in a block's mean, far below 1 mm, itself far below
// what lips and jaw move in 25 ms.
std::vector<double> MotionFromScans(const std::string& folder, int frames)
{
  vtkNew<vtkScanSequenceReader> reader;
  ObserveErrors(reader);
  reader->SetFileName((folder + "/scans.pvd").c_str());
  reader->UpdateInformation();
  if (!std::string(reader->GetErrorMessage()).empty())
  {
    throw CommandError(reader->GetErrorMessage());
  }
  if (reader->GetNumberOfFrames() != frames)
  {
    throw CommandError(folder + "/scans.pvd: " + std::to_string(reader->GetNumberOfFrames()) + " scan frames for " +
      std::to_string(frames) + " frames in corpus.json");
  }
  constexpr int Block = 4;
  std::vector<double> motion(static_cast<std::size_t>(frames), 0.0);
  std::vector<float> previous;
  for (int f = 0; f < frames; ++f)
  {
    reader->UpdateTimeStep(reader->GetFrameTime(f));
    vtkImageData* frame = reader->GetOutput();
    vtkDataArray* coordinates = frame->GetPointData()->GetArray(names::Coordinates);
    vtkDataArray* valid = frame->GetPointData()->GetArray(names::Valid);
    if (!coordinates || !valid)
    {
      throw CommandError(folder + "/" + reader->GetFrameFileName(f) + ": not a scan frame (no Coordinates or Valid)");
    }
    const int width = frame->GetDimensions()[0], height = frame->GetDimensions()[1];
    const int bw = width / Block, bh = height / Block;
    // Mean depth of each block with at least 3/4 of its pixels valid, else NaN.
    std::vector<float> depth(static_cast<std::size_t>(bw) * bh, std::numeric_limits<float>::quiet_NaN());
    for (int bj = 0; bj < bh; ++bj)
    {
      for (int bi = 0; bi < bw; ++bi)
      {
        double sum = 0.0;
        int count = 0;
        for (int j = bj * Block; j < (bj + 1) * Block; ++j)
        {
          for (int i = bi * Block; i < (bi + 1) * Block; ++i)
          {
            const vtkIdType k = static_cast<vtkIdType>(j) * width + i;
            if (valid->GetTuple1(k))
            {
              sum += coordinates->GetComponent(k, 2);
              ++count;
            }
          }
        }
        if (4 * count >= 3 * Block * Block)
        {
          depth[static_cast<std::size_t>(bj) * bw + bi] = static_cast<float>(sum / count);
        }
      }
    }
    if (f > 0 && previous.size() == depth.size())
    {
      std::size_t both = 0, moved = 0;
      for (std::size_t k = 0; k < depth.size(); ++k)
      {
        if (!std::isnan(depth[k]) && !std::isnan(previous[k]))
        {
          ++both;
          moved += std::abs(depth[k] - previous[k]) > 1.0f;
        }
      }
      motion[static_cast<std::size_t>(f)] = both ? static_cast<double>(moved) / both : 0.0;
    }
    previous.swap(depth);
  }
  motion[0] = frames > 1 ? motion[1] : 0.0;
  return motion;
}

// Per-frame motion energy, one number per line (frame order).
std::vector<double> ReadMotion(const std::string& fileName, int frames)
{
  std::istringstream in(ReadText(fileName));
  std::vector<double> motion;
  std::string line;
  int lineNumber = 0;
  while (std::getline(in, line))
  {
    ++lineNumber;
    if (Trimmed(line).empty() || line[0] == '#')
    {
      continue;
    }
    try
    {
      motion.push_back(std::stod(line));
    }
    catch (const std::exception&)
    {
      throw CommandError(fileName + ":" + std::to_string(lineNumber) + ": not a number");
    }
  }
  if (static_cast<int>(motion.size()) != frames)
  {
    throw CommandError(fileName + ": " + std::to_string(motion.size()) + " values for " +
      std::to_string(frames) + " frames");
  }
  return motion;
}

void RunLabel(const LabelOptions& o)
{
  int keepFirst = -1, keepLast = -1;
  if (!o.Keep.empty() && (std::sscanf(o.Keep.c_str(), "%d:%d", &keepFirst, &keepLast) != 2 ||
                           keepFirst < 0 || keepLast < keepFirst))
  {
    throw CommandError("--keep '" + o.Keep + "' is not FIRST:LAST (frame numbers, FIRST <= LAST)");
  }
  vtkNew<vtkCorpusManifest> manifest;
  if (!manifest->Read(o.Corpus + "/corpus.json"))
  {
    throw CommandError(manifest->GetErrorMessage());
  }
  if (manifest->GetNumberOfSequences() == 0)
  {
    throw CommandError(o.Corpus + "/corpus.json: no sequences to label");
  }
  vtkNew<vtkPronunciationDictionary> dictionary;
  std::unique_ptr<PhoneAligner> aligner;
  ProgressReporter progress("labelling " + o.Corpus);
  const int n = manifest->GetNumberOfSequences();
  int labelled = 0;
  for (int i = 0; i < n; ++i)
  {
    progress.Report(static_cast<double>(i) / n);
    const std::string id = manifest->GetSequenceId(i);
    const std::string folder = o.Corpus + "/" + manifest->GetSequenceDirectory(i);
    const int frames = manifest->GetSequenceNumberOfFrames(i);
    const double rate = manifest->GetSequenceFrameRate(i);
    const std::string where = "sequence " + id + ": ";
    if (manifest->GetSequenceKind(i) == "expression")
    {
      Verbose(where + "an expression sequence, nothing said: not labelled");
      continue;
    }
    try
    {
      const AudioSignal audio = ReadAudio(folder + "/audio.wav");
      const SessionSync sync = SynchronizeSession(audio, frames, rate);
      std::vector<std::string> warnings = sync.Warnings;
      if (ClippedFraction(audio) > 0.001)
      {
        warnings.push_back(Fixed(100 * ClippedFraction(audio), 2) + " % of the samples are clipped");
      }

      // Segments in audio time: aligned between the beeps, or read.
      std::vector<PhonemeSegment> segments;
      double match = -1.0;
      if (!o.Segments.empty())
      {
        segments = ReadSegments(folder + "/" + o.Segments);
        CheckSegmentsWithin(segments, 0.0, audio.GetDuration(), folder + "/" + o.Segments);
      }
      else
      {
        std::string text = manifest->GetSequenceText(i);
        if (Exists(folder + "/transcript.txt"))
        {
          text = ReadText(folder + "/transcript.txt");
        }
        if (Trimmed(text).empty())
        {
          throw CommandError("no transcript (transcript.txt or the manifest's text)");
        }
        if (!aligner)
        {
          LoadDictionary(dictionary, "");
          AlignmentOptions options;
          options.Passes = o.Passes;
          aligner = std::make_unique<PhoneAligner>(options);
        }
        AudioSignal speech;
        speech.SampleRate = audio.SampleRate;
        const auto from = static_cast<std::size_t>(std::ceil(sync.StartBeep.Offset * audio.SampleRate));
        const auto to = std::min(audio.Samples.size(), static_cast<std::size_t>(sync.EndBeep.Onset * audio.SampleRate));
        speech.Samples.assign(audio.Samples.begin() + static_cast<long>(from), audio.Samples.begin() + static_cast<long>(std::max(from, to)));
        const double offset = static_cast<double>(from) / audio.SampleRate;
        const auto alignment = aligner->Align(speech, Transcribe(text, dictionary));
        match = alignment.MatchFactor;
        warnings.insert(warnings.end(), alignment.Warnings.begin(), alignment.Warnings.end());
        segments = PlaceSegments(alignment.Phones, offset, audio.GetDuration());
        WriteSegments(segments, folder + "/phonemes.tsv", "phones");
      }

      // The frames to keep, and every frame's phoneme.
      double speechStart = 0.0, speechEnd = 0.0;
      int first = 0, last = frames - 1;
      const bool heard = FindSpeechSpan(audio, { sync.StartBeep, sync.EndBeep }, speechStart, speechEnd, 20.0,
        sync.StartBeep.Offset, sync.EndBeep.Onset);
      const std::vector<double> motion = !o.Motion.empty() ? ReadMotion(folder + "/" + o.Motion, frames)
        : o.MotionFromScans                                 ? MotionFromScans(folder, frames)
                                                            : std::vector<double>();
      if (keepFirst >= 0)
      {
        first = std::min(keepFirst, frames - 1);
        last = std::min(keepLast, frames - 1);
      }
      else if (heard)
      {
        CropFrames(sync, speechStart, speechEnd, motion, o.Lead, o.Lag, first, last);
      }
      else
      {
        warnings.push_back("no speech heard: all frames kept");
      }
      const auto labels = LabelFrames(segments, sync.StartBeep.Onset, rate, frames);
      std::ostringstream table;
      table << "frame\ttime\tphoneme\tis_viseme\tkept\n";
      for (const auto& l : labels)
      {
        table << l.Frame << "\t" << FormatDouble(l.Time) << "\t" << l.Phoneme << "\t" << l.IsViseme
              << "\t" << (l.Frame >= first && l.Frame <= last) << "\n";
      }
      WriteFileAtomically(folder + "/labels.tsv", table.str());
      std::ostringstream tri;
      tri << "previous\tphoneme\tnext\tfirst_frame\tlast_frame\tstart\tend\n";
      for (const auto& t : ExtractTriphones(labels))
      {
        tri << t.Previous << "\t" << t.Phoneme << "\t" << t.Next << "\t" << t.FirstFrame << "\t"
            << t.LastFrame << "\t" << FormatDouble(t.Start) << "\t" << FormatDouble(t.End) << "\n";
      }
      WriteFileAtomically(folder + "/triphones.tsv", tri.str());
      SessionSyncRecord record;
      record.StartBeep = sync.StartBeep.Onset;
      record.EndBeep = sync.EndBeep.Onset;
      record.Frames = frames;
      record.FrameRate = rate;
      record.MismatchSeconds = sync.Mismatch;
      record.MismatchFrames = sync.MismatchFrames;
      record.Heard = heard;
      record.SpeechStart = speechStart;
      record.SpeechEnd = speechEnd;
      record.FirstKept = first;
      record.LastKept = last;
      record.Match = match;
      record.Warnings = warnings;
      WriteSessionSync(folder + "/sync.json", record);
      for (const auto& w : warnings)
      {
        std::fprintf(stderr, "articulate: warning: %s%s\n", where.c_str(), w.c_str());
      }
      ++labelled;
      Verbose(where + "beeps at " + Fixed(sync.StartBeep.Onset) + " and " + Fixed(sync.EndBeep.Onset) +
        " s, frames " + std::to_string(first) + "-" + std::to_string(last) + " kept");
    }
    catch (const std::exception& e)
    {
      throw CommandError(where + e.what());
    }
  }
  progress.Report(1.0);
  progress.Finish();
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
