/**
 * @class   vtkStripeSmoothingFilter
 * @brief   Smooths away the residue of the projected fringes (thesis 7.2).
 *
 * The fringes leave thin undulations on the skin that run along the image
 * rows (the coded axis is x). A horizontal binomial filter of KernelSize taps
 * (default 5), Passes times (default 2), over the valid pixels of
 * `Coordinates` (invalid neighbours left out, weights renormalized) removes
 * them and leaves the eyes and eyebrows, whose details are larger.
 */
#ifndef vtkStripeSmoothingFilter_h
#define vtkStripeSmoothingFilter_h

#include "ArticulatePreprocessingModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For std::string

class ARTICULATEPREPROCESSING_EXPORT vtkStripeSmoothingFilter : public vtkImageAlgorithm
{
public:
  static vtkStripeSmoothingFilter* New();
  vtkTypeMacro(vtkStripeSmoothingFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Binomial taps along rows, odd (default 5, the thesis's).
  vtkSetClampMacro(KernelSize, int, 1, 99);
  vtkGetMacro(KernelSize, int);
  ///@}

  ///@{
  /// Passes of the filter (default 2, the thesis's).
  vtkSetClampMacro(Passes, int, 0, 100);
  vtkGetMacro(Passes, int);
  ///@}

  /// The reason of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkStripeSmoothingFilter() = default;
  ~vtkStripeSmoothingFilter() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int KernelSize = 5;
  int Passes = 2;
  std::string ErrorMessage;

private:
  vtkStripeSmoothingFilter(const vtkStripeSmoothingFilter&) = delete;
  void operator=(const vtkStripeSmoothingFilter&) = delete;
};

#endif
