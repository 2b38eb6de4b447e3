// Benchmarks of the Analysis module (thesis 6.3, chapter 10).
//
//   ArticulateAnalysisBenchmark points|trajectories N FILE.csv
//       N points in 8-D on a smooth 3-D manifold with a little noise (the lip
//       trajectories' dimension after denoising), drawn uniformly or along
//       smooth trajectories sampled at 40 Hz, for us and the peer.
//   ArticulateAnalysisBenchmark lle FILE.csv OUT.csv K D [dense|shift-invert|auto]
//       our LLE of the file, timed (one core: run under taskset with
//       VTK_SMP_MAX_THREADS=1), with the peak memory.
//   ArticulateAnalysisBenchmark synthesis DIR [STEP]
//       leave-one-sentence-out on the corpus `truth` wrote (Synthesis): the
//       three methods, each concatenation cost, the corpus halved three times
//       (thesis 13.4; Fig. 13.1 as DIR/figure-13-1-COST-N.png: needs an X
//       server), and the lip-reading test (13.3) on the five sentences
//       `truth` recorded apart from the corpus.
//   ArticulateAnalysisBenchmark synthesis-registered CORPUS [STEP]
//       the same leave-one-sentence-out on a corpus simulated, decoded,
//       preprocessed, registered, labelled, modelled and analysed by the
//       command line (`articulate analyze` done), against three references:
//       the recordings projected into the model (the synthesis alone), the
//       registered recordings (and the model's error) and the simulator's
//       truth (and the registration's); both concatenation costs.
//   ArticulateAnalysisBenchmark codes VISEMES.tsv
//       the same comparison with the targets for any analysis of a simulated corpus.
//   ArticulateAnalysisBenchmark truth DIR [SENTENCES]
//       the virtual actor speaks the thesis corpus (116 sentences: short,
//       long-a, long-b) without scanner or registration: its meshes are in
//       exact correspondence, the phonemes exactly timed. The weighted PCA of
//       the mouth, the coefficient table and vtkCorpusAnalysis follow, as on a
//       recorded corpus; the codes are compared with the articulation targets
//       the simulator spoke them with (Data/articulation_targets.tsv). The
//       lip-reading test's five sentences go to DIR/perception, in the model.
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCorpusLayout.h"
#include "CoarticulationModel.h"
#include "EspeakSpeech.h"
#include "MorphableModel.h"
#include "ParametricHead.h"
#include "SynthesisEvaluation.h"
#include "TriphoneDatabase.h"
#include "TriphoneSynthesis.h"
#include "VisemeSubstitution.h"
#include "vtkCoefficientTableReader.h"
#include "vtkCoefficientCurvesView.h"
#include "vtkCoefficientTableWriter.h"
#include "vtkCorpusAnalysis.h"
#include "vtkCorpusSentences.h"
#include "vtkDelimitedTableReader.h"
#include "vtkDelimitedTableWriter.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkLLEEmbedding.h"
#include "vtkMorphableModelReader.h"
#include "vtkMorphableModelWriter.h"
#include "vtkNew.h"
#include "vtkParametricHeadSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRegistrationAccuracy.h"
#include "vtkStringArray.h"
#include "vtkSynthesisEvaluation.h"
#include "vtkTable.h"
#include "vtkTriphoneSynthesizer.h"
#include "vtkVariant.h"
#include "WeightedPCA.h"

#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace
{
double PeakMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

// With `trajectories`, the latent point moves smoothly (sums of 4 sinusoids
// of 0.5-3 Hz per coordinate, 150 frames at 40 Hz a "sentence"), as recorded
// frames do; otherwise it is drawn uniformly in the cube.
int WritePoints(long n, const std::string& file, bool trajectories)
{
  std::mt19937 random(2008);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.01);
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(8, 3);
  Eigen::MatrixXd B = 2.0 * Eigen::MatrixXd::Random(8, 3);
  const int sentenceFrames = 150;
  Eigen::MatrixXd frequency(3, 4), phase(3, 4);
  vtkNew<vtkTable> table;
  std::vector<vtkSmartPointer<vtkDoubleArray>> columns;
  for (int c = 0; c < 8; ++c)
  {
    columns.push_back(vtkSmartPointer<vtkDoubleArray>::New());
    columns.back()->SetName(("x" + std::to_string(c + 1)).c_str());
    columns.back()->SetNumberOfValues(n);
    table->AddColumn(columns.back());
  }
  for (long i = 0; i < n; ++i)
  {
    if (i % sentenceFrames == 0)
    {
      for (int c = 0; c < 3; ++c)
      {
        for (int h = 0; h < 4; ++h)
        {
          frequency(c, h) = 0.5 + 2.5 * uniform(random);
          phase(c, h) = 2.0 * M_PI * uniform(random);
        }
      }
    }
    Eigen::Vector3d u(uniform(random), uniform(random), uniform(random));
    if (trajectories)
    {
      const double t = static_cast<double>(i % sentenceFrames) / 40.0;
      for (int c = 0; c < 3; ++c)
      {
        u(c) = 0.5;
        for (int h = 0; h < 4; ++h)
        {
          u(c) += 0.12 * std::sin(2.0 * M_PI * frequency(c, h) * t + phase(c, h));
        }
      }
    }
    for (int c = 0; c < 8; ++c)
    {
      columns[static_cast<std::size_t>(c)]->SetValue(i, A.row(c).dot(u) + 0.3 * std::sin(B.row(c).dot(u)) + noise(random));
    }
  }
  vtkNew<vtkDelimitedTableWriter> writer;
  writer->SetInputData(table);
  writer->SetFileName(file.c_str());
  if (!writer->Write())
  {
    std::cerr << writer->GetErrorMessage() << "\n";
    return 1;
  }
  std::cout << (trajectories ? "trajectories: " : "points: ") << n << " in 8-D to " << file << "\n";
  return 0;
}

