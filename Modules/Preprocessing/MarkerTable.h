/**
 * @file MarkerTable.h
 * @brief vtkMarkerTracker's table as the markers.tsv file, and one frame's markers from it.
 *
 * The file vtkRigidHeadAlignment reads (columns frame, time, marker, name,
 * rigid, x, y, z, then u, v, score, weak, lost), written by the tracker and
 * by vtkCorpusRegistration, which renames the markers of other sequences
 * after the reference's. The same table in memory goes to the alignment's
 * marker ports, so that no file connects two filters of one process.
 */
#ifndef MarkerTable_h
#define MarkerTable_h

#include "ArticulatePreprocessingModule.h" // For export macro

#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <map>    // For std::map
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
ARTICULATEPREPROCESSING_EXPORT void WriteMarkerTable(vtkTable* table, const std::vector<int>& ids, const std::string& file);
/// The tracker's table with its markers renamed as WriteMarkerTable does (the file's columns).
ARTICULATEPREPROCESSING_EXPORT vtkSmartPointer<vtkTable> RenameMarkers(vtkTable* table, const std::vector<int>& ids);
/// frame -> marker -> x, y, z of the rigid markers that are not lost.
using RigidMarkerPositions = std::map<int, std::map<int, std::vector<double>>>;
/// The rigid markers of a tracker's (or RenameMarkers') table; std::runtime_error when it is not one.
ARTICULATEPREPROCESSING_EXPORT RigidMarkerPositions RigidMarkersOf(vtkTable* table);
/// The rigid markers of a markers.tsv file; std::runtime_error "FILE: reason".
ARTICULATEPREPROCESSING_EXPORT RigidMarkerPositions ReadRigidMarkers(const std::string& file);

/// Frame f's marker positions (x, y, z; NaN where lost), in marker order.
ARTICULATEPREPROCESSING_EXPORT std::vector<std::vector<double>> MarkersAt(vtkTable* table, int frame);
} // namespace articulate

#endif
