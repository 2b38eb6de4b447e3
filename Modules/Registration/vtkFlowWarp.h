/**
 * @class   vtkFlowWarp
 * @brief   Bilinear backward warping of a map by a flow field, and flow composition.
 *
 * Input 0 is any 2D map (every point array is warped, each component
 * bilinearly), input 1 a flow field (`Flow`, as vtkOpticalFlow writes it).
 * The output has the flow's geometry and W(p) = M(p + F(p)) for each array
 * of the map M, as float arrays, with `Valid` marking the cells whose sample
 * fell inside M and on its valid cells.
 *
 * With Compose on, the map must be a flow field too (F_bc) and the output is
 * the flow through both: F_ac(p) = F_ab(p) + F_bc(p + F_ab(p)), F_ab being
 * input 1 (thesis 8.3: F_i = F_k->i o P_i). Cells whose second flow falls
 * outside keep the first flow alone and are marked invalid.
 */
#ifndef vtkFlowWarp_h
#define vtkFlowWarp_h

#include "ArticulateRegistrationModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For std::string

class ARTICULATEREGISTRATION_EXPORT vtkFlowWarp : public vtkImageAlgorithm
{
public:
  static vtkFlowWarp* New();
  vtkTypeMacro(vtkFlowWarp, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The flow field (port 1); the map is port 0 (SetInputConnection).
  void SetFlowConnection(vtkAlgorithmOutput* flow) { this->SetInputConnection(1, flow); }

  ///@{
  /// Compose the map's flow with the flow of port 1 (default off: warp).
  vtkSetMacro(Compose, bool);
  vtkGetMacro(Compose, bool);
  vtkBooleanMacro(Compose, bool);
  ///@}

  /// The reason of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkFlowWarp();
  ~vtkFlowWarp() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool Compose = false;
  std::string ErrorMessage;

private:
  vtkFlowWarp(const vtkFlowWarp&) = delete;
  void operator=(const vtkFlowWarp&) = delete;
};

#endif