int RunLLE(const std::string& in, const std::string& out, int k, int d, const std::string& solver)
{
  vtkNew<vtkDelimitedTableReader> reader;
  reader->SetFileName(in.c_str());
  reader->NumericOnlyOn();
  reader->Update();
  vtkNew<vtkTable> points;
  points->ShallowCopy(reader->GetOutput());
  vtkNew<vtkLLEEmbedding> lle;
  lle->SetInputData(points);
  lle->SetNumberOfNeighbors(k);
  lle->SetNumberOfDimensions(d);
  lle->AppendInputOff();
  lle->SetEigenSolver(solver == "dense" ? vtkLLEEmbedding::DENSE
      : solver == "shift-invert"      ? vtkLLEEmbedding::SHIFT_INVERT
                                      : vtkLLEEmbedding::AUTOMATIC);
  const auto start = std::chrono::steady_clock::now();
  lle->Update();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (*lle->GetErrorMessage())
  {
    std::cerr << lle->GetErrorMessage() << "\n";
    return 1;
  }
  vtkNew<vtkDelimitedTableWriter> writer;
  writer->SetInputConnection(lle->GetOutputPort());
  writer->SetFileName(out.c_str());
  writer->Write();
  std::cout << "{\"name\": \"ours/" << lle->GetUsedSolver() << "/" << points->GetNumberOfRows() << "\", \"seconds\": " << seconds
            << ", \"peak_mb\": " << PeakMegabytes() << ", \"components\": " << lle->GetNeighborGraphComponents() << "}\n";
  return 0;
}

// ---------------------------------------------------------------- truth corpus
struct Frame
{
  std::string Sequence;
  int Index = 0;
  double Time = 0.0;
  std::string Phoneme;
  int IsViseme = 0;
};

// Phonemes of near-identical targets (the simulator's, Data/articulation_targets.tsv)
// should get codes within 1; different targets, codes 2 or more apart.
int ComparePairs(vtkTable* visemes)
{
  using namespace articulate;
  // Phonemes of near-identical targets: their codes should be within 1.
  std::map<std::string, std::string> codeOf;
  std::map<std::string, int> samplesOf;
  for (vtkIdType r = 0; r < visemes->GetNumberOfRows(); ++r)
  {
    codeOf[visemes->GetValueByName(r, names::Phoneme).ToString()] = visemes->GetValueByName(r, names::Code).ToString();
    samplesOf[visemes->GetValueByName(r, names::Phoneme).ToString()] = visemes->GetValueByName(r, "Samples").ToInt();
  }
  const double nearTargets = 0.45; // P-B-M differ by 0.40 in lip_press (Data/articulation_targets.tsv)
  int pairs = 0, close = 0, farPairs = 0, apart = 0;
  std::vector<std::string> phonemes;
  for (const auto& entry : codeOf)
  {
    if (entry.first != NeutralClusterName && entry.first != SilenceName)
    {
      phonemes.push_back(entry.first);
    }
  }
  for (std::size_t i = 0; i < phonemes.size(); ++i)
  {
    for (std::size_t j = i + 1; j < phonemes.size(); ++j)
    {
      const Articulation& a = GetArticulationTarget(phonemes[i]).Target;
      const Articulation& b = GetArticulationTarget(phonemes[j]).Target;
      double distance = 0.0;
      for (int p = 0; p < NumberOfArticulatoryParameters; ++p)
      {
        distance += (a[static_cast<std::size_t>(p)] - b[static_cast<std::size_t>(p)]) *
          (a[static_cast<std::size_t>(p)] - b[static_cast<std::size_t>(p)]);
      }
      const std::string& ca = codeOf[phonemes[i]];
      const std::string& cb = codeOf[phonemes[j]];
      int digits = 0;
      for (std::size_t c = 0; c < ca.size() && c < cb.size(); ++c)
      {
        digits += std::abs(ca[c] - cb[c]);
      }
      if (std::sqrt(distance) > nearTargets)
      {
        // Different targets should get different codes (else "all zeros" would pass).
        ++farPairs;
        apart += digits >= 2;
        continue;
      }
      ++pairs;
      close += digits <= 1;
      std::cout << "  near targets " << phonemes[i] << " (" << samplesOf[phonemes[i]] << ") " << ca << "  " << phonemes[j]
                << " (" << samplesOf[phonemes[j]] << ") " << cb << "  distance " << digits << (digits <= 1 ? "" : "  far")
                << "\n";
    }
  }
  std::cout << "pairs of near-identical targets (distance <= " << nearTargets << ") with codes within 1: " << close << " of "
            << pairs << " (" << (pairs ? 100.0 * close / pairs : 0.0) << " %; goal >= 80 %)\n";
  std::cout << "pairs of different targets (distance > " << nearTargets << ") with codes 2 or more apart: " << apart << " of "
            << farPairs << " (" << (farPairs ? 100.0 * apart / farPairs : 0.0) << " %)\n";
  return 0;
}

