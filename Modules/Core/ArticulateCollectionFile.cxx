#include "ArticulateCollectionFile.h"

#include "ArticulateAtomicFile.h"
#include "PhonemeSegmentFormats.h"
#include "vtkNew.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace articulate
{
std::vector<CollectionEntry> ReadCollection(const std::string& fileName)
{
  if (!std::ifstream(fileName))
  {
    throw std::runtime_error(fileName + ": cannot open the collection (.pvd)");
  }
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(fileName.c_str());
  if (!parser->Parse())
  {
    throw std::runtime_error(fileName + ": not an XML collection (.pvd)");
  }
  vtkXMLDataElement* root = parser->GetRootElement();
  vtkXMLDataElement* collection = root ? root->FindNestedElementWithName("Collection") : nullptr;
  if (!root || std::string(root->GetName()) != "VTKFile" || !root->GetAttribute("type") ||
    std::string(root->GetAttribute("type")) != "Collection" || !collection)
  {
    throw std::runtime_error(fileName + ": not a VTKFile of type Collection");
  }
  std::vector<CollectionEntry> entries;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* e = collection->GetNestedElement(i);
    if (std::string(e->GetName()) != "DataSet")
    {
      continue;
    }
    const char* file = e->GetAttribute("file");
    if (!file || !*file)
    {
      throw std::runtime_error(fileName + ": DataSet " + std::to_string(i) + " has no file");
    }
    CollectionEntry entry;
    entry.File = file;
    entry.Time = static_cast<double>(entries.size());
    if (const char* time = e->GetAttribute("timestep"))
    {
      char* end = nullptr;
      entry.Time = std::strtod(time, &end);
      if (end == time || *end != '\0' || !std::isfinite(entry.Time))
      {
        throw std::runtime_error(fileName + ": DataSet " + std::to_string(i) + " has timestep '" +
          std::string(time).substr(0, 40) + "', not a number");
      }
    }
    entries.push_back(entry);
  }
  if (entries.empty())
  {
    throw std::runtime_error(fileName + ": the collection lists no frame");
  }
  std::stable_sort(entries.begin(), entries.end(),
    [](const CollectionEntry& a, const CollectionEntry& b) { return a.Time < b.Time; });
  for (std::size_t i = 1; i < entries.size(); ++i)
  {
    if (entries[i].Time == entries[i - 1].Time)
    {
      throw std::runtime_error(fileName + ": timestep " + FormatDouble(entries[i].Time) + " is listed twice (" +
        entries[i - 1].File + " and " + entries[i].File + ")");
    }
  }
  return entries;
}

void WriteCollection(const std::string& fileName, const std::vector<CollectionEntry>& entries)
{
  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const auto& e : entries)
  {
    pvd << "    <DataSet timestep=\"" << FormatDouble(e.Time) << "\" part=\"0\" file=\"" << e.File << "\"/>\n";
  }
  pvd << "  </Collection>\n</VTKFile>\n";
  WriteFileAtomically(fileName, pvd.str());
}

std::string FolderOfFile(const std::string& fileName)
{
  const std::size_t slash = fileName.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : fileName.substr(0, slash);
}
} // namespace articulate
