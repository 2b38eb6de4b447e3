#include "vtkRegistrationAccuracy.h"

#include "RegisteredVertexTruth.h"
#include "TruthLipReference.h"
#include "vtkSynthesisEvaluation.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCollectionFile.h"
#include "ArticulateCorpusLayout.h"
#include "vtkCorpusManifest.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <Eigen/Core>

#include <cmath>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkRegistrationAccuracy);

void vtkRegistrationAccuracy::SetVertexWeights(vtkDataArray* weights)
{
  this->VertexWeights = weights;
  this->Modified();
}

bool vtkRegistrationAccuracy::Run()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    RegisteredVertexTruth truth(this->Corpus);
    std::vector<long long> vertices;
    for (long long v = 0; v < truth.GetNumberOfVertices(); ++v)
    {
      if (!this->VertexWeights || (v < this->VertexWeights->GetNumberOfTuples() && this->VertexWeights->GetTuple1(v) > 0))
      {
        vertices.push_back(v);
      }
    }
    std::vector<std::string> ids;
    if (this->SequenceId.empty())
    {
      vtkNew<vtkCorpusManifest> manifest;
      if (!manifest->Read(layout::Manifest(this->Corpus).c_str()))
      {
        throw std::runtime_error(manifest->GetErrorMessage());
      }
      for (int i = 0; i < manifest->GetNumberOfSequences(); ++i)
      {
        ids.push_back(manifest->GetSequenceId(i));
      }
    }
    else
    {
      ids.push_back(this->SequenceId);
    }
    double squares = 0.0;
    long long found = 0, missed = 0;
    int measured = 0;
    for (const std::string& id : ids)
    {
      const std::string framesFile = layout::RegisteredFrames(this->Corpus, id);
      const std::vector<CollectionEntry> frames = ReadCollection(framesFile);
      const int truthFrames = truth.GetNumberOfFrames(id);
      for (int f = 0; f < static_cast<int>(frames.size()) && f < truthFrames; f += this->FrameStep)
      {
        const Eigen::MatrixXd expected = truth.TruePositions(id, f, vertices, this->MatchTolerance);
        const vtkSmartPointer<vtkPolyData> mesh =
          ReadRegisteredMesh(ParentFolder(framesFile) + "/" + frames[static_cast<std::size_t>(f)].File);
        for (std::size_t i = 0; i < vertices.size(); ++i)
        {
          if (!expected.row(static_cast<Eigen::Index>(i)).allFinite())
          {
            ++missed;
            continue;
          }
          squares += (Eigen::Vector3d(mesh->GetPoint(vertices[i])) - expected.row(static_cast<Eigen::Index>(i)).transpose())
                       .squaredNorm();
          ++found;
        }
        ++measured;
      }
    }
    this->NumberOfFrames = measured;
    this->RMS = std::sqrt(squares / std::max(1LL, found));
    this->Seen = static_cast<double>(found) / std::max(1LL, found + missed);
  }) != 0;
}

void vtkRegistrationAccuracy::SetTruthReference(vtkSynthesisEvaluation* evaluation, const char* corpus)
{
  if (evaluation)
  {
    evaluation->SetReferenceFunction(corpus ? articulate::TruthLipReference(corpus) : articulate::synthesis::LipReference());
  }
}

void vtkRegistrationAccuracy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Corpus: " << this->Corpus << "\n";
  os << indent << "SequenceId: " << this->SequenceId << "\n";
  os << indent << "FrameStep: " << this->FrameStep << "\n";
  os << indent << "MatchTolerance: " << this->MatchTolerance << "\n";
}
