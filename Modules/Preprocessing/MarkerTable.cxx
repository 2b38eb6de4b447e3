#include "MarkerTable.h"

#include "ArticulateAtomicFile.h"
#include "ArticulateTSV.h"
#include "PhonemeSegmentFormats.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkStringArray.h"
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
  const vtkSmartPointer<vtkTable> renamed = RenameMarkers(t, ids);
  std::ostringstream out;
  out.precision(9);
  for (vtkIdType c = 0; c < renamed->GetNumberOfColumns(); ++c)
  {
    out << (c ? "\t" : "") << renamed->GetColumnName(c);
  }
  out << '\n';
  for (vtkIdType r = 0; r < renamed->GetNumberOfRows(); ++r)
  {
    for (vtkIdType c = 0; c < renamed->GetNumberOfColumns(); ++c)
    {
      const vtkVariant value = renamed->GetValue(r, c);
      out << (c ? "\t" : "");
      if (value.IsDouble())
      {
        out << value.ToDouble();
      }
      else
      {
        out << value.ToString();
      }
    }
    out << '\n';
  }
  WriteFileAtomically(file, out.str());
}

vtkSmartPointer<vtkTable> RenameMarkers(vtkTable* t, const std::vector<int>& ids)
{
  if (!t || t->GetNumberOfRows() == 0 || !t->GetColumnByName("marker"))
  {
    throw std::runtime_error("no markers to rename (update the tracker first)");
  }
  auto renamed = vtkSmartPointer<vtkTable>::New();
  auto column = [&](vtkAbstractArray* a, const char* name) {
    a->SetName(name);
    a->SetNumberOfTuples(t->GetNumberOfRows());
    renamed->AddColumn(a);
  };
  vtkNew<vtkIntArray> frame, marker, rigid, weak, lost;
  vtkNew<vtkStringArray> name;
  vtkNew<vtkDoubleArray> time, x, y, z, u, v, score;
  column(frame, "frame");
  column(time, "time");
  column(marker, "marker");
  column(name, "name");
  column(rigid, "rigid");
  vtkDoubleArray* values[] = { x, y, z, u, v, score };
  const char* valueNames[] = { "x", "y", "z", "u", "v", "score" };
  for (int c = 0; c < 6; ++c)
  {
    column(values[c], valueNames[c]);
  }
  column(weak, "weak");
  column(lost, "lost");
  for (vtkIdType r = 0; r < t->GetNumberOfRows(); ++r)
  {
    auto get = [&](const char* c) { return t->GetValueByName(r, c).ToDouble(); };
    const int k = static_cast<int>(get("marker"));
    const int id = ids.empty() ? k : ids.at(static_cast<std::size_t>(k));
    const int isLost = static_cast<int>(get("lost"));
    frame->SetValue(r, static_cast<int>(get("frame")));
    time->SetValue(r, get("time"));
    marker->SetValue(r, id >= 0 ? id : 1000 + k);
    name->SetValue(r, "m" + std::to_string(k));
    rigid->SetValue(r, id >= 0 && !isLost ? static_cast<int>(get("rigid")) : 0);
    for (int c = 0; c < 6; ++c)
    {
      values[c]->SetValue(r, get(valueNames[c]));
    }
    weak->SetValue(r, static_cast<int>(get("weak")));
    lost->SetValue(r, isLost);
  }
  return renamed;
}

RigidMarkerPositions RigidMarkersOf(vtkTable* t)
{
  if (!t || !t->GetColumnByName("frame") || !t->GetColumnByName("marker") || !t->GetColumnByName("rigid") ||
    !t->GetColumnByName("x") || !t->GetColumnByName("y") || !t->GetColumnByName("z"))
  {
    throw std::runtime_error("not a marker table (columns frame, marker, rigid, x, y, z)");
  }
  const bool hasLost = t->GetColumnByName("lost") != nullptr;
  RigidMarkerPositions markers;
  for (vtkIdType r = 0; r < t->GetNumberOfRows(); ++r)
  {
    if (t->GetValueByName(r, "rigid").ToInt() != 1 || (hasLost && t->GetValueByName(r, "lost").ToInt() != 0))
    {
      continue;
    }
    markers[t->GetValueByName(r, "frame").ToInt()][t->GetValueByName(r, "marker").ToInt()] = {
      t->GetValueByName(r, "x").ToDouble(), t->GetValueByName(r, "y").ToDouble(), t->GetValueByName(r, "z").ToDouble()
    };
  }
  return markers;
}

RigidMarkerPositions ReadRigidMarkers(const std::string& file)
{
  const auto table = ParseTSV(ReadFileBytes(file), file);
  RigidMarkerPositions markers;
  for (std::size_t r = 0; r < table.Rows.size(); ++r)
  {
    if (table.Get(r, "rigid") != "1")
    {
      continue;
    }
    markers[std::stoi(table.Get(r, "frame"))][std::stoi(table.Get(r, "marker"))] = { std::stod(table.Get(r, "x")),
      std::stod(table.Get(r, "y")), std::stod(table.Get(r, "z")) };
  }
  return markers;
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
