// The glTF morph-target animation against the model it comes from: a model
// with known components and a known trajectory is written; our reader gives
// back, at every keyframe, the face of thesis Eq. 8.15 (to 32-bit floats)
// and the coefficients, and between keyframes the linear blend a player
// shows; VTK's own glTF reader (written by others) sees the same faces
// through the node's transform (metres, y up, centred); a face in the
// corpus's camera frame faces +z in the file; the duration holds the last
// face; the writer refuses what does not fit, and the reader broken files.
// The files are left in the test's output folder for the Khronos validator
// (the test Export-GLTFValidator).
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "ExpressionVector.h"
#include "EyelidMotion.h"
#include "GLTFMorphAnimation.h"
#include "MorphableModel.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkGLTFAnimationReader.h"
#include "vtkGLTFAnimationWriter.h"
#include "vtkGLTFReader.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkTrivialProducer.h"

#include <Eigen/QR>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

namespace
{
using namespace articulate;

constexpr int Components = 4;
constexpr int Samples = 30;
constexpr double Rate = 25.0;

/// A face-like bowl 300 mm in front of the camera (camera frame: z away),
/// a quad grid, with components of known spread.
vtkSmartPointer<vtkPolyData> MakeModel(WeightedPCABasis& basis, int resolution)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-60, -80, 0);
  plane->SetPoint1(60, -80, 0);
  plane->SetPoint2(-60, 80, 0);
  plane->SetResolution(resolution, resolution);
  plane->Update();
  vtkPolyData* mesh = plane->GetOutput();
  const vtkIdType n = mesh->GetNumberOfPoints();
  basis.Mean.resize(3 * n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    double p[3];
    mesh->GetPoint(v, p);
    // The bowl bulges towards the camera (smaller z), as a face does.
    basis.Mean.segment<3>(3 * v) << p[0], p[1], 300.0 - 40.0 * std::exp(-(p[0] * p[0] + p[1] * p[1]) / 5000.0);
  }
  std::mt19937 random(7);
  std::normal_distribution<double> gaussian;
  Eigen::MatrixXd raw(3 * n, Components);
  for (Eigen::Index i = 0; i < raw.size(); ++i)
  {
    raw.data()[i] = gaussian(random);
  }
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(raw);
  basis.Components = qr.householderQ() * Eigen::MatrixXd::Identity(3 * n, Components);
  basis.VertexWeights = Eigen::VectorXd::Ones(n);
  basis.Variances.resize(Components);
  basis.Variances << 400.0, 100.0, 25.0, 4.0;
  basis.SingularValues = (basis.Variances * Samples).cwiseSqrt();
  basis.TotalVariance = basis.Variances.sum();
  basis.NumberOfSamples = Samples;
  basis.UpdateReducedComponents();
  auto model = vtkSmartPointer<vtkPolyData>::New();
  BasisToPolyData(basis, std::vector<double>(n, 128.0), {}, mesh, model);
  return model;
}

vtkSmartPointer<vtkTable> MakeTrajectory(const WeightedPCABasis& basis, int samples, Eigen::MatrixXd& a)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> time;
  time->SetName(names::Time);
  table->AddColumn(time);
  a.resize(samples, Components);
  for (int k = 0; k < Components; ++k)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName((names::CoefficientPrefix + std::to_string(k + 1)).c_str());
    table->AddColumn(column);
  }
  table->SetNumberOfRows(samples);
  for (int i = 0; i < samples; ++i)
  {
    table->SetValue(i, 0, i / Rate);
    for (int k = 0; k < Components; ++k)
    {
      a(i, k) = 2.0 * std::sqrt(basis.Variances(k)) * std::sin(0.3 * i * (k + 1) + k);
      table->SetValue(i, k + 1, a(i, k));
    }
  }
  return table;
}

double MaxDifference(vtkPolyData* mesh, const Eigen::VectorXd& shape)
{
  double worst = 0.0;
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    double p[3];
    mesh->GetPoint(v, p);
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst, std::abs(p[c] - shape(3 * v + c)));
    }
  }
  return worst;
}

std::string ReadAll(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}
} // namespace