// Removes a folder this benchmark wrote before (it holds the toolkit's
// output marker), so that it can be written anew; a folder of anyone else's
// is refused, never removed.
void ReplaceOwnFolder(const std::string& folder)
{
  if (articulate::IsOutputFolder(folder))
  {
    articulate::RemoveDirectory(folder);
  }
  else if (struct stat info; ::stat(folder.c_str(), &info) == 0)
  {
    throw std::runtime_error(folder + ": not a folder this benchmark wrote; move it away first");
  }
}

// Where `truth` puts the lip-reading test's recordings.
std::string PerceptionFolder(const std::string& dir)
{
  return dir + "/perception";
}

// A trajectory (samples x K, with times) as a coefficient table (Time, a1...).
vtkSmartPointer<vtkTable> TrajectoryTable(const Eigen::MatrixXd& trajectory, const Eigen::VectorXd& times)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> time;
  time->SetName(articulate::names::Time);
  for (Eigen::Index s = 0; s < times.size(); ++s)
  {
    time->InsertNextValue(times(s));
  }
  table->AddColumn(time);
  for (Eigen::Index k = 0; k < trajectory.cols(); ++k)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName((articulate::names::CoefficientPrefix + std::to_string(k + 1)).c_str());
    for (Eigen::Index s = 0; s < trajectory.rows(); ++s)
    {
      a->InsertNextValue(trajectory(s, k));
    }
    table->AddColumn(a);
  }
  return table;
}

// Thesis Fig. 13.1: the first coefficient of the traced sentence, the three
// methods against the recording, as a PNG.
void WriteFigure(const articulate::synthesis::EvaluationResult& result, const std::string& file)
{
  using namespace articulate;
  vtkNew<vtkCoefficientCurvesView> view;
  const auto recorded = TrajectoryTable(result.RecordedTrace, result.RecordedTimes);
  view->AddTrajectory(recorded, "", "recording");
  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (int m = 0; m < synthesis::NumberOfMethods; ++m)
  {
    tables.push_back(TrajectoryTable(result.Traces[static_cast<std::size_t>(m)], result.TraceTimes[static_cast<std::size_t>(m)]));
    view->AddTrajectory(tables.back(), "", synthesis::MethodName(m));
  }
  if (!view->Screenshot(file.c_str()))
  {
    std::cerr << "  (no figure: " << view->GetErrorMessage() << ")\n";
    return;
  }
  std::cout << "  figure: " << file << "\n";
}

// The lip-reading test (thesis 13.3) on the recordings `truth` made of its
// five sentences: each synthesized from its text (espeak-ng's phonemes and
// timing, 0.5 s of silence around as recorded) from the whole corpus.
void RunLipReading(const std::string& dir, const std::vector<articulate::synthesis::FrameRow>& rows,
  const std::map<std::string, std::vector<int>>& codes, const articulate::WeightedPCABasis& basis,
  const std::vector<Eigen::Index>& lips, articulate::synthesis::ConcatenationCost concatenation, const char* costName)
{
  using namespace articulate;
  vtkNew<vtkCoefficientTableReader> table;
  table->SetFileName(layout::Coefficients(PerceptionFolder(dir)).c_str());
  QuietMessages(table);
  table->Update();
  if (*table->GetErrorMessage())
  {
    std::cout << "lip-reading test: no recordings (run `truth " << dir << "` again)\n";
    return;
  }
  const std::vector<synthesis::FrameRow> recordedRows = synthesis::FrameRowsOf(table->GetOutput());
  const double still = 0.5;
  std::vector<std::vector<synthesis::TargetSegment>> targets;
  std::vector<Eigen::MatrixXd> recorded;
  for (int i = 0; i < vtkCorpusSentences::GetNumberOfSentences("perception"); ++i)
  {
    const SpokenText spoken = SpeakText(vtkCorpusSentences::GetSentence("perception", i));
    std::vector<synthesis::TargetSegment> sentence{ { 0.0, still, SilenceName } };
    for (const PhonemeSegment& p : spoken.Phonemes)
    {
      sentence.push_back({ p.Start + still, p.End + still, p.Label });
    }
    sentence.push_back({ sentence.back().End, sentence.back().End + still, SilenceName });
    targets.push_back(sentence);
    const std::string id = vtkCorpusSentences::GetSentenceId("perception", i);
    std::vector<Eigen::VectorXd> own;
    for (const auto& row : recordedRows)
    {
      if (row.Sequence == id)
      {
        own.push_back(row.Coefficients);
      }
    }
    Eigen::MatrixXd trajectory(static_cast<Eigen::Index>(own.size()), rows.front().Coefficients.size());
    for (std::size_t f = 0; f < own.size(); ++f)
    {
      trajectory.row(static_cast<Eigen::Index>(f)) = own[f].transpose();
    }
    recorded.push_back(trajectory);
  }
  const auto results =
    synthesis::LipReadingTest(rows, codes, basis, lips, rates::ScanFrameRate, targets, recorded, concatenation);
  std::cout << "lip-reading test (13.3), concatenation " << costName << ": " << targets.size()
            << " sentences synthesized from their text, matched to their recordings by DTW on the lip vertices "
               "(goal 5/5 for triphone; chance 1 of 5)\n";
  for (int m = 0; m < synthesis::NumberOfMethods; ++m)
  {
    const auto& r = results[static_cast<std::size_t>(m)];
    std::cout << "  " << synthesis::MethodName(m) << ": one to one " << r.AssignmentCorrect << "/" << targets.size()
              << ", nearest " << r.NearestCorrect << "/" << targets.size() << "; DTW own sentence / nearest other:";
    for (Eigen::Index i = 0; i < r.Distances.rows(); ++i)
    {
      double other = std::numeric_limits<double>::infinity();
      for (Eigen::Index j = 0; j < r.Distances.cols(); ++j)
      {
        other = j == i ? other : std::min(other, r.Distances(i, j));
      }
      std::cout << " " << r.Distances(i, i) / other;
    }
    std::cout << "\n";
  }
}

