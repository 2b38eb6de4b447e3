#include "SpeakerAdaptation.h"

#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateJSON.h"
#include "PhonemeSegmentFormats.h"
#include "PocketsphinxAligner.h"
#include "ProcessPipe.h"
#include "vtkPhonemeInventory.h"

#include <sphinxbase/bio.h>
#include <sphinxbase/ckd_alloc.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

namespace articulate
{
namespace
{
// The files of a pocketsphinx model folder that adaptation reads or writes.
const char* const ModelFiles[] = { "mdef", "feat.params", "noisedict", "means", "variances", "transition_matrices",
  "mixture_weights", "feature_transform" };

bool Exists(const std::string& fileName)
{
  return std::ifstream(fileName).good();
}

void CopyFile(const std::string& from, const std::string& to)
{
  std::ifstream in(from, std::ios::binary);
  std::ofstream out(to, std::ios::binary);
  out << in.rdbuf();
  if (!in || !out)
  {
    throw std::runtime_error("cannot copy " + from + " to " + to);
  }
}

// feat.params: "-name value" a line.
std::map<std::string, std::string> ReadFeatureParameters(const std::string& model)
{
  std::map<std::string, std::string> parameters;
  std::istringstream in(ReadFileBytes(model + "/feat.params"));
  for (std::string name, value; in >> name >> value;)
  {
    parameters[name] = value;
  }
  return parameters;
}

// A 32-bit word of a sendump in the file's byte order (little-endian unless
// a length reads as too large: the format has no byte-order mark).
struct SendumpReader
{
  std::ifstream In;
  std::string Name;
  bool Swap = false;
  bool Decided = false;

