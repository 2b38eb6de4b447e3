#include "PocketsphinxAligner.h"

#include "ArticulateArrayNames.h"
#include "BeepSynchronization.h"
#include "vtkPhonemeInventory.h"
#include "vtkPronunciationDictionary.h"

#include <pocketsphinx.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace articulate
{
namespace
{
std::string Lower(std::string s)
{
  for (auto& c : s)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return s;
}

// pocketsphinx's acoustic scores are logs in base 1.0001 (its logmath
// default) shifted right by SENSCR_SHIFT = 10 bits (hmm.h).
const double ScoreToNatural = std::log(1.0001) * 1024.0;
// Confidence from a per-frame log-likelihood deficit: a logistic with its
// midpoint between what right and wrong transcripts score.
double Confidence(double deficit, double midpoint)
{
  constexpr double width = 0.25;
  return 1.0 / (1.0 + std::exp(-(deficit - midpoint) / width));
}
// Against the phone loop. Measured (nats per frame): right -1.2 to -1.8
// (espeak-ng sentences, praatio's bobby, MFA's michael), wrong -2.6 to -4.9
// (another sentence's text).
constexpr double LoopMidpoint = -2.3;
// The forced path's own score (each frame's relative to its best senone),
// about 0.9 lower than against the loop, which pays for its transitions.
// Measured (ArticulateSpeechBenchmark match, the sets the loop's midpoint
// came from: espeak-ng clean and as recorded, bobby, mary, michael and
// emur-ae): right -2.67 at worst, wrong -3.71 at best but for one ("mary
// rolled the barrel" read as "montreal forced aligner", -2.50, which the
// loop accepts too); the midpoint between.
constexpr double OwnMidpoint = -3.2;
// The recognizer sees 16 kHz through 40 mel filters up to 6.8 kHz: the
// medium sinc converter (97 dB) is enough, and the best one had cost as much
// as the alignment itself. The boundaries within 20 ms moved by two of 517
// (espeak-ng) and none of 269 (real recordings; BENCHMARKS.md).
constexpr ResamplingQuality RecognizerResampling = ResamplingQuality::Medium;

struct RawSegment
{
  std::string Phone; // upper case ARPAbet or SIL
  int StartFrame = 0;
  int EndFrame = 0; // inclusive
  long long AcousticScore = 0;
};

// A non-silence phone of one alignment pass, in seconds of the audio.
struct TimedPhone
{
  std::string Phone;
  double Start, End;
};

// The alignment passes over the audio (each shifted by a fraction of a
// frame), and the first pass's segments and acoustic score for the match.
struct AlignmentPasses
{
  std::vector<std::vector<TimedPhone>> Runs;
  std::vector<RawSegment> FirstRaw;
  std::vector<float> FirstCepstra; // pass 0's features, shared by the loop and the refinement
  long long ForcedScore = 0;
  int ForcedFrames = 0;
};
} // namespace

std::vector<WordPronunciation> Transcribe(const std::string& text, vtkPronunciationDictionary* dictionary)
{
  if (!dictionary)
  {
    throw std::runtime_error("no pronunciation dictionary");
  }
  std::vector<WordPronunciation> words;
  std::string unknown;
  for (const auto& w : vtkPronunciationDictionary::SplitWords(text))
  {
    WordPronunciation p;
    p.Word = w;
    p.Alternatives = dictionary->GetPronunciations(w, &p.Guessed);
    if (p.Alternatives.empty())
    {
      unknown += (unknown.empty() ? "'" : ", '") + w + "'";
      continue;
    }
    words.push_back(p);
  }
  if (!unknown.empty())
  {
    throw std::runtime_error("no pronunciation for " + unknown +
      " (not in the dictionary, and espeak-ng gave none)");
  }
  if (words.empty())
  {
    throw std::runtime_error("the transcript has no words: '" + text + "'");
  }
  return words;
}

struct PhoneAligner::Internals
{
  AlignmentOptions Options;
  cmd_ln_t* Config = nullptr;
  ps_decoder_t* Decoder = nullptr;
  cmd_ln_t* LoopConfig = nullptr;
  ps_decoder_t* LoopDecoder = nullptr;
  std::string DictionaryPath;
  double Shift = 0.01;
  double Window = 0.025625;
  double SampleRate = 16000.0;
  bool LoopTried = false;

  // The loop's decoder, made on first use; false where it cannot be.
  bool MakeLoop();

  ~Internals()
  {
    if (this->Decoder)
    {
      ps_free(this->Decoder);
    }
    if (this->LoopDecoder)
    {
      ps_free(this->LoopDecoder);
    }
    if (this->LoopConfig)
    {
      cmd_ln_free_r(this->LoopConfig);
    }
    if (this->Config)
    {
      cmd_ln_free_r(this->Config);
    }
    if (!this->DictionaryPath.empty())
    {
      std::remove(this->DictionaryPath.c_str());
    }
  }

  // The front end's features of padded 16 kHz samples (frames x
  // fe_get_output_size values): computed once per alignment and given to
  // both searches and the refinement.
  std::vector<float> FrontEnd(const std::vector<int16_t>& pcm)
  {
    fe_t* fe = ps_get_fe(this->Decoder);
    const int size = fe_get_output_size(fe);
    int32 frames = 0;
    const int16* samples = pcm.data();
    std::size_t remaining = pcm.size();
    if (fe_process_frames(fe, &samples, &remaining, nullptr, &frames, nullptr) < 0 || fe_start_utt(fe) < 0)
    {
      throw std::runtime_error("pocketsphinx: the front end refused the audio");
    }
    frames += 1; // fe_end_utt may give one more from the samples left over
    std::vector<float> cepstra(static_cast<std::size_t>(frames) * size);
    std::vector<mfcc_t*> rows = Rows(cepstra, size);
    int32 produced = frames;
    if (fe_process_frames(fe, &samples, &remaining, rows.data(), &produced, nullptr) < 0)
    {
      throw std::runtime_error("pocketsphinx: the front end failed on the audio");
    }
    int32 last = 0;
    fe_end_utt(fe, rows[static_cast<std::size_t>(std::min(produced, frames - 1))], &last);
    cepstra.resize(static_cast<std::size_t>(produced + last) * size);
    return cepstra;
  }

  static std::vector<mfcc_t*> Rows(std::vector<float>& cepstra, int size)
  {
    std::vector<mfcc_t*> rows(cepstra.size() / static_cast<std::size_t>(size));
    for (std::size_t f = 0; f < rows.size(); ++f)
    {
      rows[f] = cepstra.data() + f * static_cast<std::size_t>(size);
    }
    return rows;
  }

  // One decode of the front end's features: the grammar (alignment) or the loop.
  std::vector<RawSegment> Decode(std::vector<float> cepstra, bool loop)
  {
    ps_decoder_t* decoder = loop ? this->LoopDecoder : this->Decoder;
    if (!loop && ps_set_search(decoder, "align") < 0)
    {
      throw std::runtime_error("pocketsphinx: cannot select the alignment grammar");
    }
    // The decoder may normalize the rows in place: it gets a copy.
    std::vector<mfcc_t*> rows = Rows(cepstra, fe_get_output_size(ps_get_fe(this->Decoder)));
    if (ps_start_utt(decoder) < 0 ||
      ps_process_cep(decoder, rows.data(), static_cast<int>(rows.size()), FALSE, TRUE) < 0 || ps_end_utt(decoder) < 0)
    {
      throw std::runtime_error("pocketsphinx: decoding failed");
    }
    int32 score = 0;
    const char* hyp = ps_get_hyp(decoder, &score);
    std::vector<RawSegment> segments;
    if (!hyp || !*hyp)
    {
      return segments;
    }
    for (ps_seg_t* seg = ps_seg_iter(decoder); seg; seg = ps_seg_next(seg))
    {
      RawSegment s;
      const std::string word = ps_seg_word(seg);
      ps_seg_frames(seg, &s.StartFrame, &s.EndFrame);
      int32 ascr = 0, lscr = 0, lback = 0;
      ps_seg_prob(seg, &ascr, &lscr, &lback);
      s.AcousticScore = ascr;
      if (word == "(NULL)")
      {
        continue;
      }
      const std::string symbol =
        (word == "<sil>" || word == "<s>" || word == "</s>" || word[0] == '+' || word[0] == '[')
        ? std::string(SilenceName)
        : vtkPhonemeInventory::Normalize(word);
      s.Phone = symbol.empty() ? std::string(SilenceName) : symbol;
      segments.push_back(s);
    }
    return segments;
  }

  std::vector<int16_t> Padded(const std::vector<int16_t>& pcm, std::size_t before, std::size_t after)
  {
    std::vector<int16_t> out(before, 0);
    out.insert(out.end(), pcm.begin(), pcm.end());
    out.insert(out.end(), after, 0);
    return out;
  }

  // Options.Passes decodes with the grammar, pass p padded by p / passes of
  // a frame more, so that their boundaries can be averaged (the frame grid
  // shifted); the window delay corrected where asked.
  AlignmentPasses DecodePasses(const std::vector<int16_t>& pcm, int passes)
  {
    const double delay = this->Options.CorrectWindowDelay ? (this->Window - this->Shift) / 2 : 0.0;
    AlignmentPasses result;
    for (int p = 0; p < passes; ++p)
    {
      const double lead = this->Options.Padding + this->Shift * p / passes;
      const auto before = static_cast<std::size_t>(std::lround(lead * this->SampleRate));
      const auto after = static_cast<std::size_t>(std::lround(this->Options.Padding * this->SampleRate));
      const double offset = static_cast<double>(before) / this->SampleRate;
      std::vector<float> cepstra = this->FrontEnd(this->Padded(pcm, before, after));
      const auto raw = this->Decode(cepstra, false);
      if (raw.empty())
      {
        if (p == 0)
        {
          throw std::runtime_error("the audio does not fit the transcript (no path through the alignment grammar)");
        }
        continue;
      }
      std::vector<TimedPhone> run;
      for (const auto& r : raw)
      {
        if (p == 0)
        {
          result.ForcedScore += r.AcousticScore;
          result.ForcedFrames += r.EndFrame - r.StartFrame + 1;
        }
        if (r.Phone != SilenceName)
        {
          run.push_back({ r.Phone, r.StartFrame * this->Shift + delay - offset, (r.EndFrame + 1) * this->Shift + delay - offset });
        }
      }
      if (p == 0)
      {
        result.FirstRaw = raw;
        result.FirstCepstra = std::move(cepstra);
      }
      result.Runs.push_back(run);
    }
    return result;
  }

  // The match against the free phone loop over the same (first-pass) audio:
  // per phone, its forced-path acoustic score minus the loop's over its
  // frames (a goodness-of-pronunciation measure), per frame, as a
  // confidence; the whole utterance's into `alignment` (MatchScore,
  // MatchFactor, a warning).
  std::vector<double> ScoreMatchAgainstLoop(const AlignmentPasses& passes, Alignment& alignment)
  {
    std::vector<double> goodness;
    const auto loop = this->Decode(passes.FirstCepstra, true);
    long long loopScore = 0;
    for (const auto& r : loop)
    {
      loopScore += r.AcousticScore;
    }
    for (const auto& f : passes.FirstRaw)
    {
      if (f.Phone == SilenceName)
      {
        continue;
      }
      double share = 0.0;
      for (const auto& l : loop)
      {
        const int overlap = std::min(f.EndFrame, l.EndFrame) - std::max(f.StartFrame, l.StartFrame) + 1;
        if (overlap > 0)
        {
          share += static_cast<double>(l.AcousticScore) * overlap / (l.EndFrame - l.StartFrame + 1);
        }
      }
      goodness.push_back(Confidence(
        std::min(0.0, (f.AcousticScore - share) * ScoreToNatural / (f.EndFrame - f.StartFrame + 1)), LoopMidpoint));
    }
    SetMatch(alignment,
      std::min(0.0, static_cast<double>(passes.ForcedScore - loopScore) * ScoreToNatural / passes.ForcedFrames),
      LoopMidpoint);
    return goodness;
  }

  // The same from the forced path alone: pocketsphinx scores each frame's
  // senones relative to the frame's best, so the path's score per frame is
  // already its deficit against the best any phones could do there, bar
  // the loop's transitions (Alignment::ForcedScore, PhoneScores).
  static std::vector<double> ScoreMatchFromForcedPath(Alignment& alignment)
  {
    std::vector<double> goodness;
    for (double score : alignment.PhoneScores)
    {
      goodness.push_back(Confidence(std::min(0.0, score), OwnMidpoint));
    }
    SetMatch(alignment, std::min(0.0, alignment.ForcedScore), OwnMidpoint);
    return goodness;
  }

  static void SetMatch(Alignment& alignment, double score, double midpoint)
  {
    alignment.MatchScore = score;
    alignment.MatchFactor = Confidence(score, midpoint);
    if (alignment.MatchFactor < 0.5)
    {
      alignment.Warnings.push_back("the audio fits the transcript poorly (match " + std::to_string(alignment.MatchFactor) +
        "): is it the right transcript?");
    }
  }
};

PhoneAligner::PhoneAligner(const AlignmentOptions& options)
  : Impl(new Internals)
{
  Impl->Options = options;
  // A dictionary in which every phone is a word of its own.
  char path[] = "/tmp/articulate-phones-XXXXXX";
  const int fd = ::mkstemp(path);
  if (fd < 0)
  {
    throw std::runtime_error("cannot create a temporary phone dictionary");
  }
  ::close(fd);
  Impl->DictionaryPath = path;
  {
    std::ofstream dict(Impl->DictionaryPath);
    for (int i = 0; i < vtkPhonemeInventory::GetNumberOfPhonemes(); ++i)
    {
      const std::string p = vtkPhonemeInventory::GetPhoneme(i);
      dict << Lower(p) << " " << p << "\n";
    }
  }
  std::ifstream probe(options.Model + "/mdef");
  if (!probe)
  {
    throw std::runtime_error(options.Model + ": no pocketsphinx acoustic model there (install pocketsphinx-en-us)");
  }
  const std::string frameRate = std::to_string(options.FrameRate);
  Impl->Config = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", options.Model.c_str(), "-dict",
    Impl->DictionaryPath.c_str(), "-remove_silence", "no", "-beam", "1e-200", "-wbeam", "1e-200",
    "-pbeam", "1e-200", "-lpbeam", "1e-200", "-lponlybeam", "1e-200", "-maxhmmpf", "-1",
    "-maxwpf", "-1", "-logfn", "/dev/null", "-frate", frameRate.c_str(), nullptr);
  if (!Impl->Config)
  {
    throw std::runtime_error("pocketsphinx: bad configuration");
  }
  Impl->Decoder = ps_init(Impl->Config);
  if (!Impl->Decoder)
  {
    throw std::runtime_error(options.Model + ": pocketsphinx cannot load the acoustic model");
  }
  Impl->Shift = 1.0 / cmd_ln_int32_r(Impl->Config, "-frate");
  // -wlen is a float32: round away its binary noise (0.025625 -> 0.0256249998).
  Impl->Window = std::round(cmd_ln_float32_r(Impl->Config, "-wlen") * 1e7) / 1e7;
  Impl->SampleRate = cmd_ln_float32_r(Impl->Config, "-samprate");
}