// Leave-one-sentence-out on the corpus `truth` wrote: every `step`-th
// sentence synthesized from the others with its own (frame) timing, by the
// three methods, against its recording at the actor's lip vertices.
int RunLeaveOneOut(const std::string& dir, int step)
{
  using namespace articulate;
  vtkNew<vtkCoefficientTableReader> table;
  table->SetFileName(layout::Coefficients(layout::ModelFolder(dir)).c_str());
  table->Update();
  vtkNew<vtkMorphableModelReader> modelReader;
  modelReader->SetFileName(layout::ModelMesh(layout::ModelFolder(dir)).c_str());
  modelReader->Update();
  vtkNew<vtkDelimitedTableReader> visemes;
  visemes->SetFileName(layout::VisemeTable(layout::AnalysisFolder(dir)).c_str());
  visemes->AddTextColumn(names::Code);
  visemes->AddTextColumn(names::Phoneme);
  visemes->Update();
  if (*table->GetErrorMessage() || *modelReader->GetErrorMessage() || *visemes->GetErrorMessage())
  {
    std::cerr << "run `truth " << dir << "` first\n";
    return 1;
  }
  const WeightedPCABasis basis = PolyDataToBasis(modelReader->GetOutput());
  // The actor's lip vertices (its Region codes), on the same grid as the model.
  vtkNew<vtkParametricHeadSource> head;
  head->SetPhiStep(4.0);
  head->SetHeightStep(4.0);
  head->Update();
  vtkDataArray* region = head->GetOutput()->GetPointData()->GetArray("Region");
  std::vector<Eigen::Index> lips;
  for (vtkIdType v = 0; v < head->GetOutput()->GetNumberOfPoints(); ++v)
  {
    const int code = static_cast<int>(region->GetTuple1(v));
    if (code == RegionUpperLip || code == RegionLowerLip)
    {
      lips.push_back(v);
    }
  }
  const std::vector<synthesis::FrameRow> rows = synthesis::FrameRowsOf(table->GetOutput());
  const Eigen::Index K = table->GetNumberOfCoefficients();
  const std::map<std::string, std::vector<int>> codes = synthesis::CodesOf(visemes->GetOutput());
  const synthesis::EvaluationResult result =
    synthesis::LeaveOneOut(rows, codes, basis, lips, rates::ScanFrameRate, synthesis::EvaluationOptions{ step });
  std::vector<std::string> sequences;
  for (const auto& row : rows)
  {
    if (sequences.empty() || sequences.back() != row.Sequence)
    {
      sequences.push_back(row.Sequence);
    }
  }
  std::cout << "leave-one-sentence-out: " << result.HeldOut << " sentences held out (every " << step << "th of "
            << sequences.size() << "), " << result.Frames << " frames, " << lips.size()
            << " lip vertices; the codes from the whole corpus\n";
  for (int m = 0; m < synthesis::NumberOfMethods; ++m)
  {
    std::cout << "  " << synthesis::MethodName(m) << ": LVE " << result.LVE[m] << " mm, mean lip vertex error "
              << result.MeanVertexError[m] << " mm, " << 1000.0 * result.Seconds[m] / std::max(1, result.HeldOut)
              << " ms a sentence\n";
  }
  const double lve[3] = { result.LVE[0], result.LVE[1], result.LVE[2] };
  // Speed: a 10-second utterance (sentences one after the other), the whole
  // corpus as database, on one core.
  {
    std::vector<synthesis::TargetSegment> utterance;
    double offset = 0.0;
    for (std::size_t s = 0; s < sequences.size() && offset < 10.0; ++s)
    {
      double last = 0.0;
      for (const auto& row : rows)
      {
        if (row.Sequence == sequences[s] && row.IsViseme)
        {
          if (!utterance.empty() && utterance.back().End < offset + row.Time)
          {
            utterance.back().End = offset + row.Time;
          }
          utterance.push_back({ offset + row.Time, offset + row.Time, row.Phoneme });
        }
        if (row.Sequence == sequences[s])
        {
          last = row.Time;
        }
      }
      utterance.back().End = offset + last;
      offset += last + 0.025;
    }
    const auto database = synthesis::BuildTriphones(rows);
    synthesis::SynthesisOptions options;
    const auto start = std::chrono::steady_clock::now();
    const auto timed = synthesis::Synthesize(database, codes, utterance, K, options);
    const double ms = 1000.0 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "  speed: " << utterance.size() << " triphones, " << offset << " s of speech at 100 Hz from " << database.size()
              << " triphones in " << ms << " ms (goal <= 50 ms for 10 s), " << timed.Trajectory.rows() << " samples\n";
  }
  std::cout << "  triphone / average LVE " << lve[0] / lve[2] << " (goal <= 0.7), triphone / pca " << lve[0] / lve[1]
            << " (goal <= 1)\n";

  // The concatenation costs (Eqs 11.4, 11.5, 16.1, 16.2) of both triphone methods.
  for (const auto& cost : { std::make_pair(synthesis::ConcatenationCost::Distance, "distance (Eq. 11.4)"),
         std::make_pair(synthesis::ConcatenationCost::Continuity, "continuity (Eq. 16.1)"),
         std::make_pair(synthesis::ConcatenationCost::SignedContinuity, "signed continuity (Eq. 16.2)") })
  {
    synthesis::EvaluationOptions options{ step };
    options.Concatenation = cost.first;
    const synthesis::EvaluationResult r = synthesis::LeaveOneOut(rows, codes, basis, lips, rates::ScanFrameRate, options);
    std::cout << "  concatenation " << cost.second << ": LVE triphone " << r.LVE[0] << " mm, pca " << r.LVE[1]
              << " mm (tangent, Eq. 11.5: " << lve[0] << ", " << lve[1] << ")\n";
  }

  // The corpus halved three times (13.4, Fig. 13.1): the codes and the PCA
  // rule's distances from the whole corpus; the first held-out sentence traced.
  for (const auto& cost : { std::make_pair(synthesis::ConcatenationCost::Tangent, "tangent"),
         std::make_pair(synthesis::ConcatenationCost::Distance, "distance") })
  {
    std::cout << "corpus halved (13.4; goal: triphone <= pca at 1/8), concatenation " << cost.second << ":\n";
    for (int divisor = 1; divisor <= 8; divisor *= 2)
    {
      synthesis::EvaluationOptions options{ step };
      options.CorpusDivisor = divisor;
      options.Concatenation = cost.first;
      options.TracedSequence = sequences.front();
      const synthesis::EvaluationResult r = synthesis::LeaveOneOut(rows, codes, basis, lips, rates::ScanFrameRate, options);
      std::cout << "  1/" << divisor << ": LVE triphone " << r.LVE[0] << ", pca " << r.LVE[1] << ", average " << r.LVE[2]
                << " mm; triphone / pca " << r.LVE[0] / r.LVE[1] << ", / average " << r.LVE[0] / r.LVE[2] << "\n";
      WriteFigure(r, dir + "/figure-13-1-" + cost.second + "-" + std::to_string(divisor) + ".png");
    }
  }

  RunLipReading(dir, rows, codes, basis, lips, synthesis::ConcatenationCost::Tangent, "tangent");
  RunLipReading(dir, rows, codes, basis, lips, synthesis::ConcatenationCost::Distance, "distance");
  return 0;
}