  std::uint32_t Word()
  {
    unsigned char b[4];
    if (!this->In.read(reinterpret_cast<char*>(b), 4))
    {
      throw std::runtime_error(this->Name + ": truncated sendump");
    }
    const std::uint32_t little = b[0] | (b[1] << 8) | (b[2] << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
    const std::uint32_t big = b[3] | (b[2] << 8) | (b[1] << 16) | (static_cast<std::uint32_t>(b[0]) << 24);
    if (!this->Decided)
    {
      this->Swap = little > 65536;
      this->Decided = true;
    }
    return this->Swap ? big : little;
  }

  std::string Text()
  {
    const std::uint32_t length = this->Word();
    if (length > 65536)
    {
      throw std::runtime_error(this->Name + ": not a sendump (a header string of " + std::to_string(length) + " bytes)");
    }
    std::string s(length, '\0');
    this->In.read(&s[0], length);
    while (!s.empty() && s.back() == '\0')
    {
      s.pop_back();
    }
    return s;
  }
};

// The one line of a tool's output that says why it failed.
std::string ErrorLine(const std::string& output, const std::string& fallback)
{
  std::istringstream in(output);
  std::string line, error;
  while (std::getline(in, line))
  {
    if (line.find("ERROR") != std::string::npos || line.find("FATAL") != std::string::npos)
    {
      error = line;
    }
  }
  return error.empty() ? fallback : error;
}

// Runs one sphinxtrain tool; its output is returned (and kept in `log`).
std::string RunTool(const std::string& program, const std::vector<std::string>& arguments, const std::string& log)
{
  std::vector<std::string> argv = { program };
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  ProcessPipe tool(argv);
  std::string output;
  try
  {
    tool.Finish();
    output = tool.Output();
  }
  catch (const std::exception& e)
  {
    output = tool.Output();
    WriteFileAtomically(log, output);
    throw std::runtime_error(LastPathPart(program) + " failed: " + ErrorLine(output, e.what()) + " (log: " + log + ")");
  }
  WriteFileAtomically(log, output);
  return output;
}

// bw's average log-likelihood per frame: its "overall>" line reads
// "overall> HOST FRAMES (DELETED) PER_FRAME TOTAL" (natural log).
double OverallLogLikelihood(const std::string& output, long long& frames)
{
  std::istringstream in(output);
  std::string line, overall;
  while (std::getline(in, line))
  {
    if (line.find("overall>") != std::string::npos)
    {
      overall = line;
    }
  }
  std::istringstream fields(overall);
  std::vector<std::string> words;
  for (std::string w; fields >> w;)
  {
    words.push_back(w);
  }
  if (words.size() >= 5 && words[0] == "overall>")
  {
    try
    {
      frames = std::stoll(words[2]);
      return std::stod(words[4]);
    }
    catch (const std::exception&)
    {
    }
  }
  throw std::runtime_error("bw reported no overall likelihood");
}

// The current model of an iteration: a folder with the files above, and
// mixture weights sphinxtrain can read.
struct ModelFolder
{
  std::string Path;
  std::string MixtureWeights;
};

// What the aligner made of the corpus, as sphinxtrain reads it: one
// feature file per utterance, the transcripts with pauses, and a
// dictionary of the pronunciations chosen.
struct AlignedCorpus
{
  std::vector<std::string> Ids;
  std::vector<std::string> Transcripts;
  std::set<std::string> Pronunciations;
  double Seconds = 0.0;
  std::vector<std::string> Warnings;
};

// A dictionary key for a pronunciation: its phones joined (bw only needs
// the phones; the words' own spelling could clash with its syntax).
std::string PronunciationKey(const std::vector<std::string>& phones)
{
  std::string key = "W";
  for (const auto& p : phones)
  {
    key += "_" + p;
  }
  return key;
}

// Aligns every utterance with `model` and writes what bw reads into `work`.
AlignedCorpus AlignCorpus(const std::vector<AdaptationUtterance>& utterances, vtkPronunciationDictionary* dictionary,
  const std::string& model, const SpeakerAdaptationOptions& options, const std::string& work,
  const std::function<void(double)>& aligned)
{
  AlignmentOptions alignment;
  alignment.Model = model;
  alignment.FrameRate = options.FrameRate;
  alignment.ScoreMatch = false;
  // bw needs the phones and pauses, not where the boundaries lie.
  alignment.RefineBoundaries = false;
  PhoneAligner aligner(alignment);
  AlignedCorpus corpus;
  MakeDirectories(work + "/features");
  for (std::size_t u = 0; u < utterances.size(); ++u)
  {
    const auto& utterance = utterances[u];
    aligned(static_cast<double>(u) / utterances.size());
    Alignment alignment;
    try
    {
      alignment = aligner.Align(utterance.Audio, Transcribe(utterance.Text, dictionary));
    }
    catch (const std::exception& e)
    {
      corpus.Warnings.push_back(utterance.Id + ": left out (" + e.what() + ")");
      continue;
    }
    // The transcript as aligned: each word's phones, a pause where the
    // aligner put one (the padding's silence at both ends).
    std::string transcript = "<s>";
    for (std::size_t w = 0; w < alignment.Words.size(); ++w)
    {
      const auto& word = alignment.Words[w];
      if (w > 0 && word.Start > alignment.Words[w - 1].End + 1e-6)
      {
        transcript += " <sil>";
      }
      std::vector<std::string> phones;
      for (const auto& p : alignment.Phones)
      {
        if (p.Label != SilenceName && p.Start >= word.Start - 1e-9 && p.End <= word.End + 1e-9)
        {
          phones.push_back(p.Label);
        }
      }
      if (phones.empty())
      {
        continue;
      }
      corpus.Pronunciations.insert(PronunciationKey(phones));
      transcript += " " + PronunciationKey(phones);
    }
    if (alignment.Words.empty())
    {
      corpus.Warnings.push_back(utterance.Id + ": left out (its phones did not spell its words)");
      continue;
    }
    const std::string id = "u" + std::to_string(u);
    WriteSphinxFeatures(work + "/features/" + id + ".mfc", alignment.Cepstra);
    corpus.Ids.push_back(id);
    corpus.Transcripts.push_back(transcript + " </s> (" + id + ")");
    corpus.Seconds += utterance.Audio.GetDuration();
  }
  std::ostringstream ids, transcripts, pronunciations;
  for (std::size_t k = 0; k < corpus.Ids.size(); ++k)
  {
    ids << corpus.Ids[k] << "\n";
    transcripts << corpus.Transcripts[k] << "\n";
  }
  for (const auto& key : corpus.Pronunciations)
  {
    pronunciations << key;
    for (std::size_t at = 2; at <= key.size();)
    {
      const std::size_t next = std::min(key.find('_', at), key.size());
      pronunciations << " " << key.substr(at, next - at);
      at = next + 1;
    }
    pronunciations << "\n";
  }
  WriteFileAtomically(work + "/corpus.fileids", ids.str());
  WriteFileAtomically(work + "/corpus.transcription", transcripts.str());
  WriteFileAtomically(work + "/corpus.dict", pronunciations.str());
  return corpus;
}

// The sphinxtrain tools, their common arguments from the model's feat.params.
struct Trainer
{
  SpeakerAdaptationOptions Options;
  std::string Work;
  std::string TextMdef;
  std::vector<std::string> FeatureArguments;
  std::string TiedStates; // -ts2cbfn: .ptm., .semi. or .cont.

