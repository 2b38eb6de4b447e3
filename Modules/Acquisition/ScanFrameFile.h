/**
 * @file ScanFrameFile.h
 * @brief One scan frame as the toolkit stores it on disk: a `.vti` with LZ4 and raw appended data.
 *
 * The frames of every scan sequence (vtkScanSequenceWriter, the simulator's
 * scans and truth, `articulate decode -o frame.vti`) are VTK XML image data
 * written the same way, so that any VTK or ParaView reader opens them:
 * LZ4-compressed (noisy floats hardly compress, and zlib takes four times as
 * long) and raw appended, not base64 (a third smaller and much faster).
 * Read back with vtkXMLImageDataReader or vtkScanSequenceReader.
 */
#ifndef ScanFrameFile_h
#define ScanFrameFile_h

#include "ArticulateAcquisitionModule.h" // For export macro

#include <string> // For std::string

class vtkImageData;

namespace articulate
{
/// Writes `frame` to `file` (not atomically: into a temporary folder, or
/// through AtomicFile). Throws std::runtime_error "FILE: cannot write (disk
/// full?)".
ARTICULATEACQUISITION_EXPORT void WriteScanFrame(vtkImageData* frame, const std::string& file);

/// The pixels of `frame` whose `Valid` is not 0 (0 without the array).
ARTICULATEACQUISITION_EXPORT long CountValidPixels(vtkImageData* frame);
}

#endif
