/**
 * @class   vtkSubstitutionGraphView
 * @brief   A window that draws the substitution graph (thesis Fig. 10.10): viseme codes, their phonemes, and the valid substitutions with their costs.
 *
 * Input: vtkSubstitutionGraph's graph (or the graph of any vtkDirectedGraph
 * source with vertex arrays `Code` and `Phonemes` and edge array `Cost`).
 * Each vertex is labelled with its code and phonemes, each edge (A -> B: B's
 * instances may stand in for A's) with its cost; the vertices on a circle in
 * the order of their codes, so that the drawing is the same every time.
 * vtkGraphLayoutView (VTK's Infovis views) draws it. Screenshot() for
 * scripts and tests, Start() for people (pan and zoom with the mouse).
 */
#ifndef vtkSubstitutionGraphView_h
#define vtkSubstitutionGraphView_h

#include "ArticulateViewsModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkAlgorithmOutput;
class vtkRenderWindow;

class ARTICULATEVIEWS_EXPORT vtkSubstitutionGraphView : public vtkObject
{
public:
  static vtkSubstitutionGraphView* New();
  vtkTypeMacro(vtkSubstitutionGraphView, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetGraphConnection(vtkAlgorithmOutput* port);
  ///@{
  /// The window's size in pixels (default 800 x 800).
  vtkSetVector2Macro(Size, int);
  vtkGetVector2Macro(Size, int);
  ///@}

  /// Builds the drawing; false with ErrorMessage.
  bool Update();
  bool Screenshot(const char* fileName);
  void Start();
  vtkRenderWindow* GetRenderWindow();
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkSubstitutionGraphView();
  ~vtkSubstitutionGraphView() override;

  int Size[2] = { 800, 800 };
  std::string ErrorMessage;

private:
  vtkSubstitutionGraphView(const vtkSubstitutionGraphView&) = delete;
  void operator=(const vtkSubstitutionGraphView&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Scene;
};

#endif
