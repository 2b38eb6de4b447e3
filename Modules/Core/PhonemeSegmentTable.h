/**
 * @file PhonemeSegmentTable.h
 * @brief Phoneme segments as a vtkTable and back (DESIGN.md section 3).
 *
 * The table has columns `Start`, `End` (double, seconds), `Phoneme`
 * (vtkStringArray) and, when any segment has one, `Confidence` (double, -1
 * where not given). Not wrapped: plain helpers of the segment reader/writer.
 */
#ifndef PhonemeSegmentTable_h
#define PhonemeSegmentTable_h

#include "ArticulateCoreModule.h"     // For export macro
#include "PhonemeSegmentFormats.h" // For PhonemeSegment

#include <vector> // For std::vector

class vtkTable;

namespace articulate
{
/// Fills (replaces the columns of) a table with segments.
ARTICULATECORE_EXPORT void SegmentsToTable(const std::vector<PhonemeSegment>& segments, vtkTable* table);

/// Segments of a table with Start, End and Phoneme columns (Confidence
/// optional). Throws SegmentFormatError naming the missing column otherwise.
ARTICULATECORE_EXPORT std::vector<PhonemeSegment> TableToSegments(vtkTable* table);
} // namespace articulate

#endif
