/**
 * @class   vtkModelFigureWriter
 * @brief   The morphable model's figures as PNG files (thesis Figs 8.7-8.8): components and variance curve.
 *
 * Input: the model polydata (vtkWeightedPCA, vtkMorphableModelReader).
 * Writes into Directory:
 *  - `components.png`: the mean face (left) and, for each of the first
 *    NumberOfComponents components, the mean moved by +Deviations (top) and
 *    -Deviations (bottom) standard deviations along it (the thesis uses 3),
 *    shaded, seen from the front, in one image;
 *  - `variance.png`: the cumulative share of the region's variance against
 *    the number of components (Eq. 5.5).
 * Rendering is off screen in an OpenGL window: on Debian's VTK this needs an
 * X display (`xvfb-run` where there is none); without one Write fails with
 * that reason. Each file appears whole or not at all.
 */
#ifndef vtkModelFigureWriter_h
#define vtkModelFigureWriter_h

#include "ArticulateViewsModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string

class ARTICULATEVIEWS_EXPORT vtkModelFigureWriter : public vtkPolyDataAlgorithm
{
public:
  static vtkModelFigureWriter* New();
  vtkTypeMacro(vtkModelFigureWriter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The folder the figures go to (it must exist).
  vtkSetStdStringFromCharMacro(Directory);
  vtkGetCharFromStdStringMacro(Directory);
  ///@}

  ///@{
  /// Components shown (default 4, as Figs 8.7-8.8; at most the model's).
  vtkSetClampMacro(NumberOfComponents, int, 1, 20);
  vtkGetMacro(NumberOfComponents, int);
  ///@}

  ///@{
  /// Standard deviations each way along a component (default 3, the thesis's).
  vtkSetClampMacro(Deviations, double, 0.0, 100.0);
  vtkGetMacro(Deviations, double);
  ///@}

  ///@{
  /// The size of one face's panel in pixels (default 240 x 300).
  vtkSetVector2Macro(PanelSize, int);
  vtkGetVector2Macro(PanelSize, int);
  ///@}

  /// Renders and writes both figures; false with ErrorMessage.
  bool Write();

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkModelFigureWriter();
  ~vtkModelFigureWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  std::string Directory;
  int NumberOfComponents = 4;
  double Deviations = 3.0;
  int PanelSize[2] = { 240, 300 };
  std::string ErrorMessage;

private:
  vtkModelFigureWriter(const vtkModelFigureWriter&) = delete;
  void operator=(const vtkModelFigureWriter&) = delete;
};

#endif