// The actor speaks `texts` as the simulator does (a rate, a strength and a
// little jitter per sentence drawn from `random`, 0.5 s of silence around),
// without scanner: one exactly corresponding mesh of the parametric head a
// 40 Hz frame, appended to `frames` and `shapes`; `reference` is the first.
void SpeakSentences(const std::vector<std::string>& texts, const std::vector<std::string>& ids, std::mt19937& random,
  std::vector<Frame>& frames, std::vector<Eigen::VectorXd>& shapes, vtkSmartPointer<vtkPolyData>& reference)
{
  using namespace articulate;
  const double still = 0.5; // silence before and after each sentence, s
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (std::size_t s = 0; s < texts.size(); ++s)
  {
    // As the simulator speaks: a rate, a strength and a little jitter per sentence.
    SpeechVoice voice;
    voice.WordsPerMinute = static_cast<int>(150 + 40 * uniform(random));
    UtteranceStyle style;
    style.Strength = 0.85 + 0.3 * uniform(random);
    style.Jitter = 0.03;
    style.Seed = static_cast<unsigned>(random());
    const SpokenText spoken = SpeakText(texts[s], voice);
    std::vector<PhonemeSegment> segments{ { 0.0, still, SilenceName } };
    for (const PhonemeSegment& p : spoken.Phonemes)
    {
      segments.push_back({ p.Start + still, p.End + still, p.Label });
    }
    const double end = segments.back().End + still;
    segments.push_back({ segments.back().End, end, SilenceName });
    const CoarticulationModel model(segments, style);
    std::size_t segment = 0;
    std::size_t lastSegment = static_cast<std::size_t>(-1);
    for (int f = 0; (f + 0.5) / rates::ScanFrameRate < end; ++f)
    {
      const double t = (f + 0.5) / rates::ScanFrameRate;
      while (segment + 1 < segments.size() && t >= segments[segment].End)
      {
        ++segment;
      }
      const Articulation a = model.Evaluate(t);
      vtkNew<vtkParametricHeadSource> head;
      head->SetPhiStep(4.0);
      head->SetHeightStep(4.0);
      head->SetArticulation(a.data());
      head->Update();
      vtkPolyData* mesh = head->GetOutput();
      if (!reference)
      {
        reference = vtkSmartPointer<vtkPolyData>::New();
        reference->DeepCopy(mesh);
      }
      shapes.push_back(ShapeVectorOf(mesh));
      Frame frame;
      frame.Sequence = ids[s];
      frame.Index = f;
      frame.Time = t;
      frame.Phoneme = segments[segment].Label;
      frame.IsViseme = segment != lastSegment;
      lastSegment = segment;
      frames.push_back(frame);
    }
  }
}

