#include "vtkCorpusPreprocessing.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCorpusLayout.h"
#include "ArticulateCorpusLock.h"
#include "ArticulateProvenance.h"
#include "vtkCommand.h"
#include "vtkCorpusManifest.h"
#include "vtkHoleFillFilter.h"
#include "vtkMouthCavityFilter.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkScanSequenceReader.h"
#include "vtkScanSequenceWriter.h"
#include "vtkStripeSmoothingFilter.h"

#include <filesystem>
#include <stdexcept>

vtkStandardNewMacro(vtkCorpusPreprocessing);

vtkCorpusPreprocessing::vtkCorpusPreprocessing()
{
  vtkNew<vtkMouthCavityFilter> defaults;
  this->MaximumFringeResidual = defaults->GetMaximumFringeResidual();
  this->MinimumRelativeModulation = defaults->GetMinimumRelativeModulation();
}

bool vtkCorpusPreprocessing::Run()
{
  this->Sequences.clear();
  this->Warnings.clear();
  this->Notes.clear();
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    const std::string& corpus = this->Corpus;
    if (corpus.empty())
    {
      throw std::runtime_error("vtkCorpusPreprocessing: no Corpus");
    }
    vtkNew<vtkCorpusManifest> manifest;
    if (!std::filesystem::exists(layout::Manifest(corpus)))
    {
      throw std::runtime_error(corpus + ": not a corpus (no corpus.json)");
    }
    if (!manifest->Read(layout::Manifest(corpus)))
    {
      throw std::runtime_error(manifest->GetErrorMessage());
    }
    std::vector<std::string> ids;
    for (int s = 0; s < manifest->GetNumberOfSequences(); ++s)
    {
      ids.push_back(manifest->GetSequenceId(s));
    }
    const CorpusLock lock(corpus, "preprocess"); // one run at a time writes into a corpus
    // Every sequence's scans are there before any is cleaned: a later missing
    // one would otherwise fail the run after the earlier ones were done.
    for (const std::string& id : ids)
    {
      if (!std::filesystem::exists(layout::SequenceScans(corpus, id)))
      {
        throw std::runtime_error(layout::SequenceScans(corpus, id) +
          ": no scan sequence (decode the camera images first: articulate decode " + corpus + ")");
      }
    }
    TemporaryFolder staged(corpus + "/preprocessed", "vtkCorpusPreprocessing");
    const int* roi = this->RegionOfInterest;
    const json::Value settings = { { "roi", { roi[0], roi[1], roi[2], roi[3] } },
      { "edges", this->EdgeMode == vtkMouthCavityFilter::EDGES_TEXTURE ? "texture" : "depth" },
      { "depth_jump_mm", this->DepthJump }, { "cavity_depth_mm", this->CavityDepth },
      { "max_fringe_residual", this->MaximumFringeResidual },
      { "min_relative_modulation", this->MinimumRelativeModulation },
      { "max_hole_pixels", this->MaximumHoleSize },
      { "hole_fill", vtkHoleFillFilter::GetMethodName(this->HoleFillMethod) }, { "mouth", this->MouthRemoval }, { "holes", this->HoleFilling },
      { "stripes", this->StripeSmoothing } };
    for (std::size_t s = 0; s < ids.size(); ++s)
    {
      const std::string& id = ids[s];
      Provenance made;
      made.Stage = "preprocess";
      made.Inputs = RecordCollection(corpus, "sequences/" + id + "/scans.pvd");
      made.Settings = settings;
      vtkNew<vtkScanSequenceReader> reader;
      QuietMessages(reader);
      reader->SetFileName(layout::SequenceScans(corpus, id).c_str());
      reader->UpdateInformation();
      if (*reader->GetErrorMessage())
      {
        throw std::runtime_error(reader->GetErrorMessage());
      }
      // The thesis's order: the mouth emptied and closed with its concave
      // surface, then the other holes, then the fringes' residue.
      vtkAlgorithm* last = reader;
      vtkNew<vtkMouthCavityFilter> mouth;
      QuietMessages(mouth);
      mouth->SetRegionOfInterest(this->RegionOfInterest);
      mouth->SetEdgeMode(this->EdgeMode);
      mouth->SetDepthJump(this->DepthJump);
      mouth->SetCavityDepth(this->CavityDepth);
      mouth->SetMaximumFringeResidual(this->MaximumFringeResidual);
      mouth->SetMinimumRelativeModulation(this->MinimumRelativeModulation);
      if (this->MouthRemoval)
      {
        mouth->SetInputConnection(last->GetOutputPort());
        last = mouth;
      }
      vtkNew<vtkHoleFillFilter> holes;
      QuietMessages(holes);
      holes->SetMaximumHoleSize(this->MaximumHoleSize);
      holes->SetMethod(this->HoleFillMethod);
      if (this->HoleFilling)
      {
        holes->SetInputConnection(last->GetOutputPort());
        last = holes;
      }
      vtkNew<vtkStripeSmoothingFilter> stripes;
      QuietMessages(stripes);
      if (this->StripeSmoothing)
      {
        stripes->SetInputConnection(last->GetOutputPort());
        last = stripes;
      }
      const std::string folder = staged.GetPath() + "/" + id;
      MakeDirectories(folder);
      vtkNew<vtkScanSequenceWriter> writer;
      QuietMessages(writer);
      writer->SetInputConnection(last->GetOutputPort());
      writer->SetFileName((folder + "/scans.pvd").c_str());
      // A frame that cannot be read or cleaned is an error: leaving it out
      // would shift every later frame against the audio's labels.
      writer->AllowDroppedFramesOff();
      const double share = 1.0 / static_cast<double>(ids.size());
      ForwardProgress(this, writer, share * static_cast<double>(s), share * static_cast<double>(s + 1));
      const bool ok = writer->Write();
      for (const char* failed : { mouth->GetErrorMessage(), holes->GetErrorMessage(), stripes->GetErrorMessage() })
      {
        if (*failed)
        {
          this->Warnings.push_back(id + ": " + failed);
        }
      }
      if (!ok)
      {
        throw std::runtime_error(*reader->GetErrorMessage() ? reader->GetErrorMessage() : writer->GetErrorMessage());
      }
      for (const auto& dropped : writer->GetDroppedFrames())
      {
        this->Warnings.push_back(id + ": frame " + std::to_string(dropped.first) + " left out: " + dropped.second);
      }
      WriteProvenance(folder, made);
      const int* used = mouth->GetUsedRegionOfInterest();
      this->Notes.push_back(id + ": mouth region " + std::to_string(used[0]) + "-" + std::to_string(used[1]) + " x " +
        std::to_string(used[2]) + "-" + std::to_string(used[3]));
      this->Sequences.push_back(id);
    }
    staged.Commit();
  }) != 0;
}

void vtkCorpusPreprocessing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RegionOfInterest: " << this->RegionOfInterest[0] << " " << this->RegionOfInterest[1] << " "
     << this->RegionOfInterest[2] << " " << this->RegionOfInterest[3] << "\n";
  os << indent << "EdgeMode: " << this->EdgeMode << "\n";
  os << indent << "DepthJump: " << this->DepthJump << "\n";
  os << indent << "MaximumFringeResidual: " << this->MaximumFringeResidual << "\n";
  os << indent << "MinimumRelativeModulation: " << this->MinimumRelativeModulation << "\n";
  os << indent << "CavityDepth: " << this->CavityDepth << "\n";
  os << indent << "MaximumHoleSize: " << this->MaximumHoleSize << "\n";
  os << indent << "MouthRemoval: " << this->MouthRemoval << "\n";
  os << indent << "HoleFilling: " << this->HoleFilling << "\n";
  os << indent << "HoleFillMethod: " << vtkHoleFillFilter::GetMethodName(this->HoleFillMethod) << "\n";
  os << indent << "StripeSmoothing: " << this->StripeSmoothing << "\n";
}
