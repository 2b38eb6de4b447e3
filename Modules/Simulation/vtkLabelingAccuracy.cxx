#include "vtkLabelingAccuracy.h"

#include "AlignmentEvaluation.h"
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateCorpusLayout.h"
#include "ArticulateJSON.h"
#include "PhonemeSegmentFormats.h"
#include "SessionSyncFile.h"
#include "vtkCorpusManifest.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkLabelingAccuracy);

namespace
{
std::vector<articulate::PhonemeSegment> ReadPhonemes(const std::string& file)
{
  auto segments = articulate::ReadSegmentFile(file);
  articulate::NormalizePhonemeLabels(segments, file);
  return segments;
}
}

bool vtkLabelingAccuracy::Run()
{
  this->NumberOfBoundaries = 0;
  this->Within20ms = this->MeanBoundaryError = this->WorstBeepError = 0.0;
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    const std::string& corpus = this->Corpus;
    vtkNew<vtkCorpusManifest> manifest;
    if (!manifest->Read(layout::Manifest(corpus)))
    {
      throw std::runtime_error(manifest->GetErrorMessage());
    }
    std::vector<BoundaryAccuracy> parts;
    for (int i = 0; i < manifest->GetNumberOfSequences(); ++i)
    {
      const std::string id = manifest->GetSequenceId(i);
      const std::string truthFolder = corpus + "/truth/" + id;
      parts.push_back(
        CompareBoundaries(ReadPhonemes(truthFolder + "/phonemes.tsv"), ReadPhonemes(layout::SequencePhonemes(corpus, id))));
      const SessionSyncRecord found = ReadSessionSync(layout::SequenceSync(corpus, id));
      const json::Value truthFile = json::ReadFile(truthFolder + "/session.json");
      const json::Object truth(truthFile, truthFolder + "/session.json", "");
      this->WorstBeepError = std::max({ this->WorstBeepError, std::abs(found.StartBeep - truth.Number("start_beep")),
        std::abs(found.EndBeep - truth.Number("end_beep")) });
    }
    const BoundaryAccuracy all = PoolBoundaries(parts);
    this->NumberOfBoundaries = all.Boundaries;
    this->Within20ms = all.Within20ms;
    this->MeanBoundaryError = all.MeanError;
  }) != 0;
}

void vtkLabelingAccuracy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Corpus: " << this->Corpus << "\n";
}
