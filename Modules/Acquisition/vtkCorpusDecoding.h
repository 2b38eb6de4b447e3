/**
 * @class   vtkCorpusDecoding
 * @brief   Decodes the camera images of every sequence of a corpus into scan frames: what `articulate decode CORPUS` runs.
 *
 * For C++ and Python users alike. Each sequence of `CORPUS/corpus.json`
 * that has camera images (`sequences/<id>/patterns/patterns.json`) is read
 * by vtkPhaseShiftReader (Gray code + phase shifting, or tracking, thesis
 * 6.2) and streamed by vtkScanSequenceWriter into `sequences/<id>/scans.pvd`,
 * which is replaced only once the new frames are complete. A sequence without
 * camera images (scans recorded elsewhere) is left as it is.
 *
 * The scanner's geometry is CalibrationFileName, or by default the corpus's
 * own `calibration.json`; without either the frames hold projector
 * coordinates only (no `Coordinates`), which a note says. The corpus lock is
 * held while writing.
 */
#ifndef vtkCorpusDecoding_h
#define vtkCorpusDecoding_h

#include "ArticulateAcquisitionModule.h" // For export macro
#include "vtkCorpusStage.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATEACQUISITION_EXPORT vtkCorpusDecoding : public vtkCorpusStage
{
public:
  static vtkCorpusDecoding* New();
  vtkTypeMacro(vtkCorpusDecoding, vtkCorpusStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// calibration.json to triangulate with; empty (default): the corpus's own.
  vtkSetStdStringFromCharMacro(CalibrationFileName);
  vtkGetCharFromStdStringMacro(CalibrationFileName);

  /// vtkPhaseShiftReader's Channel: the grey value of colour images
  /// (default vtkPhaseShiftReader::LUMINANCE).
  vtkSetClampMacro(Channel, int, 0, 3);
  vtkGetMacro(Channel, int);

  ///@{
  /// vtkPhaseShiftReader's thresholds, in 8-bit grey levels scaled to the
  /// images' depth (defaults: the reader's, set in the constructor).
  vtkSetClampMacro(MinimumModulation, double, -1.0, 255.0);
  vtkGetMacro(MinimumModulation, double);
  vtkSetClampMacro(MinimumGrayContrast, double, -1.0, 255.0);
  vtkGetMacro(MinimumGrayContrast, double);
  vtkSetClampMacro(SaturationLevel, double, -1.0, 255.0);
  vtkGetMacro(SaturationLevel, double);
  /// vtkPhaseShiftReader's AutomaticModulation (default off).
  vtkSetMacro(AutomaticModulation, bool);
  vtkGetMacro(AutomaticModulation, bool);
  /// vtkPhaseShiftReader's TemporalBlend (default: the reader's).
  vtkSetClampMacro(TemporalBlend, double, 0.0, 0.9);
  vtkGetMacro(TemporalBlend, double);
  ///@}

  /// Decodes and writes; false with ErrorMessage. ProgressEvent over the
  /// whole corpus.
  bool Run();

  ///@{
  /// After Run: the sequences decoded with their frames written and in all,
  /// what the user should hear ("ID: dropped frame N: reason", no
  /// calibration) and may want to (a sequence without camera images).
  int GetNumberOfSequences() const { return static_cast<int>(this->Sequences.size()); }
  std::string GetSequence(int i) const { return this->Sequences.at(static_cast<std::size_t>(i)); }
  int GetNumberOfWrittenFrames(int i) const { return this->WrittenFrames.at(static_cast<std::size_t>(i)); }
  int GetNumberOfFrames(int i) const { return this->Frames.at(static_cast<std::size_t>(i)); }
  bool GetTriangulated() const { return this->Triangulated; }
  ///@}

protected:
  vtkCorpusDecoding();
  ~vtkCorpusDecoding() override = default;

  std::string CalibrationFileName;
  int Channel = 0;
  double MinimumModulation = 0.0;
  double MinimumGrayContrast = 0.0;
  double SaturationLevel = 0.0;
  bool AutomaticModulation = false;
  double TemporalBlend = 0.0;
  std::vector<std::string> Sequences;
  std::vector<int> WrittenFrames;
  std::vector<int> Frames;
  bool Triangulated = false;

private:
  vtkCorpusDecoding(const vtkCorpusDecoding&) = delete;
  void operator=(const vtkCorpusDecoding&) = delete;
};

#endif
