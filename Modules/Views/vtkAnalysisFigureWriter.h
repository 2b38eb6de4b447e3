/**
 * @class   vtkAnalysisFigureWriter
 * @brief   The viseme analysis's figures as PNG files (thesis Figs 10.4, 10.5/10.7, 10.8).
 *
 * Input 0: the frames with their LLE coordinates, labels and branches
 * (vtkVisemeStarAnalysis's output 2, or `analysis/embedding.tsv` read by
 * vtkDelimitedTableReader): `LLE01`..., `Phoneme`, `IsViseme`, `Branch`,
 * `BranchPosition`, and `Retained` where present. Input 1 (optional): the
 * reduction curve (`Threshold`, `Remaining`, vtkHomogeneousSubsampler's
 * output 1). Writes into Directory:
 *  - `reduction.png` (with input 1): the samples left against the threshold
 *    (Fig. 10.4), the threshold used (SetThreshold) marked in red;
 *  - `embedding.png`: the frames in three chosen LLE dimensions
 *    (SetDimensions, 1-based, default 1, 2, 3; the thesis showed 1, 2 and 4)
 *    as small grey points, the viseme frames as larger points coloured by
 *    phoneme (Figs 10.5 and 10.7), seen along the diagonal;
 *  - `branches.png`: every viseme frame's position on its branch (x, 0 at
 *    the origin, 1 at the tip) against the branch (y), coloured by phoneme
 *    as above: the projection of Fig. 10.8.
 * Rendering is off screen in an OpenGL window: on Debian's VTK this needs an
 * X display (`xvfb-run` where there is none). Each file appears whole or not
 * at all.
 */
#ifndef vtkAnalysisFigureWriter_h
#define vtkAnalysisFigureWriter_h

#include "ArticulateViewsModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string

class ARTICULATEVIEWS_EXPORT vtkAnalysisFigureWriter : public vtkTableAlgorithm
{
public:
  static vtkAnalysisFigureWriter* New();
  vtkTypeMacro(vtkAnalysisFigureWriter, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The reduction curve (port 1, optional).
  void SetReductionCurveConnection(vtkAlgorithmOutput* curve) { this->SetInputConnection(1, curve); }

  ///@{
  /// The folder the figures are written to.
  vtkSetStdStringFromCharMacro(Directory);
  vtkGetCharFromStdStringMacro(Directory);
  ///@}

  ///@{
  /// The LLE dimensions of embedding.png (1-based; default 1, 2, 3).
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /// The subsampling threshold marked on reduction.png (negative: none).
  vtkSetMacro(Threshold, double);
  vtkGetMacro(Threshold, double);
  ///@}

  /// Writes the figures; false with ErrorMessage.
  bool Write();

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkAnalysisFigureWriter();
  ~vtkAnalysisFigureWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  std::string Directory;
  int Dimensions[3] = { 1, 2, 3 };
  double Threshold = -1.0;
  std::string ErrorMessage;

private:
  vtkAnalysisFigureWriter(const vtkAnalysisFigureWriter&) = delete;
  void operator=(const vtkAnalysisFigureWriter&) = delete;
};

#endif
