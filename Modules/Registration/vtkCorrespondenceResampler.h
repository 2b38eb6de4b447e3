/**
 * @class   vtkCorrespondenceResampler
 * @brief   A frame sampled on the reference grid through its flow: a registered mesh (thesis 8.2, Eqs 8.5-8.6).
 *
 * Inputs: port 0 the frame's cylindrical map (vtkCylindricalProjection:
 * `Radius`, `Texture`, `Valid` and the axis in field data), port 1 the flow
 * from the reference map's cells to the frame's map (e.g. G_k o F_i of the
 * multistage flow), port 2 the reference map, whose valid cells (the mask)
 * are the registered mesh's vertices. Each vertex p takes the frame's radius
 * and texture at p + F(p) and becomes the 3D point at that map position
 * (the inverse of Eq. 8.1's projection, in the aligned frame's
 * coordinates); two triangles join each 2 x 2 block of mask cells. Every
 * frame so has the same vertices in the same order: its points are the shape
 * vector s (Eq. 8.5), its `Texture` the texture vector t (Eq. 8.6).
 *
 * Point data: `Texture`, `Valid` (0 where the frame had no data there: the
 * vertex then keeps the reference's radius at the flowed position),
 * `ReferenceCell` (the map cell of the vertex). Field data: `ValidFraction`.
 */
#ifndef vtkCorrespondenceResampler_h
#define vtkCorrespondenceResampler_h

#include "ArticulateRegistrationModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string

class ARTICULATEREGISTRATION_EXPORT vtkCorrespondenceResampler : public vtkPolyDataAlgorithm
{
public:
  static vtkCorrespondenceResampler* New();
  vtkTypeMacro(vtkCorrespondenceResampler, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The flow (port 1) and the reference map (port 2); the frame's map is port 0.
  void SetFlowConnection(vtkAlgorithmOutput* flow) { this->SetInputConnection(1, flow); }
  void SetReferenceConnection(vtkAlgorithmOutput* reference) { this->SetInputConnection(2, reference); }

  /// The reason of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkCorrespondenceResampler();
  ~vtkCorrespondenceResampler() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string ErrorMessage;

private:
  vtkCorrespondenceResampler(const vtkCorrespondenceResampler&) = delete;
  void operator=(const vtkCorrespondenceResampler&) = delete;
};

#endif
