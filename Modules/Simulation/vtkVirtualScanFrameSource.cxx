#include "vtkVirtualScanFrameSource.h"

#include "ArticulateArrayNames.h"
#include "ParametricHead.h"
#include "VirtualScanner.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

vtkStandardNewMacro(vtkVirtualScanFrameSource);

vtkVirtualScanFrameSource::vtkVirtualScanFrameSource()
  : HeadPose(vtkMatrix4x4::New())
{
  GetDefaultHeadPose(this->HeadPose);
}

vtkVirtualScanFrameSource::~vtkVirtualScanFrameSource()
{
  this->HeadPose->Delete();
}

void vtkVirtualScanFrameSource::GetDefaultHeadPose(vtkMatrix4x4* pose)
{
  const double m[16] = { 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, -1, 400, 0, 0, 0, 1 };
  pose->DeepCopy(m);
}

void vtkVirtualScanFrameSource::SetHeadPose(vtkMatrix4x4* pose)
{
  if (pose)
  {
    this->HeadPose->DeepCopy(pose);
    this->Modified();
  }
}

vtkMatrix4x4* vtkVirtualScanFrameSource::GetHeadPose()
{
  return this->HeadPose;
}

vtkMTimeType vtkVirtualScanFrameSource::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->HeadPose->GetMTime());
}

int vtkVirtualScanFrameSource::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkVirtualScanFrameSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* out = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->ImageSize[0] - 1, 0, this->ImageSize[1] - 1, 0, 0 };
  out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

int vtkVirtualScanFrameSource::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* mesh = vtkPolyData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  if (this->ImageSize[0] < 32 || this->ImageSize[1] < 24 || this->ImageSize[0] % 2 || this->ImageSize[1] % 2)
  {
    vtkErrorMacro(<< "image size " << this->ImageSize[0] << "x" << this->ImageSize[1]
                  << " is not an even size of at least 32x24");
    return 0;
  }
  if (!mesh || !mesh->GetPoints() || mesh->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro(<< "no face mesh (polygons) on the input");
    return 0;
  }
  std::vector<articulate::Vector3> points(static_cast<std::size_t>(mesh->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[4] = { 0, 0, 0, 1 }, q[4];
    mesh->GetPoint(i, p);
    this->HeadPose->MultiplyPoint(p, q);
    points[static_cast<std::size_t>(i)] = { q[0], q[1], q[2] };
  }
  std::vector<std::vector<long long>> cells;
  vtkCellArray* polys = mesh->GetPolys();
  polys->InitTraversal();
  vtkIdType count;
  const vtkIdType* ids;
  while (polys->GetNextCell(count, ids))
  {
    cells.emplace_back(ids, ids + count);
  }
  vtkDataArray* regionArray = mesh->GetPointData()->GetArray(articulate::names::Region);
  vtkDataArray* albedoArray = mesh->GetPointData()->GetArray("Albedo");
  std::vector<int> regions(points.size(), articulate::RegionSkin);
  std::vector<double> albedo(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (regionArray)
    {
      regions[i] = static_cast<int>(regionArray->GetTuple1(static_cast<vtkIdType>(i)));
    }
    albedo[i] = albedoArray ? albedoArray->GetTuple1(static_cast<vtkIdType>(i))
                            : articulate::DefaultAlbedo(regions[i]);
  }
  const auto geometry = articulate::MakeScannerGeometry(this->ImageSize[0], this->ImageSize[1]);
  articulate::ScanOptions options;
  options.DepthNoise = this->DepthNoise;
  options.TextureNoise = this->TextureNoise;
  options.Seed = this->Seed;
  const auto frame = articulate::SimulateScanFrame(
    points, articulate::Triangulate(cells), regions, albedo, geometry, options);
  articulate::ScanFrameToImage(frame, output);
  return 1;
}

void vtkVirtualScanFrameSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ImageSize: " << this->ImageSize[0] << " " << this->ImageSize[1] << "\n";
  os << indent << "DepthNoise: " << this->DepthNoise << "\n";
  os << indent << "TextureNoise: " << this->TextureNoise << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
}
