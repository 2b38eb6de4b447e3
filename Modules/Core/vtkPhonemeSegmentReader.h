/**
 * @class   vtkPhonemeSegmentReader
 * @brief   Reads time-aligned phoneme segments into a vtkTable.
 *
 * Output: a vtkTable with `Start`, `End` (seconds), `Phoneme` and, where the
 * file gives one, `Confidence` (DESIGN.md section 3). Formats (see
 * PhonemeSegmentFormats.h): TSV, Praat TextGrid (long and short text
 * forms, UTF-8 and UTF-16; the interval tier is chosen by TierName), CTM,
 * HTK and Festival/CMU ARCTIC `.lab`, pocketsphinx `-time yes` output. The
 * format is found from the file name and content unless Format is set.
 *
 * With MapPhonemes on (the default), labels are mapped to the ARPAbet
 * inventory of vtkPhonemeInventory (stress digits stripped, TIMIT and IPA
 * symbols mapped, blanks to SIL) and an unknown label is an error; turn it off
 * to read word tiers or labels as written.
 *
 * Malformed files (truncated, overlapping or negative intervals, unknown
 * phonemes, text that is neither UTF-8 nor UTF-16) make the request fail with
 * ErrorMessage "FILE:LINE: reason", also reported through vtkErrorMacro.
 */
#ifndef vtkPhonemeSegmentReader_h
#define vtkPhonemeSegmentReader_h

#include "ArticulateCoreModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string

class ARTICULATECORE_EXPORT vtkPhonemeSegmentReader : public vtkTableAlgorithm
{
public:
  static vtkPhonemeSegmentReader* New();
  vtkTypeMacro(vtkPhonemeSegmentReader, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// File formats; the values match articulate::SegmentFormat.
  enum Formats
  {
    AUTOMATIC = 0,
    TSV = 1,
    TEXTGRID = 2,
    CTM = 3,
    HTK_LAB = 4,
    FESTIVAL_LAB = 5,
    SPHINX = 6
  };

  ///@{
  /// The file to read.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// The file format; AUTOMATIC (default) guesses it from the name and content.
  vtkSetClampMacro(Format, int, AUTOMATIC, SPHINX);
  vtkGetMacro(Format, int);
  void SetFormatToAutomatic() { this->SetFormat(AUTOMATIC); }
  void SetFormatToTSV() { this->SetFormat(TSV); }
  void SetFormatToTextGrid() { this->SetFormat(TEXTGRID); }
  void SetFormatToCTM() { this->SetFormat(CTM); }
  void SetFormatToHTKLab() { this->SetFormat(HTK_LAB); }
  void SetFormatToFestivalLab() { this->SetFormat(FESTIVAL_LAB); }
  void SetFormatToSphinx() { this->SetFormat(SPHINX); }
  ///@}

  ///@{
  /**
   * TextGrid: name of the interval tier. Empty (default): the first interval
   * tier whose name contains "phone", else the first interval tier.
   */
  vtkSetStdStringFromCharMacro(TierName);
  vtkGetCharFromStdStringMacro(TierName);
  ///@}

  ///@{
  /// Map labels to the phoneme inventory (default on); off reads them as written.
  vtkSetMacro(MapPhonemes, bool);
  vtkGetMacro(MapPhonemes, bool);
  vtkBooleanMacro(MapPhonemes, bool);
  ///@}

  ///@{
  /// Sphinx: seconds per recognizer frame (default 0.01, thesis section 8.4.2).
  vtkSetClampMacro(FrameShift, double, 0.0, 1.0);
  vtkGetMacro(FrameShift, double);
  ///@}

  /// The format of the last file read (or guessed).
  vtkGetMacro(DetectedFormat, int);

  /// "FILE:LINE: reason" of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkPhonemeSegmentReader();
  ~vtkPhonemeSegmentReader() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  int Format = AUTOMATIC;
  std::string TierName;
  bool MapPhonemes = true;
  double FrameShift = 0.01;
  int DetectedFormat = AUTOMATIC;
  std::string ErrorMessage;

private:
  vtkPhonemeSegmentReader(const vtkPhonemeSegmentReader&) = delete;
  void operator=(const vtkPhonemeSegmentReader&) = delete;
};

#endif
