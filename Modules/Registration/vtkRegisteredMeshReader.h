/**
 * @class   vtkRegisteredMeshReader
 * @brief   Streams a sequence's registered meshes (`registered/<id>/frames.pvd`) as time steps.
 *
 * The meshes `articulate register` writes: every frame the reference grid's
 * vertices moved to where they lie in that frame (the shape vector s, Eq.
 * 8.5) with `Texture` (the texture vector t, Eq. 8.6), in the same vertex
 * order in every frame of every sequence. One frame is read per requested
 * time step. With SkipFlaggedFrames (default on) the frames that
 * `registration.json` beside the sequence's folder flags (too few valid
 * cells, closed eyes: thesis Fig. 8.5) are not among the time steps at all,
 * so that a model is not trained on them (a sequence whose every frame is
 * flagged has no time step and GetNumberOfFrames() is 0). The output's field data holds the
 * frame's `Frame` index in the sequence, its `Time` and the `Sequence` id.
 */
#ifndef vtkRegisteredMeshReader_h
#define vtkRegisteredMeshReader_h

#include "ArticulateRegistrationModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATEREGISTRATION_EXPORT vtkRegisteredMeshReader : public vtkPolyDataAlgorithm
{
public:
  static vtkRegisteredMeshReader* New();
  vtkTypeMacro(vtkRegisteredMeshReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The sequence's collection, `registered/<id>/frames.pvd`.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// Leave out the frames registration.json flags (default on). Without a
  /// registration.json beside the folder no frame is flagged.
  vtkSetMacro(SkipFlaggedFrames, bool);
  vtkGetMacro(SkipFlaggedFrames, bool);
  vtkBooleanMacro(SkipFlaggedFrames, bool);
  ///@}

  /// After UpdateInformation: the frames published as time steps, their
  /// index in the sequence and time, and the flagged frames left out.
  int GetNumberOfFrames() const { return static_cast<int>(this->Frames.size()); }
  int GetFrameIndex(int i) const { return this->Frames[static_cast<std::size_t>(i)]; }
  double GetFrameTime(int i) const { return this->Times[static_cast<std::size_t>(i)]; }
  int GetNumberOfFlaggedFrames() const { return this->FlaggedFrames; }
  /// All frames of the sequence, flagged ones included.
  int GetNumberOfSequenceFrames() const { return this->SequenceFrames; }
  /// The sequence id: its folder's name.
  vtkGetCharFromStdStringMacro(SequenceId);

  /// "FILE: reason" of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkRegisteredMeshReader();
  ~vtkRegisteredMeshReader() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  bool SkipFlaggedFrames = true;
  std::string SequenceId;
  std::string ErrorMessage;
  std::vector<int> Frames;
  std::vector<double> Times;
  std::vector<std::string> Files;
  int FlaggedFrames = 0;
  int SequenceFrames = 0;

private:
  vtkRegisteredMeshReader(const vtkRegisteredMeshReader&) = delete;
  void operator=(const vtkRegisteredMeshReader&) = delete;
};

#endif
