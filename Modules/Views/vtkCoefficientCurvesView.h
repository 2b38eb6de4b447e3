/**
 * @class   vtkCoefficientCurvesView
 * @brief   A chart of one model coefficient over time for several trajectories: a synthesis against its recording and the baselines (thesis Fig. 13.1).
 *
 * Each trajectory is a coefficient table (`Time`, `a1`...: a synthesized
 * `trajectory.tsv`, or the model's `coefficients.tsv` with the sequence to
 * take) with its name in the legend; each is drawn from 0 at its first row,
 * so that curves of different clocks line up. Component (1-based, default
 * 1) says which a_k. vtkChartXY draws it; Screenshot() for scripts and
 * tests, Start() for people (zoom and pan with the mouse).
 */
#ifndef vtkCoefficientCurvesView_h
#define vtkCoefficientCurvesView_h

#include "ArticulateViewsModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkRenderWindow;
class vtkTable;

class ARTICULATEVIEWS_EXPORT vtkCoefficientCurvesView : public vtkObject
{
public:
  static vtkCoefficientCurvesView* New();
  vtkTypeMacro(vtkCoefficientCurvesView, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// A trajectory: its table, the sequence of it to take (empty: every row), its name.
  void AddTrajectory(vtkTable* coefficients, const char* sequence, const char* name);
  void RemoveAllTrajectories();

  ///@{
  /// The coefficient drawn (1-based, default 1).
  vtkSetClampMacro(Component, int, 1, 1000);
  vtkGetMacro(Component, int);
  /// The window's size in pixels (default 960 x 480).
  vtkSetVector2Macro(Size, int);
  vtkGetVector2Macro(Size, int);
  ///@}

  bool Update();
  bool Screenshot(const char* fileName);
  void Start();
  vtkRenderWindow* GetRenderWindow();
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkCoefficientCurvesView();
  ~vtkCoefficientCurvesView() override;

  int Component = 1;
  int Size[2] = { 960, 480 };
  std::string ErrorMessage;

private:
  vtkCoefficientCurvesView(const vtkCoefficientCurvesView&) = delete;
  void operator=(const vtkCoefficientCurvesView&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Scene;
};

#endif
