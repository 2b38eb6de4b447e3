/**
 * @class   vtkCommonMask
 * @brief   The map cells valid in every frame of a sequence of maps: the common mask of thesis 8.2.
 *
 * The input is a sequence of maps (time steps of 2D images with `Valid`,
 * such as vtkAlignedCylindricalMap's); the output is one map of the same
 * cells whose `Valid` is 1 where every frame had the cell. The filter asks
 * for each time step in turn (CONTINUE_EXECUTING), one map held at a time.
 * A frame with a `RegistrationProblem` (not aligned) is left out: a frame
 * that is flagged later must not empty the mask. The output's field data
 * `NumberOfFrames` counts the frames that were used. The scans are cropped
 * to the mask of a whole corpus (the AND of its sequences') before the flows.
 */
#ifndef vtkCommonMask_h
#define vtkCommonMask_h

#include "ArticulateRegistrationModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATEREGISTRATION_EXPORT vtkCommonMask : public vtkImageAlgorithm
{
public:
  static vtkCommonMask* New();
  vtkTypeMacro(vtkCommonMask, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkCommonMask() = default;
  ~vtkCommonMask() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string ErrorMessage;
  std::vector<double> Times;
  std::size_t Current = 0;
  std::vector<unsigned char> Mask;
  int Used = 0;

private:
  vtkCommonMask(const vtkCommonMask&) = delete;
  void operator=(const vtkCommonMask&) = delete;
};

#endif
