/**
 * @class   vtkScanSequenceReader
 * @brief   Reads a scan sequence (`.pvd` + `.vti` frames) one time step at a time.
 *
 * The collection's `DataSet` entries give the frames' times and files
 * (relative to the `.pvd`); the output has those TIME_STEPS and reads the
 * frame of the requested time (the nearest) when asked, nothing more: a
 * filter that walks the sequence holds one frame. Reads what
 * vtkScanSequenceWriter, `articulate decode` and `articulate simulate` write,
 * and ParaView's own collections of image data.
 */
#ifndef vtkScanSequenceReader_h
#define vtkScanSequenceReader_h

#include "ArticulateAcquisitionModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATEACQUISITION_EXPORT vtkScanSequenceReader : public vtkImageAlgorithm
{
public:
  static vtkScanSequenceReader* New();
  vtkTypeMacro(vtkScanSequenceReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The collection (`.pvd`).
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /// Frames of the collection (after UpdateInformation).
  int GetNumberOfFrames() const { return static_cast<int>(this->Files.size()); }
  /// Time and file (as the collection names it) of frame i.
  double GetFrameTime(int i) const { return this->Times[static_cast<std::size_t>(i)]; }
  std::string GetFrameFileName(int i) const { return this->Files[static_cast<std::size_t>(i)]; }
  /// The path of frame i's file: the collection's folder joined with its name.
  std::string GetFramePath(int i) const;

  /// "FILE: reason" of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkScanSequenceReader();
  ~vtkScanSequenceReader() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  std::string ErrorMessage;
  std::vector<double> Times;
  std::vector<std::string> Files;

private:
  vtkScanSequenceReader(const vtkScanSequenceReader&) = delete;
  void operator=(const vtkScanSequenceReader&) = delete;
};

#endif