  std::string Tool(const std::string& name) const { return this->Options.TrainerDirectory + "/" + name; }

  // Baum-Welch counts of the corpus under `model` (with `means` instead of
  // its own where given) into `accumulators`; the log-likelihood per frame.
  double CollectCounts(const ModelFolder& model, const std::string& means, const std::string& accumulators,
    long long& frames) const
  {
    MakeDirectories(accumulators);
    std::vector<std::string> arguments = { "-hmmdir", model.Path, "-moddeffn", this->TextMdef, "-ts2cbfn",
      this->TiedStates, "-meanfn", means.empty() ? model.Path + "/means" : means, "-varfn", model.Path + "/variances",
      "-mixwfn", model.MixtureWeights, "-tmatfn", model.Path + "/transition_matrices", "-dictfn",
      this->Work + "/corpus.dict", "-fdictfn", model.Path + "/noisedict", "-ctlfn", this->Work + "/corpus.fileids",
      "-lsnfn", this->Work + "/corpus.transcription", "-cepdir", this->Work + "/features", "-cepext", "mfc",
      "-accumdir", accumulators, "-timing", "no" };
    arguments.insert(arguments.end(), this->FeatureArguments.begin(), this->FeatureArguments.end());
    const std::string output = RunTool(this->Tool("bw"), arguments, accumulators + "/bw.log");
    return OverallLogLikelihood(output, frames);
  }

  // One global MLLR transform of `model`'s means from `accumulators`: the transformed means' file.
  std::string TransformMeans(const ModelFolder& model, const std::string& accumulators) const
  {
    const std::string matrix = accumulators + "/mllr_matrix";
    RunTool(this->Tool("mllr_solve"),
      { "-meanfn", model.Path + "/means", "-varfn", model.Path + "/variances", "-outmllrfn", matrix, "-accumdir",
        accumulators },
      accumulators + "/mllr_solve.log");
    const std::string means = accumulators + "/means.mllr";
    RunTool(this->Tool("mllr_transform"), { "-inmeanfn", model.Path + "/means", "-outmeanfn", means, "-mllrmat", matrix },
      accumulators + "/mllr_transform.log");
    return means;
  }

