/**
 * @class   vtkRegistrationAccuracy
 * @brief   How far registered meshes are from the simulator's truth (mm), over the face or a region of it.
 *
 * For a simulated corpus after `articulate register`: each vertex of the
 * reference frame's registered mesh gets the true surface point under it
 * (the `TrueCorrespondence` of the nearest decoded reference pixel); in
 * frame f of a sequence, the truth's pixel showing that surface point
 * (nearest correspondence, within MatchTolerance) gives the point's true
 * camera position, moved into the reference frame's head pose
 * (`truth/<id>/pose.tsv`; the truth is `truth/<id>/scans.pvd` for a corpus
 * simulated as camera images, the scans themselves for one simulated as
 * scans); the registered vertex should be there. RMS is
 * over the vertex-frames so found (every FrameStep-th frame), Seen their
 * share of all. VertexWeights (optional: a model's `Region`) restricts the
 * vertices to those with weight > 0. Model's benchmark measures the same.
 */
#ifndef vtkRegistrationAccuracy_h
#define vtkRegistrationAccuracy_h

#include "ArticulateSimulationModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <string> // For std::string

class vtkDataArray;
class vtkSynthesisEvaluation;

class ARTICULATESIMULATION_EXPORT vtkRegistrationAccuracy : public vtkObject
{
public:
  static vtkRegistrationAccuracy* New();
  vtkTypeMacro(vtkRegistrationAccuracy, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The corpus, and its sequence to measure (default empty: every one).
  vtkSetStdStringFromCharMacro(Corpus);
  vtkGetCharFromStdStringMacro(Corpus);
  vtkSetStdStringFromCharMacro(SequenceId);
  vtkGetCharFromStdStringMacro(SequenceId);
  ///@}

  ///@{
  /// Every this many frames are measured (default 4).
  vtkSetClampMacro(FrameStep, int, 1, 1000);
  vtkGetMacro(FrameStep, int);
  /// The largest difference of true correspondences that still matches (default 1.5, as the benchmark).
  vtkSetClampMacro(MatchTolerance, double, 0.0, 1e6);
  vtkGetMacro(MatchTolerance, double);
  ///@}

  /// Per-vertex weights (a model's Region); only vertices with weight > 0 count (default: all).
  void SetVertexWeights(vtkDataArray* weights);

  bool Run();

  /**
   * The simulator's truth of `corpus` as the reference of a synthesis
   * evaluation (TruthLipReference.h): what a C++ user sets with
   * vtkSynthesisEvaluation::SetReferenceFunction, for Python and the demo.
   */
  static void SetTruthReference(vtkSynthesisEvaluation* evaluation, const char* corpus);
  vtkGetCharFromStdStringMacro(ErrorMessage);

  ///@{
  /// After Run: mm, and the share of vertex-frames the truth showed.
  vtkGetMacro(RMS, double);
  vtkGetMacro(Seen, double);
  vtkGetMacro(NumberOfFrames, int);
  ///@}

protected:
  vtkRegistrationAccuracy() = default;
  ~vtkRegistrationAccuracy() override = default;

  std::string Corpus;
  std::string SequenceId;
  int FrameStep = 4;
  double MatchTolerance = 1.5;
  vtkSmartPointer<vtkDataArray> VertexWeights;
  std::string ErrorMessage;
  double RMS = 0.0;
  double Seen = 0.0;
  int NumberOfFrames = 0;

private:
  vtkRegistrationAccuracy(const vtkRegistrationAccuracy&) = delete;
  void operator=(const vtkRegistrationAccuracy&) = delete;
};

#endif
