/**
 * @class   vtkManifoldInspector
 * @brief   A window that shows the viseme manifold: three dimensions of the LLE (or PCA) coordinates as a 3D scatter coloured by phoneme (thesis Fig. 10.6).
 *
 * Input: an embedding table (`analysis/embedding.tsv` of vtkCorpusAnalysis,
 * vtkLLEEmbedding's output: one row per frame with `Sequence`, `Time`,
 * `Phoneme` and the columns `LLE01`, ...; ColumnPrefix says which). Each
 * row is a point at its Dimensions (1-based, default 1, 2, 3), coloured by
 * its phoneme (a legend lists them); HighlightPhoneme greys out the others,
 * to see where one phoneme's cluster lies. Picking a row (Pick(row), or a
 * click in the window) marks it and shows its lip shape, the model's face of
 * that row (SetModelConnection, SetCoefficientsConnection: the model and its
 * `coefficients.tsv`), with its sequence, frame time and phoneme.
 *
 * Screenshot() for scripts and tests, Start() for people (the scatter turns
 * with the mouse; a click picks the nearest point).
 */
#ifndef vtkManifoldInspector_h
#define vtkManifoldInspector_h

#include "ArticulateViewsModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkAlgorithmOutput;
class vtkRenderWindow;
class vtkTable;

class ARTICULATEVIEWS_EXPORT vtkManifoldInspector : public vtkObject
{
public:
  static vtkManifoldInspector* New();
  vtkTypeMacro(vtkManifoldInspector, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The embedding table.
  void SetEmbedding(vtkTable* embedding);
  ///@{
  /// The model and its coefficient table, for the picked row's lip shape (optional).
  void SetModelConnection(vtkAlgorithmOutput* port);
  void SetCoefficientsConnection(vtkAlgorithmOutput* port);
  ///@}

  ///@{
  /// The embedding's columns: PREFIX01... (default "LLE"), and the three shown (1-based, default 1 2 3).
  vtkSetStdStringFromCharMacro(ColumnPrefix);
  vtkGetCharFromStdStringMacro(ColumnPrefix);
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /// One phoneme in colour, the others grey (default empty: all in colour).
  vtkSetStdStringFromCharMacro(HighlightPhoneme);
  vtkGetCharFromStdStringMacro(HighlightPhoneme);
  ///@}

  ///@{
  /// The window's size in pixels (default 960 x 640).
  vtkSetVector2Macro(Size, int);
  vtkGetVector2Macro(Size, int);
  ///@}

  /// Builds the view (again after a change); false with ErrorMessage.
  bool Update();
  /// Marks a row and shows its lip shape; false with ErrorMessage.
  bool Pick(int row);
  vtkGetMacro(PickedRow, int);

  bool Screenshot(const char* fileName);
  void Start();
  vtkRenderWindow* GetRenderWindow();
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkManifoldInspector();
  ~vtkManifoldInspector() override;

  std::string ColumnPrefix = "LLE";
  int Dimensions[3] = { 1, 2, 3 };
  std::string HighlightPhoneme;
  int Size[2] = { 960, 640 };
  int PickedRow = -1;
  std::string ErrorMessage;

private:
  vtkManifoldInspector(const vtkManifoldInspector&) = delete;
  void operator=(const vtkManifoldInspector&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Scene;
};

#endif
