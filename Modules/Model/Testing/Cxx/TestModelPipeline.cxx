// The Model module's pipeline on registered sequences of the virtual actor,
// whose vertices are in exact correspondence in every frame (the truth a real
// registration approximates): registered-mesh reader (flagged frames left
// out), vtkWeightedPCA with the mouth region found from the motion, the model files
// written and read back, projection into the coefficient table with labels,
// the table's TSV round trip, reconstruction (Eq. 8.15), and bad inputs.
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCollectionFile.h"
#include "ArticulateFrameLabels.h"
#include "ArticulateTestCheck.h"
#include "MorphableModel.h"
#include "ParametricHead.h"
#include "vtkCallbackCommand.h"
#include "vtkCoefficientTableReader.h"
#include "vtkCoefficientTableWriter.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkModelProjection.h"
#include "vtkModelReconstruction.h"
#include "vtkMorphableModelReader.h"
#include "vtkMorphableModelWriter.h"
#include "vtkNew.h"
#include "vtkParametricHeadSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRegisteredMeshReader.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVariant.h"
#include "vtkWeightedPCA.h"
#include "vtkXMLPolyDataWriter.h"

#include <cstdio>
#include <iostream>
#include <fstream>
#include <random>
#include <set>

namespace
{
const char* const Phones[] = { "SIL", "M", "AA", "IY", "UW", "F", "S" };

// One sequence of the actor: silence at rest, speech as random articulations, a blink every 5th frame;
// written as `articulate register` writes registered meshes, with labels.
// Returns the head's FaceRegion codes.
std::vector<int> WriteSequence(const std::string& corpus, const std::string& id, int frames, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const std::string folder = corpus + "/registered/" + id;
  articulate::MakeDirectories(folder + "/frames");
  articulate::MakeDirectories(corpus + "/sequences/" + id);
  std::vector<articulate::CollectionEntry> entries;
  std::vector<int> codes;
  std::ofstream labels(corpus + "/sequences/" + id + "/labels.tsv");
  labels << "frame\ttime\tphoneme\tis_viseme\tkept\n";
  for (int f = 0; f < frames; ++f)
  {
    vtkNew<vtkParametricHeadSource> head;
    head->SetPhiStep(6.0);
    head->SetHeightStep(6.0);
    double articulation[8];
    for (double& a : articulation)
    {
      a = uniform(random) * uniform(random);
    }
    articulation[7] = 0.0; // the tongue stays inside
    const int phone = (f / 3) % 7;
    if (phone == 0)
    {
      // Silence at rest (the first frame too, as a session's still start: the reference).
      std::fill(articulation, articulation + 8, 0.0);
    }
    head->SetArticulation(articulation);
    head->SetEyelidClosure(f % 5 == 2 ? 1.0 : 0.0);
    head->Update();
    vtkPolyData* actor = head->GetOutput();
    // The registration's noise (a twentieth of a millimetre): the frames then
    // span as many dimensions as there are frames, as real ones do.
    vtkNew<vtkPoints> noisy;
    noisy->SetNumberOfPoints(actor->GetNumberOfPoints());
    std::normal_distribution<double> noise(0.0, 0.05);
    for (vtkIdType v = 0; v < actor->GetNumberOfPoints(); ++v)
    {
      double p[3];
      actor->GetPoint(v, p);
      noisy->SetPoint(v, p[0] + noise(random), p[1] + noise(random), p[2] + noise(random));
    }
    vtkNew<vtkPolyData> mesh;
    mesh->SetPoints(noisy);
    mesh->SetPolys(actor->GetPolys());
    vtkNew<vtkDoubleArray> texture;
    texture->SetName(articulate::names::Texture);
    vtkDataArray* albedo = actor->GetPointData()->GetArray("Albedo");
    vtkDataArray* region = actor->GetPointData()->GetArray("Region");
    codes.resize(static_cast<std::size_t>(actor->GetNumberOfPoints()));
    for (vtkIdType v = 0; v < actor->GetNumberOfPoints(); ++v)
    {
      texture->InsertNextValue(200.0 * albedo->GetTuple1(v));
      codes[static_cast<std::size_t>(v)] = static_cast<int>(region->GetTuple1(v));
    }
    mesh->GetPointData()->AddArray(texture);
    char name[64];
    std::snprintf(name, sizeof(name), "frames/frame_%05d.vtp", f);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(mesh);
    writer->SetFileName((folder + "/" + name).c_str());
    writer->Write();
    entries.push_back({ f / 40.0, name });
    labels << f << "\t" << 0.5 + f / 40.0 << "\t" << Phones[phone] << "\t" << (f % 3 == 0) << "\t" << (phone != 0) << "\n";
  }
  articulate::WriteCollection(folder + "/frames.pvd", entries);
  return codes;
}

double EyeEnergy(vtkPolyData* model, const std::vector<int>& codes)
{
  const articulate::WeightedPCABasis basis = articulate::PolyDataToBasis(model);
  double share = 0.0;
  for (Eigen::Index k = 0; k < basis.GetNumberOfComponents(); ++k)
  {
    double eyes = 0.0;
    for (std::size_t v = 0; v < codes.size(); ++v)
    {
      if (codes[v] == articulate::RegionEye)
      {
        eyes += basis.Components.col(k).segment(3 * static_cast<Eigen::Index>(v), 3).squaredNorm();
      }
    }
    share += eyes / basis.Components.col(k).squaredNorm();
  }
  return share / basis.GetNumberOfComponents();
}
} // namespace

