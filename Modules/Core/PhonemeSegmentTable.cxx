#include "PhonemeSegmentTable.h"

#include "ArticulateArrayNames.h"
#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

namespace articulate
{
void SegmentsToTable(const std::vector<PhonemeSegment>& segments, vtkTable* table)
{
  vtkNew<vtkDoubleArray> start;
  start->SetName(names::Start);
  vtkNew<vtkDoubleArray> end;
  end->SetName(names::End);
  vtkNew<vtkStringArray> phoneme;
  phoneme->SetName(names::Phoneme);
  vtkNew<vtkDoubleArray> confidence;
  confidence->SetName(names::Confidence);
  bool anyConfidence = false;
  for (const auto& s : segments)
  {
    start->InsertNextValue(s.Start);
    end->InsertNextValue(s.End);
    phoneme->InsertNextValue(s.Label);
    confidence->InsertNextValue(s.Confidence);
    anyConfidence = anyConfidence || s.Confidence >= 0;
  }
  table->Initialize();
  table->AddColumn(start);
  table->AddColumn(end);
  table->AddColumn(phoneme);
  if (anyConfidence)
  {
    table->AddColumn(confidence);
  }
}

std::vector<PhonemeSegment> TableToSegments(vtkTable* table)
{
  if (!table)
  {
    throw SegmentFormatError("segment table", 0, "no table");
  }
  auto* start = vtkDataArray::SafeDownCast(table->GetColumnByName(names::Start));
  auto* end = vtkDataArray::SafeDownCast(table->GetColumnByName(names::End));
  vtkAbstractArray* phoneme = table->GetColumnByName(names::Phoneme);
  auto* confidence = vtkDataArray::SafeDownCast(table->GetColumnByName(names::Confidence));
  for (auto [array, name] : { std::pair<vtkAbstractArray*, const char*>{ start, names::Start },
         { end, names::End }, { phoneme, names::Phoneme } })
  {
    if (!array)
    {
      throw SegmentFormatError("segment table", 0, std::string("no numeric column '") + name + "'");
    }
  }
  std::vector<PhonemeSegment> segments(static_cast<std::size_t>(table->GetNumberOfRows()));
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    auto& s = segments[static_cast<std::size_t>(r)];
    s.Start = start->GetTuple1(r);
    s.End = end->GetTuple1(r);
    s.Label = phoneme->GetVariantValue(r).ToString();
    s.Confidence = confidence ? confidence->GetTuple1(r) : -1.0;
  }
  return segments;
}
} // namespace articulate
