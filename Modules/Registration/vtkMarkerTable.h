/**
 * @file vtkMarkerTable.h
 * @brief vtkMarkerTracker's table as the markers.tsv file, and one frame's markers from it.
 *
 * The file vtkRigidHeadAlignment reads (columns frame, time, marker, name,
 * rigid, x, y, z, then u, v, score, weak, lost), written by the tracker and
 * by `articulate register`, which renames the markers of other sequences
 * after the reference's.
 */
#ifndef vtkMarkerTable_h
#define vtkMarkerTable_h

#include "ArticulateRegistrationModule.h" // For export macro

#include <string> // For std::string
#include <vector> // For std::vector

class vtkTable;

namespace articulate
{
/**
 * Writes the table (atomically) in the markers.tsv form. `ids`, when not
 * empty, renames marker k to ids[k]; a negative id (a marker with no
 * counterpart) becomes 1000 + k, not rigid. Lost positions are never rigid.
 * std::runtime_error when the table is not a tracker's or cannot be written.
 */
ARTICULATEREGISTRATION_EXPORT void WriteMarkerTable(vtkTable* table, const std::vector<int>& ids, const std::string& file);

/// Frame f's marker positions (x, y, z; NaN where lost), in marker order.
ARTICULATEREGISTRATION_EXPORT std::vector<std::vector<double>> MarkersAt(vtkTable* table, int frame);
} // namespace articulate

#endif