  // MAP from `accumulators` with `means` as the prior's means, into `out`.
  void MapAdapt(const ModelFolder& model, const std::string& means, const std::string& accumulators,
    const std::string& out) const
  {
    std::vector<std::string> arguments = { "-moddeffn", this->TextMdef, "-ts2cbfn", this->TiedStates, "-meanfn",
      means, "-varfn", model.Path + "/variances", "-mixwfn", model.MixtureWeights, "-tmatfn",
      model.Path + "/transition_matrices", "-accumdir", accumulators, "-mapmeanfn", out + "/means" };
    const std::pair<bool, const char*> others[] = { { this->Options.MapVariances, "variances" },
      { this->Options.MapMixtureWeights, "mixture_weights" }, { this->Options.MapTransitions, "transition_matrices" } };
    const char* const flags[] = { "-mapvarfn", "-mapmixwfn", "-maptmatfn" };
    for (std::size_t k = 0; k < 3; ++k)
    {
      if (others[k].first)
      {
        arguments.insert(arguments.end(), { flags[k], out + "/" + others[k].second });
      }
    }
    RunTool(this->Tool("map_adapt"), arguments, accumulators + "/map_adapt.log");
  }
};

// The files of `from` that `to` lacks, copied (the model's definition,
// features and noise dictionary stay what they were).
void CompleteModel(const std::string& from, const std::string& mixtureWeights, const std::string& to)
{
  for (const char* name : ModelFiles)
  {
    const std::string target = to + "/" + name;
    const std::string source = std::string(name) == "mixture_weights" ? mixtureWeights : from + "/" + name;
    if (!Exists(target) && Exists(source))
    {
      CopyFile(source, target);
    }
  }
}

void WriteAdaptationRecord(const std::string& fileName, const AdaptationResult& result,
  const SpeakerAdaptationOptions& options)
{
  json::Value iterations = json::Value::array();
  for (const auto& it : result.Iterations)
  {
    iterations.push_back({ { "log_likelihood_before", it.LogLikelihoodBefore },
      { "log_likelihood_after", it.LogLikelihoodAfter }, { "frames", it.Frames }, { "kept", it.Kept } });
  }
  json::Value record = { { "format", "articulate-speaker-adaptation" }, { "version", 1 },
    { "base_model", options.Model }, { "frame_rate", options.FrameRate }, { "mllr", options.Mllr },
    { "map", options.Map }, { "utterances", result.Utterances }, { "seconds", result.Seconds },
    { "iterations", iterations } };
  json::WriteFile(fileName, record);
}
} // namespace

void WriteMixtureWeightsFromSendump(const std::string& sendump, const std::string& mixtureWeights)
{
  SendumpReader in;
  in.Name = sendump;
  in.In.open(sendump, std::ios::binary);
  if (!in.In)
  {
    throw std::runtime_error(sendump + ": cannot open");
  }
  in.Text(); // the title
  int shift = 10, streams = 0, clusters = 0, senones = 0, codewords = 0;
  for (std::string header = in.Text(); !header.empty(); header = in.Text())
  {
    std::istringstream h(header);
    std::string name;
    int value = 0;
    h >> name >> value;
    if (name == "mixw_shift")
    {
      shift = value;
    }
    else if (name == "feature_count")
    {
      streams = value;
    }
    else if (name == "cluster_count")
    {
      clusters = value;
    }
  }
  if (clusters != 0)
  {
    throw std::runtime_error(sendump + ": clustered mixture weights (cluster_count " + std::to_string(clusters) +
      ") are not supported");
  }
  codewords = static_cast<int>(in.Word());
  senones = static_cast<int>(in.Word());
  if (streams <= 0 || codewords <= 0 || senones <= 0)
  {
    throw std::runtime_error(sendump + ": no streams, codewords or senones in its header");
  }
  auto*** weights = static_cast<float***>(ckd_calloc_3d(senones, streams, codewords, sizeof(float)));
  std::vector<unsigned char> row(static_cast<std::size_t>(senones));
  for (int f = 0; f < streams; ++f)
  {
    for (int c = 0; c < codewords; ++c)
    {
      if (!in.In.read(reinterpret_cast<char*>(row.data()), senones))
      {
        ckd_free_3d(weights);
        throw std::runtime_error(sendump + ": truncated sendump");
      }
      for (int s = 0; s < senones; ++s)
      {
        // The byte is -log_1.0001(w) >> shift.
        weights[s][f][c] = static_cast<float>(std::pow(1.0001, -static_cast<double>(row[s] << shift)));
      }
    }
  }
  for (int s = 0; s < senones; ++s)
  {
    for (int f = 0; f < streams; ++f)
    {
      double sum = 0.0;
      for (int c = 0; c < codewords; ++c)
      {
        sum += weights[s][f][c];
      }
      for (int c = 0; sum > 0 && c < codewords; ++c)
      {
        weights[s][f][c] = static_cast<float>(weights[s][f][c] / sum);
      }
    }
  }
  FILE* out = std::fopen(mixtureWeights.c_str(), "wb");
  bool written = out != nullptr;
  if (written)
  {
    std::uint32_t checksum = 0;
    // "chksum0 yes": the checksum after the array is read and verified.
    written = bio_writehdr(out, "version", "1.0", "chksum0", "yes", nullptr) == 0 &&
      bio_fwrite_3d(reinterpret_cast<void***>(weights), sizeof(float), senones, streams, codewords, out, &checksum) >= 0 &&
      bio_fwrite(&checksum, sizeof(checksum), 1, out, 0, nullptr) == 1;
    written = std::fclose(out) == 0 && written;
  }
  ckd_free_3d(weights);
  if (!written)
  {
    throw std::runtime_error(mixtureWeights + ": cannot write the mixture weights");
  }
}

std::vector<float> ReadMixtureWeights(const std::string& fileName, int& senones, int& streams, int& codewords)
{
  FILE* in = std::fopen(fileName.c_str(), "rb");
  if (!in)
  {
    throw std::runtime_error(fileName + ": cannot open");
  }
  char** names = nullptr;
  char** values = nullptr;
  int32 swap = 0;
  if (bio_readhdr(in, &names, &values, &swap) < 0)
  {
    std::fclose(in);
    throw std::runtime_error(fileName + ": not a sphinx parameter file");
  }
  bio_hdrarg_free(names, values);
  void*** data = nullptr;
  uint32 d1 = 0, d2 = 0, d3 = 0, n = 0;
  std::uint32_t checksum = 0;
  const int32 read = bio_fread_3d(&data, sizeof(float), &d1, &d2, &d3, in, swap, &checksum);
  std::fclose(in);
  if (read < 0 || !data)
  {
    throw std::runtime_error(fileName + ": cannot read the mixture weights");
  }
  n = d1 * d2 * d3;
  const float* first = static_cast<const float*>(static_cast<void*>(data[0][0]));
  std::vector<float> weights(first, first + n);
  ckd_free_3d(data);
  senones = static_cast<int>(d1);
  streams = static_cast<int>(d2);
  codewords = static_cast<int>(d3);
  return weights;
}

void WriteSphinxFeatures(const std::string& fileName, const std::vector<float>& cepstra)
{
  std::ofstream out(fileName, std::ios::binary);
  const auto count = static_cast<std::int32_t>(cepstra.size());
  out.write(reinterpret_cast<const char*>(&count), sizeof(count));
  out.write(reinterpret_cast<const char*>(cepstra.data()), static_cast<std::streamsize>(cepstra.size() * sizeof(float)));
  if (!out)
  {
    throw std::runtime_error(fileName + ": cannot write the features");
  }
}

std::vector<AdaptationIteration> ReadAdaptationRecord(const std::string& fileName)
{
  const json::Value value = json::ReadFile(fileName);
  const json::Object record(value, fileName, "");
  record.FormatVersion("articulate-speaker-adaptation", 1);
  std::vector<AdaptationIteration> iterations;
  for (const auto& it : record.Children("iterations"))
  {
    AdaptationIteration i;
    i.LogLikelihoodBefore = it.Number("log_likelihood_before");
    i.LogLikelihoodAfter = it.Number("log_likelihood_after");
    i.Frames = it.Integer("frames", 0);
    i.Kept = it.Boolean("kept", false);
    iterations.push_back(i);
  }
  return iterations;
}

AdaptationResult AdaptSpeaker(const std::vector<AdaptationUtterance>& utterances,
  vtkPronunciationDictionary* dictionary, const std::string& output, const SpeakerAdaptationOptions& options,
  const std::function<void(double)>& progress)
{
  for (const char* tool : { "bw", "mllr_solve", "mllr_transform", "map_adapt" })
  {
    if (!ProcessPipe::Available(options.TrainerDirectory + "/" + tool))
    {
      throw std::runtime_error(options.TrainerDirectory + "/" + tool +
        ": sphinxtrain's tool is missing (install the Debian package sphinxtrain)");
    }
  }
  if (!ProcessPipe::Available(options.MdefConverter))
  {
    throw std::runtime_error(options.MdefConverter + ": missing (install the Debian package pocketsphinx)");
  }
  if (!Exists(options.Model + "/mdef") || !Exists(options.Model + "/feat.params"))
  {
    throw std::runtime_error(options.Model + ": no pocketsphinx acoustic model there (mdef, feat.params)");
  }
  if (utterances.empty())
  {
    throw std::runtime_error("no utterances to adapt to");
  }
  if (!options.Mllr && !options.Map)
  {
    throw std::runtime_error("MLLR and MAP both off leave nothing to adapt");
  }
  // The work folder inside `output` is removed at the end: never in a folder
  // that holds anything of its caller's.
  std::error_code error;
  bool empty = std::filesystem::is_directory(output, error);
  for (std::filesystem::directory_iterator entry(output, error), end; empty && !error && entry != end; ++entry)
  {
    empty = entry->path().filename() == OutputFolderMark; // a TemporaryFolder's own mark
  }
  if (!empty)
  {
    throw std::runtime_error(output + ": the adapted model's folder must exist and be empty");
  }
  const auto report = [&progress](double p) {
    if (progress)
    {
      progress(p);
    }
  };
  Trainer trainer;
  trainer.Options = options;
  trainer.Work = output + "/work";
  MakeDirectories(trainer.Work);
  trainer.TextMdef = trainer.Work + "/mdef.txt";
  RunTool(options.MdefConverter, { "-text", options.Model + "/mdef", trainer.TextMdef }, trainer.Work + "/mdef.log");
  const auto parameters = ReadFeatureParameters(options.Model);
  const auto model = parameters.count("-model") ? parameters.at("-model") : std::string("ptm");
  trainer.TiedStates = model == "ptm" ? ".ptm." : model == "semi" ? ".semi." : ".cont.";
  for (const char* name : { "-feat", "-svspec", "-cmn", "-agc", "-varnorm", "-ceplen" })
  {
    if (parameters.count(name))
    {
      trainer.FeatureArguments.insert(trainer.FeatureArguments.end(), { name, parameters.at(name) });
    }
  }
  if (Exists(options.Model + "/feature_transform"))
  {
    trainer.FeatureArguments.insert(trainer.FeatureArguments.end(), { "-lda", options.Model + "/feature_transform" });
  }

  ModelFolder current{ options.Model, options.Model + "/mixture_weights" };
  if (!Exists(current.MixtureWeights))
  {
    current.MixtureWeights = trainer.Work + "/mixture_weights";
    WriteMixtureWeightsFromSendump(options.Model + "/sendump", current.MixtureWeights);
  }

  AdaptationResult result;
  std::string kept;
  const int iterations = std::max(1, options.MaximumIterations);
  for (int it = 0; it < iterations; ++it)
  {
    const std::string step = trainer.Work + "/iteration" + std::to_string(it + 1);
    report(static_cast<double>(it) / iterations);
    // Aligning takes about half of an iteration, the sphinxtrain tools the rest.
    const AlignedCorpus corpus = AlignCorpus(utterances, dictionary, current.Path, options, trainer.Work,
      [&](double done) { report((it + 0.5 * done) / iterations); });
    if (corpus.Ids.empty())
    {
      throw std::runtime_error("no utterance could be aligned to adapt to: " +
        (corpus.Warnings.empty() ? std::string() : corpus.Warnings.front()));
    }
    if (it == 0)
    {
      result.Warnings = corpus.Warnings;
      result.Utterances = static_cast<int>(corpus.Ids.size());
      result.Seconds = corpus.Seconds;
    }
    AdaptationIteration record;
    report((it + 0.5) / iterations);
    record.LogLikelihoodBefore = trainer.CollectCounts(current, "", step + "/counts", record.Frames);
    const std::string means = options.Mllr ? trainer.TransformMeans(current, step + "/counts") : current.Path + "/means";
    const std::string adapted = step + "/model";
    MakeDirectories(adapted);
    if (options.Map)
    {
      long long frames = 0;
      const std::string counts = options.Mllr ? step + "/counts-mllr" : step + "/counts";
      if (options.Mllr)
      {
        trainer.CollectCounts(current, means, counts, frames);
      }
      trainer.MapAdapt(current, means, counts, adapted);
    }
    else
    {
      CopyFile(means, adapted + "/means");
    }
    CompleteModel(current.Path, current.MixtureWeights, adapted);
    const ModelFolder next{ adapted, adapted + "/mixture_weights" };
    long long frames = 0;
    record.LogLikelihoodAfter = trainer.CollectCounts(next, "", step + "/check", frames);
    const double gain = record.LogLikelihoodAfter - record.LogLikelihoodBefore;
    record.Kept = gain > 0.0;
    result.Iterations.push_back(record);
    if (!record.Kept)
    {
      break;
    }
    kept = adapted;
    current = next;
    if (gain < options.MinimumGain)
    {
      break;
    }
  }
  if (kept.empty())
  {
    throw std::runtime_error("adaptation did not raise the corpus's likelihood under the model: nothing to keep");
  }
  for (const char* name : ModelFiles)
  {
    if (Exists(kept + "/" + name))
    {
      CopyFile(kept + "/" + name, output + "/" + name);
    }
  }
  WriteAdaptationRecord(output + "/adaptation.json", result, options);
  RemoveDirectory(trainer.Work);
  report(1.0);
  return result;
}
} // namespace articulate
