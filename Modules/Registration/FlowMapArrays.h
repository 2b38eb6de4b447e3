/**
 * @file FlowMapArrays.h
 * @brief Maps and flow fields between vtkImageData and the flow kernel's plain vectors.
 *
 * A map is a 2D vtkImageData (one slice) whose point arrays are its channels
 * (each component of each named array a channel) with an optional unsigned
 * char `Valid`; a flow field is a 2D vtkImageData with the 2-component float
 * `Flow` (du, dv in cells, DESIGN.md 3) and optionally `Reliable`. Errors (a
 * missing array, a volume) are std::runtime_error naming what is wrong.
 */
#ifndef FlowMapArrays_h
#define FlowMapArrays_h

#include "ArticulateRegistrationModule.h" // For export macro
#include "OpticalFlowEstimation.h"     // For FlowMap, FlowField

#include <string> // For std::string
#include <vector> // For std::vector

class vtkImageData;
class vtkInformationVector;

namespace articulate
{
/// The named arrays of `image` as channels (all components of each); `Valid`
/// when the image has it. `what` names the image in errors ("map A").
ARTICULATEREGISTRATION_EXPORT FlowMap ReadFlowMap(
  vtkImageData* image, const std::vector<std::string>& arrays, const std::string& what);

/// Every point array except `Valid` as channels, in order, with the number of
/// components of each (so that WriteFlowMapArrays can put them back).
ARTICULATEREGISTRATION_EXPORT FlowMap ReadAllArrays(
  vtkImageData* image, std::vector<std::string>& names, std::vector<int>& components, const std::string& what);

/// The channels back as float arrays of the given names and component
/// counts, and `Valid`, into `image` (geometry already set).
ARTICULATEREGISTRATION_EXPORT void WriteFlowMapArrays(vtkImageData* image, const FlowMap& map,
  const std::vector<std::string>& names, const std::vector<int>& components);

/// `Flow` (and `Reliable` when present) of a flow image.
ARTICULATEREGISTRATION_EXPORT FlowField ReadFlowField(vtkImageData* image, const std::string& what);

/// `Flow` and, when the field has it, `Reliable` into `image`.
ARTICULATEREGISTRATION_EXPORT void WriteFlowField(vtkImageData* image, const FlowField& flow);

/// A filter's RequestUpdateExtent for whole maps: each connected input port
/// of the first `ports` asked for its whole extent (pyramids and warps need
/// every cell).
ARTICULATEREGISTRATION_EXPORT void RequestWholeExtents(vtkInformationVector** inputVector, int ports);
} // namespace articulate

#endif
