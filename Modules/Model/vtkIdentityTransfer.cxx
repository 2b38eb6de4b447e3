#include "vtkIdentityTransfer.h"

#include "CylindricalCorrespondence.h"
#include "IdentityFit.h"
#include "IdentityTransfer.h"
#include "MorphableModel.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

vtkStandardNewMacro(vtkIdentityTransfer);

namespace
{
// sqrt(l) + FarMargin: a draw of l standard normals is that far 1 in 1000 times.
constexpr double FarMargin = 3.0;

Eigen::VectorXd ToEigen(const std::vector<double>& v)
{
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// The novel person: S_novel (Eq. 9.1) and its coefficients, from a head in
// correspondence, a face fitted by its landmarks, or coefficients.
struct NovelPerson
{
  Eigen::VectorXd Head, Coefficients;
  double FitRMS = 0.0; // the fitted face's
};

NovelPerson NovelPersonOf(vtkPolyData* face, bool inCorrespondence, const std::string& landmarkFile,
  const std::vector<double>& coefficients, const articulate::IdentityBasis& identity,
  const articulate::IdentityFitOptions& fitOptions)
{
  NovelPerson novel;
  if (!face)
  {
    if (coefficients.empty())
    {
      throw std::runtime_error("no novel identity: give a face (port 2) or identity coefficients");
    }
    if (static_cast<Eigen::Index>(coefficients.size()) > identity.Components.cols())
    {
      throw std::runtime_error(std::to_string(coefficients.size()) + " identity coefficients for an identity model of " +
        std::to_string(identity.Components.cols()) + " components");
    }
    novel.Coefficients = ToEigen(coefficients);
    novel.Head = identity.Shape(novel.Coefficients);
    return novel;
  }
  const Eigen::VectorXd faceShape = articulate::ShapeVectorOf(face);
  if (inCorrespondence)
  {
    if (faceShape.size() != identity.Mean.size())
    {
      throw std::runtime_error("the novel face has " + std::to_string(face->GetNumberOfPoints()) +
        " vertices, the identity model " + std::to_string(identity.Mean.size() / 3) +
        ": it is not in correspondence (give its landmark map to fit it instead)");
    }
    // As it is: a head in correspondence is in the heads' frame, and
    // aligning it again would turn identity (a longer jaw) into pose.
    novel.Head = faceShape;
    novel.Coefficients = identity.Components.transpose() * (novel.Head - identity.Mean);
    return novel;
  }
  const articulate::FaceFeatures features =
    articulate::ReadFaceFeatures(articulate::LandmarkMapText(face, landmarkFile, "the novel face"),
      landmarkFile.empty() ? "the novel face's landmark map" : landmarkFile, face->GetNumberOfPoints());
  // In mm, as the landmark map's units_to_mm says (its features are).
  const Eigen::Matrix3Xd facePoints = articulate::PointsOf(faceShape) * features.ToMillimetres;
  const articulate::IdentityFitResult fit = articulate::FitIdentity(
    identity, facePoints, features.PointsOf(faceShape), fitOptions, articulate::SurfaceVertices(face));
  novel.FitRMS = fit.RMS;
  novel.Coefficients = fit.Coefficients;
  novel.Head = identity.Shape(novel.Coefficients);
  return novel;
}

void CheckFinite(vtkPolyData* mesh, const std::string& what)
{
  if (!mesh || mesh->GetNumberOfPoints() == 0 || mesh->GetNumberOfPolys() == 0)
  {
    throw std::runtime_error(what + " has no surface (no points or no polygons)");
  }
  if (!articulate::ShapeVectorOf(mesh).allFinite())
  {
    throw std::runtime_error(what + " has NaN or infinite coordinates");
  }
}
} // namespace

vtkIdentityTransfer::vtkIdentityTransfer()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(2);
}

void vtkIdentityTransfer::SetIdentityCoefficients(const std::vector<double>& coefficients)
{
  this->IdentityCoefficients = coefficients;
  this->Modified();
}

void vtkIdentityTransfer::SetNeutralCoefficients(const std::vector<double>& coefficients)
{
  this->NeutralCoefficients = coefficients;
  this->Modified();
}

