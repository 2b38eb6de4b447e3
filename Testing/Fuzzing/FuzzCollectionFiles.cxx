// Fuzz target: `.pvd` collections (ReadCollection), which every sequence
// reader opens first. What is accepted is ordered by finite, distinct times
// and names a file for each.
#include "ArticulateFuzzing.h"

#include "ArticulateCollectionFile.h"

#include <cmath>

using namespace articulate;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string file = fuzzing::InputFile("scans.pvd", data, size);
  std::vector<CollectionEntry> entries;
  if (!fuzzing::Accepted([&] { entries = ReadCollection(file); }))
    return 0;
  if (entries.empty())
    fuzzing::Broken("an accepted collection lists no dataset");
  for (std::size_t i = 0; i < entries.size(); ++i)
  {
    if (!std::isfinite(entries[i].Time) || entries[i].File.empty())
      fuzzing::Broken("an accepted entry has no finite time or no file");
    if (i > 0 && !(entries[i - 1].Time < entries[i].Time))
      fuzzing::Broken("accepted entries are not ordered by distinct times");
  }
  return 0;
}