// The coefficient table of `frames` (their shapes the columns of `columns`)
// in `basis`, as the model stage writes it.
bool WriteCoefficients(const std::vector<Frame>& frames, const Eigen::MatrixXd& columns,
  const articulate::WeightedPCABasis& basis, const std::string& file)
{
  using namespace articulate;
  vtkNew<vtkTable> table;
  auto text = [&](const char* name) {
    vtkNew<vtkStringArray> a;
    a->SetName(name);
    table->AddColumn(a);
    return a.GetPointer();
  };
  auto integer = [&](const char* name) {
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    table->AddColumn(a);
    return a.GetPointer();
  };
  auto real = [&](const std::string& name) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    table->AddColumn(a);
    return a.GetPointer();
  };
  auto* sequence = text(names::Sequence);
  auto* frameColumn = integer(names::Frame);
  auto* time = real(names::Time);
  auto* phoneme = text(names::Phoneme);
  auto* isViseme = integer(names::IsViseme);
  auto* kept = integer(names::Kept);
  auto* residual = real("Residual");
  std::vector<vtkDoubleArray*> coefficients;
  for (int k = 0; k < basis.GetNumberOfComponents(); ++k)
  {
    coefficients.push_back(real(names::CoefficientPrefix + std::to_string(k + 1)));
  }
  for (std::size_t j = 0; j < frames.size(); ++j)
  {
    const Eigen::VectorXd a = basis.Project(columns.col(static_cast<Eigen::Index>(j)));
    sequence->InsertNextValue(frames[j].Sequence);
    frameColumn->InsertNextValue(frames[j].Index);
    time->InsertNextValue(frames[j].Time);
    phoneme->InsertNextValue(frames[j].Phoneme);
    isViseme->InsertNextValue(frames[j].IsViseme);
    kept->InsertNextValue(1);
    residual->InsertNextValue(0.0);
    for (std::size_t k = 0; k < coefficients.size(); ++k)
    {
      coefficients[k]->InsertNextValue(a(static_cast<Eigen::Index>(k)));
    }
  }
  vtkNew<vtkCoefficientTableWriter> tableWriter;
  tableWriter->SetInputData(table);
  tableWriter->SetFileName(file.c_str());
  if (!tableWriter->Write())
  {
    std::cerr << tableWriter->GetErrorMessage() << "\n";
    return false;
  }
  return true;
}


