#include "vtkRigidHeadAlignment.h"

#include "vtkArticulateArrayNames.h"
#include "vtkArticulateTSV.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPhonemeSegmentFormats.h"
#include "vtkPointData.h"
#include "vtkScanPreprocessing.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <stdexcept>

vtkStandardNewMacro(vtkRigidHeadAlignment);

namespace
{
// frame -> marker -> x y z of the rigid markers of a markers.tsv file.
std::map<int, std::map<int, std::vector<double>>> ReadRigidMarkers(const std::string& file)
{
  const auto table = articulate::ParseTSV(articulate::ReadFileBytes(file), file);
  std::map<int, std::map<int, std::vector<double>>> markers;
  for (std::size_t r = 0; r < table.Rows.size(); ++r)
  {
    if (table.Get(r, "rigid") != "1")
    {
      continue;
    }
    markers[std::stoi(table.Get(r, "frame"))][std::stoi(table.Get(r, "marker"))] = { std::stod(table.Get(r, "x")),
      std::stod(table.Get(r, "y")), std::stod(table.Get(r, "z")) };
  }
  return markers;
}
} // namespace

int vtkRigidHeadAlignment::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  this->ErrorMessage.clear();
  try
  {
    vtkDataArray* coordinates = input ? input->GetPointData()->GetArray(articulate::names::Coordinates) : nullptr;
    if (!coordinates || coordinates->GetNumberOfComponents() != 3)
    {
      throw std::runtime_error("the input is not a scan frame (no Coordinates)");
    }
    if (this->TablesTime != this->GetMTime())
    {
      this->Tables.clear(); // a file name changed: read again
      this->TablesTime = this->GetMTime();
    }
    for (const std::string* file : { &this->MarkersFileName, &this->ReferenceMarkersFileName })
    {
      if (file->empty())
      {
        throw std::runtime_error("MarkersFileName and ReferenceMarkersFileName are both needed");
      }
      if (!this->Tables.count(*file))
      {
        this->Tables[*file] = ReadRigidMarkers(*file);
      }
    }
    int frame = 0;
    if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      frame = static_cast<int>(std::lround(outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()) * this->FrameRate));
    }
    const auto& mine = this->Tables[this->MarkersFileName];
    const auto& reference = this->Tables[this->ReferenceMarkersFileName];
    const auto here = mine.find(frame);
    const auto there = reference.find(this->ReferenceFrame);
    if (here == mine.end() || there == reference.end())
    {
      throw std::runtime_error((here == mine.end() ? this->MarkersFileName + ": no rigid markers for frame " + std::to_string(frame)
                                                   : this->ReferenceMarkersFileName + ": no rigid markers for frame " +
                                   std::to_string(this->ReferenceFrame)));
    }
    std::vector<std::array<double, 3>> from, to;
    for (const auto& m : here->second)
    {
      const auto other = there->second.find(m.first);
      if (other != there->second.end())
      {
        from.push_back({ m.second[0], m.second[1], m.second[2] });
        to.push_back({ other->second[0], other->second[1], other->second[2] });
      }
    }
    if (from.size() < 3)
    {
      throw std::runtime_error("frame " + std::to_string(frame) + ": " + std::to_string(from.size()) +
        " rigid markers in common with the reference, absolute orientation needs 3");
    }
    const auto similarity = articulate::AbsoluteOrientation(from, to, this->EstimateScale);
    output->ShallowCopy(input);
    vtkNew<vtkDoubleArray> aligned;
    aligned->SetName(articulate::names::Coordinates);
    aligned->SetNumberOfComponents(3);
    aligned->SetNumberOfTuples(coordinates->GetNumberOfTuples());
    const double* M = similarity.Matrix;
    for (vtkIdType k = 0; k < coordinates->GetNumberOfTuples(); ++k)
    {
      double p[3], q[3];
      coordinates->GetTuple(k, p);
      for (int r = 0; r < 3; ++r)
      {
        q[r] = M[4 * r] * p[0] + M[4 * r + 1] * p[1] + M[4 * r + 2] * p[2] + M[4 * r + 3];
      }
      aligned->SetTuple(k, q);
    }
    output->GetPointData()->AddArray(aligned);
    vtkNew<vtkDoubleArray> matrix;
    matrix->SetName("RigidAlignment");
    for (int i = 0; i < 12; ++i)
    {
      matrix->InsertNextValue(M[i]);
    }
    output->GetFieldData()->AddArray(matrix);
    for (const auto& entry : { std::make_pair("AlignmentScale", similarity.Scale), std::make_pair("AlignmentResidual", similarity.Residual) })
    {
      vtkNew<vtkDoubleArray> value;
      value->SetName(entry.first);
      value->InsertNextValue(entry.second);
      output->GetFieldData()->AddArray(value);
    }
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    vtkErrorMacro(<< this->ErrorMessage);
    output->Initialize();
    return 0;
  }
  return 1;
}

void vtkRigidHeadAlignment::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MarkersFileName: " << this->MarkersFileName << "\n";
  os << indent << "ReferenceMarkersFileName: " << this->ReferenceMarkersFileName << "\n";
  os << indent << "ReferenceFrame: " << this->ReferenceFrame << "\n";
  os << indent << "EstimateScale: " << this->EstimateScale << "\n";
  os << indent << "FrameRate: " << this->FrameRate << "\n";
}
