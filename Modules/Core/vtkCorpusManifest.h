/**
 * @class   vtkCorpusManifest
 * @brief   The manifest `corpus.json` of a recording session (DESIGN.md section 4).
 *
 * A corpus folder holds `corpus.json`, `calibration.json` and
 * `sequences/<id>/...`. The manifest says which sequences there are, how many
 * scan frames each has and at which rate, the camera image size, the reference
 * frame of the registration (thesis section 8.3: f_ref), the length unit and
 * whether the corpus is simulated (then `truth/` exists). Keys other stages add
 * are kept through a read/write round trip.
 *
 * File layout (JSON):
 * @code
 * {
 *   "format": "articulate-corpus", "version": 1,
 *   "name": "session", "units": "mm", "simulated": false,
 *   "scan_frame_rate": 40, "camera_frame_rate": 200,
 *   "image_size": [640, 480],
 *   "reference": { "sequence": "s001", "frame": 0 },
 *   "sequences": [ { "id": "s001", "frames": 412, "frame_rate": 40,
 *                    "kind": "sentence", "text": "..." } ]
 * }
 * @endcode
 */
#ifndef vtkCorpusManifest_h
#define vtkCorpusManifest_h

#include "ArticulateCoreModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class ARTICULATECORE_EXPORT vtkCorpusManifest : public vtkObject
{
public:
  static vtkCorpusManifest* New();
  vtkTypeMacro(vtkCorpusManifest, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Reads/writes `corpus.json`. Read returns false and sets ErrorMessage
   * ("FILE:LINE: reason" or "FILE: key reason") on a bad file, leaving the
   * manifest unchanged. Write is atomic (temporary file, then rename).
   */
  bool Read(const std::string& fileName);
  bool Write(const std::string& fileName);
  ///@}

  /// Empties the manifest (no sequences, defaults).
  void Initialize();

  vtkGetCharFromStdStringMacro(ErrorMessage);

  ///@{
  /// Name of the session (default "corpus").
  vtkSetStdStringFromCharMacro(Name);
  vtkGetCharFromStdStringMacro(Name);
  ///@}

  ///@{
  /// Length unit of all coordinates (default "mm").
  vtkSetStdStringFromCharMacro(Units);
  vtkGetCharFromStdStringMacro(Units);
  ///@}

  ///@{
  /// True for corpora made by the simulator (default false).
  vtkSetMacro(Simulated, bool);
  vtkGetMacro(Simulated, bool);
  vtkBooleanMacro(Simulated, bool);
  ///@}

  ///@{
  /// Scan frames per second (default 40, thesis section 7.1).
  vtkSetClampMacro(ScanFrameRate, double, 1e-3, 1e6);
  vtkGetMacro(ScanFrameRate, double);
  ///@}

  ///@{
  /// Camera images per second (default 200, thesis section 7.1).
  vtkSetClampMacro(CameraFrameRate, double, 1e-3, 1e6);
  vtkGetMacro(CameraFrameRate, double);
  ///@}

  ///@{
  /// Camera image size in pixels (default 640 x 480).
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /// The registration's global reference frame: sequence id and frame index.
  vtkSetStdStringFromCharMacro(ReferenceSequence);
  vtkGetCharFromStdStringMacro(ReferenceSequence);
  vtkSetClampMacro(ReferenceFrame, int, 0, VTK_INT_MAX);
  vtkGetMacro(ReferenceFrame, int);
  ///@}

  ///@{
  /**
   * Sequences. AddSequence returns the new index, or -1 when the id is empty,
   * not a plain file name, or already used. A frame rate of 0 means the corpus
   * rate.
   */
  int AddSequence(const std::string& id, int numberOfFrames, double frameRate = 0.0);
  int GetNumberOfSequences() const;
  /// Index of a sequence id, -1 when absent.
  int FindSequence(const std::string& id) const;
  std::string GetSequenceId(int i) const;
  int GetSequenceNumberOfFrames(int i) const;
  void SetSequenceNumberOfFrames(int i, int numberOfFrames);
  /// The sequence's own frame rate, or the corpus's when it has none.
  double GetSequenceFrameRate(int i) const;
  /// "sentence", "expression", "still", ... (free text, default "sentence").
  std::string GetSequenceKind(int i) const;
  void SetSequenceKind(int i, const std::string& kind);
  /// What is spoken (the transcript), empty when nothing.
  std::string GetSequenceText(int i) const;
  void SetSequenceText(int i, const std::string& text);
  /// The sequence's folder relative to the corpus: "sequences/<id>".
  std::string GetSequenceDirectory(int i) const;
  ///@}

protected:
  vtkCorpusManifest();
  ~vtkCorpusManifest() override;

  std::string ErrorMessage;
  std::string Name = "corpus";
  std::string Units = "mm";
  bool Simulated = false;
  double ScanFrameRate = 40.0;
  double CameraFrameRate = 200.0;
  int ImageSize[2] = { 640, 480 };
  std::string ReferenceSequence;
  int ReferenceFrame = 0;

private:
  vtkCorpusManifest(const vtkCorpusManifest&) = delete;
  void operator=(const vtkCorpusManifest&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