bool PhoneAligner::Internals::MakeLoop()
{
  if (this->LoopDecoder || this->LoopTried)
  {
    return this->LoopDecoder != nullptr;
  }
  this->LoopTried = true; // made on first use: only Recognize and ConfidenceFromPhoneLoop need it
  // The free phone loop has its own decoder with pocketsphinx's default
  // beams: unpruned, a phone loop costs a hundred times more than the grammar;
  // pruned harder (beams 1e-20 or 1e-10, GMMs every other frame) it costs a
  // tenth of the alignment, but its scores no longer tell a wrong transcript
  // from a right one (BENCHMARKS.md).
  std::ifstream phoneModel(this->Options.PhoneModel);
  if (phoneModel)
  {
    const std::string frameRate = std::to_string(this->Options.FrameRate);
    this->LoopConfig = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", this->Options.Model.c_str(), "-dict",
      this->DictionaryPath.c_str(), "-allphone", this->Options.PhoneModel.c_str(), "-allphone_ci", "yes",
      "-remove_silence", "no", "-logfn", "/dev/null", "-frate", frameRate.c_str(), nullptr);
    this->LoopDecoder = this->LoopConfig ? ps_init(this->LoopConfig) : nullptr;
  }
  return this->LoopDecoder != nullptr;
}

