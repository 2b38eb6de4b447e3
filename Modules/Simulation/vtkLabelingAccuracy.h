/**
 * @class   vtkLabelingAccuracy
 * @brief   How far `articulate label`'s phonemes and beeps are from the simulator's truth.
 *
 * For every sequence of a simulated, labelled corpus: the phone boundaries of
 * `sequences/<id>/phonemes.tsv` against the truth's `truth/<id>/phonemes.tsv`
 * (CompareBoundaries of AlignmentEvaluation.h, pooled over the corpus), and
 * the start and end beeps found (`sequences/<id>/sync.json`) against the
 * times the simulator played them (`truth/<id>/session.json`). The figures of
 * the demo's label stage and of BENCHMARKS.md.
 */
#ifndef vtkLabelingAccuracy_h
#define vtkLabelingAccuracy_h

#include "ArticulateSimulationModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For std::string

class ARTICULATESIMULATION_EXPORT vtkLabelingAccuracy : public vtkObject
{
public:
  static vtkLabelingAccuracy* New();
  vtkTypeMacro(vtkLabelingAccuracy, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The simulated corpus, labelled.
  vtkSetStdStringFromCharMacro(Corpus);
  vtkGetCharFromStdStringMacro(Corpus);

  /// Compares; false with ErrorMessage (a file missing or unreadable).
  bool Run();

  ///@{
  /// After Run: the boundaries compared, the share within 20 ms, their mean
  /// absolute error (s), and the worst beep error (s) over all sequences.
  vtkGetMacro(NumberOfBoundaries, int);
  vtkGetMacro(Within20ms, double);
  vtkGetMacro(MeanBoundaryError, double);
  vtkGetMacro(WorstBeepError, double);
  ///@}

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkLabelingAccuracy() = default;
  ~vtkLabelingAccuracy() override = default;

  std::string Corpus;
  int NumberOfBoundaries = 0;
  double Within20ms = 0.0;
  double MeanBoundaryError = 0.0;
  double WorstBeepError = 0.0;
  std::string ErrorMessage;

private:
  vtkLabelingAccuracy(const vtkLabelingAccuracy&) = delete;
  void operator=(const vtkLabelingAccuracy&) = delete;
};

#endif
