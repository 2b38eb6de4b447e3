/**
 * @class   vtkPhonemeSegmentWriter
 * @brief   Writes a phoneme segment table (Start, End, Phoneme) to a file.
 *
 * Input: a vtkTable as vtkPhonemeSegmentReader makes it. Formats as for the
 * reader; AUTOMATIC picks one from the file name's extension (`.tsv`,
 * `.TextGrid`, `.ctm`, `.lab` = HTK, `.seg` = Sphinx). The file is written to
 * a temporary name and renamed when complete, so a failed write leaves
 * nothing behind. Times are written in shortest round-trip form where the
 * format allows (TSV, TextGrid, CTM, Festival); HTK rounds to 100 ns and
 * Sphinx to 1 ms. TextGrid and Festival fill gaps between segments (empty
 * interval, SIL), since neither format can leave a gap.
 */
#ifndef vtkPhonemeSegmentWriter_h
#define vtkPhonemeSegmentWriter_h

#include "ArticulateCoreModule.h" // For export macro
#include "vtkWriter.h"

#include <string> // For std::string

class vtkTable;

class ARTICULATECORE_EXPORT vtkPhonemeSegmentWriter : public vtkWriter
{
public:
  static vtkPhonemeSegmentWriter* New();
  vtkTypeMacro(vtkPhonemeSegmentWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// Output format (vtkPhonemeSegmentReader::Formats); AUTOMATIC (default)
  /// from the extension, TSV when it says nothing.
  vtkSetClampMacro(Format, int, 0, 6);
  vtkGetMacro(Format, int);
  ///@}

  ///@{
  /// TextGrid: tier name (default "phones").
  vtkSetStdStringFromCharMacro(TierName);
  vtkGetCharFromStdStringMacro(TierName);
  ///@}

  ///@{
  /// TextGrid: Praat's short text form (default off: the long form).
  vtkSetMacro(ShortTextGrid, bool);
  vtkGetMacro(ShortTextGrid, bool);
  vtkBooleanMacro(ShortTextGrid, bool);
  ///@}

  ///@{
  /// TextGrid: UTF-16 big endian with byte order mark (default off: UTF-8).
  vtkSetMacro(UTF16, bool);
  vtkGetMacro(UTF16, bool);
  vtkBooleanMacro(UTF16, bool);
  ///@}

  ///@{
  /// CTM: utterance id (default "utterance").
  vtkSetStdStringFromCharMacro(Utterance);
  vtkGetCharFromStdStringMacro(Utterance);
  ///@}

  /// "FILE: reason" of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

  vtkTable* GetInput();

protected:
  vtkPhonemeSegmentWriter() = default;
  ~vtkPhonemeSegmentWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  std::string FileName;
  int Format = 0;
  std::string TierName = "phones";
  bool ShortTextGrid = false;
  bool UTF16 = false;
  std::string Utterance = "utterance";
  std::string ErrorMessage;

private:
  vtkPhonemeSegmentWriter(const vtkPhonemeSegmentWriter&) = delete;
  void operator=(const vtkPhonemeSegmentWriter&) = delete;
};

#endif
