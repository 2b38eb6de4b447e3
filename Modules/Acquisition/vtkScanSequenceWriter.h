/**
 * @class   vtkScanSequenceWriter
 * @brief   Writes a scan sequence as a ParaView collection: `.pvd` + one `.vti` per frame.
 *
 * Asks its input for one time step after another (streaming: one frame in
 * memory) and writes each to `<stem>/frame_NNNNN.vti` beside FileName
 * (`<stem>.pvd`): VTK XML image data, LZ4, raw appended. The `.pvd` lists
 * every frame with its time. Frames are written to `<stem>.part/` and moved
 * into place when all are done, and the `.pvd` is written last, atomically:
 * a failed run leaves no half-written sequence. An existing `<stem>/` is
 * replaced only when the toolkit wrote it (it holds the output mark of
 * ArticulateAtomicFile.h) or is empty, unless Force is on; the old frames
 * are removed only after the new ones are in place. Input frames that carry a
 * field-data string `DropReason` (vtkPhaseShiftReader's dropped frames) are
 * left out and listed in GetDroppedFrames. An input without time steps is
 * written as one frame at time 0.
 */
#ifndef vtkScanSequenceWriter_h
#define vtkScanSequenceWriter_h

#include "ArticulateAcquisitionModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string>  // For std::string
#include <utility> // For std::pair
#include <vector>  // For std::vector

namespace articulate
{
/// A `.pvd` collection listing `files` (relative to it) at `times`, written atomically.
ARTICULATEACQUISITION_EXPORT void WriteScanCollection(
  const std::string& fileName, const std::vector<double>& times, const std::vector<std::string>& files);
}

class ARTICULATEACQUISITION_EXPORT vtkScanSequenceWriter : public vtkImageAlgorithm
{
public:
  static vtkScanSequenceWriter* New();
  vtkTypeMacro(vtkScanSequenceWriter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The collection to write (`.pvd`).
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// Replace an existing `<stem>/` folder that the toolkit did not write.
  /// Default off: such a folder is a user's, and Write refuses it.
  vtkSetMacro(Force, bool);
  vtkGetMacro(Force, bool);
  vtkBooleanMacro(Force, bool);
  ///@}

  ///@{
  /// Leave out frames the input fails on (listed in GetDroppedFrames). Default
  /// on (the decoder drops frames it cannot decode); off makes any such frame
  /// an error and nothing is written (a reader's unreadable file is bad input).
  vtkSetMacro(AllowDroppedFrames, bool);
  vtkGetMacro(AllowDroppedFrames, bool);
  vtkBooleanMacro(AllowDroppedFrames, bool);
  ///@}

  /// Writes every time step of the input; false with ErrorMessage. Progress
  /// events per frame.
  bool Write();

  /// Frames written by the last Write.
  int GetNumberOfWrittenFrames() const { return this->WrittenFrames; }

  /// Frames left out by the last Write: (frame index, reason).
  const std::vector<std::pair<int, std::string>>& GetDroppedFrames() const { return this->DroppedFrames; }
  ///@{
  /// The same for Python and other wrapped languages: how many, and the i-th's
  /// frame index and reason.
  int GetNumberOfDroppedFrames() const { return static_cast<int>(this->DroppedFrames.size()); }
  int GetDroppedFrameIndex(int i) const { return this->DroppedFrames.at(static_cast<std::size_t>(i)).first; }
  std::string GetDroppedFrameReason(int i) const { return this->DroppedFrames.at(static_cast<std::size_t>(i)).second; }
  ///@}

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkScanSequenceWriter();
  ~vtkScanSequenceWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  std::string FileName;
  std::string ErrorMessage;
  bool Force = false;
  bool AllowDroppedFrames = true;
  int WrittenFrames = 0;
  std::vector<std::pair<int, std::string>> DroppedFrames;

private:
  vtkScanSequenceWriter(const vtkScanSequenceWriter&) = delete;
  void operator=(const vtkScanSequenceWriter&) = delete;
};

#endif
