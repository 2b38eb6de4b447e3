#include "vtkMorphableModelWriter.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCorpusLayout.h"
#include "ArticulateJSON.h"
#include "ExpressionVector.h"
#include "MorphableModel.h"
#include "vtkAlgorithmOutput.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkXMLPolyDataWriter.h"

#include <stdexcept>

vtkStandardNewMacro(vtkMorphableModelWriter);

vtkMorphableModelWriter::vtkMorphableModelWriter()
{
  this->SetNumberOfOutputPorts(0);
}

int vtkMorphableModelWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

bool vtkMorphableModelWriter::Write()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    const std::size_t dot = this->FileName.rfind(".vtp");
    if (this->FileName.empty() || dot == std::string::npos || dot + 4 != this->FileName.size())
    {
      throw std::runtime_error("'" + this->FileName + "': the model's file name must end in .vtp");
    }
    vtkAlgorithmOutput* connection = this->GetInputConnection(0, 0);
    if (!connection)
    {
      throw std::runtime_error(this->FileName + ": no model to write");
    }
    connection->GetProducer()->Update(connection->GetIndex());
    vtkPolyData* model = vtkPolyData::SafeDownCast(connection->GetProducer()->GetOutputDataObject(connection->GetIndex()));
    const WeightedPCABasis basis = PolyDataToBasis(model);
    const std::vector<TrainingFrame> training = TrainingFramesOf(model);

    AtomicFile mesh(this->FileName);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(model);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToLZ4();
    writer->SetFileName(mesh.GetTemporaryPath().c_str());
    if (!writer->Write())
    {
      throw std::runtime_error(this->FileName + ": cannot write (disk full?)");
    }
    json::Value side;
    side["format"] = "articulate-model";
    side["version"] = 1;
    side["components"] = basis.GetNumberOfComponents();
    side["vertices"] = basis.Mean.size() / 3;
    side["region"] = this->RegionDescription;
    side["region_vertices"] = (basis.VertexWeights.array() > 0).count();
    side["method"] = this->MethodDescription;
    side["samples"] = basis.NumberOfSamples;
    side["total_variance_mm2"] = basis.TotalVariance;
    const Eigen::VectorXd cumulative = basis.CumulativeVariance();
    side["variances_mm2"] = std::vector<double>(basis.Variances.data(), basis.Variances.data() + basis.Variances.size());
    side["cumulative_variance"] = std::vector<double>(cumulative.data(), cumulative.data() + cumulative.size());
    side["singular_values"] =
      std::vector<double>(basis.SingularValues.data(), basis.SingularValues.data() + basis.SingularValues.size());
    json::Value frames = json::Value::array();
    for (const auto& t : training)
    {
      frames.push_back({ { "sequence", t.Sequence }, { "frame", t.Frame } });
    }
    side["training_frames"] = frames;
    json::Value expressions = json::Value::array();
    auto* names = vtkStringArray::SafeDownCast(model->GetFieldData()->GetAbstractArray("ExpressionNames"));
    vtkDataArray* peaks = model->GetFieldData()->GetArray("ExpressionPeakFrames");
    vtkDataArray* rms = model->GetFieldData()->GetArray("ExpressionRMS");
    for (vtkIdType i = 0; names && peaks && rms && i < names->GetNumberOfValues(); ++i)
    {
      expressions.push_back({ { "name", names->GetValue(i) }, { "array", ExpressionArrayName(names->GetValue(i)) },
        { "peak_frame", static_cast<int>(peaks->GetTuple1(i)) }, { "rms_mm", rms->GetTuple1(i) } });
    }
    side["expressions"] = expressions;
    side["provenance"] = { { "corpus", this->Corpus }, { "command_line", this->CommandLine },
      { "toolkit", std::string("articulate ") + ARTICULATE_VERSION } };
    const std::string sideFile = layout::ModelSideFile(this->FileName);
    AtomicFile sideOutput(sideFile);
    WriteFileAtomically(sideOutput.GetTemporaryPath(), side.dump(2) + "\n");
    mesh.Commit();
    sideOutput.Commit();
  }) != 0;
}

void vtkMorphableModelWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "RegionDescription: " << this->RegionDescription << "\n";
  os << indent << "Corpus: " << this->Corpus << "\n";
}
