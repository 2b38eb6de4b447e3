/**
 * @class   vtkMouthCueWriter
 * @brief   Writes phoneme segments as Rhubarb Lip Sync mouth cues (A-H, X), TSV or JSON by the file's extension.
 *
 * The input is a phoneme segment table (vtkPhonemeSegmentReader, a
 * synthesis's `phonemes.tsv`, `articulate align`): MouthCues.h gives the
 * shapes and the layouts. `.json` writes Rhubarb's JSON (with SoundFile and
 * Duration in its metadata), anything else its TSV. Cues shorter than
 * ShortestCue (default 0.04 s, one frame at 25 fps: a drawing held for less
 * is never seen) join the cue before. The file appears whole or not at
 * all; vtkMouthCueReader reads it back.
 */
#ifndef vtkMouthCueWriter_h
#define vtkMouthCueWriter_h

#include "ArticulateExportModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string

class ARTICULATEEXPORT_EXPORT vtkMouthCueWriter : public vtkTableAlgorithm
{
public:
  static vtkMouthCueWriter* New();
  vtkTypeMacro(vtkMouthCueWriter, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  ///@{
  /// The audio the cues belong to (JSON metadata; default empty).
  vtkSetStdStringFromCharMacro(SoundFile);
  vtkGetCharFromStdStringMacro(SoundFile);
  ///@}

  ///@{
  /// The cues' end in seconds (default 0: the last segment's end).
  vtkSetClampMacro(Duration, double, 0.0, 1e6);
  vtkGetMacro(Duration, double);
  ///@}

  ///@{
  /// Cues shorter than this (seconds) join the one before (default 0.04; 0: keep all).
  vtkSetClampMacro(ShortestCue, double, 0.0, 10.0);
  vtkGetMacro(ShortestCue, double);
  ///@}

  /// Writes the file; false with ErrorMessage.
  bool Write();
  vtkGetCharFromStdStringMacro(ErrorMessage);
  /// The number of cues last written.
  vtkGetMacro(NumberOfCues, int);

protected:
  vtkMouthCueWriter();
  ~vtkMouthCueWriter() override = default;

  std::string FileName;
  std::string SoundFile;
  double Duration = 0.0;
  double ShortestCue = 0.04;
  std::string ErrorMessage;
  int NumberOfCues = 0;

private:
  vtkMouthCueWriter(const vtkMouthCueWriter&) = delete;
  void operator=(const vtkMouthCueWriter&) = delete;
};

#endif
