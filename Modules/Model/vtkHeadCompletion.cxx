#include "vtkHeadCompletion.h"

#include "HeadCompletion.h"
#include "IdentityFit.h"
#include "MorphableModel.h"

#include "ArticulateArrayNames.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <stdexcept>

vtkStandardNewMacro(vtkHeadCompletion);

vtkHeadCompletion::vtkHeadCompletion()
{
  this->SetNumberOfInputPorts(2);
}

void vtkHeadCompletion::SetNeutralCoefficients(const std::vector<double>& coefficients)
{
  this->NeutralCoefficients = coefficients;
  this->Modified();
}

int vtkHeadCompletion::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->ErrorMessage.clear();
  try
  {
    vtkPolyData* model = vtkPolyData::GetData(inputVector[0], 0);
    vtkPolyData* identity = vtkPolyData::GetData(inputVector[1], 0);
    if (!model || model->GetNumberOfPolys() == 0)
    {
      throw std::runtime_error("the viseme model has no surface (no polygons)");
    }
    if (!identity)
    {
      throw std::runtime_error("no identity model");
    }
    const articulate::WeightedPCABasis basis = articulate::PolyDataToBasis(model);
    const articulate::IdentityBasis identityBasis = articulate::IdentityBasisOf(identity);
    const articulate::NeutralFaceFit neutralFit =
      articulate::FitNeutralFace(model, basis, identityBasis, this->NeutralCoefficients, this->ModelLandmarksFileName);
    const articulate::IdentityFitResult& fit = neutralFit.Fit;
    const Eigen::Matrix3Xd face = articulate::PointsOf(neutralFit.Neutral);
    this->FitRMS = fit.RMS;
    const Eigen::VectorXd head = identityBasis.Shape(fit.Coefficients);
    const Eigen::Matrix3d linear = fit.FaceToModel.topLeftCorner<3, 3>();
    const Eigen::Vector3d shift = fit.FaceToModel.topRightCorner<3, 1>();
    const Eigen::Matrix3Xd placed = (linear * face).colwise() + shift;
    articulate::HeadCompletionOptions options;
    options.BorderWidth = this->BorderWidth;
    options.ProjectionTolerance = this->ProjectionTolerance;
    options.BackBlendDistance = this->BackBlendDistance;
    const articulate::HeadCompletionWeights weights =
      articulate::CompletionWeights(head, placed, articulate::TrianglesOf(model), options);

    // The completed model, in the viseme model's frame: the face's share of
    // every vertex moves with the components, the head's stays.
    const Eigen::Matrix3d back = linear.inverse();
    const Eigen::Index n = head.size() / 3, l = basis.GetNumberOfComponents();
    articulate::WeightedPCABasis completed = basis;
    completed.Mean.resize(3 * n);
    completed.VertexWeights.resize(n);
    completed.Components.resize(3 * n, l);
    std::vector<double> texture(static_cast<std::size_t>(n), 0.0);
    auto* faceTexture = model->GetPointData()->GetArray(articulate::names::MeanTexture);
    double meanTexture = 0.0;
    for (vtkIdType i = 0; faceTexture && i < faceTexture->GetNumberOfTuples(); ++i)
    {
      meanTexture += faceTexture->GetTuple1(i) / static_cast<double>(faceTexture->GetNumberOfTuples());
    }
    vtkNew<vtkDoubleArray> share;
    share->SetName("FaceShare");
    share->SetNumberOfValues(n);
    Eigen::Index fromFace = 0;
    for (Eigen::Index j = 0; j < n; ++j)
    {
      const auto u = static_cast<std::size_t>(j);
      const double w = weights.FaceShare[u], b = weights.MeanShare[u];
      const Eigen::Vector3d headPoint = (1.0 - b) * head.segment<3>(3 * j) + b * identityBasis.Mean.segment<3>(3 * j);
      Eigen::Vector3d point = back * (headPoint - shift);
      double region = 0.0, albedo = meanTexture;
      completed.Components.middleRows<3>(3 * j).setZero();
      if (w > 0)
      {
        const articulate::SurfacePoint& s = weights.OnFace[u];
        point = w * s.On(basis.Mean) + (1.0 - w) * point;
        for (int k = 0; k < 3; ++k)
        {
          const Eigen::Index v = s.Vertices[static_cast<std::size_t>(k)];
          const double sw = s.Weights[static_cast<std::size_t>(k)];
          completed.Components.middleRows<3>(3 * j) += w * sw * basis.Components.middleRows<3>(3 * v);
          region += sw * basis.VertexWeights[v];
          albedo += faceTexture ? w * sw * (faceTexture->GetTuple1(v) - meanTexture) : 0.0;
        }
        fromFace += w >= 1.0 ? 1 : 0;
      }
      completed.Mean.segment<3>(3 * j) = point;
      completed.VertexWeights[j] = w * region;
      texture[u] = albedo;
      share->SetValue(j, w);
    }
    this->FaceFraction = static_cast<double>(fromFace) / static_cast<double>(n);
    completed.UpdateReducedComponents();
    vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
    articulate::BasisToPolyData(
      completed, faceTexture ? texture : std::vector<double>{}, articulate::TrainingFramesOf(model), identity, output);
    output->GetPointData()->AddArray(share);
    vtkNew<vtkStringArray> kind;
    kind->SetName("HeadCompletion");
    kind->InsertNextValue("pasted onto the identity model's fitted head (thesis 9.1)");
    output->GetFieldData()->AddArray(kind);
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  return 1;
}

void vtkHeadCompletion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ModelLandmarksFileName: " << this->ModelLandmarksFileName << "\n";
  os << indent << "BorderWidth: " << this->BorderWidth << "\n";
  os << indent << "ProjectionTolerance: " << this->ProjectionTolerance << "\n";
  os << indent << "BackBlendDistance: " << this->BackBlendDistance << "\n";
}
