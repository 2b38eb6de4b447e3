/**
 * @class   vtkLLEEmbedding
 * @brief   Locally Linear Embedding of the rows of a table (thesis 6.3, Eqs 6.3-6.4).
 *
 * The input is a vtkTable, one row a point: its coordinates are the columns
 * PREFIX1, PREFIX2, ... (InputColumnPrefix, e.g. `Lip`), or with an empty
 * prefix (the default) every numeric column; or a vtkPointSet (vtkPolyData,
 * ...), whose points are the points. The output is the input's type: the
 * input with the embedding's coordinates added as the columns (a table) or
 * point arrays (a point set) `LLE01`...`LLEd`.
 *
 * With an EmbeddedColumn (e.g. `Retained` of vtkHomogeneousSubsampler), only
 * the rows where it is nonzero are embedded; every other row is placed out
 * of sample (its weights over its k nearest embedded rows applied to their
 * coordinates), so that every row has coordinates.
 *
 * The kernel is articulate::lle (LocallyLinearEmbedding.h): FLANN's exact
 * neighbours, weights regularized by reg * trace of the local Gram matrix
 * (scikit-learn's `method="standard"`), the sparse M = (I - W)^T (I - W), and
 * its bottom eigenvectors by a dense solver (up to DenseLimit rows) or by
 * Spectra's shift-invert Lanczos. Coordinates are M's unit eigenvectors, so
 * they scale with 1/sqrt(m).
 */
#ifndef vtkLLEEmbedding_h
#define vtkLLEEmbedding_h

#include "ArticulateAnalysisModule.h" // For export macro
#include "vtkPassInputTypeAlgorithm.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATEANALYSIS_EXPORT vtkLLEEmbedding : public vtkPassInputTypeAlgorithm
{
public:
  static vtkLLEEmbedding* New();
  vtkTypeMacro(vtkLLEEmbedding, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// k, neighbours of each point (default 6, the thesis's large corpus).
  vtkSetClampMacro(NumberOfNeighbors, int, 1, 1000);
  vtkGetMacro(NumberOfNeighbors, int);
  ///@}

  ///@{
  /// d, dimensions of the embedding (default 6); at most k.
  vtkSetClampMacro(NumberOfDimensions, int, 1, 1000);
  vtkGetMacro(NumberOfDimensions, int);
  ///@}

  ///@{
  /// reg, the local Gram matrix's regularization relative to its trace
  /// (default 1e-3, scikit-learn's).
  vtkSetClampMacro(Regularization, double, 0.0, 1e6);
  vtkGetMacro(Regularization, double);
  ///@}

  enum EigenSolvers
  {
    AUTOMATIC = 0,
    DENSE = 1,
    SHIFT_INVERT = 2
  };
  ///@{
  /// AUTOMATIC (default: dense up to DenseLimit rows, default 200, shift-invert beyond).
  vtkSetClampMacro(EigenSolver, int, AUTOMATIC, SHIFT_INVERT);
  vtkGetMacro(EigenSolver, int);
  vtkSetClampMacro(DenseLimit, int, 0, 100000);
  vtkGetMacro(DenseLimit, int);
  ///@}

  enum NeighborhoodRules
  {
    AUTOMATIC_NEIGHBORHOODS = 0,
    NEAREST_NEIGHBORHOODS = 1,
    SYMMETRIC_NEIGHBORHOODS = 2
  };
  ///@{
  /// AUTOMATIC_NEIGHBORHOODS (default): the k nearest, separate parts
  /// joined, made symmetric where they form more than one closed class,
  /// which leaves LLE ill-posed (LocallyLinearEmbedding.h); NEAREST: standard
  /// LLE always (neither joined nor symmetric); SYMMETRIC: joined and always
  /// symmetric.
  vtkSetClampMacro(Neighborhood, int, AUTOMATIC_NEIGHBORHOODS, SYMMETRIC_NEIGHBORHOODS);
  vtkGetMacro(Neighborhood, int);
  ///@}

  ///@{
  /// The coordinates' columns: PREFIX1, PREFIX2, ...; empty (default) for
  /// every numeric column.
  vtkSetStdStringFromCharMacro(InputColumnPrefix);
  vtkGetCharFromStdStringMacro(InputColumnPrefix);
  ///@}

  ///@{
  /// A column whose nonzero rows are embedded, the others placed out of
  /// sample; empty (default): every row is embedded.
  vtkSetStdStringFromCharMacro(EmbeddedColumn);
  vtkGetCharFromStdStringMacro(EmbeddedColumn);
  ///@}

  ///@{
  /// The output holds the input's columns and the LLE columns (default on),
  /// or the LLE columns only.
  vtkSetMacro(AppendInput, bool);
  vtkGetMacro(AppendInput, bool);
  vtkBooleanMacro(AppendInput, bool);
  ///@}

  ///@{
  /// After an update: M's eigenvalues of the kept dimensions (ascending), the
  /// solver taken ("dense" or "shift-invert"), the neighbour graph's
  /// connected parts and the edges that joined them, the closed classes of
  /// the joined graph and whether the neighbourhoods were made symmetric, the rows
  /// embedded and the points whose neighbours all coincide with them; a
  /// sentence on the neighbour graph for the user where it was not one
  /// closed, connected part (empty otherwise).
  int GetNumberOfEigenvalues() const { return static_cast<int>(this->Eigenvalues.size()); }
  double GetEigenvalue(int i) const { return this->Eigenvalues[static_cast<std::size_t>(i)]; }
  vtkGetCharFromStdStringMacro(UsedSolver);
  vtkGetMacro(NeighborGraphComponents, int);
  vtkGetMacro(NumberOfJoiningEdges, int);
  vtkGetMacro(NumberOfClosedNeighborClasses, int);
  vtkGetMacro(SymmetricNeighborhoods, bool);
  vtkGetCharFromStdStringMacro(NeighborGraphNote);
  vtkGetMacro(NumberOfEmbeddedRows, vtkIdType);
  vtkGetMacro(NumberOfCoincidentPoints, vtkIdType);
  ///@}

  /// The reason of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkLLEEmbedding();
  ~vtkLLEEmbedding() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfNeighbors = 6;
  int NumberOfDimensions = 6;
  double Regularization = 1e-3;
  int EigenSolver = AUTOMATIC;
  int DenseLimit = 200;
  std::string InputColumnPrefix;
  std::string EmbeddedColumn;
  bool AppendInput = true;
  std::vector<double> Eigenvalues;
  std::string UsedSolver;
  int Neighborhood = AUTOMATIC_NEIGHBORHOODS;
  int NeighborGraphComponents = 0;
  int NumberOfJoiningEdges = 0;
  int NumberOfClosedNeighborClasses = 0;
  bool SymmetricNeighborhoods = false;
  std::string NeighborGraphNote;
  vtkIdType NumberOfEmbeddedRows = 0;
  vtkIdType NumberOfCoincidentPoints = 0;
  std::string ErrorMessage;

private:
  vtkLLEEmbedding(const vtkLLEEmbedding&) = delete;
  void operator=(const vtkLLEEmbedding&) = delete;
};

#endif