int RunTruth(const std::string& dir, int sentenceCount)
{
  using namespace articulate;
  std::vector<std::string> texts, ids;
  for (const char* set : { "short", "long-a", "long-b" })
  {
    for (int i = 0; i < vtkCorpusSentences::GetNumberOfSentences(set); ++i)
    {
      texts.push_back(vtkCorpusSentences::GetSentence(set, i));
      ids.push_back(vtkCorpusSentences::GetSentenceId(set, i));
    }
  }
  if (sentenceCount > 0 && sentenceCount < static_cast<int>(texts.size()))
  {
    texts.resize(static_cast<std::size_t>(sentenceCount));
    ids.resize(static_cast<std::size_t>(sentenceCount));
  }
  const auto start = std::chrono::steady_clock::now();
  std::mt19937 random(116);
  std::vector<Frame> frames;
  std::vector<Eigen::VectorXd> shapes;
  vtkSmartPointer<vtkPolyData> reference;
  SpeakSentences(texts, ids, random, frames, shapes, reference);
  std::vector<double> texture;
  std::vector<int> regions;
  vtkDataArray* albedo = reference->GetPointData()->GetArray("Albedo");
  vtkDataArray* region = reference->GetPointData()->GetArray("Region");
  for (vtkIdType v = 0; v < reference->GetNumberOfPoints(); ++v)
  {
    texture.push_back(200.0 * albedo->GetTuple1(v));
    regions.push_back(static_cast<int>(region->GetTuple1(v)));
  }
  const double speaking = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "truth corpus: " << texts.size() << " sentences, " << frames.size() << " frames of "
            << reference->GetNumberOfPoints() << " vertices in " << speaking << " s\n";

  // The mouth region: the lips and the skin within 15 mm of them.
  const Eigen::Index n = reference->GetNumberOfPoints();
  Eigen::VectorXd weights = Eigen::VectorXd::Zero(n);
  for (Eigen::Index v = 0; v < n; ++v)
  {
    if (regions[static_cast<std::size_t>(v)] == RegionUpperLip || regions[static_cast<std::size_t>(v)] == RegionLowerLip)
    {
      double p[3];
      reference->GetPoint(v, p);
      for (Eigen::Index w = 0; w < n; ++w)
      {
        double q[3];
        reference->GetPoint(w, q);
        const int code = regions[static_cast<std::size_t>(w)];
        if ((code == RegionSkin || code == RegionUpperLip || code == RegionLowerLip) &&
          std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]) < 15.0)
        {
          weights(w) = 1.0;
        }
      }
    }
  }
  Eigen::MatrixXd columns(3 * n, static_cast<Eigen::Index>(shapes.size()));
  for (std::size_t j = 0; j < shapes.size(); ++j)
  {
    columns.col(static_cast<Eigen::Index>(j)) = shapes[j];
  }
  shapes.clear();
  MatrixShapeSource source(columns);
  WeightedPCAOptions options;
  options.Components = 10; // the actor's 8 parameters move the mouth in about 10 dimensions (measured)
  options.Method = WeightedPCAOptions::SVDMethod::Randomized;
  const WeightedPCABasis basis = ComputeWeightedPCA(source, weights, options);

  MakeDirectories(dir);
  std::ofstream(layout::Manifest(dir)) << "{}\n";
  const std::string modelFolder = layout::ModelFolder(dir);
  ReplaceOwnFolder(modelFolder);
  MakeOutputFolder(modelFolder, "ArticulateAnalysisBenchmark");
  vtkNew<vtkPolyData> modelData;
  BasisToPolyData(basis, texture, {}, reference, modelData);
  vtkNew<vtkMorphableModelWriter> modelWriter;
  modelWriter->SetInputData(modelData);
  modelWriter->SetFileName(layout::ModelMesh(modelFolder).c_str());
  modelWriter->SetRegionDescription("the lips and 15 mm of skin around them (the actor's regions)");
  if (!modelWriter->Write())
  {
    std::cerr << modelWriter->GetErrorMessage() << "\n";
    return 1;
  }
  if (!WriteCoefficients(frames, columns, basis, layout::Coefficients(modelFolder)))
  {
    return 1;
  }
  // The lip-reading test's five sentences (thesis 13.3), spoken by the same
  // actor but not part of the corpus, in the corpus's model.
  {
    std::vector<std::string> perception, perceptionIds;
    for (int i = 0; i < vtkCorpusSentences::GetNumberOfSentences("perception"); ++i)
    {
      perception.push_back(vtkCorpusSentences::GetSentence("perception", i));
      perceptionIds.push_back(vtkCorpusSentences::GetSentenceId("perception", i));
    }
    std::mt19937 perceptionRandom(133);
    std::vector<Frame> perceptionFrames;
    std::vector<Eigen::VectorXd> perceptionShapes;
    vtkSmartPointer<vtkPolyData> unused;
    SpeakSentences(perception, perceptionIds, perceptionRandom, perceptionFrames, perceptionShapes, unused);
    Eigen::MatrixXd perceptionColumns(3 * n, static_cast<Eigen::Index>(perceptionShapes.size()));
    for (std::size_t j = 0; j < perceptionShapes.size(); ++j)
    {
      perceptionColumns.col(static_cast<Eigen::Index>(j)) = perceptionShapes[j];
    }
    const std::string folder = PerceptionFolder(dir);
    ReplaceOwnFolder(folder);
    MakeOutputFolder(folder, "ArticulateAnalysisBenchmark");
    if (!WriteCoefficients(perceptionFrames, perceptionColumns, basis, layout::Coefficients(folder)))
    {
      return 1;
    }
    std::cout << "lip-reading test: " << perception.size() << " sentences, " << perceptionFrames.size() << " frames in "
              << folder << "\n";
  }

  const auto analysisStart = std::chrono::steady_clock::now();
  vtkNew<vtkCorpusAnalysis> analysis;
  analysis->SetCorpus(dir.c_str());
  analysis->ForceOn();
  analysis->SetCommandLine("ArticulateAnalysisBenchmark truth");
  if (!analysis->Run())
  {
    std::cerr << analysis->GetErrorMessage() << "\n";
    return 1;
  }
  const double analysing = std::chrono::duration<double>(std::chrono::steady_clock::now() - analysisStart).count();
  std::cout << "analysis: " << analysis->GetNumberOfFrames() << " frames, " << analysis->GetNumberOfRetainedFrames()
            << " kept at k = " << analysis->GetUsedThreshold() << ", LLE " << analysis->GetUsedSolver() << ", "
            << analysis->GetNumberOfBranches() << " branches, in " << analysing << " s\n";
  vtkTable* branches = analysis->GetBranches();
  for (vtkIdType b = 0; b < branches->GetNumberOfRows(); ++b)
  {
    std::cout << "  branch " << b + 1 << ": tip " << branches->GetValueByName(b, "TipPhoneme").ToString() << " ("
              << branches->GetValueByName(b, "TipSequence").ToString() << " frame "
              << branches->GetValueByName(b, "TipFrame").ToString() << "), support "
              << branches->GetValueByName(b, "Support").ToString() << "\n";
  }
  vtkTable* visemes = analysis->GetVisemeTable();
  std::cout << vtkCorpusAnalysis::FormatVisemeTable(visemes, 4);

  return ComparePairs(visemes);
}
} // namespace