int TestGLTFAnimation(int, char*[])
{
  int failures = 0;
  WeightedPCABasis basis;
  vtkSmartPointer<vtkPolyData> model = MakeModel(basis, 20);
  Eigen::MatrixXd a;
  vtkSmartPointer<vtkTable> trajectory = MakeTrajectory(basis, Samples, a);
  vtkNew<vtkTrivialProducer> modelSource;
  modelSource->SetOutput(model);
  vtkNew<vtkTrivialProducer> tableSource;
  tableSource->SetOutput(trajectory);

  const std::string file = articulate_test::Output("TestGLTFAnimation.glb");
  const double duration = (Samples - 1) / Rate + 0.5;
  vtkNew<vtkGLTFAnimationWriter> writer;
  writer->SetModelConnection(modelSource->GetOutputPort());
  writer->SetCoefficientsConnection(tableSource->GetOutputPort());
  writer->SetFileName(file.c_str());
  writer->SetDuration(duration);
  ARTICULATE_CHECK(failures, writer->Write(), writer->GetErrorMessage());
  ARTICULATE_CHECK(failures, writer->GetNumberOfTargets() == Components && writer->GetNumberOfKeyframes() == Samples + 1,
    writer->GetNumberOfTargets() << " targets, " << writer->GetNumberOfKeyframes() << " keyframes");

  // Our reader: the faces of Eq. 8.15 at the keyframes, the coefficients back.
  vtkNew<vtkGLTFAnimationReader> reader;
  reader->SetFileName(file.c_str());
  reader->UpdateInformation();
  ARTICULATE_CHECK(failures, reader->GetNumberOfTargets() == Components && reader->GetNumberOfKeyframes() == Samples + 1,
    reader->GetErrorMessage());
  double worst = 0.0;
  for (int i = 0; i < Samples; ++i)
  {
    reader->UpdateTimeStep(i / Rate);
    worst = std::max(worst, MaxDifference(reader->GetOutput(), basis.Reconstruct(a.row(i).transpose())));
  }
  // 32-bit floats of coordinates near 300 mm: about 2e-5 mm apart.
  ARTICULATE_CHECK(failures, worst < 2e-4, "faces at the keyframes within 2e-4 mm of Eq. 8.15: " << worst);
  reader->UpdateTimeStep(2.5 / Rate);
  const Eigen::VectorXd between = basis.Reconstruct(0.5 * (a.row(2) + a.row(3)).transpose());
  ARTICULATE_CHECK(failures, MaxDifference(reader->GetOutput(), between) < 2e-4, "halfway, the linear blend");
  reader->UpdateTimeStep(duration);
  ARTICULATE_CHECK(failures,
    MaxDifference(reader->GetOutput(), basis.Reconstruct(a.row(Samples - 1).transpose())) < 2e-4,
    "the last face held to the duration");
  vtkTable* weights = vtkTable::SafeDownCast(reader->GetOutputDataObject(1));
  double coefficientError = 0.0;
  for (int i = 0; i < Samples; ++i)
  {
    for (int k = 0; k < Components; ++k)
    {
      coefficientError = std::max(coefficientError,
        std::abs(weights->GetValue(i, k + 1).ToDouble() - a(i, k)) / std::sqrt(basis.Variances(k)));
    }
  }
  ARTICULATE_CHECK(failures, weights->GetNumberOfColumns() == Components + 1 && coefficientError < 1e-6,
    "the coefficients back, relative to sigma_k: " << coefficientError);

  // A keyed expression (thesis 12.2): a target of its own after the
  // components, its weight curve sampled at the keyframes, so that the face
  // at a keyframe is Eq. 8.15's plus the weighted expression vector.
  {
    vtkNew<vtkPolyData> expressive;
    expressive->ShallowCopy(model);
    vtkNew<vtkDoubleArray> smile;
    smile->SetName(articulate::ExpressionArrayName("smile").c_str());
    smile->SetNumberOfComponents(3);
    Eigen::VectorXd field(3 * model->GetNumberOfPoints());
    for (vtkIdType v = 0; v < model->GetNumberOfPoints(); ++v)
    {
      const double e[3] = { 0.5 * std::sin(0.1 * v), 2.0, -1.0 + 0.01 * v };
      smile->InsertNextTuple(e);
      field.segment<3>(3 * v) = Eigen::Vector3d(e[0], e[1], e[2]);
    }
    expressive->GetPointData()->AddArray(smile);
    vtkNew<vtkTrivialProducer> expressiveSource;
    expressiveSource->SetOutput(expressive);
    const std::string keyed = articulate_test::Output("TestGLTFAnimation-expression.glb");
    vtkNew<vtkGLTFAnimationWriter> expressionWriter;
    expressionWriter->SetModelConnection(expressiveSource->GetOutputPort());
    expressionWriter->SetCoefficientsConnection(tableSource->GetOutputPort());
    expressionWriter->SetFileName(keyed.c_str());
    expressionWriter->AddExpressionKeyframe("smile", 4 / Rate, 0.0);
    expressionWriter->AddExpressionKeyframe("smile", 14 / Rate, 1.0);
    ARTICULATE_CHECK(failures, expressionWriter->Write() && expressionWriter->GetNumberOfTargets() == Components + 1,
      "a keyed expression: " << expressionWriter->GetErrorMessage() << ", " << expressionWriter->GetNumberOfTargets()
                             << " targets");
    vtkNew<vtkGLTFAnimationReader> expressionReader;
    expressionReader->SetFileName(keyed.c_str());
    expressionReader->UpdateInformation();
    double keyedWorst = 0.0;
    for (int i : { 0, 4, 9, 14, 20 })
    {
      const double w = i <= 4 ? 0.0 : i >= 14 ? 1.0 : (i - 4) / 10.0;
      expressionReader->UpdateTimeStep(i / Rate);
      keyedWorst = std::max(keyedWorst,
        MaxDifference(expressionReader->GetOutput(), basis.Reconstruct(a.row(i).transpose()) + w * field));
    }
    vtkTable* keyedWeights = vtkTable::SafeDownCast(expressionReader->GetOutputDataObject(1));
    vtkAbstractArray* smileWeight = keyedWeights ? keyedWeights->GetColumnByName("Expression_smile") : nullptr;
    ARTICULATE_CHECK(failures, keyedWorst < 2e-4 && smileWeight && std::abs(keyedWeights->GetValueByName(9, "Expression_smile").ToDouble() - 0.5) < 1e-6 &&
        keyedWeights->GetColumnByName("a1") && keyedWeights->GetColumnByName("a4"),
      "the keyed expression's faces within 2e-4 mm: " << keyedWorst);
    vtkNew<vtkGLTFAnimationWriter> unknown;
    unknown->SetModelConnection(modelSource->GetOutputPort());
    unknown->SetCoefficientsConnection(tableSource->GetOutputPort());
    unknown->SetFileName(articulate_test::Output("TestGLTFAnimation-unknown.glb").c_str());
    unknown->AddExpressionKeyframe("anger", 0.0, 1.0);
    articulate::QuietMessages(unknown);
    ARTICULATE_CHECK(failures, !unknown->Write() && std::string(unknown->GetErrorMessage()).find("no expression 'anger'") != std::string::npos,
      "an expression the model lacks: " << unknown->GetErrorMessage());
  }

  // Blinks (thesis 12.2): the model's eyelid motion as in-between targets
  // with colour changes. Shut (closure 1, an in-between), the face is Eq.
  // 8.15's plus the lid's displacement and the opening's colour that of the
  // shut lid's texture; before and after the blink, the plain face.
  {
    vtkNew<vtkPolyData> eyed;
    eyed->ShallowCopy(model);
    const vtkIdType n = model->GetNumberOfPoints();
    vtkNew<vtkDoubleArray> grey;
    grey->SetName(articulate::names::MeanTexture);
    grey->SetNumberOfTuples(n);
    grey->Fill(100.0);
    eyed->GetPointData()->AddArray(grey);
    articulate::EyelidMotion lids;
    lids.Displacement = Eigen::VectorXd::Zero(3 * n);
    lids.TextureChange = Eigen::VectorXd::Zero(n);
    lids.Order = Eigen::VectorXd::Constant(n, -1.0);
    lids.Blinks = 1;
    std::vector<bool> inOpening(static_cast<std::size_t>(n), false);
    for (vtkIdType v = 0; v < n; ++v)
    {
      double p[3];
      model->GetPoint(v, p);
      // Two eyes, 30 mm either side, 10 mm wide.
      if (std::abs(std::abs(p[0]) - 30.0) < 12.0 && std::abs(p[1] - 30.0) < 8.0)
      {
        inOpening[static_cast<std::size_t>(v)] = true;
        lids.Order(v) = (38.0 - p[1]) / 16.0;
        lids.Displacement.segment<3>(3 * v) << 0.0, 0.0, -1.5;
        lids.TextureChange(v) = 40.0;
      }
    }
    articulate::EyelidMotionToPolyData(lids, eyed);
    vtkNew<vtkTrivialProducer> eyedSource;
    eyedSource->SetOutput(eyed);
    const std::string blinking = articulate_test::Output("TestGLTFAnimation-blink.glb");
    vtkNew<vtkGLTFAnimationWriter> blinkWriter;
    blinkWriter->SetModelConnection(eyedSource->GetOutputPort());
    blinkWriter->SetCoefficientsConnection(tableSource->GetOutputPort());
    blinkWriter->SetFileName(blinking.c_str());
    blinkWriter->AddBlink(0.15);
    ARTICULATE_CHECK(failures, blinkWriter->Write() && blinkWriter->GetNumberOfTargets() == Components + 4,
      "blinks: " << blinkWriter->GetErrorMessage() << ", " << blinkWriter->GetNumberOfTargets() << " targets");
    vtkNew<vtkGLTFAnimationReader> blinkReader;
    blinkReader->SetFileName(blinking.c_str());
    blinkReader->UpdateInformation();
    // sRGB to linear, as glTF wants its colours.
    auto linear = [](double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); };
    double shapeWorst = 0.0, colourWorst = 0.0;
    for (int i : { 3, 6, 12 })
    {
      blinkReader->UpdateTimeStep(i / Rate);
      const bool shut = i == 6; // 0.24 s: 90 ms into the blink
      Eigen::VectorXd expected = basis.Reconstruct(a.row(i).transpose());
      if (shut)
      {
        expected += lids.Displacement;
      }
      shapeWorst = std::max(shapeWorst, MaxDifference(blinkReader->GetOutput(), expected));
      vtkDataArray* colours = blinkReader->GetOutput()->GetPointData()->GetArray("COLOR_0");
      for (vtkIdType v = 0; colours && v < n; ++v)
      {
        const double want = linear((shut && inOpening[static_cast<std::size_t>(v)] ? 140.0 : 100.0) / 255.0);
        colourWorst = std::max(colourWorst, std::abs(colours->GetComponent(v, 0) - want));
      }
      colourWorst = colours ? colourWorst : 1e9;
    }
    std::printf("blinks in the .glb: faces within %.2g mm, colours within %.2g\n", shapeWorst, colourWorst);
    ARTICULATE_CHECK(failures, shapeWorst < 2e-4 && colourWorst < 1e-5,
      "the shut lid in the .glb: " << shapeWorst << " mm, colours " << colourWorst);
    // A model without eyelid motion cannot blink.
    vtkNew<vtkGLTFAnimationWriter> still;
    still->SetModelConnection(modelSource->GetOutputPort());
    still->SetCoefficientsConnection(tableSource->GetOutputPort());
    still->SetFileName(articulate_test::Output("TestGLTFAnimation-still.glb").c_str());
    still->AddBlink(0.15);
    articulate::QuietMessages(still);
    ARTICULATE_CHECK(failures, !still->Write() && std::string(still->GetErrorMessage()).find("no eyelid motion") != std::string::npos,
      "blinks asked of a model without eyelid motion: " << still->GetErrorMessage());
  }

  // The file's layout: targets one sigma each, unit normals, 16-bit indices
  // and a quad grid split into two triangles per quad.
  const gltf::MorphAnimation decoded = gltf::Decode(ReadAll(file));
  const double sigma0 = Eigen::Map<const Eigen::VectorXf>(decoded.Targets[0].Positions.data(),
    static_cast<Eigen::Index>(decoded.Targets[0].Positions.size())).cast<double>().norm();
  ARTICULATE_CHECK(failures, std::abs(sigma0 - 20.0) < 1e-4, "target 1 is one standard deviation (20 mm): " << sigma0);
  ARTICULATE_CHECK(failures, decoded.Triangles.size() == 3 * 2 * 20 * 20, "two triangles per quad");
  ARTICULATE_CHECK(failures, decoded.Targets[1].Name == "PC02", "targets named as the model's components");

  // VTK's glTF reader (others' code) through the node's transform: metres,
  // y up, the face towards +z, centred.
  vtkNew<vtkGLTFReader> vtkReader;
  vtkReader->SetFileName(file.c_str());
  vtkReader->SetFrameRate(Rate);
  vtkReader->UpdateInformation();
  ARTICULATE_CHECK(failures, vtkReader->GetNumberOfAnimations() == 1, "one animation for VTK's reader");
  vtkReader->EnableAnimation(0);
  vtkReader->UpdateTimeStep(7 / Rate);
  vtkMultiBlockDataSet* blocks = vtkReader->GetOutput();
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(blocks->NewIterator());
  vtkPolyData* seen = nullptr;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    seen = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
  }
  ARTICULATE_CHECK(failures, seen && seen->GetNumberOfPoints() == model->GetNumberOfPoints(), "VTK reads the mesh");
  if (seen && seen->GetNumberOfPoints() == model->GetNumberOfPoints())
  {
    const Eigen::VectorXd face = basis.Reconstruct(a.row(7).transpose());
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (vtkIdType v = 0; v < model->GetNumberOfPoints(); ++v)
    {
      centre += basis.Mean.segment<3>(3 * v) / static_cast<double>(model->GetNumberOfPoints());
    }
    Eigen::VectorXd expected(face.size());
    for (vtkIdType v = 0; v < model->GetNumberOfPoints(); ++v)
    {
      const Eigen::Vector3d p = face.segment<3>(3 * v) - centre;
      expected.segment<3>(3 * v) << 0.001 * p(0), -0.001 * p(1), -0.001 * p(2);
    }
    ARTICULATE_CHECK(failures, MaxDifference(seen, expected) < 1e-6,
      "VTK's reader sees Eq. 8.15 in metres, y up: " << MaxDifference(seen, expected) << " m");
    // The bowl's apex (nearest the camera, 35 mm before its corners) is in front in glTF: larger z.
    const vtkIdType apex = model->GetNumberOfPoints() / 2;
    const double depth = seen->GetPoint(apex)[2] - seen->GetPoint(0)[2];
    ARTICULATE_CHECK(failures, depth > 0.025, "the face looks along +z: apex " << depth << " m before a corner");
  }
  // The normals point out of the face's front (towards the camera: -z in the camera frame).
  ARTICULATE_CHECK(failures, decoded.Normals[3 * (model->GetNumberOfPoints() / 2) + 2] < -0.99,
    "the apex's normal towards the camera");

  // A model alone (no trajectory) and a large mesh (32-bit indices) for the validator.
  vtkNew<vtkGLTFAnimationWriter> still;
  still->SetModelConnection(modelSource->GetOutputPort());
  still->SetNumberOfComponents(2);
  still->SetFileName(articulate_test::Output("TestGLTFModelOnly.glb").c_str());
  ARTICULATE_CHECK(failures, still->Write() && still->GetNumberOfTargets() == 2 && still->GetNumberOfKeyframes() == 0,
    still->GetErrorMessage());
  WeightedPCABasis large;
  vtkSmartPointer<vtkPolyData> largeModel = MakeModel(large, 260);
  vtkNew<vtkTrivialProducer> largeSource;
  largeSource->SetOutput(largeModel);
  vtkNew<vtkGLTFAnimationWriter> big;
  big->SetModelConnection(largeSource->GetOutputPort());
  big->SetCoefficientsConnection(tableSource->GetOutputPort());
  big->SetFileName(articulate_test::Output("TestGLTFLarge.glb").c_str());
  ARTICULATE_CHECK(failures, big->Write(), big->GetErrorMessage());
  const gltf::MorphAnimation bigDecoded = gltf::Decode(ReadAll(articulate_test::Output("TestGLTFLarge.glb")));
  ARTICULATE_CHECK(failures, bigDecoded.GetNumberOfVertices() == 261 * 261 && bigDecoded.Triangles.back() > 65535,
    "32-bit indices past 65,535 vertices");

  // Refusals: a table without coefficients, a file that is not .glb, broken files.
  vtkNew<vtkTable> empty;
  vtkNew<vtkDoubleArray> onlyTime;
  onlyTime->SetName(names::Time);
  onlyTime->InsertNextValue(0.0);
  empty->AddColumn(onlyTime);
  vtkNew<vtkTrivialProducer> emptySource;
  emptySource->SetOutput(empty);
  vtkNew<vtkGLTFAnimationWriter> refused;
  QuietMessages(refused);
  refused->SetModelConnection(modelSource->GetOutputPort());
  refused->SetCoefficientsConnection(emptySource->GetOutputPort());
  refused->SetFileName(articulate_test::Output("TestGLTFRefused.glb").c_str());
  ARTICULATE_CHECK(failures, !refused->Write() && std::string(refused->GetErrorMessage()).find("a1") != std::string::npos &&
      !articulate_test::FileExists(articulate_test::Output("TestGLTFRefused.glb")),
    "no coefficient columns: refused, nothing written: " << refused->GetErrorMessage());
  refused->SetCoefficientsConnection(tableSource->GetOutputPort());
  refused->SetFileName(articulate_test::Output("TestGLTFRefused.gltf").c_str());
  ARTICULATE_CHECK(failures, !refused->Write(), "only .glb is written");
  const std::string bytes = ReadAll(file);
  for (const std::string& broken : { bytes.substr(0, bytes.size() / 2), std::string("glTF"), bytes.substr(12) })
  {
    bool threw = false;
    try
    {
      gltf::Decode(broken);
    }
    catch (const std::runtime_error&)
    {
      threw = true;
    }
    ARTICULATE_CHECK(failures, threw, "a broken file is refused");
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