PhoneAligner::~PhoneAligner() = default;

double PhoneAligner::GetFrameShift() const
{
  return Impl->Shift;
}

double PhoneAligner::GetWindowLength() const
{
  return Impl->Window;
}

int PhoneAligner::GetCepstrumSize() const
{
  return fe_get_output_size(ps_get_fe(Impl->Decoder));
}

std::vector<PhonemeSegment> PhoneAligner::Recognize(const AudioSignal& audio)
{
  if (!Impl->MakeLoop())
  {
    throw std::runtime_error(Impl->Options.PhoneModel + ": no phone language model for -allphone");
  }
  const auto pcm = ToInt16(Resample(audio, Impl->SampleRate, RecognizerResampling));
  const auto pad = static_cast<std::size_t>(Impl->Options.Padding * Impl->SampleRate);
  const auto raw = Impl->Decode(Impl->FrontEnd(Impl->Padded(pcm, pad, pad)), true);
  const double delay = Impl->Options.CorrectWindowDelay ? (Impl->Window - Impl->Shift) / 2 : 0.0;
  const double duration = audio.GetDuration();
  std::vector<PhonemeSegment> phones;
  for (const auto& r : raw)
  {
    PhonemeSegment s;
    s.Label = r.Phone;
    s.Start = std::min(duration, std::max(0.0, r.StartFrame * Impl->Shift + delay - Impl->Options.Padding));
    s.End = std::min(duration, std::max(0.0, (r.EndFrame + 1) * Impl->Shift + delay - Impl->Options.Padding));
    if (s.End <= s.Start)
    {
      continue;
    }
    if (!phones.empty() && phones.back().Label == SilenceName && s.Label == SilenceName)
    {
      phones.back().End = s.End;
      continue;
    }
    phones.push_back(s);
  }
  return phones;
}

