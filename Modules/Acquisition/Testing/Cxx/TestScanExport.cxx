// Scan frames out to PCL and in from the thesis scanner's raw arrays: a
// simulated frame written as .pcd (organized binary, unorganized ascii) is
// read by PCL itself (pcl::io::loadPCDFile) with every point, NaN and
// intensity where it belongs; the same frame written as raw five-array files
// (planar; interleaved in another order, big-endian, with a header) imports
// through vtkRawScanReader exactly. Wrong sizes and orders are refused.
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkParametricHeadSource.h"
#include "vtkPointData.h"
#include "vtkRawScanReader.h"
#include "vtkScanPointCloudWriter.h"
#include "vtkVirtualScanFrameSource.h"

#if ARTICULATE_HAVE_PCL
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#endif

#include <cmath>
#include <cstring>
#include <fstream>

namespace
{
// The frame's five arrays in raw order (row 0 on top), as the scanner writes them.
void WriteRaw(vtkImageData* frame, const std::string& file, bool interleaved, const std::vector<int>& order,
  bool bigEndian, int header)
{
  const int w = frame->GetDimensions()[0], h = frame->GetDimensions()[1];
  vtkDataArray* t = frame->GetPointData()->GetArray(articulate::names::Texture);
  vtkDataArray* v = frame->GetPointData()->GetArray(articulate::names::Valid);
  vtkDataArray* c = frame->GetPointData()->GetArray(articulate::names::Coordinates);
  const int sizes[5] = { 1, 1, 4, 4, 4 };
  std::string bytes(static_cast<std::size_t>(header), 'H');
  auto value = [&](int a, int u, int row) {
    const vtkIdType k = static_cast<vtkIdType>(h - 1 - row) * w + u;
    std::string b(static_cast<std::size_t>(sizes[a]), '\0');
    if (a == 0)
    {
      b[0] = static_cast<char>(static_cast<unsigned char>(t->GetTuple1(k)));
    }
    else if (a == 1)
    {
      b[0] = v->GetTuple1(k) ? 0 : 1;
    }
    else
    {
      const float x = v->GetTuple1(k) ? static_cast<float>(c->GetComponent(k, a - 2)) : 12345.0f;
      std::memcpy(&b[0], &x, 4);
      if (bigEndian)
      {
        std::swap(b[0], b[3]);
        std::swap(b[1], b[2]);
      }
    }
    return b;
  };
  if (interleaved)
  {
    for (int row = 0; row < h; ++row)
      for (int u = 0; u < w; ++u)
        for (int a : order)
          bytes += value(a, u, row);
  }
  else
  {
    for (int a : order)
      for (int row = 0; row < h; ++row)
        for (int u = 0; u < w; ++u)
          bytes += value(a, u, row);
  }
  std::ofstream(file, std::ios::binary) << bytes;
}
} // namespace

