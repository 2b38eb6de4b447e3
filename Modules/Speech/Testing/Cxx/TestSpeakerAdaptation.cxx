// Speaker adaptation (SpeakerAdaptation.h) against what would be false were
// it wrong: the mixture weights expanded from the en-us sendump align exactly
// as the sendump does (a transposed or mis-scaled expansion would not); the
// adapted model raises the likelihood of the speaker's speech, differs from
// the base, loads in the aligner and aligns the speaker's sentences against
// espeak-ng's truth about as well as the base; its record reads back; bad input
// is refused in one line.
#include "AlignmentEvaluation.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateTestCheck.h"
#include "EspeakSpeech.h"
#include "PocketsphinxAligner.h"
#include "SpeakerAdaptation.h"
#include "vtkNew.h"
#include "vtkPronunciationDictionary.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace
{
const std::string BaseModel = articulate::AlignmentOptions().Model;

std::string Bytes(const std::string& fileName)
{
  std::ifstream in(fileName, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void Copy(const std::string& from, const std::string& to)
{
  std::ofstream(to, std::ios::binary) << Bytes(from);
}

struct Spoken
{
  std::string Text;
  articulate::SpokenText Speech;
};

articulate::BoundaryAccuracy Accuracy(const std::vector<Spoken>& spoken, const std::string& model,
  vtkPronunciationDictionary* dictionary, std::vector<std::vector<articulate::PhonemeSegment>>* phones = nullptr)
{
  articulate::AlignmentOptions options;
  options.Model = model;
  options.ScoreMatch = false;
  articulate::PhoneAligner aligner(options);
  std::vector<articulate::BoundaryAccuracy> parts;
  for (const auto& s : spoken)
  {
    const auto a = aligner.Align(s.Speech.Audio, articulate::Transcribe(s.Text, dictionary));
    parts.push_back(articulate::CompareBoundaries(s.Speech.Phonemes, a.Phones));
    if (phones)
    {
      phones->push_back(a.Phones);
    }
  }
  return articulate::PoolBoundaries(parts);
}
} // namespace

int TestSpeakerAdaptation(int, char*[])
{
  using namespace articulate;
  int failures = 0;
  vtkNew<vtkPronunciationDictionary> dictionary;
  ARTICULATE_CHECK(failures, dictionary->Load(), dictionary->GetErrorMessage());
  const std::string root = std::string(ARTICULATE_TEST_OUTPUT_DIR) + "/TestSpeakerAdaptation";
  RemoveDirectory(root);
  MakeDirectories(root);

  // One voice reading sentences: the corpus of one speaker.
  std::vector<Spoken> spoken;
  for (const char* s : { "The birch canoe slid on the smooth planks.", "Glue the sheet to the dark blue background.",
         "It's easy to tell the depth of a well.", "These days a chicken leg is a rare dish.",
         "Rice is often served in round bowls.", "The juice of lemons makes fine punch." })
  {
    spoken.push_back({ s, SpeakText(s) });
  }

  // The sendump expanded: normalized weights of every senone, and a model
  // folder holding them instead of the sendump aligns as the original does.
  const std::string expanded = root + "/expanded";
  MakeDirectories(expanded);
  WriteMixtureWeightsFromSendump(BaseModel + "/sendump", expanded + "/mixture_weights");
  int senones = 0, streams = 0, codewords = 0;
  const auto weights = ReadMixtureWeights(expanded + "/mixture_weights", senones, streams, codewords);
  ARTICULATE_CHECK(failures, senones == 5126 && streams == 3 && codewords == 128,
    senones << " x " << streams << " x " << codewords);
  double worstSum = 0.0;
  for (int k = 0; k + codewords <= static_cast<int>(weights.size()); k += codewords)
  {
    double sum = 0.0;
    for (int c = 0; c < codewords; ++c)
    {
      sum += weights[static_cast<std::size_t>(k + c)];
    }
    worstSum = std::max(worstSum, std::abs(sum - 1.0));
  }
  ARTICULATE_CHECK(failures, worstSum < 1e-4, "a senone's weights sum to 1 within " << worstSum);
  for (const char* name : { "mdef", "feat.params", "noisedict", "means", "variances", "transition_matrices" })
  {
    Copy(BaseModel + "/" + name, expanded + "/" + name);
  }
  std::vector<std::vector<PhonemeSegment>> original, fromExpanded;
  const auto base = Accuracy(spoken, BaseModel, dictionary, &original);
  Accuracy(spoken, expanded, dictionary, &fromExpanded);
  int moved = 0, compared = 0;
  for (std::size_t u = 0; u < original.size(); ++u)
  {
    ARTICULATE_CHECK(failures, original[u].size() == fromExpanded[u].size(), spoken[u].Text);
    for (std::size_t p = 0; p < std::min(original[u].size(), fromExpanded[u].size()); ++p)
    {
      ++compared;
      moved += original[u][p].Label != fromExpanded[u][p].Label ||
        std::abs(original[u][p].Start - fromExpanded[u][p].Start) > 0.0051;
    }
  }
  std::printf("expanded mixture weights: %d of %d segments differ from the sendump's alignment\n", moved, compared);
  ARTICULATE_CHECK(failures, compared > 100 && moved <= compared / 50, moved << " of " << compared << " moved");

  // Adaptation to the voice.
  std::vector<AdaptationUtterance> utterances;
  for (const auto& s : spoken)
  {
    utterances.push_back({ s.Text, s.Speech.Audio, s.Text });
  }
  utterances.push_back({ "wrong", spoken[0].Speech.Audio, "" }); // no words: left out with a warning
  const std::string adapted = root + "/adapted";
  MakeDirectories(adapted);
  SpeakerAdaptationOptions options;
  options.MaximumIterations = 2;
  options.MinimumGain = 0.0;
  const AdaptationResult result = AdaptSpeaker(utterances, dictionary, adapted, options);
  ARTICULATE_CHECK(failures, result.Utterances == 6, result.Utterances);
  ARTICULATE_CHECK(failures, result.Warnings.size() == 1 && result.Warnings[0].find("wrong: left out") == 0,
    (result.Warnings.empty() ? std::string("no warning") : result.Warnings[0]));
  ARTICULATE_CHECK(failures, result.Iterations.size() == 2, result.Iterations.size());
  for (const auto& it : result.Iterations)
  {
    std::printf("iteration: log-likelihood per frame %.2f -> %.2f over %lld frames\n", it.LogLikelihoodBefore,
      it.LogLikelihoodAfter, it.Frames);
    ARTICULATE_CHECK(failures, it.Kept && it.LogLikelihoodAfter > it.LogLikelihoodBefore + 0.5,
      it.LogLikelihoodBefore << " -> " << it.LogLikelihoodAfter);
    ARTICULATE_CHECK(failures, it.Frames > 1000, it.Frames);
  }
  ARTICULATE_CHECK(failures, !std::ifstream(adapted + "/work").good(), "the work folder is left behind");
  ARTICULATE_CHECK(failures, Bytes(adapted + "/means") != Bytes(BaseModel + "/means"), "the means are the base's");
  ARTICULATE_CHECK(failures, Bytes(adapted + "/mdef") == Bytes(BaseModel + "/mdef"), "the model definition changed");
  const auto record = ReadAdaptationRecord(adapted + "/adaptation.json");
  ARTICULATE_CHECK(failures, record.size() == result.Iterations.size(), record.size());
  for (std::size_t i = 0; i < std::min(record.size(), result.Iterations.size()); ++i)
  {
    ARTICULATE_CHECK(failures, std::abs(record[i].LogLikelihoodAfter - result.Iterations[i].LogLikelihoodAfter) < 1e-9,
      record[i].LogLikelihoodAfter);
  }
  const auto after = Accuracy(spoken, adapted, dictionary);
  std::printf("boundaries within 20 ms: base model %.1f %%, adapted %.1f %% (%d boundaries)\n", 100 * base.Within20ms,
    100 * after.Within20ms, after.Boundaries);
  // Adaptation trains on the aligner's own transcripts: on 20 and more
  // sentences it gained 1-3 points (BENCHMARKS.md), on these six it loses
  // about 3. What is asserted is a sound model (a wrong expansion, feature
  // file or transform loses far more), not a gain.
  ARTICULATE_CHECK(failures, after.Boundaries >= base.Boundaries - 2 && after.Within20ms >= base.Within20ms - 0.05,
    "adapted " << after.Within20ms << " against " << base.Within20ms);

  // Bad input.
  auto refused = [&](const std::vector<AdaptationUtterance>& u, const SpeakerAdaptationOptions& o, const char* says) {
    const std::string out = root + "/refused";
    RemoveDirectory(out);
    MakeDirectories(out);
    try
    {
      AdaptSpeaker(u, dictionary, out, o);
      ARTICULATE_CHECK(failures, false, "accepted, should say: " << says);
    }
    catch (const std::exception& e)
    {
      ARTICULATE_CHECK(failures, std::string(e.what()).find(says) != std::string::npos, e.what());
    }
  };
  SpeakerAdaptationOptions noTrainer;
  noTrainer.TrainerDirectory = root + "/nowhere";
  refused(utterances, noTrainer, "install the Debian package sphinxtrain");
  refused({}, options, "no utterances to adapt to");
  refused({ utterances.back() }, options, "no utterance could be aligned");
  SpeakerAdaptationOptions nothing;
  nothing.Mllr = nothing.Map = false;
  refused(utterances, nothing, "leave nothing to adapt");
  // A folder holding anything (its own "work" folder, even) is not written
  // into: the adaptation's work folder is removed at the end.
  const std::string users = root + "/users";
  MakeDirectories(users + "/work");
  std::ofstream(users + "/work/notes.txt") << "a user's notes";
  try
  {
    AdaptSpeaker(utterances, dictionary, users, options);
    ARTICULATE_CHECK(failures, false, "adapted into a folder that holds a user's files");
  }
  catch (const std::exception& e)
  {
    ARTICULATE_CHECK(failures, std::string(e.what()).find("must exist and be empty") != std::string::npos, e.what());
  }
  ARTICULATE_CHECK(failures, std::ifstream(users + "/work/notes.txt").good(), "a user's file was removed");
  SpeakerAdaptationOptions noModel;
  noModel.Model = root + "/nowhere";
  refused(utterances, noModel, "no pocketsphinx acoustic model there");
  try
  {
    WriteMixtureWeightsFromSendump(BaseModel + "/means", root + "/bad_mixture_weights");
    ARTICULATE_CHECK(failures, false, "a means file read as a sendump");
  }
  catch (const std::exception& e)
  {
    ARTICULATE_CHECK(failures, std::string(e.what()).find("means") != std::string::npos, e.what());
  }
  return failures ? 1 : 0;
}
