#include "vtkCorpusLabeling.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCorpusLayout.h"
#include "ArticulateCorpusLock.h"
#include "ArticulateProvenance.h"
#include "BeepSynchronization.h"
#include "CorpusSpeech.h"
#include "PhonemeSegmentFormats.h"
#include "PhonemeSegmentTable.h"
#include "PocketsphinxAligner.h"
#include "SessionSyncFile.h"
#include "SpeechAudio.h"
#include "vtkCorpusManifest.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPhonemeInventory.h"
#include "vtkPhonemeSegmentWriter.h"
#include "vtkPointData.h"
#include "vtkPronunciationDictionary.h"
#include "vtkScanSequenceReader.h"
#include "vtkSpeakerAdaptation.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkCorpusLabeling);

namespace
{
// Motion energy of a sequence's scans (thesis 8.4.2: frames are kept where
// the face moves): for each frame, the share of 4 x 4 pixel blocks valid in it
// and in the frame before whose mean depth changed by more than 1 mm. Blocks,
// not pixels: a decoded scan's depth noise (about 0.7 mm per pixel at
// 160 x 120) falls by 4 in a block's mean, far below 1 mm, itself far below
// what lips and jaw move in 25 ms.
std::vector<double> SequenceMotion(const std::string& folder, int frames)
{
  vtkNew<vtkScanSequenceReader> reader;
  articulate::QuietMessages(reader);
  reader->SetFileName((folder + "/scans.pvd").c_str());
  reader->UpdateInformation();
  if (!std::string(reader->GetErrorMessage()).empty())
  {
    throw std::runtime_error(reader->GetErrorMessage());
  }
  if (reader->GetNumberOfFrames() != frames)
  {
    throw std::runtime_error(folder + "/scans.pvd: " + std::to_string(reader->GetNumberOfFrames()) + " scan frames for " +
      std::to_string(frames) + " frames in corpus.json");
  }
  constexpr int Block = 4;
  std::vector<double> motion(static_cast<std::size_t>(frames), 0.0);
  std::vector<float> previous;
  for (int f = 0; f < frames; ++f)
  {
    reader->UpdateTimeStep(reader->GetFrameTime(f));
    vtkImageData* frame = reader->GetOutput();
    vtkDataArray* coordinates = frame->GetPointData()->GetArray(articulate::names::Coordinates);
    vtkDataArray* valid = frame->GetPointData()->GetArray(articulate::names::Valid);
    if (!coordinates || !valid)
    {
      throw std::runtime_error(folder + "/" + reader->GetFrameFileName(f) + ": not a scan frame (no Coordinates or Valid)");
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
  std::istringstream in(articulate::ReadFileBytes(fileName));
  std::vector<double> motion;
  std::string line;
  int lineNumber = 0;
  while (std::getline(in, line))
  {
    ++lineNumber;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#')
    {
      continue;
    }
    try
    {
      motion.push_back(std::stod(line));
    }
    catch (const std::exception&)
    {
      throw std::runtime_error(fileName + ":" + std::to_string(lineNumber) + ": not a number");
    }
  }
  if (static_cast<int>(motion.size()) != frames)
  {
    throw std::runtime_error(fileName + ": " + std::to_string(motion.size()) + " values for " +
      std::to_string(frames) + " frames");
  }
  return motion;
}

/// `labels.tsv`: every frame's time, phoneme, viseme flag and whether it is kept.
void WriteFrameLabels(const std::string& fileName, const std::vector<articulate::FrameLabel>& labels, int first, int last)
{
  std::ostringstream table;
  table << "frame\ttime\tphoneme\tis_viseme\tkept\n";
  for (const auto& l : labels)
  {
    table << l.Frame << "\t" << articulate::FormatDouble(l.Time) << "\t" << l.Phoneme << "\t" << l.IsViseme << "\t"
          << (l.Frame >= first && l.Frame <= last) << "\n";
  }
  articulate::WriteFileAtomically(fileName, table.str());
}

/// `triphones.tsv`: one phoneme span a line in its context, with its frames and times.
void WriteTriphones(const std::string& fileName, const std::vector<articulate::Triphone>& triphones)
{
  std::ostringstream tri;
  tri << "previous\tphoneme\tnext\tfirst_frame\tlast_frame\tstart\tend\n";
  for (const auto& t : triphones)
  {
    tri << t.Previous << "\t" << t.Phoneme << "\t" << t.Next << "\t" << t.FirstFrame << "\t" << t.LastFrame << "\t"
        << articulate::FormatDouble(t.Start) << "\t" << articulate::FormatDouble(t.End) << "\n";
  }
  articulate::WriteFileAtomically(fileName, tri.str());
}
} // namespace

bool vtkCorpusLabeling::Run()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    if (this->KeepFirst >= 0 && this->KeepLast < this->KeepFirst)
    {
      throw std::runtime_error("the frames to keep end before they start");
    }
    vtkNew<vtkCorpusManifest> manifest;
    if (!manifest->Read(this->Corpus + "/corpus.json"))
    {
      throw std::runtime_error(manifest->GetErrorMessage());
    }
    if (manifest->GetNumberOfSequences() == 0)
    {
      throw std::runtime_error(this->Corpus + "/corpus.json: no sequences to label");
    }
    const CorpusLock lock(this->Corpus, "label"); // one run at a time writes into a corpus
    this->Warnings.clear();
    this->Notes.clear();
    this->NumberOfLabelled = 0;
    vtkNew<vtkPronunciationDictionary> dictionary;
    std::unique_ptr<PhoneAligner> aligner;
    std::string acousticModel = this->AcousticModel;
    if (this->AdaptToSpeaker && this->SegmentsFile.empty())
    {
      vtkNew<vtkSpeakerAdaptation> adaptation;
      QuietMessages(adaptation);
      adaptation->SetCorpus(this->Corpus.c_str());
      adaptation->SetBaseModel(this->AcousticModel.c_str());
      if (!adaptation->Run())
      {
        throw std::runtime_error("adapting to the speaker: " + std::string(adaptation->GetErrorMessage()));
      }
      acousticModel = adaptation->GetAdaptedModel();
      this->Notes.push_back("aligned with the acoustic model adapted to the speaker (" + acousticModel + ", " +
        std::to_string(adaptation->GetNumberOfUtterances()) + " sequences, log-likelihood per frame " +
        FormatDouble(adaptation->GetLogLikelihoodBefore(0)) + " -> " +
        FormatDouble(adaptation->GetLogLikelihoodAfter(adaptation->GetNumberOfIterations() - 1)) + ")");
      for (int w = 0; w < adaptation->GetNumberOfWarnings(); ++w)
      {
        this->Warnings.push_back(adaptation->GetWarning(w));
      }
    }
    const int n = manifest->GetNumberOfSequences();
    this->NumberOfSequences = n;
    for (int i = 0; i < n; ++i)
    {
      double progress = static_cast<double>(i) / n;
      this->InvokeEvent(vtkCommand::ProgressEvent, &progress);
      const std::string id = manifest->GetSequenceId(i);
      const std::string folder = this->Corpus + "/" + manifest->GetSequenceDirectory(i);
      const int frames = manifest->GetSequenceNumberOfFrames(i);
      const double rate = manifest->GetSequenceFrameRate(i);
      const std::string where = "sequence " + id + ": ";
      if (manifest->GetSequenceKind(i) == "expression")
      {
        continue; // an expression sequence says nothing
      }
    try
    {
      const AudioSignal audio = ReadAudio(folder + "/audio.wav");
      const SessionSync sync = SynchronizeSession(audio, frames, rate);
      std::vector<std::string> warnings = audio.Warnings;
      warnings.insert(warnings.end(), sync.Warnings.begin(), sync.Warnings.end());
      if (ClippedFraction(audio) > 0.001)
      {
        char clipped[64];
        std::snprintf(clipped, sizeof(clipped), "%.2f %% of the samples are clipped", 100 * ClippedFraction(audio));
        warnings.push_back(clipped);
      }

      // Segments in audio time: aligned between the beeps, or read.
      std::vector<PhonemeSegment> segments;
      double match = -1.0;
      if (!this->SegmentsFile.empty())
      {
        segments = ReadSegmentFile(folder + "/" + this->SegmentsFile);
        NormalizePhonemeLabels(segments, folder + "/" + this->SegmentsFile);
        CheckSegmentsWithin(segments, 0.0, audio.GetDuration(), folder + "/" + this->SegmentsFile);
      }
      else
      {
        const std::string text = SequenceTranscript(folder, manifest->GetSequenceText(i));
        if (text.empty())
        {
          throw std::runtime_error("no transcript (transcript.txt or the manifest's text)");
        }
        if (!aligner)
        {
          if (!dictionary->Load(""))
          {
            throw std::runtime_error(dictionary->GetErrorMessage());
          }
          AlignmentOptions options;
          options.Passes = this->Passes;
          if (!acousticModel.empty())
          {
            options.Model = acousticModel;
          }
          aligner = std::make_unique<PhoneAligner>(options);
        }
        double offset = 0.0;
        const AudioSignal speech = SpeechBetweenBeeps(audio, sync, offset);
        const auto alignment = aligner->Align(speech, Transcribe(text, dictionary));
        match = alignment.MatchFactor;
        warnings.insert(warnings.end(), alignment.Warnings.begin(), alignment.Warnings.end());
        segments = PlaceSegments(alignment.Phones, offset, audio.GetDuration());
        vtkNew<vtkTable> table;
        SegmentsToTable(segments, table);
        vtkNew<vtkPhonemeSegmentWriter> writer;
        QuietMessages(writer);
        writer->SetInputData(table);
        writer->SetFileName((folder + "/phonemes.tsv").c_str());
        writer->SetTierName("phones");
        writer->Write();
        if (*writer->GetErrorMessage())
        {
          throw std::runtime_error(writer->GetErrorMessage());
        }
      }

      // The frames to keep, and every frame's phoneme.
      double speechStart = 0.0, speechEnd = 0.0;
      int first = 0, last = frames - 1;
      const bool heard = FindSpeechSpan(audio, { sync.StartBeep, sync.EndBeep }, speechStart, speechEnd, 20.0,
        sync.StartBeep.Offset, sync.EndBeep.Onset);
      const std::vector<double> motion = !this->MotionFile.empty() ? ReadMotion(folder + "/" + this->MotionFile, frames)
        : this->MotionFromScans                                      ? SequenceMotion(folder, frames)
                                                                     : std::vector<double>();
      if (this->KeepFirst >= 0)
      {
        first = std::min(this->KeepFirst, frames - 1);
        last = std::min(this->KeepLast, frames - 1);
      }
      else if (heard)
      {
        CropFrames(sync, speechStart, speechEnd, motion, this->Lead, this->Lag, first, last);
      }
      else
      {
        warnings.push_back("no speech heard: all frames kept");
      }
      const auto labels = LabelFrames(segments, sync.StartBeep.Onset, rate, frames);
      WriteFrameLabels(folder + "/labels.tsv", labels, first, last);
      WriteTriphones(folder + "/triphones.tsv", ExtractTriphones(labels));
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
      // What the three files were made from: a sequence recorded, decoded or
      // simulated again makes them stale, and the model refuses them.
      Provenance provenance;
      provenance.Stage = "label";
      const std::string directory = manifest->GetSequenceDirectory(i);
      std::vector<std::string> inputs = { directory + "/audio.wav" };
      if (!this->SegmentsFile.empty())
      {
        inputs.push_back(directory + "/" + this->SegmentsFile);
      }
      else if (std::ifstream(folder + "/transcript.txt").good())
      {
        inputs.push_back(directory + "/transcript.txt");
      }
      if (!this->MotionFile.empty())
      {
        inputs.push_back(directory + "/" + this->MotionFile);
      }
      else if (this->MotionFromScans)
      {
        inputs.push_back(directory + "/scans.pvd");
      }
      for (const std::string& input : inputs)
      {
        provenance.Inputs.push_back(RecordInput(this->Corpus, input));
      }
      provenance.Settings = { { "frames", frames }, { "lead", this->Lead }, { "lag", this->Lag },
        { "segments_file", this->SegmentsFile }, { "motion_file", this->MotionFile },
        { "motion_from_scans", this->MotionFromScans }, { "keep_first", this->KeepFirst },
        { "keep_last", this->KeepLast }, { "passes", this->Passes },
        { "acoustic_model", acousticModel } };
      WriteProvenance(folder, provenance, layout::LabelsProvenanceName());
      for (const auto& w : warnings)
      {
        this->Warnings.push_back(where + w);
      }
      ++this->NumberOfLabelled;
    }
      catch (const std::exception& e)
      {
        throw std::runtime_error(where + e.what());
      }
    }
    double done = 1.0;
    this->InvokeEvent(vtkCommand::ProgressEvent, &done);
  }) != 0;
}

void vtkCorpusLabeling::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Lead: " << this->Lead << "\n";
  os << indent << "Lag: " << this->Lag << "\n";
  os << indent << "SegmentsFile: " << this->SegmentsFile << "\n";
  os << indent << "MotionFile: " << this->MotionFile << "\n";
  os << indent << "MotionFromScans: " << this->MotionFromScans << "\n";
  os << indent << "KeepFirst: " << this->KeepFirst << "\n";
  os << indent << "KeepLast: " << this->KeepLast << "\n";
  os << indent << "Passes: " << this->Passes << "\n";
  os << indent << "AcousticModel: " << this->AcousticModel << "\n";
  os << indent << "AdaptToSpeaker: " << this->AdaptToSpeaker << "\n";
}