int TestScanExport(int, char*[])
{
  int failures = 0;
  vtkNew<vtkParametricHeadSource> head;
  vtkNew<vtkVirtualScanFrameSource> source;
  source->SetInputConnection(head->GetOutputPort());
  source->SetImageSize(96, 72);
  source->Update();
  vtkImageData* frame = source->GetOutput();
  const int w = 96, h = 72;
  vtkDataArray* texture = frame->GetPointData()->GetArray(articulate::names::Texture);
  vtkDataArray* valid = frame->GetPointData()->GetArray(articulate::names::Valid);
  vtkDataArray* coordinates = frame->GetPointData()->GetArray(articulate::names::Coordinates);
  long validCount = 0;
  for (vtkIdType k = 0; k < valid->GetNumberOfTuples(); ++k)
  {
    validCount += valid->GetTuple1(k) != 0;
  }

  // PCD, read by PCL.
  vtkNew<vtkScanPointCloudWriter> pcd;
  pcd->SetInputData(frame);
  const std::string organized = articulate_test::Output("export-organized.pcd");
  const std::string sparse = articulate_test::Output("export-sparse.pcd");
  pcd->SetFileName(organized.c_str());
  pcd->Write();
  pcd->OrganizedOff();
  pcd->BinaryOff();
  pcd->SetFileName(sparse.c_str());
  pcd->Write();
  ARTICULATE_CHECK(failures, std::string(pcd->GetErrorMessage()).empty(), pcd->GetErrorMessage());
#if ARTICULATE_HAVE_PCL
  {
    pcl::PointCloud<pcl::PointXYZI> cloud, points;
    ARTICULATE_CHECK(failures, pcl::io::loadPCDFile(organized, cloud) == 0, "PCL reads " << organized);
    ARTICULATE_CHECK(failures, pcl::io::loadPCDFile(sparse, points) == 0, "PCL reads " << sparse);
    int wrong = 0;
    ARTICULATE_CHECK(failures, cloud.width == static_cast<unsigned>(w) && cloud.height == static_cast<unsigned>(h) &&
        !cloud.is_dense && points.size() == static_cast<std::size_t>(validCount) && points.height == 1,
      cloud.width << "x" << cloud.height << ", " << points.size() << " points for " << validCount << " valid");
    std::size_t next = 0;
    for (int row = 0; row < h && cloud.size() == static_cast<std::size_t>(w * h); ++row)
    {
      for (int u = 0; u < w; ++u)
      {
        const vtkIdType k = static_cast<vtkIdType>(h - 1 - row) * w + u;
        const auto& p = cloud.at(u, row);
        if (!valid->GetTuple1(k))
        {
          wrong += !std::isnan(p.x);
          continue;
        }
        const auto& q = next < points.size() ? points[next++] : p;
        for (int c = 0; c < 3; ++c)
        {
          const float x = static_cast<float>(coordinates->GetComponent(k, c));
          wrong += (c == 0 ? p.x : c == 1 ? p.y : p.z) != x || std::abs((c == 0 ? q.x : c == 1 ? q.y : q.z) - x) > 1e-4f;
        }
        wrong += p.intensity != static_cast<float>(texture->GetTuple1(k));
      }
    }
    ARTICULATE_CHECK(failures, wrong == 0, wrong << " values differ in PCL's reading");
  }
#else
  std::printf("PCL not found at configure time: the .pcd files are not read back by PCL\n");
#endif

  // Raw five-array frames: planar in the thesis's order, and interleaved in
  // another, big-endian, after a 16-byte header.
  const std::string planar = articulate_test::Output("raw-planar-%03d.raw");
  const std::string packed = articulate_test::Output("raw-packed-%03d.raw");
  char name[4096];
  for (int f = 0; f < 2; ++f)
  {
    std::snprintf(name, sizeof(name), planar.c_str(), f);
    WriteRaw(frame, name, false, { 0, 1, 2, 3, 4 }, false, 0);
    std::snprintf(name, sizeof(name), packed.c_str(), f + 1);
    WriteRaw(frame, name, true, { 4, 3, 2, 1, 0 }, true, 16);
  }
  for (int interleaved = 0; interleaved < 2; ++interleaved)
  {
    vtkNew<vtkRawScanReader> raw;
    raw->SetFilePattern((interleaved ? packed : planar).c_str());
    raw->SetFrameSize(w, h);
    if (interleaved)
    {
      raw->SetLayout(vtkRawScanReader::INTERLEAVED);
      raw->SetOrder("z,y,x,mask,texture");
      raw->BigEndianOn();
      raw->SetHeaderSize(16);
      raw->SetFirstFrame(1);
    }
    raw->UpdateInformation();
    raw->UpdateTimeStep(1 / 40.0);
    vtkImageData* back = raw->GetOutput();
    int wrong = raw->GetNumberOfFrames() == 2 ? 0 : 1000000;
    vtkDataArray* bt = back->GetPointData()->GetArray(articulate::names::Texture);
    vtkDataArray* bv = back->GetPointData()->GetArray(articulate::names::Valid);
    vtkDataArray* bc = back->GetPointData()->GetArray(articulate::names::Coordinates);
    for (vtkIdType k = 0; bt && bv && bc && k < valid->GetNumberOfTuples(); ++k)
    {
      wrong += bt->GetTuple1(k) != texture->GetTuple1(k) || bv->GetTuple1(k) != valid->GetTuple1(k);
      for (int c = 0; c < 3; ++c)
      {
        wrong += valid->GetTuple1(k) && bc->GetComponent(k, c) != static_cast<float>(coordinates->GetComponent(k, c));
      }
    }
    ARTICULATE_CHECK(failures, bt && bv && bc && wrong == 0,
      (interleaved ? "interleaved" : "planar") << ": " << wrong << " values differ, " << raw->GetNumberOfFrames() << " frames");
  }
  vtkObject::GlobalWarningDisplayOff();
  {
    vtkNew<vtkRawScanReader> raw;
    raw->SetFilePattern(planar.c_str());
    raw->SetFrameSize(w, h + 1);
    raw->UpdateInformation();
    raw->Update();
    ARTICULATE_CHECK(failures, std::string(raw->GetErrorMessage()).find("raw-planar-000.raw: 96768 bytes, a 96x73 frame") != std::string::npos,
      raw->GetErrorMessage());
    raw->SetFrameSize(w, h);
    raw->SetOrder("texture,mask,x,y");
    raw->UpdateInformation();
    ARTICULATE_CHECK(failures, std::string(raw->GetErrorMessage()).find("must name texture, mask, x, y and z once each") != std::string::npos,
      raw->GetErrorMessage());
  }
  {
    vtkNew<vtkImageData> empty;
    empty->SetDimensions(4, 4, 1);
    pcd->SetInputData(empty);
    pcd->Write();
    ARTICULATE_CHECK(failures, std::string(pcd->GetErrorMessage()).find("not a triangulated scan frame") != std::string::npos,
      pcd->GetErrorMessage());
  }
  vtkObject::GlobalWarningDisplayOn();
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
