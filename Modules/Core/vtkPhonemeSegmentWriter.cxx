#include "vtkPhonemeSegmentWriter.h"

#include "vtkArticulateAtomicFile.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPhonemeSegmentFormats.h"
#include "vtkPhonemeSegmentTable.h"
#include "vtkTable.h"

vtkStandardNewMacro(vtkPhonemeSegmentWriter);

int vtkPhonemeSegmentWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  return 1;
}

vtkTable* vtkPhonemeSegmentWriter::GetInput()
{
  return vtkTable::SafeDownCast(this->Superclass::GetInput());
}

void vtkPhonemeSegmentWriter::WriteData()
{
  this->ErrorMessage.clear();
  try
  {
    if (this->FileName.empty())
    {
      throw std::runtime_error("vtkPhonemeSegmentWriter: no FileName set");
    }
    auto format = static_cast<articulate::SegmentFormat>(this->Format);
    if (format == articulate::SegmentFormat::Unknown)
    {
      format = articulate::GuessSegmentFormat(this->FileName, "");
    }
    const auto segments = articulate::TableToSegments(this->GetInput());
    articulate::ValidateSegments(segments, this->FileName);
    articulate::SegmentWriteOptions options;
    options.TierName = this->TierName;
    options.ShortTextGrid = this->ShortTextGrid;
    options.UTF16 = this->UTF16;
    options.Utterance = this->Utterance;
    articulate::WriteFileAtomically(
      this->FileName, articulate::FormatSegments(segments, format, options));
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    vtkErrorMacro(<< this->ErrorMessage);
  }
}

void vtkPhonemeSegmentWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Format: " << this->Format << "\n";
  os << indent << "TierName: " << this->TierName << "\n";
  os << indent << "ShortTextGrid: " << this->ShortTextGrid << "\n";
  os << indent << "UTF16: " << this->UTF16 << "\n";
  os << indent << "Utterance: " << this->Utterance << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
