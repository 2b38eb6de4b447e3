#include "vtkCorpusCheck.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateCollectionFile.h"
#include "ArticulateCorpusLayout.h"
#include "vtkCorpusManifest.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkScannerCalibration.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLImageDataReader.h"

#include <sys/stat.h>

#include <stdexcept>

vtkStandardNewMacro(vtkCorpusCheck);

namespace
{
bool Exists(const std::string& path)
{
  struct stat s;
  return ::stat(path.c_str(), &s) == 0;
}

std::string Size(const int size[2])
{
  return std::to_string(size[0]) + "x" + std::to_string(size[1]);
}
} // namespace

bool vtkCorpusCheck::Run()
{
  this->Problems.clear();
  this->Notes.clear();
  const bool read = articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    vtkNew<vtkCorpusManifest> manifest;
    if (!manifest->Read(layout::Manifest(this->Corpus)))
    {
      throw std::runtime_error(manifest->GetErrorMessage());
    }
    const int* imageSize = manifest->GetImageSize();
    const std::string calibrationFile = this->Corpus + "/calibration.json";
    if (Exists(calibrationFile))
    {
      vtkNew<vtkScannerCalibration> calibration;
      if (!calibration->Read(calibrationFile))
      {
        this->Problems.push_back(calibration->GetErrorMessage());
      }
      else if (calibration->GetCameraSize()[0] != imageSize[0] || calibration->GetCameraSize()[1] != imageSize[1])
      {
        this->Problems.push_back(calibrationFile + ": a camera of " + Size(calibration->GetCameraSize()) +
          " where corpus.json says images are " + Size(imageSize));
      }
    }
    for (int i = 0; i < manifest->GetNumberOfSequences(); ++i)
    {
      const std::string id = manifest->GetSequenceId(i);
      const std::string folder = this->Corpus + "/" + manifest->GetSequenceDirectory(i);
      const int frames = manifest->GetSequenceNumberOfFrames(i);
      if (!Exists(folder))
      {
        this->Problems.push_back(folder + ": sequence " + id + " of corpus.json has no folder");
        continue;
      }
      const std::string scans = folder + "/scans.pvd";
      if (!Exists(scans))
      {
        if (Exists(folder + "/patterns/patterns.json"))
        {
          this->Notes.push_back("sequence " + id + ": camera images, not decoded yet (articulate decode)");
        }
        else
        {
          this->Problems.push_back(folder + ": sequence " + id + " has neither scans.pvd nor patterns/patterns.json");
        }
        continue;
      }
      std::vector<CollectionEntry> entries;
      try
      {
        entries = ReadCollection(scans);
      }
      catch (const std::exception& e)
      {
        this->Problems.push_back(e.what());
        continue;
      }
      if (static_cast<int>(entries.size()) != frames)
      {
        this->Problems.push_back(scans + ": " + std::to_string(entries.size()) + " frames where corpus.json says " +
          std::to_string(frames));
      }
      int missing = 0;
      std::string firstMissing;
      for (const CollectionEntry& e : entries)
      {
        if (!Exists(folder + "/" + e.File))
        {
          if (missing++ == 0)
          {
            firstMissing = e.File;
          }
        }
      }
      if (missing)
      {
        this->Problems.push_back(scans + ": " + std::to_string(missing) + " frame file" + (missing > 1 ? "s" : "") +
          " missing (" + firstMissing + (missing > 1 ? ", ..." : "") + ")");
      }
      if (!entries.empty() && Exists(folder + "/" + entries.front().File))
      {
        vtkNew<vtkXMLImageDataReader> frame;
        frame->SetFileName((folder + "/" + entries.front().File).c_str());
        QuietMessages(frame);
        frame->UpdateInformation();
        int extent[6] = { 0, -1, 0, -1, 0, -1 };
        frame->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
        const int size[2] = { extent[1] - extent[0] + 1, extent[3] - extent[2] + 1 };
        if (size[0] != imageSize[0] || size[1] != imageSize[1])
        {
          this->Problems.push_back(folder + "/" + entries.front().File + ": " + Size(size) +
            " where corpus.json says images are " + Size(imageSize));
        }
      }
    }
  }) != 0;
  return read && this->Problems.empty();
}

void vtkCorpusCheck::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