// Leave-one-sentence-out on a corpus registered by the command line, against
// the projection, the registered recording and the truth (vtkSynthesisEvaluation).
int RunRegisteredLeaveOneOut(const std::string& corpus, int step)
{
  std::cout << "Synthesis on the registered corpus " << corpus << ": every " << step
            << "th sentence held out, LVE (mm) of triphone / PCA / average\n";
  for (const auto& cost : { std::make_pair(vtkTriphoneSynthesizer::TANGENT, "tangent (Eq. 11.5)"),
         std::make_pair(vtkTriphoneSynthesizer::DISTANCE, "distance (Eq. 11.4)") })
  {
    for (const char* reference : { "projected", "registered", "truth" })
    {
      vtkNew<vtkSynthesisEvaluation> evaluation;
      evaluation->SetCorpus(corpus.c_str());
      evaluation->SetStep(step);
      evaluation->SetConcatenationCost(cost.first);
      if (std::string(reference) == "registered")
      {
        evaluation->SetReference(vtkSynthesisEvaluation::REGISTERED);
      }
      else if (std::string(reference) == "truth")
      {
        vtkRegistrationAccuracy::SetTruthReference(evaluation, corpus.c_str());
      }
      if (!evaluation->Run())
      {
        std::cerr << evaluation->GetErrorMessage() << "\n";
        return 1;
      }
      const double triphone = evaluation->GetLVE(vtkSynthesisEvaluation::TRIPHONE),
                   pca = evaluation->GetLVE(vtkSynthesisEvaluation::PCA),
                   average = evaluation->GetLVE(vtkSynthesisEvaluation::AVERAGE);
      std::cout << "  " << cost.second << ", against the " << reference << ": " << evaluation->GetNumberOfHeldOut()
                << " sentences, " << evaluation->GetNumberOfFrames() << " frames, " << evaluation->GetNumberOfLipVertices()
                << " lip vertices: " << triphone << " / " << pca << " / " << average << "; triphone / average "
                << triphone / average << ", triphone / PCA " << triphone / pca << "\n";
    }
  }
  return 0;
}

int main(int argc, char* argv[])
{
  const std::string mode = argc > 1 ? argv[1] : "";
  if ((mode == "points" || mode == "trajectories") && argc == 4)
  {
    return WritePoints(std::atol(argv[2]), argv[3], mode == "trajectories");
  }
  if (mode == "lle" && argc >= 6)
  {
    return RunLLE(argv[2], argv[3], std::atoi(argv[4]), std::atoi(argv[5]), argc > 6 ? argv[6] : "auto");
  }
  if (mode == "codes" && argc == 3)
  {
    // The pair figures of any analysis of a simulated corpus (visemes.tsv).
    vtkNew<vtkDelimitedTableReader> reader;
    reader->SetFileName(argv[2]);
    reader->AddTextColumn("Code");
    reader->Update();
    if (*reader->GetErrorMessage())
    {
      std::cerr << reader->GetErrorMessage() << "\n";
      return 1;
    }
    return ComparePairs(reader->GetOutput());
  }
  if (mode == "synthesis" && argc >= 3)
  {
    return RunLeaveOneOut(argv[2], argc > 3 ? std::atoi(argv[3]) : 10);
  }
  if (mode == "synthesis-registered" && argc >= 3)
  {
    return RunRegisteredLeaveOneOut(argv[2], argc > 3 ? std::atoi(argv[3]) : 10);
  }
  if (mode == "truth" && argc >= 3)
  {
    return RunTruth(argv[2], argc > 3 ? std::atoi(argv[3]) : 0);
  }
  std::cerr << "usage: ArticulateAnalysisBenchmark points|trajectories N FILE.csv | lle IN.csv OUT.csv K D [SOLVER] | truth DIR [SENTENCES] | codes VISEMES.tsv | synthesis DIR [STEP] | synthesis-registered CORPUS [STEP]\n";
  return 2;
}