int vtkIdentityTransfer::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 2)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkIdentityTransfer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->ErrorMessage.clear();
  try
  {
    vtkPolyData* model = vtkPolyData::GetData(inputVector[0], 0);
    vtkPolyData* identity = vtkPolyData::GetData(inputVector[1], 0);
    vtkPolyData* face =
      inputVector[2]->GetNumberOfInformationObjects() > 0 ? vtkPolyData::GetData(inputVector[2], 0) : nullptr;
    CheckFinite(model, "the viseme model");
    CheckFinite(identity, "the identity model");
    const articulate::WeightedPCABasis basis = articulate::PolyDataToBasis(model);
    const articulate::IdentityBasis identityBasis = articulate::IdentityBasisOf(identity);

    // The viseme model's neutral face V_viseme, fitted into the identity model.
    articulate::IdentityFitOptions fitOptions;
    fitOptions.NoiseDeviation = this->NoiseDeviation;
    fitOptions.OutlierDistance = this->OutlierDistance;
    const articulate::NeutralFaceFit neutralFit = articulate::FitNeutralFace(
      model, basis, identityBasis, this->NeutralCoefficients, this->ModelLandmarksFileName, fitOptions);
    articulate::IdentityFitResult fit = neutralFit.Fit;
    const Eigen::Matrix3Xd visemeFace = articulate::PointsOf(neutralFit.Neutral);
    if (this->Mapping == CYLINDRICAL_FLOW)
    {
      // About the vertical axis through the identity model's mean head.
      const Eigen::Matrix3Xd meanHead = articulate::PointsOf(identityBasis.Mean);
      const Eigen::Vector2d axis(meanHead.row(0).mean(), meanHead.row(2).mean());
      const Eigen::Matrix3Xd placed =
        (fit.FaceToModel.topLeftCorner<3, 3>() * visemeFace).colwise() + fit.FaceToModel.topRightCorner<3, 1>();
      fit.Mapping = articulate::CylindricalCorrespondence(placed, articulate::TrianglesOf(model),
        identityBasis.Shape(fit.Coefficients), identityBasis.Surface, axis);
    }
    this->VisemeFitRMS = fit.RMS;
    this->VisemeMappedFraction = static_cast<double>(fit.MappedVertices) / static_cast<double>(visemeFace.cols());
    const Eigen::VectorXd visemeHead = identityBasis.Shape(fit.Coefficients);

    // The novel person's head S_novel (Eq. 9.1).
    if (face)
    {
      CheckFinite(face, "the novel face");
    }
    const NovelPerson novel = NovelPersonOf(face, this->FaceInCorrespondence, this->FaceLandmarksFileName,
      this->IdentityCoefficients, identityBasis, fitOptions);
    const Eigen::VectorXd& novelHead = novel.Head;
    this->FaceFitRMS = novel.FitRMS;
    this->FaceMahalanobis = articulate::MahalanobisDistance(identityBasis, novel.Coefficients);
    this->FaceCoefficients.assign(novel.Coefficients.data(), novel.Coefficients.data() + novel.Coefficients.size());
    const double far = this->FarIdentityDistance > 0
      ? this->FarIdentityDistance
      : std::sqrt(static_cast<double>(identityBasis.Components.cols())) + FarMargin;
    this->FaceIsFar = this->FaceMahalanobis > far;
    if (this->FaceIsFar)
    {
      vtkWarningMacro(<< "the novel identity lies far outside the identity model (Mahalanobis distance "
                      << this->FaceMahalanobis << ", more than " << far << "): its face is extrapolated");
    }

    // Eq. 9.6, and the components in proportion to the new face.
    const Eigen::Matrix3Xd morph = articulate::MorphOnFace(fit, visemeFace, visemeHead, novelHead);
    const Eigen::Matrix3Xd novelFace = visemeFace + morph;
    const Eigen::Matrix3Xd mean = articulate::PointsOf(basis.Mean);
    Eigen::Matrix3Xd newMean = mean + morph;
    vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
    output->DeepCopy(model);
    if (this->Method == LOCAL_FRAMES)
    {
      const std::vector<Eigen::Matrix3d> maps = articulate::LocalLinearMaps(visemeFace, novelFace, this->FrameRadius, this->MorphSmoothing);
      for (Eigen::Index i = 0; i < mean.cols(); ++i)
      {
        newMean.col(i) = novelFace.col(i) - maps[static_cast<std::size_t>(i)] * (visemeFace.col(i) - mean.col(i));
      }
      for (Eigen::Index k = 0; k < basis.GetNumberOfComponents(); ++k)
      {
        vtkDataArray* component =
          output->GetPointData()->GetArray(articulate::ComponentArrayName(static_cast<int>(k)).c_str());
        for (vtkIdType i = 0; i < component->GetNumberOfTuples(); ++i)
        {
          double u[3];
          component->GetTuple(i, u);
          const Eigen::Vector3d mapped = maps[static_cast<std::size_t>(i)] * Eigen::Vector3d(u[0], u[1], u[2]);
          component->SetTuple(i, mapped.data());
        }
      }
    }
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(newMean.cols());
    for (Eigen::Index i = 0; i < newMean.cols(); ++i)
    {
      points->SetPoint(i, newMean(0, i), newMean(1, i), newMean(2, i));
    }
    output->SetPoints(points);
    vtkNew<vtkStringArray> method;
    method->SetName("IdentityTransfer");
    method->InsertNextValue(this->Method == LOCAL_FRAMES ? "local-frames" : "naive");
    output->GetFieldData()->AddArray(method);

    vtkPolyData* neutralOut = vtkPolyData::GetData(outputVector, 1);
    articulate::ShapeToPolyData(
      model, Eigen::Map<const Eigen::VectorXd>(novelFace.data(), novelFace.size()), neutralOut);
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  return 1;
}

void vtkIdentityTransfer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << (this->Method == LOCAL_FRAMES ? "LOCAL_FRAMES" : "NAIVE") << "\n";
  os << indent << "Mapping: " << (this->Mapping == CYLINDRICAL_FLOW ? "CYLINDRICAL_FLOW" : "CLOSEST_POINTS") << "\n";
  os << indent << "FrameRadius: " << this->FrameRadius << "\n";
  os << indent << "MorphSmoothing: " << this->MorphSmoothing << "\n";
  os << indent << "ModelLandmarksFileName: " << this->ModelLandmarksFileName << "\n";
  os << indent << "FaceLandmarksFileName: " << this->FaceLandmarksFileName << "\n";
  os << indent << "FaceInCorrespondence: " << this->FaceInCorrespondence << "\n";
  os << indent << "NoiseDeviation: " << this->NoiseDeviation << "\n";
  os << indent << "OutlierDistance: " << this->OutlierDistance << "\n";
}
