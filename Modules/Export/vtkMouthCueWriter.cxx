#include "vtkMouthCueWriter.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateAtomicFile.h"
#include "MouthCues.h"
#include "PhonemeSegmentTable.h"
#include "vtkAlgorithmOutput.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"

#include <stdexcept>

vtkStandardNewMacro(vtkMouthCueWriter);

vtkMouthCueWriter::vtkMouthCueWriter()
{
  this->SetNumberOfOutputPorts(0);
}

bool vtkMouthCueWriter::Write()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    vtkAlgorithmOutput* connection = this->GetInputConnection(0, 0);
    if (!connection || this->FileName.empty())
    {
      throw std::runtime_error("vtkMouthCueWriter: no input or no FileName");
    }
    connection->GetProducer()->Update(connection->GetIndex());
    auto* table = vtkTable::SafeDownCast(connection->GetProducer()->GetOutputDataObject(connection->GetIndex()));
    if (!table)
    {
      throw std::runtime_error(this->FileName + ": the input is not a table");
    }
    const std::vector<PhonemeSegment> segments = TableToSegments(table);
    if (segments.empty())
    {
      throw std::runtime_error(this->FileName + ": no phoneme segments to write cues for");
    }
    const std::vector<cues::MouthCue> cues = cues::CuesOf(segments, this->Duration, this->ShortestCue);
    const bool json = articulate::HasExtension(this->FileName, ".json");
    const double duration = cues.empty() ? this->Duration : cues.back().End;
    WriteFileAtomically(this->FileName, json ? cues::ToJSON(cues, this->SoundFile, duration) : cues::ToTSV(cues));
    this->NumberOfCues = static_cast<int>(cues.size());
  }) != 0;
}

void vtkMouthCueWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "SoundFile: " << this->SoundFile << "\n";
  os << indent << "Duration: " << this->Duration << "\n";
  os << indent << "ShortestCue: " << this->ShortestCue << "\n";
}