int TestModelPipeline(int, char*[])
{
  int failures = 0;
  const std::string corpus = articulate_test::Output("model-corpus");
  articulate::RemoveDirectory(corpus);
  const std::vector<int> codes = WriteSequence(corpus, "speech-a", 30, 1);
  WriteSequence(corpus, "speech-b", 25, 2);
  {
    std::ofstream summary(corpus + "/registered/registration.json");
    summary << R"({"reference": {"sequence": "speech-a", "frame": 0}, "map": [60, 60], "mode": "multistage",
      "sequences": [{"id": "speech-a", "frames": 30, "flagged": [{"frame": 7, "reason": "the eyes look closed"}]},
                    {"id": "speech-b", "frames": 25, "flagged": []}]})";
  }
  vtkNew<vtkRegisteredMeshReader> a, b;
  a->SetFileName((corpus + "/registered/speech-a/frames.pvd").c_str());
  b->SetFileName((corpus + "/registered/speech-b/frames.pvd").c_str());
  a->UpdateInformation();
  ARTICULATE_CHECK(failures, a->GetNumberOfFrames() == 29 && a->GetNumberOfFlaggedFrames() == 1 &&
      a->GetFrameIndex(7) == 8 && std::string(a->GetSequenceId()) == "speech-a",
    "the reader leaves the flagged frame out: " << a->GetNumberOfFrames() << " frames");

  // The weighted PCA on the mouth region found from the motion in speech.
  vtkNew<vtkTable> labelsA, labelsB;
  articulate::ReadFrameLabels(corpus + "/sequences/speech-a/labels.tsv", labelsA);
  articulate::ReadFrameLabels(corpus + "/sequences/speech-b/labels.tsv", labelsB);
  vtkNew<vtkWeightedPCA> pca;
  pca->AddInputConnection(a->GetOutputPort());
  pca->AddInputConnection(b->GetOutputPort());
  pca->AddLabelsData(labelsA);
  pca->AddLabelsData(labelsB);
  pca->SetNumberOfComponents(10);
  pca->Update();
  vtkPolyData* model = pca->GetOutput();
  ARTICULATE_CHECK(failures, pca->GetNumberOfTrainingFrames() == 54, "training frames " << pca->GetNumberOfTrainingFrames());
  vtkDataArray* region = model->GetPointData()->GetArray(articulate::names::Region);
  int lips = 0, lipsIn = 0, eyesIn = 0, inside = 0;
  for (std::size_t v = 0; region && v < codes.size(); ++v)
  {
    const bool in = region->GetTuple1(static_cast<vtkIdType>(v)) > 0;
    const bool lip = codes[v] == articulate::RegionUpperLip || codes[v] == articulate::RegionLowerLip;
    lips += lip;
    lipsIn += lip && in;
    eyesIn += codes[v] == articulate::RegionEye && in;
    inside += in;
  }
  ARTICULATE_CHECK(failures, lips > 0 && lipsIn >= 0.95 * lips && eyesIn == 0 && inside < 0.5 * codes.size(),
    "mouth region: " << lipsIn << " of " << lips << " lip vertices, " << eyesIn << " eye vertices, " << inside << " of "
                     << codes.size() << " in all");
  const auto training = articulate::TrainingFramesOf(model);
  bool flaggedUsed = false;
  for (const auto& t : training)
  {
    flaggedUsed = flaggedUsed || (t.Sequence == "speech-a" && t.Frame == 7);
  }
  ARTICULATE_CHECK(failures, training.size() == 54 && !flaggedUsed && training.back().Sequence == "speech-b" &&
      training.back().Frame == 24, "training frames listed, the flagged one not among them");

  // Blinks do not pull the weighted components; they do pull plain PCA's.
  vtkNew<vtkWeightedPCA> plain;
  plain->AddInputConnection(a->GetOutputPort());
  plain->AddInputConnection(b->GetOutputPort());
  plain->SetNumberOfComponents(10);
  plain->SetRegionToFace();
  plain->Update();
  const double weightedEyes = EyeEnergy(model, codes), plainEyes = EyeEnergy(plain->GetOutput(), codes);
  std::cout << "eye energy of the first 10 components (exact correspondence): weighted " << 100 * weightedEyes
            << " %, plain " << 100 * plainEyes << " %\n";
  ARTICULATE_CHECK(failures, weightedEyes <= 0.02 && plainEyes > 2 * weightedEyes,
    "eye energy of the first 10 components: weighted " << weightedEyes << ", plain " << plainEyes);

  // Written and read back: the same model, to the last bit.
  const std::string modelFile = corpus + "/model/model.vtp";
  articulate::MakeDirectories(corpus + "/model");
  vtkNew<vtkMorphableModelWriter> writer;
  writer->SetInputConnection(pca->GetOutputPort());
  writer->SetFileName(modelFile.c_str());
  writer->SetCorpus(corpus.c_str());
  ARTICULATE_CHECK(failures, writer->Write(), writer->GetErrorMessage());
  vtkNew<vtkMorphableModelReader> reader;
  reader->SetFileName(modelFile.c_str());
  reader->Update();
  const auto original = articulate::PolyDataToBasis(model);
  const auto readBack = articulate::PolyDataToBasis(reader->GetOutput());
  ARTICULATE_CHECK(failures, reader->GetNumberOfComponents() == 10 && readBack.Components == original.Components &&
      readBack.Mean == original.Mean && readBack.Variances == original.Variances &&
      readBack.VertexWeights == original.VertexWeights && reader->GetOutput()->GetNumberOfPolys() == model->GetNumberOfPolys(),
    "the model read back: " << reader->GetErrorMessage());

  // Projection with labels: one row per frame, joined with labels.tsv.
  vtkNew<vtkModelProjection> projection;
  projection->SetModelConnection(reader->GetOutputPort());
  projection->AddSequenceConnection(a->GetOutputPort());
  projection->AddSequenceConnection(b->GetOutputPort());
  projection->AddLabelsData(labelsA);
  projection->AddLabelsData(labelsB);
  projection->Update();
  vtkTable* table = projection->GetOutput();
  auto* phoneme = vtkStringArray::SafeDownCast(table->GetColumnByName(articulate::names::Phoneme));
  vtkDataArray* frame = vtkArrayDownCast<vtkDataArray>(table->GetColumnByName(articulate::names::Frame));
  ARTICULATE_CHECK(failures, table->GetNumberOfRows() == 54 && table->GetNumberOfColumns() == 7 + 10 && phoneme && frame &&
      frame->GetTuple1(8) == 9 && phoneme->GetValue(8) == Phones[3] && phoneme->GetValue(29) == Phones[0],
    "coefficient table: " << table->GetNumberOfRows() << " rows, " << table->GetNumberOfColumns() << " columns: "
                          << projection->GetErrorMessage());
  // The region's motion, against what 10 components miss of it.
  double motion = 0.0;
  {
    vtkNew<vtkWeightedPCA> all;
    all->AddInputConnection(a->GetOutputPort());
    all->AddInputConnection(b->GetOutputPort());
    all->AddLabelsData(labelsA);
    all->AddLabelsData(labelsB);
    all->SetNumberOfComponents(53);
    all->Update();
    const auto basis = articulate::PolyDataToBasis(all->GetOutput());
    motion = std::sqrt(basis.TotalVariance / (basis.RegionCoordinates.size() / 3));
    vtkNew<vtkModelProjection> exact;
    exact->SetModelConnection(all->GetOutputPort());
    exact->AddSequenceConnection(a->GetOutputPort());
    exact->AddSequenceConnection(b->GetOutputPort());
    exact->Update();
    ARTICULATE_CHECK(failures, exact->GetMeanResidual() < 1e-6,
      "with every component the training frames are reconstructed (Eq. 8.15): " << exact->GetMeanResidual() << " mm");
  }
  ARTICULATE_CHECK(failures, projection->GetMeanResidual() < 0.25 * motion && projection->GetMeanResidual() > 0,
    "10 components leave " << projection->GetMeanResidual() << " mm of the region's " << motion << " mm motion");

  // The table as coefficients.tsv and back: identical.
  const std::string tableFile = corpus + "/model/coefficients.tsv";
  vtkNew<vtkCoefficientTableWriter> tableWriter;
  tableWriter->SetInputConnection(projection->GetOutputPort());
  tableWriter->SetFileName(tableFile.c_str());
  ARTICULATE_CHECK(failures, tableWriter->Write(), tableWriter->GetErrorMessage());
  vtkNew<vtkCoefficientTableReader> tableReader;
  tableReader->SetFileName(tableFile.c_str());
  tableReader->Update();
  vtkTable* back = tableReader->GetOutput();
  bool same = back->GetNumberOfRows() == table->GetNumberOfRows() && back->GetNumberOfColumns() == table->GetNumberOfColumns();
  for (vtkIdType c = 0; same && c < table->GetNumberOfColumns(); ++c)
  {
    for (vtkIdType r = 0; same && r < table->GetNumberOfRows(); ++r)
    {
      const vtkVariant written = table->GetValue(r, c), read = back->GetValue(r, c);
      same = written.IsNumeric() ? written.ToDouble() == read.ToDouble() : written.ToString() == read.ToString();
      if (!same)
      {
        std::cerr << "row " << r << " column " << table->GetColumnName(c) << ": " << table->GetValue(r, c).ToString()
                  << " read back as " << back->GetValue(r, c).ToString() << "\n";
      }
    }
  }
  ARTICULATE_CHECK(failures, same && tableReader->GetNumberOfCoefficients() == 10, "coefficients.tsv round trip: "
      << tableReader->GetErrorMessage() << " " << back->GetNumberOfRows() << "x" << back->GetNumberOfColumns());

  // A frame number beyond an int (undefined behaviour in the cast once; the
  // fuzzer found it): refused with its line.
  {
    std::ifstream in(tableFile);
    std::string header, first;
    std::getline(in, header);
    std::getline(in, first);
    const std::string bad = corpus + "/model/huge-frame.tsv";
    // The sequence column, then the frame's.
    const std::size_t frameAt = first.find('\t') + 1;
    std::ofstream(bad) << header << "\n" << first.substr(0, frameAt) << "1e18" << first.substr(first.find('\t', frameAt)) << "\n";
    vtkNew<vtkCoefficientTableReader> badReader;
    articulate::QuietMessages(badReader);
    badReader->SetFileName(bad.c_str());
    badReader->Update();
    ARTICULATE_CHECK(failures, std::string(badReader->GetErrorMessage()).find(bad + ":2: frame '1e18' is not a whole number in range") == 0,
      badReader->GetErrorMessage());
  }

  // Reconstruction of one sequence's rows as a time series (Eq. 8.15).
  vtkNew<vtkModelReconstruction> faces;
  faces->SetModelConnection(reader->GetOutputPort());
  faces->SetCoefficientsConnection(tableReader->GetOutputPort());
  faces->SetSequenceId("speech-b");
  faces->UpdateTimeStep(5 / 40.0);
  Eigen::VectorXd a5(10);
  for (int k = 0; k < 10; ++k)
  {
    a5(k) = back->GetValueByName(29 + 5, ("a" + std::to_string(k + 1)).c_str()).ToDouble();
  }
  const Eigen::VectorXd expected = readBack.Reconstruct(a5);
  ARTICULATE_CHECK(failures, faces->GetOutput()->GetNumberOfPoints() * 3 == expected.size() &&
      (articulate::ShapeVectorOf(faces->GetOutput()) - expected).norm() < 1e-9 &&
      faces->GetOutput()->GetPointData()->GetArray(articulate::names::Texture),
    "reconstructed frame 5 of speech-b: " << faces->GetErrorMessage());

  // Bad inputs: labels of another length, too many components, a mesh of
  // another grid; one line each, and the filter fails.
  vtkNew<vtkCallbackCommand> quiet; // keeps the expected errors off the log
  vtkNew<vtkTable> shortLabels;
  shortLabels->DeepCopy(labelsA);
  shortLabels->SetNumberOfRows(10);
  vtkNew<vtkModelProjection> mismatched;
  mismatched->SetModelConnection(reader->GetOutputPort());
  mismatched->AddSequenceConnection(a->GetOutputPort());
  mismatched->AddLabelsData(shortLabels);
  mismatched->AddObserver(vtkCommand::ErrorEvent, quiet);
  mismatched->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  mismatched->Update();
  ARTICULATE_CHECK(failures, std::string(mismatched->GetErrorMessage()).find("the labels of sequence speech-a have 10 frames") == 0,
    "labels that do not match: " << mismatched->GetErrorMessage());
  vtkNew<vtkWeightedPCA> tooMany;
  tooMany->AddInputConnection(b->GetOutputPort());
  tooMany->SetNumberOfComponents(25);
  tooMany->SetRegionToFace();
  tooMany->AddObserver(vtkCommand::ErrorEvent, quiet);
  tooMany->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  tooMany->Update();
  ARTICULATE_CHECK(failures, std::string(tooMany->GetErrorMessage()) == "25 training frames give at most 24 components; 25 asked for",
    "more components than frames: " << tooMany->GetErrorMessage());
  // A sequence registered on another grid (fewer vertices): the sequence and
  // frame are named.
  {
    vtkNew<vtkParametricHeadSource> coarse;
    coarse->SetPhiStep(9.0);
    coarse->SetHeightStep(9.0);
    coarse->Update();
    const std::string folder = corpus + "/registered/other-grid";
    articulate::MakeDirectories(folder + "/frames");
    std::vector<articulate::CollectionEntry> entries;
    for (int f = 0; f < 3; ++f)
    {
      char name[64];
      std::snprintf(name, sizeof(name), "frames/frame_%05d.vtp", f);
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetInputConnection(coarse->GetOutputPort());
      writer->SetFileName((folder + "/" + name).c_str());
      writer->Write();
      entries.push_back({ f / 40.0, name });
    }
    articulate::WriteCollection(folder + "/frames.pvd", entries);
    vtkNew<vtkRegisteredMeshReader> other;
    other->SetFileName((folder + "/frames.pvd").c_str());
    vtkNew<vtkWeightedPCA> mixed;
    mixed->AddInputConnection(b->GetOutputPort());
    mixed->AddInputConnection(other->GetOutputPort());
    mixed->SetRegionToFace();
    mixed->SetNumberOfComponents(5);
    mixed->AddObserver(vtkCommand::ErrorEvent, quiet);
    mixed->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
    mixed->Update();
    ARTICULATE_CHECK(failures, std::string(mixed->GetErrorMessage()).find("sequence other-grid frame 0 has ") == 0 &&
        std::string(mixed->GetErrorMessage()).find("registered on another reference grid?") != std::string::npos,
      "frames of another grid: " << mixed->GetErrorMessage());
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
