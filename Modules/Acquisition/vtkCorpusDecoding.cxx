#include "vtkCorpusDecoding.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCorpusLayout.h"
#include "ArticulateCorpusLock.h"
#include "vtkCorpusManifest.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPhaseShiftReader.h"
#include "vtkScanSequenceWriter.h"

#include <filesystem>
#include <stdexcept>

vtkStandardNewMacro(vtkCorpusDecoding);

vtkCorpusDecoding::vtkCorpusDecoding()
{
  // The reader's defaults, written once there.
  vtkNew<vtkPhaseShiftReader> defaults;
  this->MinimumModulation = defaults->GetMinimumModulation();
  this->MinimumGrayContrast = defaults->GetMinimumGrayContrast();
  this->SaturationLevel = defaults->GetSaturationLevel();
  this->AutomaticModulation = defaults->GetAutomaticModulation();
  this->TemporalBlend = defaults->GetTemporalBlend();
}

bool vtkCorpusDecoding::Run()
{
  this->Sequences.clear();
  this->WrittenFrames.clear();
  this->Frames.clear();
  this->Warnings.clear();
  this->Notes.clear();
  this->Triangulated = false;
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    const std::string& corpus = this->Corpus;
    if (corpus.empty())
    {
      throw std::runtime_error("vtkCorpusDecoding: no Corpus");
    }
    if (!std::filesystem::exists(layout::Manifest(corpus)))
    {
      throw std::runtime_error(corpus + ": not a corpus (no corpus.json)");
    }
    vtkNew<vtkCorpusManifest> manifest;
    if (!manifest->Read(layout::Manifest(corpus)))
    {
      throw std::runtime_error(manifest->GetErrorMessage());
    }
    std::string calibration = this->CalibrationFileName;
    if (calibration.empty())
    {
      calibration = layout::Calibration(corpus);
      if (!std::filesystem::exists(calibration))
      {
        // A capture without a calibration yet: projector coordinates only.
        this->Warnings.push_back(corpus + " has no calibration.json: projector coordinates only, no Coordinates");
        calibration.clear();
      }
    }
    else if (!std::filesystem::exists(calibration))
    {
      throw std::runtime_error(calibration + ": no such calibration file");
    }
    std::vector<std::string> ids;
    for (int s = 0; s < manifest->GetNumberOfSequences(); ++s)
    {
      const std::string id = manifest->GetSequenceId(s);
      if (std::filesystem::exists(layout::SequencePatterns(corpus, id)))
      {
        ids.push_back(id);
      }
      else
      {
        this->Notes.push_back(id + ": no camera images (patterns/patterns.json), left as it is");
      }
    }
    if (ids.empty())
    {
      throw std::runtime_error(
        corpus + ": no sequence has camera images to decode (sequences/<id>/patterns/patterns.json)");
    }
    const CorpusLock lock(corpus, "decode"); // one run at a time writes into a corpus
    for (std::size_t s = 0; s < ids.size(); ++s)
    {
      const std::string& id = ids[s];
      // The scans replaced may not hold what they are decoded from.
      for (const std::string& output : { layout::SequenceScans(corpus, id), layout::SequenceFolder(corpus, id) + "/scans" })
      {
        CheckOutputAgainstInputs(output, { calibration, layout::SequencePatterns(corpus, id) });
      }
      vtkNew<vtkPhaseShiftReader> reader;
      QuietMessages(reader);
      reader->SetDescriptionFileName(layout::SequencePatterns(corpus, id).c_str());
      reader->SetCalibrationFileName(calibration.c_str());
      reader->SetChannel(this->Channel);
      reader->SetAutomaticModulation(this->AutomaticModulation);
      reader->SetTemporalBlend(this->TemporalBlend);
      reader->SetMinimumModulation(this->MinimumModulation);
      reader->SetMinimumGrayContrast(this->MinimumGrayContrast);
      reader->SetSaturationLevel(this->SaturationLevel);
      reader->UpdateInformation();
      if (*reader->GetErrorMessage())
      {
        throw std::runtime_error(reader->GetErrorMessage());
      }
      vtkNew<vtkScanSequenceWriter> writer;
      QuietMessages(writer);
      writer->SetInputConnection(reader->GetOutputPort());
      writer->SetFileName(layout::SequenceScans(corpus, id).c_str());
      const double share = 1.0 / static_cast<double>(ids.size());
      ForwardProgress(this, writer, share * static_cast<double>(s), share * static_cast<double>(s + 1));
      if (!writer->Write())
      {
        throw std::runtime_error(writer->GetErrorMessage());
      }
      for (const auto& dropped : writer->GetDroppedFrames())
      {
        this->Warnings.push_back(id + ": dropped frame " + std::to_string(dropped.first) + ": " + dropped.second);
      }
      this->Sequences.push_back(id);
      this->WrittenFrames.push_back(writer->GetNumberOfWrittenFrames());
      this->Frames.push_back(reader->GetNumberOfFrames());
    }
    this->Triangulated = !calibration.empty();
  }) != 0;
}

void vtkCorpusDecoding::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CalibrationFileName: " << this->CalibrationFileName << "\n";
  os << indent << "Channel: " << this->Channel << "\n";
  os << indent << "AutomaticModulation: " << this->AutomaticModulation << "\n";
  os << indent << "TemporalBlend: " << this->TemporalBlend << "\n";
}
