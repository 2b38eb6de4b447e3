/**
 * @file ArticulateCollectionFile.h
 * @brief The `.pvd` collection files of the toolkit (ParaView's format), read and written in one place.
 *
 * A collection lists one dataset file per time step, relative to the `.pvd`:
 * `<DataSet timestep="T" part="0" file="F"/>`. Scan sequences, registered
 * meshes, model figures and exported animations all use it, so ParaView opens
 * each of them as a time series. Not wrapped: a plain C++ helper of Core.
 */
#ifndef ArticulateCollectionFile_h
#define ArticulateCollectionFile_h

#include "ArticulateCoreModule.h" // For export macro

#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
struct ARTICULATECORE_EXPORT CollectionEntry
{
  double Time = 0.0;
  std::string File; ///< as the collection names it: relative to the .pvd's folder
};

/**
 * The entries of a `.pvd`, ordered by time. Throws std::runtime_error
 * "FILE: reason" when the file is missing or not a VTK collection, lists no
 * dataset, or has a dataset without a file, a timestep that is not a finite
 * number, or a timestep listed twice (either would reorder or lose frames).
 */
ARTICULATECORE_EXPORT std::vector<CollectionEntry> ReadCollection(const std::string& fileName);

/// Writes the collection atomically (one version string for the toolkit).
ARTICULATECORE_EXPORT void WriteCollection(const std::string& fileName, const std::vector<CollectionEntry>& entries);

/// The folder of a file name ("." when it has none): where its entries are.
ARTICULATECORE_EXPORT std::string FolderOfFile(const std::string& fileName);
} // namespace articulate

#endif
