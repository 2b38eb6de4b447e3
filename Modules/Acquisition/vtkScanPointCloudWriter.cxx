#include "vtkScanPointCloudWriter.h"

#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateTimeSteps.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkScanSequenceReader.h"

#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkScanPointCloudWriter);

int vtkScanPointCloudWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

void vtkScanPointCloudWriter::WriteData()
{
  this->ErrorMessage.clear();
  try
  {
    if (this->FileName.empty())
    {
      throw std::runtime_error("no FileName to write the point cloud to");
    }
    vtkImageData* frame = vtkImageData::SafeDownCast(this->GetInput());
    vtkDataArray* coordinates =
      frame ? frame->GetPointData()->GetArray(articulate::names::Coordinates) : nullptr;
    vtkDataArray* valid = frame ? frame->GetPointData()->GetArray(articulate::names::Valid) : nullptr;
    vtkDataArray* texture = frame ? frame->GetPointData()->GetArray(articulate::names::Texture) : nullptr;
    if (!coordinates || coordinates->GetNumberOfComponents() != 3 || !valid)
    {
      throw std::runtime_error(this->FileName + ": the input is not a triangulated scan frame (Coordinates, Valid)");
    }
    const int width = frame->GetDimensions()[0], height = frame->GetDimensions()[1];
    std::vector<float> points; // x y z intensity, camera row 0 first
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int v = 0; v < height; ++v)
    {
      // Upright storage: camera row v is VTK row height - 1 - v.
      for (int u = 0; u < width; ++u)
      {
        const vtkIdType k = static_cast<vtkIdType>(height - 1 - v) * width + u;
        const bool ok = valid->GetTuple1(k) != 0;
        if (!ok && !this->Organized)
        {
          continue;
        }
        for (int c = 0; c < 3; ++c)
        {
          points.push_back(ok ? static_cast<float>(coordinates->GetComponent(k, c)) : nan);
        }
        points.push_back(texture ? static_cast<float>(texture->GetTuple1(k)) : 0.0f);
      }
    }
    const std::size_t n = points.size() / 4;
    std::ostringstream out;
    out << "# .PCD v0.7 - Point Cloud Data file format (Articulate scan frame, mm)\n"
        << "VERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
        << "WIDTH " << (this->Organized ? width : static_cast<long>(n)) << "\n"
        << "HEIGHT " << (this->Organized ? height : 1) << "\n"
        << "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << n << "\n"
        << "DATA " << (this->Binary ? "binary" : "ascii") << "\n";
    std::string bytes = out.str();
    if (this->Binary)
    {
      const std::size_t at = bytes.size();
      bytes.resize(at + points.size() * sizeof(float));
      std::memcpy(&bytes[at], points.data(), points.size() * sizeof(float));
    }
    else
    {
      std::ostringstream text;
      text.precision(9);
      for (std::size_t i = 0; i < n; ++i)
      {
        for (int c = 0; c < 4; ++c)
        {
          const float x = points[4 * i + c];
          if (x != x)
          {
            text << "nan";
          }
          else
          {
            text << x;
          }
          text << (c == 3 ? '\n' : ' ');
        }
      }
      bytes += text.str();
    }
    articulate::WriteFileAtomically(this->FileName, bytes);
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    vtkErrorMacro(<< this->ErrorMessage);
  }
}

bool vtkScanPointCloudWriter::WriteSequence(const std::string& folder)
{
  this->ErrorMessage.clear();
  this->NumberOfWrittenFrames = 0;
  const std::string fileName = this->FileName;
  try
  {
    vtkAlgorithmOutput* connection = this->GetInputConnection(0, 0);
    const std::vector<double> times = articulate::TimeStepsOf(connection);
    if (!connection || times.empty())
    {
      throw std::runtime_error(folder + ": the input is not a scan sequence (no time steps)");
    }
    vtkAlgorithm* producer = connection->GetProducer();
    // The folder may not be, or hold, the sequence it is made from (a .pvd's
    // frame folder is the toolkit's own, so Force would not protect it).
    if (auto* sequence = vtkScanSequenceReader::SafeDownCast(producer))
    {
      std::vector<std::string> inputs{ sequence->GetFileName() };
      for (int f = 0; f < sequence->GetNumberOfFrames(); ++f)
      {
        inputs.push_back(sequence->GetFramePath(f));
      }
      articulate::CheckOutputAgainstInputs(folder, inputs);
    }
    articulate::TemporaryFolder output(folder, "vtkScanPointCloudWriter", this->Force);
    for (std::size_t f = 0; f < times.size(); ++f)
    {
      if (!producer->UpdateTimeStep(times[f]))
      {
        throw std::runtime_error(folder + ": frame " + std::to_string(f) + " of the sequence could not be read");
      }
      char name[32];
      std::snprintf(name, sizeof(name), "/frame_%05zu.pcd", f);
      this->FileName = output.GetPath() + name;
      this->WriteData();
      if (!this->ErrorMessage.empty())
      {
        throw std::runtime_error(this->ErrorMessage);
      }
      ++this->NumberOfWrittenFrames;
      double progress = (f + 1.0) / static_cast<double>(times.size());
      this->InvokeEvent(vtkCommand::ProgressEvent, &progress);
    }
    output.Commit();
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
  }
  this->FileName = fileName;
  return this->ErrorMessage.empty();
}

void vtkScanPointCloudWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Organized: " << this->Organized << "\n";
  os << indent << "Binary: " << this->Binary << "\n";
  os << indent << "Force: " << this->Force << "\n";
}
