#include "vtkPhonemeSegmentReader.h"

#include "PhonemeSegmentFormats.h"
#include "PhonemeSegmentTable.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"

vtkStandardNewMacro(vtkPhonemeSegmentReader);

vtkPhonemeSegmentReader::vtkPhonemeSegmentReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

int vtkPhonemeSegmentReader::FillInputPortInformation(int, vtkInformation*)
{
  return 1;
}

int vtkPhonemeSegmentReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  this->ErrorMessage.clear();
  try
  {
    if (this->FileName.empty())
    {
      throw articulate::SegmentFormatError("vtkPhonemeSegmentReader", 0, "no FileName set");
    }
    articulate::SegmentReadOptions options;
    options.TierName = this->TierName;
    options.FrameShift = this->FrameShift;
    auto detected = articulate::SegmentFormat::Unknown;
    auto segments = articulate::ReadSegmentFile(
      this->FileName, static_cast<articulate::SegmentFormat>(this->Format), options, &detected);
    this->DetectedFormat = static_cast<int>(detected);
    this->UpdateProgress(0.75);
    if (this->MapPhonemes)
    {
      articulate::NormalizePhonemeLabels(segments, this->FileName);
    }
    articulate::SegmentsToTable(segments, output);
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    output->Initialize();
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPhonemeSegmentReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Format: " << this->Format << "\n";
  os << indent << "TierName: " << this->TierName << "\n";
  os << indent << "MapPhonemes: " << this->MapPhonemes << "\n";
  os << indent << "FrameShift: " << this->FrameShift << "\n";
  os << indent << "DetectedFormat: " << this->DetectedFormat << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
