#include "vtkMarkerTable.h"

#include "vtkArticulateAtomicFile.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <limits>
#include <sstream>
#include <stdexcept>

namespace articulate
{
void WriteMarkerTable(vtkTable* t, const std::vector<int>& ids, const std::string& file)
{
  if (!t || t->GetNumberOfRows() == 0 || !t->GetColumnByName("marker"))
  {
    throw std::runtime_error("no markers to write (update the tracker first)");
  }
  std::ostringstream out;
  out.precision(9);
  out << "frame\ttime\tmarker\tname\trigid\tx\ty\tz\tu\tv\tscore\tweak\tlost\n";
  for (vtkIdType r = 0; r < t->GetNumberOfRows(); ++r)
  {
    auto get = [&](const char* c) { return t->GetValueByName(r, c).ToDouble(); };
    const int k = static_cast<int>(get("marker"));
    const int id = ids.empty() ? k : ids[static_cast<std::size_t>(k)];
    const int lost = static_cast<int>(get("lost"));
    out << static_cast<int>(get("frame")) << '\t' << get("time") << '\t' << (id >= 0 ? id : 1000 + k) << "\tm" << k << '\t'
        << (id >= 0 && !lost ? static_cast<int>(get("rigid")) : 0);
    for (const char* c : { "x", "y", "z", "u", "v", "score" })
    {
      out << '\t' << get(c);
    }
    out << '\t' << static_cast<int>(get("weak")) << '\t' << lost << '\n';
  }
  WriteFileAtomically(file, out.str());
}

std::vector<std::vector<double>> MarkersAt(vtkTable* t, int frame)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::vector<double>> points;
  for (vtkIdType r = 0; r < t->GetNumberOfRows(); ++r)
  {
    if (static_cast<int>(t->GetValueByName(r, "frame").ToDouble()) != frame)
    {
      continue;
    }
    const bool lost = t->GetValueByName(r, "lost").ToInt() != 0;
    points.push_back(lost ? std::vector<double>{ nan, nan, nan }
                          : std::vector<double>{ t->GetValueByName(r, "x").ToDouble(), t->GetValueByName(r, "y").ToDouble(),
                              t->GetValueByName(r, "z").ToDouble() });
  }
  return points;
}
} // namespace articulate
