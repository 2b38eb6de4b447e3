// Forced alignment measured against truth: espeak-ng's own phoneme timing for
// synthesized sentences, and the reference tiers of the shared real
// recordings (praatio's bobby, MFA's michael). Prints the figures.
#include "AlignmentEvaluation.h"
#include "ArticulateTestCheck.h"
#include "EspeakSpeech.h"
#include "PocketsphinxAligner.h"
#include "vtkNew.h"
#include "vtkPronunciationDictionary.h"

#include <algorithm>
#include <cstdio>

namespace
{
void Print(const char* what, const articulate::BoundaryAccuracy& a)
{
  std::printf("%-60s %3d/%3d phones matched, %3d boundaries: within 20 ms %5.1f %%, 30 ms %5.1f %%, "
              "mean %5.1f ms, bias %+5.1f ms\n",
    what, a.MatchedPhones, a.ReferencePhones, a.Boundaries, 100 * a.Within20ms, 100 * a.Within30ms,
    1000 * a.MeanError, 1000 * a.MeanSignedError);
}
} // namespace

int TestSpeechAlignment(int, char*[])
{
  int failures = 0;
  vtkNew<vtkPronunciationDictionary> dictionary;
  ARTICULATE_CHECK(failures, dictionary->Load(), dictionary->GetErrorMessage());
  articulate::PhoneAligner aligner;

  // The function words' reductions: "her" also without its h, unless asked not to.
  const std::vector<std::string> dropped = { "ER" };
  auto her = dictionary->GetPronunciations("her");
  ARTICULATE_CHECK(failures, her.size() >= 2 && her.front() == std::vector<std::string>({ "HH", "ER" }) &&
      std::find(her.begin(), her.end(), dropped) != her.end(), her.size() << " pronunciations of 'her'");
  dictionary->SetReductions(false);
  her = dictionary->GetPronunciations("her");
  ARTICULATE_CHECK(failures, her.size() == 1, her.size() << " pronunciations of 'her' without the reductions");
  dictionary->SetReductions(true);

  // Synthesized sentences: espeak-ng's phoneme events are the truth.
  const char* sentences[] = { "The quick brown fox jumps over the lazy dog.",
    "Bobby ripped the ledger while Mary rolled the barrel.",
    "She sells sea shells by the sea shore.", "We were away a year ago.",
    "Peter Piper picked a peck of pickled peppers." };
  std::vector<articulate::BoundaryAccuracy> parts;
  for (const char* sentence : sentences)
  {
    const auto spoken = articulate::SpeakText(sentence);
    const auto alignment = aligner.Align(spoken.Audio, articulate::Transcribe(sentence, dictionary));
    parts.push_back(articulate::CompareBoundaries(spoken.Phonemes, alignment.Phones));
    Print(sentence, parts.back());
    // The transcript fits: the utterance's match is high, and every word of
    // the transcript is there, in order, inside the audio.
    ARTICULATE_CHECK(failures, alignment.MatchFactor > 0.5, sentence << ": match " << alignment.MatchFactor);
    const auto words = vtkPronunciationDictionary::SplitWords(sentence);
    ARTICULATE_CHECK(failures, alignment.Words.size() == words.size(), sentence);
    for (std::size_t i = 0; i < std::min(words.size(), alignment.Words.size()); ++i)
    {
      ARTICULATE_CHECK(failures, alignment.Words[i].Label == words[i], alignment.Words[i].Label);
    }
    ARTICULATE_CHECK(failures, alignment.Phones.front().Start == 0.0 &&
        std::abs(alignment.Phones.back().End - spoken.Audio.GetDuration()) < 1e-9, "phones tile the audio");
  }
  const auto synthesized = articulate::PoolBoundaries(parts);
  Print("espeak-ng sentences, pooled", synthesized);
  // Measured 79.5 % and 14.6 ms (81.8 % before the recognizer's medium
  // resampler); the aligner at pocketsphinx's own 100 frames/s without the
  // window correction gets 70.5 % and 21.4 ms.
  ARTICULATE_CHECK(failures, synthesized.Within20ms >= 0.75 && synthesized.MeanError <= 0.018,
    "espeak-ng: " << 100 * synthesized.Within20ms << " % within 20 ms, mean " << 1000 * synthesized.MeanError << " ms");

  // A transcript that is not what is said: a low match and a warning.
  {
    const auto spoken = articulate::SpeakText(sentences[0]);
    const auto wrong = aligner.Align(spoken.Audio, articulate::Transcribe(sentences[2], dictionary));
    std::printf("wrong transcript: match %.3f\n", wrong.MatchFactor);
    ARTICULATE_CHECK(failures, wrong.MatchFactor < 0.5 && !wrong.Warnings.empty(), wrong.MatchFactor);
    // The same judgement against the free phone loop (the option).
    articulate::AlignmentOptions loopOptions;
    loopOptions.ConfidenceFromPhoneLoop = true;
    articulate::PhoneAligner loopAligner(loopOptions);
    const auto right = loopAligner.Align(spoken.Audio, articulate::Transcribe(sentences[0], dictionary));
    const auto wrongByLoop = loopAligner.Align(spoken.Audio, articulate::Transcribe(sentences[2], dictionary));
    std::printf("against the phone loop: right %.3f, wrong %.3f\n", right.MatchFactor, wrongByLoop.MatchFactor);
    ARTICULATE_CHECK(failures, right.MatchFactor > 0.5 && wrongByLoop.MatchFactor < 0.5,
      right.MatchFactor << " / " << wrongByLoop.MatchFactor);
  }

  // Real recordings with their reference alignments.
  const std::string bobby = articulate_test::SharedData("speech/praatio/bobby.wav");
  const std::string michael = articulate_test::SharedData("speech/mfa/mfa_michael.flac");
  if (!articulate_test::FileExists(bobby) || !articulate_test::FileExists(michael))
  {
    std::cout << "The shared real recordings are not at " << ARTICULATE_SHARED_DATA_DIR
              << ": their part of the test is skipped\n";
    return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  struct Utterance
  {
    std::string Audio, Grid, Tier, Text;
  };
  const Utterance real[] = {
    { bobby, articulate_test::SharedData("speech/praatio/bobby_phones.TextGrid"), "phone", "Bobby ripped the ledger" },
    { michael, articulate_test::SharedData("speech/mfa/mfa_michael.TextGrid"), "phones", "Montreal forced aligner" } };
  std::vector<articulate::BoundaryAccuracy> realParts;
  for (const auto& u : real)
  {
    articulate::SegmentReadOptions options;
    options.TierName = u.Tier;
    auto reference = articulate::ReadSegmentFile(u.Grid, articulate::SegmentFormat::TextGrid, options);
    // Labels the inventory does not know (bobby's "PT") stay as written:
    // they match nothing and cost only their own boundaries.
    articulate::NormalizePhonemeLabels(reference, u.Grid, true);
    const auto alignment = aligner.Align(articulate::ReadAudio(u.Audio), articulate::Transcribe(u.Text, dictionary));
    realParts.push_back(articulate::CompareBoundaries(reference, alignment.Phones));
    Print(u.Text.c_str(), realParts.back());
    ARTICULATE_CHECK(failures, alignment.MatchFactor > 0.5, u.Text << ": match " << alignment.MatchFactor);
  }
  const auto recorded = articulate::PoolBoundaries(realParts);
  Print("real recordings, pooled", recorded);
  // Measured 69.7 % within 20 ms, 16.9 ms mean over 33 boundaries (one
  // boundary is 3 %); raw pocketsphinx on a real utterance was measured at 69 %
  // and 15 ms (FACTS.md). The bound leaves three boundaries of margin; an
  // aligner 20 ms off everywhere scores about 30 %.
  ARTICULATE_CHECK(failures, recorded.Within20ms >= 0.60 && recorded.MeanError <= 0.025,
    "real: " << 100 * recorded.Within20ms << " % within 20 ms, mean " << 1000 * recorded.MeanError << " ms");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
