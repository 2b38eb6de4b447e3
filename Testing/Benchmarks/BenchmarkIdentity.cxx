// Identity benchmark (thesis chapter 9), against the simulator's truth:
//
// - transfer: the built-in actor's viseme model (the PCA of its seen face
//   over spoken sentences) moved onto other people, animated with a held-out
//   sentence that each of them "records" with the same articulation; LVE
//   (per frame the largest lip vertex error, mm, averaged over the frames) of
//   the local-frames transfer against the naive transfer of the thesis (Eq.
//   9.6: the actor's displacements on the new neutral face) in the same run,
//   and of the naive transfer with the person's true neutral face; the goal
//   is <= 0.5 x the naive LVE;
// - completion: the actor's whole head from its seen face, RMS over the
//   completed vertices against the true head (goal <= 2 mm), and the seam's
//   largest normal jump (the change of the angle between neighbouring
//   triangles against the true head's, degrees; goal <= 10);
// - time: fitting, transfer and completion.
//
//   ArticulateIdentityBenchmark [PEOPLE] [IDENTITY_MODEL_HEADS] [TRAINING_SENTENCES] [ACTOR_SHAPE]
#include "ArticulateTestIdentity.h"

#include "EspeakSpeech.h"
#include "vtkCorpusSentences.h"
#include "vtkHeadCompletion.h"
#include "vtkIdentityTransfer.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>

using namespace articulate;
using namespace articulate_test;

