/**
 * @file ArticulateFrameLabels.h
 * @brief The frame labels of a sequence (`labels.tsv`, written by `articulate label`) as a vtkTable.
 *
 * Columns `frame time phoneme is_viseme kept`: frame i of the 40 Hz scan
 * sequence, its time in audio seconds, the phoneme spoken, 1 on the first
 * frame of a phoneme span (the viseme, thesis 8.4.2), 1 inside the speech
 * span that is kept. Not wrapped: a plain C++ helper of Core.
 */
#ifndef ArticulateFrameLabels_h
#define ArticulateFrameLabels_h

#include "ArticulateCoreModule.h" // For export macro

#include <string> // For std::string

class vtkTable;

namespace articulate
{
/**
 * Reads labels.tsv into `table` with columns Frame (int), Time (double),
 * Phoneme (string, normalized to the inventory), IsViseme (int) and Kept
 * (int). Throws std::runtime_error "FILE:LINE: reason" on a missing column,
 * a value that is not a number, an unknown phoneme, or frames that are not
 * 0, 1, 2, ... in order.
 */
ARTICULATECORE_EXPORT void ReadFrameLabels(const std::string& fileName, vtkTable* table);
} // namespace articulate

#endif
