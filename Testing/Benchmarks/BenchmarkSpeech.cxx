// Speech benchmark: forced alignment accuracy and speed, ours against the
// baseline the thesis had (Sphinx at its own 100 frames/s, boundaries taken
// at frame starts: the set-up of FACTS.md), on the same audio in the same
// run; and beep synchronization error. Prints a table (markdown).
//
//   ArticulateSpeechBenchmark [SHARED_DATA_DIR]
//   ArticulateSpeechBenchmark adapt SHARED_DATA_DIR [ITERATIONS [mllr|map|both]]
//   ArticulateSpeechBenchmark match SHARED_DATA_DIR
//     the confidence's calibration: each utterance's match score (per frame,
//     against the free phone loop) with its own transcript and with the next
//     utterance's, the worst of each, and the time.
//   ArticulateSpeechBenchmark kinds SHARED_DATA_DIR
//     the boundaries by kind (AlignmentEvaluation.h's BoundaryKind: vowel>pause
//     ...), ours and the 100 frames/s baseline, per data set.
//   ArticulateSpeechBenchmark durations|voicing SHARED_DATA_DIR
//     the duration priors of BoundaryRefinement.h at several weights, or
//     the pause boundaries placed by the voice, on espeak-ng's speech and
//     the real recordings.
//     speaker adaptation (SpeakerAdaptation.h): the boundaries before and
//     after each iteration, on the real speaker of emur-ae and on one
//     espeak-ng voice, adapted to the utterances it then aligns.
#include "AlignmentEvaluation.h"
#include "BeepSynchronization.h"
#include "EspeakSpeech.h"
#include "PocketsphinxAligner.h"
#include "SpeakerAdaptation.h"
#include "ArticulateAtomicFile.h"
#include "vtkNew.h"
#include "vtkPronunciationDictionary.h"

#include <algorithm>
#include <chrono>
#include <sstream>
#include <cstdlib>
#include <map>
#include <cstdio>
#include <fstream>
#include <random>

using namespace articulate;

