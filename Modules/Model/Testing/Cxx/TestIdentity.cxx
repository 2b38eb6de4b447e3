// Identities (thesis chapter 9) against the simulator's truth: people of the
// identity family; an identity model of other people; the viseme model of
// one actor fitted into it (head completion: the completed head against the
// actor's true head, thesis 9.1); the actor's articulation moved onto other
// people (Eqs 9.1-9.6) against those people articulating the same way, the
// naive transfer of the thesis against the local frames; and the inputs
// that must be refused.
#include "ArticulateTestCheck.h"
#include "ArticulateTestIdentity.h"

#include "FaceShape.h"
#include "vtkHeadCompletion.h"
#include "vtkIdentityTransfer.h"

#include <fstream>
#include <random>
#include <stdexcept>

namespace
{
using namespace articulate_test;

std::vector<articulate::Articulation> RandomArticulations(int count, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<articulate::Articulation> frames;
  for (int f = 0; f < count; ++f)
  {
    articulate::Articulation a{};
    for (double& v : a)
    {
      v = uniform(random) < 0.5 ? uniform(random) : 0.0;
    }
    frames.push_back(a);
  }
  return frames;
}

// Speech-like articulation at 40 Hz: phonemes of 90 ms through the
// simulator's coarticulation, between silences.
std::vector<articulate::Articulation> Spoken(const std::vector<std::string>& phonemes)
{
  std::vector<articulate::PhonemeSegment> segments{ { 0.0, 0.3, articulate::SilenceName } };
  double t = 0.3;
  for (const std::string& p : phonemes)
  {
    segments.push_back({ t, t + 0.09, p });
    t += 0.09;
  }
  segments.push_back({ t, t + 0.3, articulate::SilenceName });
  const articulate::CoarticulationModel model(segments);
  std::vector<articulate::Articulation> frames;
  for (double time = 0.0125; time < t + 0.3; time += 0.025)
  {
    frames.push_back(model.Evaluate(time));
  }
  return frames;
}

Eigen::VectorXd ToEigen(const std::vector<double>& v)
{
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
} // namespace

int TestIdentity(int, char*[])
{
  int failures = 0;

  // The identity family: the default is the built-in head exactly; draws are seeded.
  {
    const articulate::FaceShape none;
    const std::array<double, 3> p{ { 12.5, -48.0, 90.0 } };
    ARTICULATE_CHECK(failures, none.IsDefault() && none.Warp(p) == p, "the default warp moves a point");
    const auto a = articulate::DrawFaceShape(7), b = articulate::DrawFaceShape(7), c = articulate::DrawFaceShape(8);
    ARTICULATE_CHECK(failures, a.ToJSON() == b.ToJSON() && a.ToJSON() != c.ToJSON(), "draws are not seeded");
    const auto back = articulate::FaceShapeFromJSON(a.ToJSON(), "test");
    ARTICULATE_CHECK(failures, back.ToJSON() == a.ToJSON(), "the JSON round trip changes the shape");
    for (const char* bad : { "{\"jaw\": 1}", "{\"jaw_length\": 3}", "{\"nose_size\": \"big\"}", "[1]" })
    {
      bool refused = false;
      try
      {
        articulate::FaceShapeFromJSON(bad, "bad.json");
      }
      catch (const std::runtime_error& e)
      {
        refused = std::string(e.what()).rfind("bad.json: ", 0) == 0;
      }
      ARTICULATE_CHECK(failures, refused, std::string("accepted ") + bad);
    }
  }

  const articulate::Articulation rest = RestArticulation();
  // The identity model: 30 other people.
  vtkNew<vtkIdentityModel> identityModel;
  for (int i = 0; i < 30; ++i)
  {
    identityModel->AddInputData(IdentityHead(std::to_string(500 + i), rest));
  }
  identityModel->Update();
  vtkPolyData* identity = identityModel->GetOutput();
  ARTICULATE_CHECK(failures, identity->GetNumberOfPoints() > 0 && *identityModel->GetErrorMessage() == '\0',
    identityModel->GetErrorMessage());

  // Actor A's viseme model from its seen face in random articulations.
  const std::string actor = "3";
  const auto actorHead = IdentityHead(actor, rest);
  const ScannerView view(actorHead);
  // Trained on one phrase (and a few random articulations, that every
  // parameter moves), tested on another.
  auto training = Spoken({ "B", "AA", "B", "IY", "R", "IH", "P", "T", "DH", "AH", "L", "EH", "JH", "ER", "W", "UW",
    "M", "AE", "N", "F", "AO", "S", "OW", "TH", "CH", "UH", "K", "G" });
  for (const auto& a : RandomArticulations(20, 1))
  {
    training.push_back(a);
  }
  const auto model = VisemeModel(view, actor, training);
  const Eigen::VectorXd neutral = ProjectFace(model, view.Points(actorHead));
  const std::vector<double> neutralCoefficients(neutral.data(), neutral.data() + neutral.size());

  // Completion: the actor's whole head from its face.
  {
    vtkNew<vtkHeadCompletion> completion;
    completion->SetInputData(0, model);
    completion->SetInputData(1, identity);
    completion->SetNeutralCoefficients(neutralCoefficients);
    completion->Update();
    vtkPolyData* head = completion->GetOutput();
    ARTICULATE_CHECK(failures, head->GetNumberOfPoints() == actorHead->GetNumberOfPoints(), completion->GetErrorMessage());
    if (head->GetNumberOfPoints() == actorHead->GetNumberOfPoints())
    {
      const Eigen::Matrix3Xd completed = ModelShape(head, neutral);
      auto* share = head->GetPointData()->GetArray("FaceShare");
      auto* region = vtkIntArray::SafeDownCast(actorHead->GetPointData()->GetArray(articulate::names::Region));
      double sum = 0.0;
      int count = 0, fromFace = 0;
      for (vtkIdType i = 0; i < head->GetNumberOfPoints(); ++i)
      {
        if (region->GetValue(i) > articulate::RegionEye)
        {
          continue;
        }
        fromFace += share->GetTuple1(i) >= 1.0;
        if (share->GetTuple1(i) < 1.0)
        {
          double t[3];
          actorHead->GetPoint(i, t);
          sum += (completed.col(i) - Eigen::Vector3d(t[0], t[1], t[2])).squaredNorm();
          ++count;
        }
      }
      const double rms = std::sqrt(sum / std::max(1, count));
      std::printf("completion: %.3f mm RMS over %d completed vertices\n", rms, count);
      // Measured 1.16 mm (the goal is 2); fitted by point-to-point ICP alone
      // it was 7.5 mm without the people's detail.
      ARTICULATE_CHECK(failures, rms < 2.0, "completed region " + std::to_string(rms) + " mm RMS from the true head");
      ARTICULATE_CHECK(failures, fromFace > 1000 && count > 1000,
        "the face gives " + std::to_string(fromFace) + " vertices, the completion " + std::to_string(count));
    }
  }

  // The actor's model moved onto a person given in correspondence.
  auto transferOnto = [&](vtkPolyData* personHead, int method, int mapping) {
    auto transfer = vtkSmartPointer<vtkIdentityTransfer>::New();
    transfer->SetInputData(0, model);
    transfer->SetInputData(1, identity);
    transfer->SetInputData(2, personHead);
    transfer->SetFaceInCorrespondence(true);
    transfer->SetNeutralCoefficients(neutralCoefficients);
    transfer->SetMethod(method);
    transfer->SetMapping(mapping);
    transfer->GlobalWarningDisplayOff();
    transfer->Update();
    return transfer;
  };
  // Transfer to other people speaking the same way.
  const auto test = Spoken({ "SH", "IY", "W", "AA", "Z", "M", "EH", "D", "F", "R", "AH", "M", "P", "AY", "N" });
  double naiveSum = 0.0, localSum = 0.0;
  for (const std::string person : { "11", "12", "13" })
  {
    const auto personHead = IdentityHead(person, rest);
    const Eigen::Matrix3Xd trueNeutral = view.Points(personHead);
    double lve[2] = { 0.0, 0.0 };
    for (int method : { vtkIdentityTransfer::NAIVE, vtkIdentityTransfer::LOCAL_FRAMES })
    {
      const auto transfer = transferOnto(personHead, method, vtkIdentityTransfer::CLOSEST_POINTS);
      vtkPolyData* moved = transfer->GetOutput(0);
      ARTICULATE_CHECK(failures, moved->GetNumberOfPoints() == model->GetNumberOfPoints(), transfer->GetErrorMessage());
      if (moved->GetNumberOfPoints() != model->GetNumberOfPoints())
      {
        continue;
      }
      // V_novel (Eq. 9.6) against the person's true neutral face, after the
      // one rigid motion that the fit's pose leaves open.
      const Eigen::Matrix3Xd novel = articulate::PointsOf(articulate::ShapeVectorOf(transfer->GetOutput(1)));
      const Eigen::Matrix4d pose = RigidOnto(novel, trueNeutral);
      const double neutralError = (Moved(pose, novel) - trueNeutral).colwise().norm().maxCoeff();
      std::printf("%s: V_novel at most %.3f mm off\n", person.c_str(), neutralError);
      // Measured 1.2-1.75 mm: each person's own detail (FaceShape.h), which
      // 30 other people's model does not hold; 2.4-2.9 mm between the actor
      // and them.
      ARTICULATE_CHECK(failures, neutralError < 2.5, person + ": neutral face off by " + std::to_string(neutralError) + " mm");
      if (method == vtkIdentityTransfer::NAIVE)
      {
        // The thesis: the components unchanged, the mean moved by Delta V_morph.
        const auto before = articulate::PolyDataToBasis(model), after = articulate::PolyDataToBasis(moved);
        ARTICULATE_CHECK(failures, (before.Components - after.Components).cwiseAbs().maxCoeff() == 0.0,
          "the naive transfer changed the components");
        const Eigen::Matrix3Xd morph = novel - view.Points(actorHead);
        const double drift = (articulate::PointsOf(after.Mean) - articulate::PointsOf(before.Mean) - morph)
                               .cwiseAbs().maxCoeff();
        ARTICULATE_CHECK(failures, drift < 0.01, "the naive mean is not mean + Delta V_morph (" + std::to_string(drift) + ")");
      }
      for (const auto& a : test)
      {
        const Eigen::VectorXd c = ProjectFace(model, view.Points(IdentityHead(actor, a)));
        const Eigen::Matrix3Xd predicted = Moved(pose, ModelShape(moved, c));
        lve[method] += LipVertexError(view, predicted, view.Points(IdentityHead(person, a))) / test.size();
      }
    }
    std::printf("%s: LVE naive %.3f, local frames %.3f\n", person.c_str(), lve[0], lve[1]);
    naiveSum += lve[0];
    localSum += lve[1];
    // Where the actor's and the person's mouths differ little the local
    // frames gain nothing and pay their trace of the detail (person 11:
    // 1.07 mm against 0.99).
    ARTICULATE_CHECK(failures, lve[1] < lve[0] + 0.3,
      person + ": local frames LVE " + std::to_string(lve[1]) + " mm, naive " + std::to_string(lve[0]));
  }
  {
    // The mapping by the cylindrical flow: V_novel as close.
    const auto personHead = IdentityHead("12", rest);
    const auto transfer =
      transferOnto(personHead, vtkIdentityTransfer::LOCAL_FRAMES, vtkIdentityTransfer::CYLINDRICAL_FLOW);
    const Eigen::Matrix3Xd novel = articulate::PointsOf(articulate::ShapeVectorOf(transfer->GetOutput(1)));
    const Eigen::Matrix3Xd trueNeutral = view.Points(personHead);
    const double error =
      novel.cols() == trueNeutral.cols() ? (Moved(RigidOnto(novel, trueNeutral), novel) - trueNeutral).colwise().norm().maxCoeff() : 1e9;
    ARTICULATE_CHECK(failures, error < 2.5, "flow mapping: neutral face off by " + std::to_string(error) + " mm");
  }
  std::printf("LVE: local frames %.3f, naive %.3f (sums over 3 people)\n", localSum, naiveSum);
  // For this actor the local frames gain little (measured 0.99; 0.39-0.82
  // over four actors in BENCHMARKS.md): never much worse.
  ARTICULATE_CHECK(failures, localSum < 1.1 * naiveSum,
    "local frames " + std::to_string(localSum) + " against naive " + std::to_string(naiveSum));
  {
    // What the local frames are for: the actor with a longer jaw and a wider
    // mouth, nothing else changed (the same detail), articulates in
    // proportion; the recorded displacements added unchanged do not.
    articulate::FaceShape stretched = articulate::DrawFaceShape(3);
    stretched.JawLength += 0.15;
    stretched.MouthWidth += 0.15;
    const std::string file = std::string(ARTICULATE_TEST_OUTPUT_DIR) + "/stretched-actor.json";
    std::ofstream(file) << stretched.ToJSON();
    const auto personHead = IdentityHead(file, rest);
    const Eigen::Matrix3Xd trueNeutral = view.Points(personHead);
    double lve[2] = { 0.0, 0.0 };
    for (int method : { vtkIdentityTransfer::NAIVE, vtkIdentityTransfer::LOCAL_FRAMES })
    {
      const auto transfer = transferOnto(personHead, method, vtkIdentityTransfer::CLOSEST_POINTS);
      const Eigen::Matrix3Xd novel = articulate::PointsOf(articulate::ShapeVectorOf(transfer->GetOutput(1)));
      const Eigen::Matrix4d pose = RigidOnto(novel, trueNeutral);
      for (const auto& a : test)
      {
        const Eigen::VectorXd c = ProjectFace(model, view.Points(IdentityHead(actor, a)));
        lve[method] += LipVertexError(view, Moved(pose, ModelShape(transfer->GetOutput(0), c)), view.Points(IdentityHead(file, a))) /
          test.size();
      }
    }
    std::printf("the stretched actor: LVE naive %.3f, local frames %.3f\n", lve[0], lve[1]);
    ARTICULATE_CHECK(failures, lve[1] < 0.6 * lve[0],
      "the stretched actor: local frames " + std::to_string(lve[1]) + " mm, naive " + std::to_string(lve[0]));
  }

  // Bad input.
  auto refused = [&](vtkIdentityTransfer* transfer, const std::string& expected) {
    transfer->GlobalWarningDisplayOff();
    transfer->Update();
    const std::string message = transfer->GetErrorMessage();
    ARTICULATE_CHECK(failures, message.find(expected) != std::string::npos,
      "expected '" + expected + "', got '" + message + "'");
  };
  {
    // A face said to be in correspondence that is not.
    vtkNew<vtkIdentityTransfer> transfer;
    transfer->SetInputData(0, model);
    transfer->SetInputData(1, identity);
    transfer->SetInputData(2, view.Face(actorHead));
    transfer->SetFaceInCorrespondence(true);
    refused(transfer, "it is not in correspondence");
  }
  {
    // A model without landmarks (another resolution's map would name ids out of range).
    auto bare = vtkSmartPointer<vtkPolyData>::New();
    bare->DeepCopy(model);
    bare->GetFieldData()->RemoveArray("LandmarkMap");
    vtkNew<vtkIdentityTransfer> transfer;
    transfer->SetInputData(0, bare);
    transfer->SetInputData(1, identity);
    transfer->SetIdentityCoefficients({ 1.0 });
    refused(transfer, "the viseme model has no landmark map");
  }
  {
    // The identity model's head as a "viseme model": its landmark ids are
    // beyond the partial face's vertices.
    vtkNew<vtkIdentityTransfer> transfer;
    transfer->SetInputData(0, model);
    transfer->SetInputData(1, identity);
    transfer->SetModelLandmarksFileName("/nonexistent/landmarks.json");
    transfer->SetIdentityCoefficients({ 1.0 });
    refused(transfer, "/nonexistent/landmarks.json: cannot open the landmark map");
  }
  {
    // A landmark map of another resolution: the whole head's ids on the seen face.
    const std::string map = std::string(ARTICULATE_TEST_OUTPUT_DIR) + "/whole-head-landmarks.json";
    std::ofstream(map) << vtkStringArray::SafeDownCast(actorHead->GetFieldData()->GetAbstractArray("LandmarkMap"))->GetValue(0);
    vtkNew<vtkIdentityTransfer> transfer;
    transfer->SetInputData(0, model);
    transfer->SetInputData(1, identity);
    transfer->SetModelLandmarksFileName(map.c_str());
    transfer->SetIdentityCoefficients({ 1.0 });
    refused(transfer, "-vertex mesh");
  }
  {
    // A person far outside the identity model: reported, not refused.
    const articulate::IdentityBasis basis = articulate::IdentityBasisOf(identity);
    vtkNew<vtkIdentityTransfer> transfer;
    transfer->SetInputData(0, model);
    transfer->SetInputData(1, identity);
    transfer->SetNeutralCoefficients(neutralCoefficients);
    transfer->SetIdentityCoefficients({ 12.0 * basis.StandardDeviations[0] });
    transfer->GlobalWarningDisplayOff();
    transfer->Update();
    ARTICULATE_CHECK(failures, transfer->GetFaceIsFar() && std::abs(transfer->GetFaceMahalanobis() - 12.0) < 1e-6,
      "Mahalanobis " + std::to_string(transfer->GetFaceMahalanobis()) + " of a 12-sigma person");
    transfer->SetIdentityCoefficients({ 0.5 * basis.StandardDeviations[0] });
    transfer->Update();
    ARTICULATE_CHECK(failures, !transfer->GetFaceIsFar(), "a half-sigma person called far");
  }
  {
    // Heads not in correspondence, and too few heads.
    vtkNew<vtkIdentityModel> bad;
    bad->AddInputData(IdentityHead("1", rest));
    bad->AddInputData(IdentityHead("2", rest));
    bad->AddInputData(view.Face(actorHead));
    bad->GlobalWarningDisplayOff();
    bad->Update();
    ARTICULATE_CHECK(failures, std::string(bad->GetErrorMessage()).find("not in correspondence") != std::string::npos,
      bad->GetErrorMessage());
    vtkNew<vtkIdentityModel> few;
    few->AddInputData(IdentityHead("1", rest));
    few->AddInputData(IdentityHead("2", rest));
    few->Update();
    ARTICULATE_CHECK(failures, std::string(few->GetErrorMessage()).find("at least 3 heads") != std::string::npos,
      few->GetErrorMessage());
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
