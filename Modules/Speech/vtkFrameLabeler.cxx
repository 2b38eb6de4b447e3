#include "vtkFrameLabeler.h"

#include "ArticulateArrayNames.h"
#include "BeepSynchronization.h"
#include "PhonemeSegmentTable.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <cmath>

vtkStandardNewMacro(vtkFrameLabeler);

vtkFrameLabeler::vtkFrameLabeler()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
}

namespace
{
template <typename Array>
Array* Column(vtkTable* table, const char* name)
{
  vtkNew<Array> a;
  a->SetName(name);
  table->AddColumn(a);
  return a;
}
} // namespace

int vtkFrameLabeler::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* input = vtkTable::GetData(inputVector[0], 0);
  vtkTable* frames = vtkTable::GetData(outputVector, 0);
  vtkTable* triphones = vtkTable::GetData(outputVector, 1);
  std::vector<articulate::PhonemeSegment> segments;
  try
  {
    segments = articulate::TableToSegments(input);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  int count = this->NumberOfFrames;
  if (count == 0 && !segments.empty())
  {
    count = static_cast<int>(std::ceil((segments.back().End - this->FirstFrameTime) * this->FrameRate));
    count = std::max(count, 0);
  }
  const auto labels = articulate::LabelFrames(segments, this->FirstFrameTime, this->FrameRate, count);
  frames->Initialize();
  auto* frame = Column<vtkIntArray>(frames, articulate::names::Frame);
  auto* time = Column<vtkDoubleArray>(frames, articulate::names::Time);
  auto* phoneme = Column<vtkStringArray>(frames, articulate::names::Phoneme);
  auto* viseme = Column<vtkIntArray>(frames, articulate::names::IsViseme);
  for (const auto& l : labels)
  {
    frame->InsertNextValue(l.Frame);
    time->InsertNextValue(l.Time);
    phoneme->InsertNextValue(l.Phoneme);
    viseme->InsertNextValue(l.IsViseme ? 1 : 0);
  }
  triphones->Initialize();
  auto* previous = Column<vtkStringArray>(triphones, "Previous");
  auto* current = Column<vtkStringArray>(triphones, articulate::names::Phoneme);
  auto* next = Column<vtkStringArray>(triphones, "Next");
  auto* first = Column<vtkIntArray>(triphones, "FirstFrame");
  auto* last = Column<vtkIntArray>(triphones, "LastFrame");
  auto* start = Column<vtkDoubleArray>(triphones, articulate::names::Start);
  auto* end = Column<vtkDoubleArray>(triphones, articulate::names::End);
  for (const auto& t : articulate::ExtractTriphones(labels))
  {
    previous->InsertNextValue(t.Previous);
    current->InsertNextValue(t.Phoneme);
    next->InsertNextValue(t.Next);
    first->InsertNextValue(t.FirstFrame);
    last->InsertNextValue(t.LastFrame);
    start->InsertNextValue(t.Start);
    end->InsertNextValue(t.End);
  }
  return 1;
}

void vtkFrameLabeler::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FrameRate: " << this->FrameRate << "\n";
  os << indent << "NumberOfFrames: " << this->NumberOfFrames << "\n";
  os << indent << "FirstFrameTime: " << this->FirstFrameTime << "\n";
}