namespace
{
// A sentence's articulation at 40 Hz, as the simulator speaks it (a still
// half second either side).
std::vector<Articulation> SpokenArticulation(const std::string& text, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  SpeechVoice voice;
  voice.WordsPerMinute = static_cast<int>(150 + 40 * uniform(random));
  UtteranceStyle style;
  style.Strength = 0.85 + 0.3 * uniform(random);
  style.Jitter = 0.03;
  style.Seed = seed;
  const double still = 0.5;
  const SpokenText spoken = SpeakText(text, voice);
  std::vector<PhonemeSegment> segments{ { 0.0, still, SilenceName } };
  for (const PhonemeSegment& p : spoken.Phonemes)
  {
    segments.push_back({ p.Start + still, p.End + still, p.Label });
  }
  const double end = segments.back().End + still;
  segments.push_back({ segments.back().End, end, SilenceName });
  const CoarticulationModel model(segments, style);
  std::vector<Articulation> frames;
  for (int f = 0; (f + 0.5) / rates::ScanFrameRate < end; ++f)
  {
    frames.push_back(model.Evaluate((f + 0.5) / rates::ScanFrameRate));
  }
  return frames;
}

double Seconds(const std::chrono::steady_clock::time_point& start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The triangles' normals of a mesh's points.
std::vector<Eigen::Vector3d> Normals(const Triangles& triangles, const Eigen::Matrix3Xd& p)
{
  std::vector<Eigen::Vector3d> n;
  for (const auto& t : triangles)
  {
    n.push_back((p.col(t[1]) - p.col(t[0])).cross(p.col(t[2]) - p.col(t[0])).normalized());
  }
  return n;
}
} // namespace

int main(int argc, char* argv[])
{
  const int people = argc > 1 ? std::atoi(argv[1]) : 8;
  const int heads = argc > 2 ? std::atoi(argv[2]) : 40;
  const int sentences = argc > 3 ? std::atoi(argv[3]) : 12;
  const Articulation rest = RestArticulation();
  // The actor: a person of the family, not among the identity model's heads (the
  // built-in actor is the family's centre, which the model's mean all but is).
  const std::string actor = argc > 4 ? argv[4] : "2000";

  auto start = std::chrono::steady_clock::now();
  vtkNew<vtkIdentityModel> identityModel;
  for (int i = 0; i < heads; ++i)
  {
    identityModel->AddInputData(IdentityHead(std::to_string(3001 + i), rest));
  }
  identityModel->Update();
  vtkPolyData* identity = identityModel->GetOutput();
  std::printf("identity model: %d heads, %d components, %lld vertices, %.2f s\n", heads,
    identity->GetPointData()->GetNumberOfArrays() - 1, static_cast<long long>(identity->GetNumberOfPoints()),
    Seconds(start));

  // The actor's viseme model: its seen face over the first short sentences.
  start = std::chrono::steady_clock::now();
  const auto actorHead = IdentityHead(actor, rest);
  const ScannerView view(actorHead);
  std::vector<Articulation> training;
  for (int s = 0; s < sentences; ++s)
  {
    const auto frames = SpokenArticulation(vtkCorpusSentences::GetSentence("short", s), 100 + s);
    training.insert(training.end(), frames.begin(), frames.end());
  }
  const auto model = VisemeModel(view, actor, training);
  const Eigen::VectorXd neutral = ProjectFace(model, view.Points(actorHead));
  const std::vector<double> neutralCoefficients(neutral.data(), neutral.data() + neutral.size());
  std::printf("viseme model: %zu frames of %d sentences, %zu face vertices (%zu on the lips), %d components, %.2f s\n",
    training.size(), sentences, view.Kept.size(), view.Lips.size(),
    model->GetPointData()->GetNumberOfArrays() - 1, Seconds(start));

  // A held-out sentence, articulated the same way by everyone.
  const std::string heldOut = vtkCorpusSentences::GetSentence("short", sentences);
  const auto test = SpokenArticulation(heldOut, 999);
  std::printf("held-out sentence (%zu frames): \"%s\"\n\n", test.size(), heldOut.c_str());
  std::vector<Eigen::VectorXd> coefficients;
  for (const auto& a : test)
  {
    coefficients.push_back(ProjectFace(model, view.Points(IdentityHead(actor, a))));
  }

  std::printf("%-7s %9s %9s %9s %9s %9s %7s %12s %12s %12s %9s %8s\n", "person", "naive", "local", "fitted", "flow",
    "naive*", "ratio", "neutral(mm)", "fitted(mm)", "flow(mm)", "Mahal.", "time(s)");
  double naiveSum = 0.0, localSum = 0.0, fittedSum = 0.0, flowSum = 0.0, trueNeutralSum = 0.0, timeSum = 0.0;
  for (int p = 0; p < people; ++p)
  {
    const std::string person = std::to_string(1 + p);
    const auto personHead = IdentityHead(person, rest);
    const Eigen::Matrix3Xd trueNeutral = view.Points(personHead);
    std::vector<Eigen::Matrix3Xd> truth;
    for (const auto& a : test)
    {
      truth.push_back(view.Points(IdentityHead(person, a)));
    }
    // Naive and local frames with the person's head in correspondence; local
    // frames with the person's seen face fitted by its landmarks (a scan of
    // the person, as a user would bring).
    double lve[4] = { 0.0, 0.0, 0.0, 0.0 }, neutralError[4] = { 0.0, 0.0, 0.0, 0.0 }, mahalanobis = 0.0, seconds = 0.0;
    for (int run = 0; run < 4; ++run)
    {
      const int method = run == 0 ? vtkIdentityTransfer::NAIVE : vtkIdentityTransfer::LOCAL_FRAMES;
      start = std::chrono::steady_clock::now();
      vtkNew<vtkIdentityTransfer> transfer;
      transfer->SetInputData(0, model);
      transfer->SetInputData(1, identity);
      transfer->SetInputData(2, run != 2 ? personHead.GetPointer() : view.Face(personHead).GetPointer());
      transfer->SetFaceInCorrespondence(run != 2);
      transfer->SetMapping(run == 3 ? vtkIdentityTransfer::CYLINDRICAL_FLOW : vtkIdentityTransfer::CLOSEST_POINTS);
      transfer->SetNeutralCoefficients(neutralCoefficients);
      transfer->SetMethod(method);
      transfer->GlobalWarningDisplayOff();
      transfer->Update();
      seconds = run == 1 ? Seconds(start) : seconds;
      const Eigen::Matrix3Xd novel = PointsOf(ShapeVectorOf(transfer->GetOutput(1)));
      // The pose the fit gives the face is not the person's: one rigid
      // motion, the same for both methods.
      const Eigen::Matrix4d pose = RigidOnto(novel, trueNeutral);
      neutralError[run] = (Moved(pose, novel) - trueNeutral).colwise().norm().mean();
      mahalanobis = run == 1 ? transfer->GetFaceMahalanobis() : mahalanobis;
      for (std::size_t f = 0; f < test.size(); ++f)
      {
        lve[run] += LipVertexError(view, Moved(pose, ModelShape(transfer->GetOutput(0), coefficients[f])), truth[f]) /
          static_cast<double>(test.size());
      }
    }
    // The naive transfer onto the true neutral face: what Eq. 9.6 gives at best.
    double trueNeutralLVE = 0.0;
    const Eigen::Matrix3Xd actorNeutral = view.Points(actorHead);
    for (std::size_t f = 0; f < test.size(); ++f)
    {
      const Eigen::Matrix3Xd actorFrame = view.Points(IdentityHead(actor, test[f]));
      trueNeutralLVE += LipVertexError(view, trueNeutral + (actorFrame - actorNeutral), truth[f]) /
        static_cast<double>(test.size());
    }
    naiveSum += lve[0];
    localSum += lve[1];
    fittedSum += lve[2];
    flowSum += lve[3];
    trueNeutralSum += trueNeutralLVE;
    timeSum += seconds;
    std::printf("%-7s %9.3f %9.3f %9.3f %9.3f %9.3f %7.2f %12.3f %12.3f %12.3f %9.2f %8.2f\n", person.c_str(), lve[0],
      lve[1], lve[2], lve[3], trueNeutralLVE, lve[1] / lve[0], neutralError[1], neutralError[2], neutralError[3],
      mahalanobis, seconds);
  }
  std::printf("%-7s %9.3f %9.3f %9.3f %9.3f %9.3f %7.2f %12s %12s %12s %9s %8.2f\n\n", "mean", naiveSum / people,
    localSum / people, fittedSum / people, flowSum / people, trueNeutralSum / people, localSum / naiveSum, "", "", "",
    "", timeSum / people);
  std::printf("LVE (mm): naive = Eq. 9.6 (the thesis), local = local frames, both with the person's head in "
              "correspondence; fitted = local frames with the person's seen face fitted by its landmarks; flow = local "
              "frames, the face's vertices mapped by the cylindrical flow instead of closest points; naive* = the "
              "actor's displacements on the person's true neutral face; ratio = local / naive (goal <= 0.5); neutral "
              "= V_novel's mean error (in correspondence, fitted)\n\n");

  // Completion of the actor's head.
  for (double backBlend : { 0.0, 40.0 })
  {
    start = std::chrono::steady_clock::now();
    vtkNew<vtkHeadCompletion> completion;
    completion->SetInputData(0, model);
    completion->SetInputData(1, identity);
    completion->SetNeutralCoefficients(neutralCoefficients);
    completion->SetBackBlendDistance(backBlend);
    completion->Update();
    const double seconds = Seconds(start);
    vtkPolyData* head = completion->GetOutput();
    const Eigen::Matrix3Xd completed = ModelShape(head, neutral);
    const Eigen::Matrix3Xd trueHead = PointsOf(ShapeVectorOf(actorHead));
    auto* share = head->GetPointData()->GetArray("FaceShare");
    double sum = 0.0;
    int count = 0;
    const Triangles triangles = TrianglesOf(head);
    std::vector<bool> used(static_cast<std::size_t>(head->GetNumberOfPoints()), false);
    for (const auto& t : triangles)
    {
      for (Eigen::Index v : t)
      {
        used[static_cast<std::size_t>(v)] = true;
      }
    }
    for (vtkIdType i = 0; i < head->GetNumberOfPoints(); ++i)
    {
      if (used[static_cast<std::size_t>(i)] && share->GetTuple1(i) < 1.0)
      {
        sum += (completed.col(i) - trueHead.col(i)).squaredNorm();
        ++count;
      }
    }
    // The seam: neighbouring triangles with a vertex in the blend.
    const auto normalsCompleted = Normals(triangles, completed), normalsTrue = Normals(triangles, trueHead);
    std::map<std::pair<Eigen::Index, Eigen::Index>, std::vector<std::size_t>> edges;
    for (std::size_t k = 0; k < triangles.size(); ++k)
    {
      for (int e = 0; e < 3; ++e)
      {
        const Eigen::Index a = triangles[k][e], b = triangles[k][(e + 1) % 3];
        edges[{ std::min(a, b), std::max(a, b) }].push_back(k);
      }
    }
    double jump = 0.0, dihedral = 0.0;
    const double degree = 180.0 / 3.14159265358979323846;
    for (const auto& e : edges)
    {
      if (e.second.size() != 2)
      {
        continue;
      }
      bool seam = false;
      for (std::size_t k : e.second)
      {
        for (Eigen::Index v : triangles[k])
        {
          const double w = share->GetTuple1(v);
          seam = seam || (w > 0.0 && w < 1.0);
        }
      }
      if (!seam)
      {
        continue;
      }
      auto angle = [&](const std::vector<Eigen::Vector3d>& n) {
        return std::acos(std::max(-1.0, std::min(1.0, n[e.second[0]].dot(n[e.second[1]])))) * degree;
      };
      jump = std::max(jump, std::abs(angle(normalsCompleted) - angle(normalsTrue)));
      dihedral = std::max(dihedral, angle(normalsCompleted));
    }
    std::printf("completion (back blend %.0f mm): RMS %.3f mm over %d completed vertices (goal <= 2), fit %.3f mm, "
                "seam: largest normal jump %.2f deg against the true head's (goal <= 10), largest angle %.1f deg; "
                "%.0f %% of the head from the face; %.2f s\n",
      backBlend, std::sqrt(sum / std::max(1, count)), count, completion->GetFitRMS(), jump, dihedral,
      100.0 * completion->GetFaceFraction(), seconds);
  }
  return 0;
}
