/**
 * @file ProjectorPreviewFile.h
 * @brief The projector-coordinate preview of a decoded frame as a PNG file.
 *
 * What `articulate decode --preview` writes (vtkProjectorCoordinatePreview
 * through vtkPNGWriter), for a C++ or Python user the same: the path is
 * checked before the decoding so that a preview that cannot be written does
 * not fail a command after its output is there, and the file is written
 * atomically (ArticulateAtomicFile.h).
 */
#ifndef ProjectorPreviewFile_h
#define ProjectorPreviewFile_h

#include "ArticulateAcquisitionModule.h" // For export macro

#include <string> // For std::string

class vtkImageData;

namespace articulate
{
/// Throws std::invalid_argument "FILE: reason" unless `file` ends in .png
/// and its folder exists.
ARTICULATEACQUISITION_EXPORT void CheckProjectorPreviewFile(const std::string& file);

/// The preview of `decoded` (a vtkPhaseShiftReader frame) written to `file`;
/// throws std::runtime_error with the preview's or the writer's reason.
ARTICULATEACQUISITION_EXPORT void WriteProjectorPreview(vtkImageData* decoded, const std::string& file);
} // namespace articulate

#endif