namespace
{
// What cannot be aligned, with the reason: no words, empty, too low a
// sample rate, silence, or no frame 10 dB over the noise floor.
void CheckAlignable(const AudioSignal& audio, const std::vector<WordPronunciation>& words)
{
  if (words.empty())
  {
    throw std::runtime_error("nothing to align: no words");
  }
  if (audio.Samples.empty() || audio.SampleRate <= 0)
  {
    throw std::runtime_error("nothing to align: the audio is empty");
  }
  if (audio.SampleRate < 8000.0)
  {
    throw std::runtime_error("a sample rate of " + std::to_string(static_cast<int>(audio.SampleRate)) +
      " Hz is too low: the recognizer's features reach 6.8 kHz and need at least 8 kHz audio");
  }
  double energy = 0.0;
  for (float x : audio.Samples)
  {
    energy += static_cast<double>(x) * x;
  }
  if (std::sqrt(energy / audio.Samples.size()) < 1e-4)
  {
    throw std::runtime_error("the audio is silent (RMS below -80 dB): nothing to align");
  }
  // Stationary noise has no frame 10 dB over its floor; speech has many.
  double speechStart = 0.0, speechEnd = 0.0;
  if (!FindSpeechSpan(audio, {}, speechStart, speechEnd, 10.0))
  {
    throw std::runtime_error("no speech in the audio (silence or steady noise only): nothing to align");
  }
}

// The grammar: silence, each word a choice of its pronunciations, optional
// pauses between words, silence (JSGF); a warning for each guessed word.
std::string AlignmentGrammar(
  const std::vector<WordPronunciation>& words, bool optionalSilence, std::vector<std::string>& warnings)
{
  std::ostringstream grammar;
  grammar << "#JSGF V1.0;\ngrammar articulate;\npublic <utterance> = sil";
  for (std::size_t w = 0; w < words.size(); ++w)
  {
    grammar << (w > 0 && optionalSilence ? " [sil]" : "") << " <w" << w << ">";
  }
  grammar << " sil;\n";
  for (std::size_t w = 0; w < words.size(); ++w)
  {
    grammar << "<w" << w << "> = (";
    for (std::size_t a = 0; a < words[w].Alternatives.size(); ++a)
    {
      grammar << (a ? " |" : "");
      for (const auto& p : words[w].Alternatives[a])
      {
        grammar << " " << Lower(p);
      }
    }
    grammar << " );\n";
    if (words[w].Guessed)
    {
      warnings.push_back("'" + words[w].Word + "' is not in the dictionary: pronounced by espeak-ng's rules");
    }
  }
  return grammar.str();
}

// The words' segments: the forced path's phones (`path`, without silences)
// matched to the words' pronunciations in order, each word from its first
// phone's start to its last one's end in `phones` (the final segments), its
// confidence the least of its phones'. Empty where no choice of
// pronunciations spells the path.
std::vector<PhonemeSegment> WordSegments(const std::vector<WordPronunciation>& words,
  const std::vector<std::string>& path, const std::vector<PhonemeSegment>& phones)
{
  std::vector<std::size_t> chosen(words.size());
  std::function<bool(std::size_t, std::size_t)> match = [&](std::size_t w, std::size_t at) {
    if (w == words.size())
    {
      return at == path.size();
    }
    for (std::size_t a = 0; a < words[w].Alternatives.size(); ++a)
    {
      const auto& alt = words[w].Alternatives[a];
      bool fits = at + alt.size() <= path.size();
      for (std::size_t k = 0; fits && k < alt.size(); ++k)
      {
        fits = path[at + k] == alt[k];
      }
      if (fits && match(w + 1, at + alt.size()))
      {
        chosen[w] = a;
        return true;
      }
    }
    return false;
  };
  std::vector<PhonemeSegment> result;
  if (!match(0, 0))
  {
    return result;
  }
  std::vector<const PhonemeSegment*> spoken;
  for (const auto& s : phones)
  {
    if (s.Label != SilenceName)
    {
      spoken.push_back(&s);
    }
  }
  std::size_t at = 0;
  for (std::size_t w = 0; w < words.size(); ++w)
  {
    const std::size_t n = words[w].Alternatives[chosen[w]].size();
    if (at + n > spoken.size())
    {
      break;
    }
    PhonemeSegment word;
    word.Label = words[w].Word;
    word.Start = spoken[at]->Start;
    word.End = spoken[at + n - 1]->End;
    double confidence = 1.0;
    for (std::size_t k = 0; k < n; ++k)
    {
      confidence = std::min(confidence, spoken[at + k]->Confidence);
    }
    word.Confidence = confidence;
    result.push_back(word);
    at += n;
  }
  return result;
}

// The passes that chose the first pass's pronunciations: only those can be
// averaged with it.
std::vector<std::vector<TimedPhone>> SamePronunciationRuns(const std::vector<std::vector<TimedPhone>>& runs)
{
  std::vector<std::vector<TimedPhone>> usable;
  for (const auto& run : runs)
  {
    bool same = run.size() == runs.front().size();
    for (std::size_t i = 0; same && i < run.size(); ++i)
    {
      same = run[i].Phone == runs.front()[i].Phone;
    }
    if (same)
    {
      usable.push_back(run);
    }
  }
  return usable;
}

// The phones with the passes' boundaries averaged and clamped to the audio,
// pauses between them; each phone's confidence is the share of the `passes`
// agreeing on both its boundaries within a frame times its `goodness` (a
// confidence; the utterance's match where there is none). Zero-length segments a clamp may
// make are dropped.
std::vector<PhonemeSegment> AveragedPhones(const std::vector<std::vector<TimedPhone>>& usable, int passes,
  const std::vector<double>& goodness, double matchFactor, double duration, double frameShift)
{
  const auto& first = usable.front();
  std::vector<PhonemeSegment> phones;
  auto add = [&phones](const std::string& label, double from, double to, double confidence) {
    PhonemeSegment segment;
    segment.Start = from;
    segment.End = to;
    segment.Label = label;
    segment.Confidence = confidence;
    if (to > from)
    {
      phones.push_back(segment);
    }
  };
  double cursor = 0.0;
  for (std::size_t i = 0; i < first.size(); ++i)
  {
    double start = 0.0, end = 0.0;
    for (const auto& run : usable)
    {
      start += run[i].Start;
      end += run[i].End;
    }
    start = std::min(duration, std::max(cursor, start / usable.size()));
    end = std::min(duration, std::max(start, end / usable.size()));
    const double tolerance = frameShift + 1e-9;
    int agreeing = 0;
    for (const auto& run : usable)
    {
      agreeing += std::abs(run[i].Start - start) <= tolerance && std::abs(run[i].End - end) <= tolerance;
    }
    if (start > cursor + 1e-9)
    {
      add(SilenceName, cursor, start, matchFactor);
    }
    add(first[i].Phone, start, end,
      agreeing / static_cast<double>(passes) * (i < goodness.size() ? goodness[i] : matchFactor));
    cursor = end;
  }
  if (cursor < duration)
  {
    add(SilenceName, cursor, duration, matchFactor);
  }
  return phones;
}
} // namespace

