#include "vtkSynthesisEvaluation.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateCorpusLayout.h"
#include "LipTrajectories.h"
#include "MorphableModel.h"
#include "SynthesisEvaluation.h"
#include "vtkCoefficientTableReader.h"
#include "vtkCorpusManifest.h"
#include "vtkDelimitedTableReader.h"
#include "vtkMorphableModelReader.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <stdexcept>

vtkStandardNewMacro(vtkSynthesisEvaluation);

namespace
{
void Check(const char* error)
{
  if (error && *error)
  {
    throw std::runtime_error(error);
  }
}
} // namespace

double vtkSynthesisEvaluation::GetLVE(int method) const
{
  return method >= 0 && method < 3 ? this->LVE[method] : 0.0;
}

double vtkSynthesisEvaluation::GetMeanVertexError(int method) const
{
  return method >= 0 && method < 3 ? this->MeanVertexError[method] : 0.0;
}

double vtkSynthesisEvaluation::GetSeconds(int method) const
{
  return method >= 0 && method < 3 ? this->Seconds[method] : 0.0;
}

bool vtkSynthesisEvaluation::Run()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    const std::string model = this->ModelDirectory.empty() ? layout::ModelFolder(this->Corpus) : this->ModelDirectory;
    const std::string analysis =
      this->AnalysisDirectory.empty() ? layout::AnalysisFolder(this->Corpus) : this->AnalysisDirectory;
    vtkNew<vtkCorpusManifest> manifest;
    if (!manifest->Read(layout::Manifest(this->Corpus)))
    {
      throw std::runtime_error(manifest->GetErrorMessage());
    }
    vtkNew<vtkMorphableModelReader> modelReader;
    modelReader->SetFileName(layout::ModelMesh(model).c_str());
    vtkNew<vtkCoefficientTableReader> coefficients;
    coefficients->SetFileName(layout::Coefficients(model).c_str());
    vtkNew<vtkDelimitedTableReader> visemes;
    visemes->SetFileName(layout::VisemeTable(analysis).c_str());
    visemes->AddTextColumn(names::Code);
    visemes->AddTextColumn(names::Phoneme);
    for (vtkAlgorithm* reader : { static_cast<vtkAlgorithm*>(modelReader), static_cast<vtkAlgorithm*>(coefficients),
           static_cast<vtkAlgorithm*>(visemes) })
    {
      QuietMessages(reader);
      reader->Update();
    }
    Check(modelReader->GetErrorMessage());
    Check(coefficients->GetErrorMessage());
    Check(visemes->GetErrorMessage());
    const WeightedPCABasis basis = PolyDataToBasis(modelReader->GetOutput());
    std::vector<Eigen::Index> lipVertices(this->LipVertices.begin(), this->LipVertices.end());
    if (lipVertices.empty())
    {
      lipVertices = lips::SelectLipVertices(basis, this->NumberOfLipVertices);
    }
    for (Eigen::Index v : lipVertices)
    {
      if (v < 0 || 3 * v >= basis.Mean.size())
      {
        throw std::runtime_error("lip vertex " + std::to_string(v) + " is not one of the model's");
      }
    }
    synthesis::EvaluationOptions options;
    options.Step = this->Step;
    options.CorpusDivisor = this->CorpusDivisor;
    options.Concatenation = static_cast<synthesis::ConcatenationCost>(this->ConcatenationCost);
    options.Reference = this->ReferenceFunction ? this->ReferenceFunction
      : this->Reference == REGISTERED          ? synthesis::RegisteredLipReference(this->Corpus)
                                               : synthesis::LipReference();
    const synthesis::EvaluationResult result = synthesis::LeaveOneOut(synthesis::FrameRowsOf(coefficients->GetOutput()),
      synthesis::CodesOf(visemes->GetOutput()), basis, lipVertices, manifest->GetScanFrameRate(), options);
    for (int m = 0; m < synthesis::NumberOfMethods; ++m)
    {
      this->LVE[m] = result.LVE[m];
      this->MeanVertexError[m] = result.MeanVertexError[m];
      this->Seconds[m] = result.Seconds[m];
    }
    this->NumberOfHeldOut = result.HeldOut;
    this->NumberOfFrames = result.Frames;
  }) != 0;
}

void vtkSynthesisEvaluation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Corpus: " << this->Corpus << "\n";
  os << indent << "Step: " << this->Step << "\n";
  os << indent << "NumberOfLipVertices: " << this->NumberOfLipVertices << "\n";
  os << indent << "CorpusDivisor: " << this->CorpusDivisor << "\n";
  os << indent << "ConcatenationCost: " << this->ConcatenationCost << "\n";
  os << indent << "Reference: " << (this->Reference == REGISTERED ? "registered" : "projected") << "\n";
}
