#include "vtkPhonemeSegmentWriter.h"

#include "ArticulateAtomicFile.h"
#include "PhonemeSegmentFormats.h"
#include "PhonemeSegmentTable.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"

#include <algorithm>
#include <cctype>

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
      // From the extension only: a name without a segment file's extension
      // (audio.wav, say) is far more likely a mistake than a TSV wanted.
      std::string lower = this->FileName;
      std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
      const std::size_t dot = lower.find_last_of('.');
      const std::string extension = dot == std::string::npos ? "" : lower.substr(dot);
      if (extension != ".tsv" && extension != ".textgrid" && extension != ".ctm" && extension != ".lab" &&
        extension != ".seg" && extension != ".sphinx" && extension != ".ps")
      {
        throw std::runtime_error(this->FileName +
          ": not a segment file name (.tsv, .TextGrid, .ctm, .lab or .seg); refusing to write it");
      }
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