Alignment PhoneAligner::Align(const AudioSignal& audio, const std::vector<WordPronunciation>& words)
{
  CheckAlignable(audio, words);
  const auto& o = Impl->Options;
  Alignment result;
  const std::string grammar = AlignmentGrammar(words, o.OptionalSilence, result.Warnings);
  if (ps_set_jsgf_string(Impl->Decoder, "align", grammar.c_str()) < 0)
  {
    throw std::runtime_error("pocketsphinx: the alignment grammar was refused");
  }
  const auto resampled = Resample(audio, Impl->SampleRate, RecognizerResampling);
  const auto pcm = ToInt16(resampled);
  const int passes = std::max(1, o.Passes);
  AlignmentPasses decoded = Impl->DecodePasses(pcm, passes);
  const std::vector<std::vector<TimedPhone>> usable = SamePronunciationRuns(decoded.Runs);
  result.UsablePasses = static_cast<int>(usable.size());
  if (result.UsablePasses < passes)
  {
    result.Warnings.push_back(std::to_string(passes - result.UsablePasses) + " of " + std::to_string(passes) +
      " alignment passes chose other pronunciations and were left out");
  }
  if (decoded.ForcedFrames > 0)
  {
    result.ForcedScore = static_cast<double>(decoded.ForcedScore) * ScoreToNatural / decoded.ForcedFrames;
  }
  for (const auto& f : decoded.FirstRaw)
  {
    if (f.Phone != SilenceName)
    {
      result.PhoneScores.push_back(f.AcousticScore * ScoreToNatural / (f.EndFrame - f.StartFrame + 1));
    }
  }
  std::vector<double> goodness;
  if (o.ScoreMatch && decoded.ForcedFrames > 0)
  {
    if (!o.ConfidenceFromPhoneLoop)
    {
      goodness = Internals::ScoreMatchFromForcedPath(result);
    }
    else if (Impl->MakeLoop())
    {
      goodness = Impl->ScoreMatchAgainstLoop(decoded, result);
    }
  }
  result.Phones = AveragedPhones(usable, passes, goodness, result.MatchFactor, audio.GetDuration(), Impl->Shift);
  result.Cepstra = std::move(decoded.FirstCepstra);
  if (o.RefineBoundaries)
  {
    // Frame f of the padded audio is centred at f * shift + wlen / 2 less the padding.
    const double padding = std::lround(o.Padding * Impl->SampleRate) / Impl->SampleRate;
    const double firstCentre = Impl->Window / 2 - padding;
    const int size = this->GetCepstrumSize();
    const int frames = static_cast<int>(result.Cepstra.size() / static_cast<std::size_t>(size));
    const std::vector<float> periodicity = o.Refinement.VoicingKinds.empty()
      ? std::vector<float>()
      : Periodicity(resampled, firstCentre, Impl->Shift, frames, o.Refinement.VoicingWindow);
    RefineBoundaries(result.Phones, result.Cepstra, size, firstCentre, Impl->Shift, o.Refinement, periodicity);
  }

  // Words: the phone sequence matched to the words' pronunciations in order.
  std::vector<std::string> firstPhones;
  for (const auto& t : usable.front())
  {
    firstPhones.push_back(t.Phone);
  }
  result.Words = WordSegments(words, firstPhones, result.Phones);
  return result;
}
} // namespace articulate