namespace
{
struct Utterance
{
  std::string Name;
  AudioSignal Audio;
  std::vector<PhonemeSegment> Reference;
  std::string Text;
};

// Harvard sentences (IEEE 1969), lists 1-2: phonetically balanced.
const char* const Sentences[] = { "The birch canoe slid on the smooth planks.",
  "Glue the sheet to the dark blue background.", "It's easy to tell the depth of a well.",
  "These days a chicken leg is a rare dish.", "Rice is often served in round bowls.",
  "The juice of lemons makes fine punch.", "The box was thrown beside the parked truck.",
  "The hogs were fed chopped corn and garbage.", "Four hours of steady work faced us.",
  "Large size in stockings is hard to sell.", "The boy was there when the sun rose.",
  "A rod is used to catch pink salmon.", "The source of the huge river is the clear spring.",
  "Kick the ball straight and follow through.", "Help the woman get back to her feet.",
  "A pot of tea helps to pass the evening.", "Smoky fires lack flame and heat.",
  "The soft cushion broke the man's fall.", "The salt breeze came across from the sea.",
  "The girl at the booth sold fifty bonds." };

struct Result
{
  BoundaryAccuracy Accuracy;
  double CollapsedShare = 0.0;          // of our phones, at the aligner's 3-frame minimum
  double ReferenceCollapsedShare = 0.0; // of the reference's, as short
  double RealTime = 0.0; // audio seconds per second of alignment
  double WorstUtterance = 1.0; // the lowest share within 20 ms of one utterance
};

Result Run(const std::vector<Utterance>& utterances, const AlignmentOptions& options,
  vtkPronunciationDictionary* dictionary)
{
  PhoneAligner aligner(options);
  std::vector<BoundaryAccuracy> parts;
  double audio = 0.0, seconds = 0.0;
  const double minimum = 3.0 / options.FrameRate + 1e-4;
  int ours = 0, oursShort = 0, reference = 0, referenceShort = 0;
  double worst = 1.0;
  for (const auto& u : utterances)
  {
    const auto words = Transcribe(u.Text, dictionary);
    const auto t0 = std::chrono::steady_clock::now();
    const auto a = aligner.Align(u.Audio, words);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    audio += u.Audio.GetDuration();
    parts.push_back(CompareBoundaries(u.Reference, a.Phones));
    worst = std::min(worst, parts.back().Within20ms);
    for (const auto& p : a.Phones)
    {
      ours += p.Label != "SIL";
      oursShort += p.Label != "SIL" && p.End - p.Start <= minimum;
    }
    for (const auto& p : u.Reference)
    {
      reference += p.Label != "SIL";
      referenceShort += p.Label != "SIL" && p.End - p.Start <= minimum;
    }
  }
  Result r{ PoolBoundaries(parts), 0.0, 0.0, audio / seconds };
  r.CollapsedShare = ours ? static_cast<double>(oursShort) / ours : 0.0;
  r.WorstUtterance = worst;
  r.ReferenceCollapsedShare = reference ? static_cast<double>(referenceShort) / reference : 0.0;
  return r;
}

// emur-ae's hand-labelled utterances (../shared/data/speech/emur-ae/README.md).
std::vector<Utterance> EmurUtterances(const std::string& shared)
{
  std::vector<Utterance> utterances;
  for (const char* id : { "msajc003", "msajc010", "msajc012", "msajc015", "msajc022", "msajc023", "msajc057" })
  {
    const std::string base = shared + "/speech/emur-ae/" + id;
    if (!std::ifstream(base + ".wav"))
    {
      continue;
    }
    auto reference = ReadSegmentFile(base + ".ref.tsv");
    NormalizePhonemeLabels(reference, base + ".ref.tsv", true);
    utterances.push_back({ id, ReadAudio(base + ".wav"), reference, ReadFileBytes(base + ".txt") });
  }
  return utterances;
}

void AdaptationRow(const char* data, int iteration, const Result& r, const AdaptationIteration* it, double seconds)
{
  std::printf("| %s | %d | %d | %.1f %% | %.1f %% | %.1f ms | %+.1f ms | %s | %s |\n", data, iteration,
    r.Accuracy.Boundaries, 100 * r.Accuracy.Within20ms, 100 * r.Accuracy.Within30ms, 1000 * r.Accuracy.MeanError,
    1000 * r.Accuracy.MeanSignedError,
    it ? (std::to_string(it->LogLikelihoodBefore) + " -> " + std::to_string(it->LogLikelihoodAfter)).c_str() : "",
    it ? (std::to_string(static_cast<int>(seconds)) + " s").c_str() : "");
}

// Each iteration adapts the model the one before made (MaximumIterations 1
// from it: the same as AdaptSpeaker's own loop, with every model kept).
int BenchmarkAdaptation(const std::string& shared, int iterations, const std::string& kind,
  vtkPronunciationDictionary* dictionary, const std::vector<Utterance>& voice)
{
  std::printf("Adaptation: %s\n\n", kind.c_str());
  std::printf("| data | iteration | boundaries | within 20 ms | within 30 ms | mean error | bias | log-likelihood per frame (bw) | adaptation time |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  const std::pair<std::string, std::vector<Utterance>> sets[] = { { "emur-ae (real, 1 speaker)", EmurUtterances(shared) },
    { "espeak-ng, 20 Harvard sentences, noise -60 dBFS", voice } };
  const std::string root = "/tmp/articulate-adaptation-benchmark";
  RemoveDirectory(root);
  for (const auto& set : sets)
  {
    if (set.second.empty())
    {
      continue;
    }
    AlignmentOptions options;
    options.ScoreMatch = false;
    AdaptationRow(set.first.c_str(), 0, Run(set.second, options, dictionary), nullptr, 0.0);
    std::vector<AdaptationUtterance> utterances;
    for (const auto& u : set.second)
    {
      utterances.push_back({ u.Name, u.Audio, u.Text });
    }
    SpeakerAdaptationOptions adaptation;
    adaptation.MaximumIterations = 1;
    adaptation.MinimumGain = 0.0;
    adaptation.Mllr = kind.find("mllr") != std::string::npos || kind == "both";
    adaptation.Map = kind.find("map") != std::string::npos || kind == "both";
    adaptation.MapTransitions = kind.find("-tmat") == std::string::npos;
    adaptation.MapVariances = kind.find("-var") == std::string::npos;
    adaptation.MapMixtureWeights = kind.find("-mixw") == std::string::npos;
    for (int k = 1; k <= iterations; ++k)
    {
      const std::string folder = root + "/" + std::to_string(&set - sets) + "-" + std::to_string(k);
      MakeDirectories(folder);
      const auto t0 = std::chrono::steady_clock::now();
      const auto result = AdaptSpeaker(utterances, dictionary, folder, adaptation);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      options.Model = folder;
      AdaptationRow(set.first.c_str(), k, Run(set.second, options, dictionary), &result.Iterations.back(), seconds);
      adaptation.Model = folder;
    }
  }
  return 0;
}

// Into (or out of) pauses, all kinds together (each kind alone is rare).
BoundaryAccuracy PauseBoundaries(const BoundaryAccuracy& all, bool intoPause)
{
  BoundaryAccuracy a;
  for (std::size_t k = 0; k < all.Kinds.size(); ++k)
  {
    const auto& kind = all.Kinds[k];
    const bool into = kind.size() > 6 && kind.compare(kind.size() - 6, 6, ">pause") == 0;
    const bool outOf = kind.compare(0, 6, "pause>") == 0;
    if (intoPause ? into : outOf)
    {
      a.Errors.push_back(all.Errors[k]);
      a.Kinds.push_back(kind);
    }
  }
  return PoolBoundaries({ a });
}

// Per kind with at least 5 boundaries: count, within 20 ms and bias, ours
// against the baseline (the same boundaries of the references).
void KindRows(const char* data, const BoundaryAccuracy& ours, const BoundaryAccuracy& baseline)
{
  std::map<std::string, int> counts;
  for (const auto& k : ours.Kinds)
  {
    ++counts[k];
  }
  std::vector<std::pair<int, std::string>> order;
  for (const auto& c : counts)
  {
    order.emplace_back(-c.second, c.first);
  }
  for (bool into : { true, false })
  {
    const auto a = PauseBoundaries(ours, into), b = PauseBoundaries(baseline, into);
    std::printf("| %s | %s | %d | %.1f %% | %+.1f ms | %.1f %% | %+.1f ms |\n", data, into ? "any>pause" : "pause>any",
      a.Boundaries, 100 * a.Within20ms, 1000 * a.MeanSignedError, 100 * b.Within20ms, 1000 * b.MeanSignedError);
  }
  std::sort(order.begin(), order.end());
  for (const auto& o : order)
  {
    if (-o.first < 5)
    {
      continue;
    }
    const auto a = BoundariesOfKind(ours, o.second), b = BoundariesOfKind(baseline, o.second);
    std::printf("| %s | %s | %d | %.1f %% | %+.1f ms | %.1f %% | %+.1f ms |\n", data, o.second.c_str(), a.Boundaries,
      100 * a.Within20ms, 1000 * a.MeanSignedError, 100 * b.Within20ms, 1000 * b.MeanSignedError);
  }
}

// The match scores of right and wrong transcripts (the next utterance's).
int BenchmarkMatch(const std::vector<std::pair<const char*, const std::vector<Utterance>*>>& sets,
  vtkPronunciationDictionary* dictionary)
{
  std::printf("| data | confidence | utterances | right transcript: worst (mean) match score | wrong transcript: best (mean) | right below 0.5 | wrong above 0.5 | phones of right transcripts below 0.5 | speed (the whole alignment) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  AlignmentOptions own, loop;
  loop.ConfidenceFromPhoneLoop = true;
  PhoneAligner ownAligner(own), loopAligner(loop);
  for (const auto& set : sets)
  {
    for (PhoneAligner* aligner : { &ownAligner, &loopAligner })
    {
      const auto& u = *set.second;
      if (u.size() < 2)
      {
        continue;
      }
      double worstRight = 0.0, bestWrong = -1e9, sumRight = 0.0, sumWrong = 0.0, audio = 0.0, seconds = 0.0;
      int rightLow = 0, wrongHigh = 0, wrongCount = 0, phones = 0, lowPhones = 0;
      for (std::size_t k = 0; k < u.size(); ++k)
      {
        const auto t0 = std::chrono::steady_clock::now();
        const auto right = aligner->Align(u[k].Audio, Transcribe(u[k].Text, dictionary));
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        audio += u[k].Audio.GetDuration();
        worstRight = std::min(worstRight, right.MatchScore);
        sumRight += right.MatchScore;
        rightLow += right.MatchFactor < 0.5;
        for (const auto& p : right.Phones)
        {
          if (p.Label != "SIL")
          {
            ++phones;
            lowPhones += p.Confidence < 0.5;
          }
        }
        try
        {
          const auto wrong = aligner->Align(u[k].Audio, Transcribe(u[(k + 1) % u.size()].Text, dictionary));
          bestWrong = std::max(bestWrong, wrong.MatchScore);
          sumWrong += wrong.MatchScore;
          wrongHigh += wrong.MatchFactor >= 0.5;
          if (wrong.MatchFactor >= 0.5)
          {
            std::fprintf(stderr, "accepted: \"%s\" as \"%s\" (%.2f)\n", u[k].Text.c_str(),
              u[(k + 1) % u.size()].Text.c_str(), wrong.MatchScore);
          }
          ++wrongCount;
        }
        catch (const std::exception&)
        {
          // no path: as wrong as it gets
        }
      }
      std::printf("| %s | %s | %zu | %.2f (%.2f) | %.2f (%.2f) | %d | %d of %d | %.1f %% | %.1fx |\n", set.first,
        aligner == &ownAligner ? "the forced path's own scores (default)" : "against the phone loop", u.size(), worstRight,
        sumRight / u.size(), bestWrong, wrongCount ? sumWrong / wrongCount : 0.0, rightLow, wrongHigh, wrongCount,
        100.0 * lowPhones / std::max(1, phones), audio / seconds);
    }
  }
  // The confidence from the alignment's own scores, without the loop: the
  // forced path's score per frame, and the spread of its phones' scores
  // (the mean of the worst tenth of the phones' per-frame scores less their
  // median: a wrong transcript forces some phones onto audio they do not fit).
  AlignmentOptions fast;
  fast.ScoreMatch = false;
  PhoneAligner plain(fast);
  auto spread = [](std::vector<double> scores) {
    if (scores.empty())
    {
      return 0.0;
    }
    std::sort(scores.begin(), scores.end());
    const std::size_t worst = std::max<std::size_t>(1, scores.size() / 10);
    double sum = 0.0;
    for (std::size_t k = 0; k < worst; ++k)
    {
      sum += scores[k];
    }
    return sum / worst - scores[scores.size() / 2];
  };
  std::printf("\n| data | statistic (no phone loop) | right transcripts: worst (mean) | wrong: best (mean) | pairs ordered right over wrong | errors at the best single threshold | speed |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const auto& set : sets)
  {
    const auto& u = *set.second;
    if (u.size() < 2)
    {
      continue;
    }
    std::vector<double> right[2], wrong[2];
    double audio = 0.0, seconds = 0.0;
    for (std::size_t k = 0; k < u.size(); ++k)
    {
      const auto t0 = std::chrono::steady_clock::now();
      const auto a = plain.Align(u[k].Audio, Transcribe(u[k].Text, dictionary));
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      audio += u[k].Audio.GetDuration();
      right[0].push_back(a.ForcedScore);
      right[1].push_back(spread(a.PhoneScores));
      try
      {
        const auto b = plain.Align(u[k].Audio, Transcribe(u[(k + 1) % u.size()].Text, dictionary));
        wrong[0].push_back(b.ForcedScore);
        wrong[1].push_back(spread(b.PhoneScores));
      }
      catch (const std::exception&)
      {
      }
    }
    const char* names[2] = { "forced score per frame", "worst tenth of the phones less their median" };
    for (int s = 0; s < 2; ++s)
    {
      int ordered = 0, pairs = 0;
      for (double r : right[s])
      {
        for (double w : wrong[s])
        {
          ordered += r > w;
          ++pairs;
        }
      }
      // The single threshold with the fewest right ones under it plus wrong ones over it.
      std::vector<double> candidates = right[s];
      candidates.insert(candidates.end(), wrong[s].begin(), wrong[s].end());
      int fewest = static_cast<int>(candidates.size());
      for (double t : candidates)
      {
        int errors = 0;
        for (double r : right[s])
        {
          errors += r < t;
        }
        for (double w : wrong[s])
        {
          errors += w >= t;
        }
        fewest = std::min(fewest, errors);
      }
      auto mean = [](const std::vector<double>& v) {
        double sum = 0.0;
        for (double x : v)
        {
          sum += x;
        }
        return v.empty() ? 0.0 : sum / v.size();
      };
      std::printf("| %s | %s | %.2f (%.2f) | %.2f (%.2f) | %d of %d | %d of %zu | %.1fx |\n", set.first, names[s],
        *std::min_element(right[s].begin(), right[s].end()), mean(right[s]),
        wrong[s].empty() ? 0.0 : *std::max_element(wrong[s].begin(), wrong[s].end()), mean(wrong[s]), ordered, pairs,
        fewest, right[s].size() + wrong[s].size(), audio / seconds);
    }
  }
  return 0;
}

void Row(const char* data, const char* method, const Result& r)
{
  std::printf("| %s | %s | %d | %.1f %% | %.1f %% | %.1f ms | %+.1f ms | %.1f %% | %.1fx |\n", data, method,
    r.Accuracy.Boundaries, 100 * r.Accuracy.Within20ms, 100 * r.Accuracy.Within30ms,
    1000 * r.Accuracy.MeanError, 1000 * r.Accuracy.MeanSignedError, 100 * r.WorstUtterance, r.RealTime);
}
} // namespace

int main(int argc, char* argv[])
{
  const bool adapt = argc > 1 && std::string(argv[1]) == "adapt";
  const std::string mode = argc > 1 ? argv[1] : "";
  const bool kinds = mode == "kinds" || mode == "match" || mode == "durations" || mode == "voicing";
  const std::string shared = argc > 1 + (adapt || kinds) ? argv[1 + (adapt || kinds)] : "";
  vtkNew<vtkPronunciationDictionary> dictionary;
  if (!dictionary->Load())
  {
    std::fprintf(stderr, "%s\n", dictionary->GetErrorMessage());
    return 1;
  }
  // Simulated speech: espeak-ng's phoneme events are the truth; as recorded,
  // at 44.1 kHz with room noise at about -60 dBFS.
  std::vector<Utterance> synthetic, noisy;
  std::mt19937 random(2026);
  std::normal_distribution<float> gauss(0.0f, 0.001f);
  for (const char* s : Sentences)
  {
    const auto spoken = SpeakText(s);
    synthetic.push_back({ s, spoken.Audio, spoken.Phonemes, s });
    AudioSignal recorded = Resample(spoken.Audio, 44100.0);
    for (auto& x : recorded.Samples)
    {
      x += gauss(random);
    }
    noisy.push_back({ s, recorded, spoken.Phonemes, s });
  }
  if (adapt)
  {
    return BenchmarkAdaptation(
      shared, argc > 3 ? std::atoi(argv[3]) : 3, argc > 4 ? argv[4] : "both", dictionary, noisy);
  }
  // Real recordings with reference alignments.
  std::vector<Utterance> real;
  struct RealFile
  {
    const char *Audio, *Grid, *Tier, *Text;
  };
  const RealFile files[] = { { "speech/praatio/bobby.wav", "speech/praatio/bobby_phones.TextGrid", "phone",
                               "bobby ripped the ledger" },
    { "speech/praatio/mary.wav", "speech/praatio/mary.TextGrid", "phone", "mary rolled the barrel" },
    { "speech/mfa/mfa_michael.flac", "speech/mfa/mfa_michael.TextGrid", "phones", "montreal forced aligner" } };
  for (const auto& f : files)
  {
    const std::string grid = shared + "/" + f.Grid;
    if (shared.empty() || !std::ifstream(grid))
    {
      continue;
    }
    SegmentReadOptions options;
    options.TierName = f.Tier;
    auto reference = ReadSegmentFile(grid, SegmentFormat::TextGrid, options);
    NormalizePhonemeLabels(reference, grid, true); // bobby's "PT" stays as written
    real.push_back({ f.Text, ReadAudio(shared + "/" + f.Audio), reference, f.Text });
  }

  const std::vector<Utterance> emur = EmurUtterances(shared);
  AlignmentOptions ours;
  AlignmentOptions oursFast = ours;
  oursFast.ScoreMatch = false;
  AlignmentOptions baseline;
  baseline.FrameRate = 100;
  baseline.CorrectWindowDelay = false;
  baseline.RefineBoundaries = false;
  baseline.ScoreMatch = false;
  // Every real recording together, for the modes that pool them.
  std::vector<Utterance> realAll = real;
  realAll.insert(realAll.end(), emur.begin(), emur.end());

  if (mode == "match")
  {
    // Held out from the loop's calibration: other voices, rates and pitches.
    std::vector<Utterance> british, fast;
    for (const char* text : Sentences)
    {
      SpeechVoice rp;
      rp.Name = "en-gb-x-rp";
      rp.WordsPerMinute = 140;
      rp.Pitch = 70;
      british.push_back({ text, SpeakText(text, rp).Audio, {}, text });
      SpeechVoice quick;
      quick.WordsPerMinute = 230;
      quick.Pitch = 30;
      AudioSignal recorded = Resample(SpeakText(text, quick).Audio, 48000.0);
      for (auto& x : recorded.Samples)
      {
        x += 3.0f * gauss(random);
      }
      fast.push_back({ text, recorded, {}, text });
    }
    return BenchmarkMatch({ { "espeak-ng clean", &synthetic }, { "espeak-ng as recorded", &noisy },
                            { "real: bobby + mary + michael + emur-ae", &realAll },
                            { "held out: espeak-ng en-gb-x-rp, 140 wpm, pitch 70", &british },
                            { "held out: espeak-ng en-us, 230 wpm, pitch 30, 48 kHz, noise -50 dBFS", &fast } },
      dictionary);
  }
  if (mode == "durations" || mode == "voicing")
  {
    const std::pair<const char*, const std::vector<Utterance>*> all[] = { { "espeak-ng clean", &synthetic },
      { "espeak-ng as recorded", &noisy }, { "real: bobby + mary + michael + emur-ae", &realAll } };
    if (mode == "durations")
    {
      std::printf("| data | duration prior weight | search | boundaries | within 20 ms | mean error | phones at the minimum |\n");
      std::printf("|---|---|---|---|---|---|---|\n");
    }
    for (const auto& set : all)
    {
      if (mode != "durations")
      {
        break;
      }
      for (const double weight : { 0.0, 0.25, 0.5, 1.0, 2.0, 4.0 })
      {
        for (const double search : { 0.04, 0.08 })
        {
          if (weight == 0.0 && search != 0.04)
          {
            continue;
          }
          AlignmentOptions o = oursFast;
          o.Refinement.DurationPrior = weight;
          o.Refinement.DurationSearch = search;
          const auto r = Run(*set.second, o, dictionary);
          std::printf("| %s | %s | %.0f ms | %d | %.1f %% | %.1f ms | %.1f %% |\n", set.first,
            weight == 0.0 ? "off (default: the collapsed search)" : std::to_string(weight).substr(0, 4).c_str(),
            1000 * search, r.Accuracy.Boundaries, 100 * r.Accuracy.Within20ms, 1000 * r.Accuracy.MeanError,
            100 * r.CollapsedShare);
          std::fflush(stdout);
        }
      }
    }
    // Into and out of pauses by the voice (BoundaryRefinementOptions::VoicingKinds).
    if (mode != "voicing")
    {
      return 0;
    }
    std::printf("| data | voicing at pause boundaries | search | window | within 20 ms | any>pause (bias) | pause>any (bias) |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    const std::vector<std::string> voicedKinds = { "vowel>pause", "liquid>pause", "nasal>pause", "pause>vowel",
      "pause>liquid", "pause>nasal" };
    for (const auto& set : all)
    {
      for (const double search : { 0.0, 0.03, 0.05 })
      {
        for (const double window : { 0.015, 0.03 })
        {
          if (search == 0.0 && window != 0.03)
          {
            continue;
          }
          const double threshold = 0.5;
          AlignmentOptions o = oursFast;
          o.Refinement.VoicingWindow = window;
          if (search > 0.0)
          {
            o.Refinement.VoicingKinds = voicedKinds;
          }
          o.Refinement.VoicingSearch = search;
          o.Refinement.VoicingThreshold = threshold;
          const auto r = Run(*set.second, o, dictionary).Accuracy;
          const auto into = PauseBoundaries(r, true), outOf = PauseBoundaries(r, false);
          std::printf("| %s | %s | %.0f ms | %.0f ms | %.1f %% | %.1f %% of %zu (%+.1f ms) | %.1f %% of %zu (%+.1f ms) |\n",
            set.first, search == 0.0 ? "off (default)" : "on", 1000 * search, 1000 * window, 100 * r.Within20ms,
            100 * into.Within20ms, into.Errors.size(), 1000 * into.MeanSignedError, 100 * outOf.Within20ms,
            outOf.Errors.size(), 1000 * outOf.MeanSignedError);
          std::fflush(stdout);
        }
      }
    }
    return 0;
  }
  if (kinds)
  {
    std::printf("| data | boundary kind | boundaries | ours within 20 ms | ours bias | baseline within 20 ms | baseline bias |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    const std::pair<const char*, const std::vector<Utterance>*> all[] = { { "espeak-ng clean", &synthetic },
      { "real: bobby + mary + michael + emur-ae", nullptr } };
    for (const auto& set : all)
    {
      const auto& u = set.second ? *set.second : realAll;
      // The refinement's variants: none, every kind, the default kinds
      // without the collapsed segments' search, the default.
      AlignmentOptions unrefined = oursFast, everyKind = oursFast, kindsOnly = oursFast;
      unrefined.RefineBoundaries = false;
      everyKind.Refinement.Kinds.clear();
      everyKind.Refinement.CollapsedDuration = 0.0;
      kindsOnly.Refinement.CollapsedDuration = 0.0;
      const auto onlyKinds = Run(u, kindsOnly, dictionary);
      vtkNew<vtkPronunciationDictionary> unreduced; // the dictionary without the function words' reductions
      unreduced->SetReductions(false);
      unreduced->Load();
      const auto withoutReductions = Run(u, oursFast, unreduced).Accuracy;
      const auto ourRun = Run(u, oursFast, dictionary);
      const auto ourResult = ourRun.Accuracy;
      std::printf("| %s | phones at the 15 ms minimum: ours %.1f %%, reference %.1f %% | | | | | |\n", set.first,
        100 * ourRun.CollapsedShare, 100 * ourRun.ReferenceCollapsedShare);
      const auto without = Run(u, unrefined, dictionary).Accuracy;
      const auto all = Run(u, everyKind, dictionary).Accuracy;
      std::printf("| %s | all (unrefined %.1f %%, every kind refined %.1f %%, vowel-liquid kinds only %.1f %% with "
                  "%.1f %% of phones at the minimum; without the reductions %.1f %%) | %d | %.1f %% | %+.1f ms | | |\n",
        set.first, 100 * without.Within20ms, 100 * all.Within20ms, 100 * onlyKinds.Accuracy.Within20ms,
        100 * onlyKinds.CollapsedShare, 100 * withoutReductions.Within20ms, ourResult.Boundaries, 100 * ourResult.Within20ms,
        1000 * ourResult.MeanSignedError);
      KindRows(set.first, ourResult, Run(u, baseline, dictionary).Accuracy);
    }
    return 0;
  }
  std::printf("| data | method | boundaries | within 20 ms | within 30 ms | mean error | bias | worst utterance within 20 ms | speed (x real time, 1 core) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  const std::pair<const char*, const std::vector<Utterance>*> sets[] = {
    { "espeak-ng, 20 Harvard sentences (22.05 kHz, clean)", &synthetic },
    { "same, as recorded (44.1 kHz, noise -60 dBFS)", &noisy }, { "real: bobby + mary + michael", &real },
    { "real: emur-ae, 7 utterances of one speaker", &emur } };
  for (const auto& set : sets)
  {
    if (set.second->empty())
    {
      continue;
    }
    Row(set.first, "baseline: pocketsphinx 100 frames/s", Run(*set.second, baseline, dictionary));
    Row(set.first, "ours, no confidence", Run(*set.second, oursFast, dictionary));
    Row(set.first, "ours, with confidence (default)", Run(*set.second, ours, dictionary));
  }

  // Beeps: sessions with unknown leads at recorder rates, noise, speech.
  double worst = 0.0, sum = 0.0;
  int count = 0;
  BeepOptions beep;
  for (double rate : { 16000.0, 22050.0, 44100.0, 48000.0 })
  {
    for (int k = 0; k < 5; ++k)
    {
      const double lead = 0.2 + 0.1371 * k + 0.013 * rate / 16000.0;
      const auto spoken = Resample(SpeakText(Sentences[k]).Audio, rate);
      const int frames = static_cast<int>(std::ceil((1.5 + spoken.GetDuration()) * 40.0));
      AudioSignal audio;
      audio.SampleRate = rate;
      audio.Samples.assign(static_cast<std::size_t>((lead + frames / 40.0 + 0.5) * rate), 0.0f);
      for (auto& x : audio.Samples)
      {
        x = 3.0f * gauss(random);
      }
      MixInto(audio, MakeBeep(rate, beep, 0.3), lead);
      MixInto(audio, spoken, lead + 1.0);
      MixInto(audio, MakeBeep(rate, beep, 0.3), lead + frames / 40.0);
      const auto sync = SynchronizeSession(audio, frames, 40.0);
      for (double e : { sync.StartBeep.Onset - lead, sync.EndBeep.Onset - lead - frames / 40.0 })
      {
        worst = std::max(worst, std::abs(e));
        sum += std::abs(e);
        ++count;
      }
    }
  }
  std::printf("\nBeep onsets (%d beeps, 16-48 kHz, noise -50 dBFS, speech between): mean error %.4f ms, worst %.4f ms\n",
    count, 1000 * sum / count, 1000 * worst);
  return 0;
}
